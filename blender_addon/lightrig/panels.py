"""The Light Rig panel in World properties: the button, its options, and a picture of the last
rig it made."""

import bpy

from .operators import PICTURE, SUMMARY, LIGHTRIG_OT_extract


class LIGHTRIG_PT_world(bpy.types.Panel):
    bl_label = "Light Rig"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "world"

    @classmethod
    def poll(cls, context):
        return context.scene.world is not None

    def draw(self, context):
        layout = self.layout
        settings = context.window_manager.lightrig
        layout.prop(settings, "lights")
        layout.prop(settings, "lambda_")
        layout.prop(settings, "world_mode")
        op = layout.operator(LIGHTRIG_OT_extract.bl_idname, icon="LIGHT_SUN")
        op.lights = settings.lights
        op.lambda_ = settings.lambda_
        op.world_mode = settings.world_mode
        picture = context.scene.get(PICTURE)
        if picture is not None:  # the last rig made: where its lights are, at a glance
            box = layout.box()
            box.label(text=context.scene.get(SUMMARY, ""), icon="LIGHT_SUN")
            picture.preview_ensure()
            box.template_icon(icon_value=picture.preview.icon_id, scale=10.0)
            box.label(text="Image Editor: %s" % picture.name, icon="IMAGE_DATA")


class LightRigSettings(bpy.types.PropertyGroup):
    """The panel's options, passed to the operator."""

    lights: LIGHTRIG_OT_extract.__annotations__["lights"]
    lambda_: LIGHTRIG_OT_extract.__annotations__["lambda_"]
    world_mode: LIGHTRIG_OT_extract.__annotations__["world_mode"]

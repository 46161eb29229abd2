"""The Light Rig panel in World properties: the button and its options, what the world's HDRI
will give (or why it cannot, or why the binary may not), and a picture of the last rig made."""

import bpy

from . import rig_builder, world
from .core import binary
from .operators import ERRORS, PICTURE, SUMMARY, LIGHTRIG_OT_extract
from .preferences import binary_preference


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
        settings = context.scene.lightrig
        lights = layout.row()
        lights.enabled = not settings.use_target_error  # the target picks the count
        lights.prop(settings, "lights")
        target = layout.row(heading="Target Error")
        target.prop(settings, "use_target_error", text="")
        field = target.row()
        field.enabled = settings.use_target_error
        field.prop(settings, "target_error", text="")
        layout.prop(settings, "lambda_")
        layout.prop(settings, "world_mode")
        layout.prop(settings, "source")
        if settings.source != "IMAGE":
            layout.prop(settings, "bake_size")
        layout.prop(settings, "measure")
        # The world as the button would read it, so that a problem shows before the click.
        try:
            reading = world.plan(rig_builder.source_world(context.scene.world), settings.source)
        except ValueError as e:
            reading = None
            layout.label(text=str(e), icon="ERROR")
        program = binary.problem(binary_preference(context))
        if program:
            layout.label(text=program, icon="ERROR")
        row = layout.row()
        row.enabled = reading is not None
        op = row.operator(LIGHTRIG_OT_extract.bl_idname, icon="LIGHT_SUN")
        op.lights = settings.lights
        op.use_target_error, op.target_error = settings.use_target_error, settings.target_error
        op.lambda_ = settings.lambda_
        op.world_mode = settings.world_mode
        op.source, op.bake_size, op.measure = settings.source, settings.bake_size, settings.measure
        if reading is not None and reading.baked_because:
            box = layout.box()
            width = int(settings.bake_size)
            box.label(text="The world will be baked by Cycles, %d × %d" % (width, width // 2), icon="RENDER_STILL")
            for line in reading.baked_because:
                box.label(text=line)
        if reading is not None and reading.left_out:
            box = layout.box()
            box.label(text="The lights will leave out", icon="INFO")
            for note in reading.left_out:
                box.label(text=note)
        picture = context.scene.get(PICTURE)
        if picture is not None:  # the last rig made: where its lights are, at a glance
            box = layout.box()
            box.label(text=context.scene.get(SUMMARY, ""), icon="LIGHT_SUN")
            if ERRORS in context.scene:
                box.label(text=context.scene[ERRORS], icon="INFO")
            picture.preview_ensure()
            box.template_icon(icon_value=picture.preview.icon_id, scale=10.0)
            box.label(text="Image Editor: %s" % picture.name, icon="IMAGE_DATA")


class LightRigSettings(bpy.types.PropertyGroup):
    """The panel's options, kept with the scene (and saved with the file), passed to the
    operator."""

    lights: LIGHTRIG_OT_extract.__annotations__["lights"]
    use_target_error: LIGHTRIG_OT_extract.__annotations__["use_target_error"]
    target_error: LIGHTRIG_OT_extract.__annotations__["target_error"]
    lambda_: LIGHTRIG_OT_extract.__annotations__["lambda_"]
    world_mode: LIGHTRIG_OT_extract.__annotations__["world_mode"]
    source: LIGHTRIG_OT_extract.__annotations__["source"]
    bake_size: LIGHTRIG_OT_extract.__annotations__["bake_size"]
    measure: LIGHTRIG_OT_extract.__annotations__["measure"]

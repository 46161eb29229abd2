"""Add-on preferences: where the lightrig binary is."""

import bpy

from .core import binary


class LIGHTRIG_AP_preferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    binary: bpy.props.StringProperty(
        name="lightrig binary",
        description="Path of the lightrig program; empty uses the one bundled with the add-on, then the one on PATH",
        subtype="FILE_PATH",
        default="",
    )

    def draw(self, context):
        self.layout.prop(self, "binary")
        # The binary the button runs, and whether it is of the add-on's version, before a click.
        problem = binary.problem(self.binary)
        if problem:
            self.layout.label(text=problem, icon="ERROR")
        else:
            path = binary.find(self.binary)
            self.layout.label(text="Runs %s, lightrig %s" % (path, binary.version(path)), icon="CHECKMARK")


def binary_preference(context):
    addon = context.preferences.addons.get(__package__)
    return addon.preferences.binary if addon else ""

"""lightrig: a button that turns the world's HDRI into a light rig.

World properties > Light Rig > Extract Lights runs the lightrig program on the world's
Environment Texture, or on the world baked by Cycles when it is not one image (a Sky Texture,
say: bake.py), and builds the rig (Sun lights under one empty) with the same builder the
`lightrig export --format blender` scripts embed. File > Import > Light Rig (.json) reads a rig
file made on the command line.
"""

import bpy

from . import operators, panels, preferences

classes = (
    preferences.LIGHTRIG_AP_preferences,
    operators.LIGHTRIG_OT_extract,
    operators.LIGHTRIG_OT_import_rig,
    panels.LightRigSettings,
    panels.LIGHTRIG_PT_world,
)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.lightrig = bpy.props.PointerProperty(type=panels.LightRigSettings)
    bpy.types.TOPBAR_MT_file_import.append(operators.menu_import)


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(operators.menu_import)
    del bpy.types.Scene.lightrig
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)

"""Builds a lightrig rig in a Blender scene.

This one module is shared by the add-on and by the scripts that `lightrig export --format
blender` writes, which embed this file verbatim: a single source of truth for how a rig becomes
Blender lights. It needs only bpy and mathutils.

Conventions (lightrig's rig frame is Blender's world frame, so no axis change is needed):
- A rig light of irradiance E (linear Rec. 709 RGB, at normal incidence) becomes a Sun light
  with strength Y(E) = 0.2126 R + 0.7152 G + 0.0722 B in W/m^2 and colour E / Y(E) in scene
  linear, so strength x colour = E; Cycles normalises the sun disk, so E holds for any angle
  (../shared/REFERENCE.md).
- The sun's angle is the light's angular diameter; a sun shines along its local -Z, so its
  rotation turns +Z towards the light's direction.
- A rig may be turned as a whole (`build_rig`'s rotation: how the add-on follows the world's
  texture coordinates); the residual world turns with it.
"""

import math
import os

import bpy
from mathutils import Color, Matrix, Vector

REC709 = (0.2126, 0.7152, 0.0722)
TAG = "lightrig"  # custom property on every datablock the builder creates
RIG = "lightrig_rig"  # on a rig's collection: the rig's name, which Blender numbers if another scene has it
ORIGINAL = "lightrig_original"  # on a world the builder made: the world it was made from


def luminance(rgb):
    """Rec. 709 luminance of a linear RGB triple."""
    return sum(w * c for w, c in zip(REC709, rgb))


def residual_is_empty(rig):
    """True when the rig's residual holds no light: lightrig then writes no residual image, and
    the world the builder makes is black."""
    return all(e <= 0.0 for e in rig["residual"]["energy"])


def sun_strength_and_colour(irradiance):
    """(strength in W/m^2, colour) of a Sun light with irradiance E at normal incidence: E is
    linear Rec. 709, as every rig is, and the colour is in the file's scene linear space (its
    working space, a choice from Blender 5.0), as Blender converts the residual's image."""
    y = luminance(irradiance)
    if y <= 0.0:
        return 0.0, (1.0, 1.0, 1.0)
    return y, tuple(Color([c / y for c in irradiance]).from_rec709_linear_to_scene_linear())


def _remove_previous(name, scene):
    """Deletes what an earlier build of the same name made in `scene`, so a rebuild does not
    duplicate; a rig that other scenes show too is only taken out of this one."""
    for old in [c for c in scene.collection.children if c.get(TAG) and c.get(RIG, c.name) == name]:
        if old.users > 1:
            scene.collection.children.unlink(old)
            continue
        for obj in list(old.objects):
            data = obj.data
            bpy.data.objects.remove(obj, do_unlink=True)
            if data is not None and data.users == 0:
                bpy.data.lights.remove(data)
        bpy.data.collections.remove(old)


def _shown_elsewhere(world, scene):
    return any(other.world == world for other in bpy.data.scenes if other != scene)


def _rig_world(scene, name, residual_image, original=None, camera_sees_original=False, strength=1.0, rotation=None):
    """A world for `scene` lit by the residual image (black for `residual_image` None: an empty
    residual), at `strength`, turned with the rig by `rotation`. It replaces an earlier build's
    world that no other scene shows.

    With an `original` world, the world is a copy of it (its other nodes, its volume) whose
    output shows the residual; with `camera_sees_original`, camera rays still see what the
    original showed (Light Path "Is Camera Ray"). Without one, a new world shows the residual
    alone."""
    for old in {scene.world, bpy.data.worlds.get(name)} - {None, original}:
        if old.get(TAG) and not _shown_elsewhere(old, scene):
            images = residual_images(old)
            bpy.data.worlds.remove(old)
            for image in images:
                if image.users == 0:
                    bpy.data.images.remove(image)
    shown = original is not None and original.node_tree is not None and world_output(original.node_tree) is not None
    world = original.copy() if shown else bpy.data.worlds.new(name)
    world.name = name
    world[TAG] = True
    if original is not None:
        world[ORIGINAL] = original  # so that a rebuild starts again from it: a reference, kept through a rename
    if bpy.app.version < (5, 0, 0):
        world.use_nodes = True  # always on, and deprecated, from Blender 5.0
    nodes, links = world.node_tree.nodes, world.node_tree.links
    if shown:
        output = world_output(world.node_tree)
        # What the output showed: a Background, or a mix of them (a backplate world).
        surface = output.inputs["Surface"]
        original_shader = surface.links[0].from_socket if surface.is_linked else None
    else:
        nodes.clear()
        output = nodes.new("ShaderNodeOutputWorld")
        original_shader = None
    background = nodes.new("ShaderNodeBackground")
    background.inputs["Strength"].default_value = strength
    if residual_image is None:
        background.inputs["Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    else:
        texture = nodes.new("ShaderNodeTexEnvironment")
        # Not check_existing: that would give back the pixels an earlier build read from this
        # path, where a re-export has since written another residual.
        texture.image = bpy.data.images.load(residual_image)
        texture.image[TAG] = True
        if rotation is not None:
            links.new(_residual_lookup(nodes, links, rotation), texture.inputs["Vector"])
        links.new(texture.outputs["Color"], background.inputs["Color"])
    if camera_sees_original and original_shader is not None:
        path = nodes.new("ShaderNodeLightPath")
        mix = nodes.new("ShaderNodeMixShader")
        links.new(path.outputs["Is Camera Ray"], mix.inputs["Fac"])
        links.new(background.outputs["Background"], mix.inputs[1])
        links.new(original_shader, mix.inputs[2])
        links.new(mix.outputs["Shader"], output.inputs["Surface"])
    else:
        links.new(background.outputs["Background"], output.inputs["Surface"])
    return world


def residual_images(world):
    """The residual images this builder loaded that `world`'s nodes show."""
    nodes = world.node_tree.nodes if world is not None and world.node_tree is not None else ()
    return [node.image for node in nodes if node.type == "TEX_ENVIRONMENT" and node.image is not None and node.image.get(TAG)]


def _residual_lookup(nodes, links, rotation):
    """The Vector at which the residual, a lat-long image in the rig's frame, shows what the
    world's direction d sees: the rig is put in the world by `rotation` F, so d is F⁻¹·d = Fᵀ·d
    in the rig. A Mapping of Point type feeds R·S·d (Generated coordinates are d, for a world):
    R·S = Fᵀ, with S = −1 along X where F is a reflection."""
    turn_back = Matrix(rotation).transposed()
    signs = (-1.0 if turn_back.determinant() < 0.0 else 1.0, 1.0, 1.0)
    mapping = nodes.new("ShaderNodeMapping")
    mapping.inputs["Rotation"].default_value = (turn_back @ Matrix.Diagonal(signs)).to_euler("XYZ")
    mapping.inputs["Scale"].default_value = signs
    links.new(nodes.new("ShaderNodeTexCoord").outputs["Generated"], mapping.inputs["Vector"])
    return mapping.outputs["Vector"]


def source_world(world):
    """The world a rig should be made from: `world`, or, for a world this builder made, the
    world it was made from (named, in files made before it was kept by reference). Raises
    ValueError for a world this builder made from none, or from one no longer in the file: its
    light is the rig's residual, not a map to find lights in."""
    if world is None or not world.get(TAG):
        return world
    original = world.get(ORIGINAL)
    if isinstance(original, str):
        original = bpy.data.worlds.get(original)
    if original is None:
        raise ValueError("The world %s is a light rig's residual, made from no world now in the file: "
                         "choose a world with an HDRI" % world.name)
    return original


def world_output(tree):
    """The World Output node Cycles renders `tree` through, or None: Blender's own choice, the
    active one of those for Cycles, else of those for all renderers. The rig is Cycles' (its
    suns' angles are normalised as Cycles does, module notes)."""
    return tree.get_output_node("CYCLES")


def build_rig(
    rig, residual_image=None, world_mode="residual", name=None, rotation=None, scene=None,
    original_world=None, world_strength=1.0,
):
    """Creates the rig's Sun lights in a collection, all parented to one empty, and returns the
    empty.

    rig: the parsed rig file (schema lightrig/1).
    residual_image: path of the residual's lat-long EXR, for the world modes that use it (None
        for an empty residual, which lightrig writes no image for).
    world_mode: "residual" (the world becomes the residual), "camera" (camera rays see the
        current world, every other ray the residual) or "keep" (the world is left alone).
    rotation: a 3x3 rotation, or reflection, applied to the whole rig and its residual (what
        turns the world's texture coordinates).
    original_world: the world whose Environment Texture the rig came from; the residual world
        is made from a copy of it.
    world_strength: that world's Background strength, given to the residual too.
    """
    if rig.get("schema") != "lightrig/1":
        raise ValueError("not a lightrig/1 rig file")
    scene = scene or bpy.context.scene
    if not name:
        # Named after its map; a rig written by hand names none (its callers name it for its
        # file).
        source = rig.get("source")
        name = "LightRig " + source["path"].replace("\\", "/").rsplit("/", 1)[-1] if source else "LightRig"
    _remove_previous(name, scene)

    collection = bpy.data.collections.new(name)
    collection[TAG], collection[RIG] = True, name
    scene.collection.children.link(collection)

    root = bpy.data.objects.new(name, None)
    root[TAG] = True
    root.empty_display_type = "SPHERE"
    collection.objects.link(root)
    if rotation is not None:
        root.matrix_world = Matrix(rotation).to_4x4()

    up = Vector((0.0, 0.0, 1.0))
    for item in rig["lights"]:
        strength, colour = sun_strength_and_colour(item["irradiance"])
        light = bpy.data.lights.new(item["id"], type="SUN")
        light[TAG] = True
        light.energy = strength
        light.color = colour
        light.angle = min(float(item["angular_diameter"]), math.pi)
        obj = bpy.data.objects.new(item["id"], light)
        obj[TAG] = True
        obj.rotation_mode = "QUATERNION"
        obj.rotation_quaternion = up.rotation_difference(Vector(item["direction"]))
        collection.objects.link(obj)
        obj.parent = root

    if world_mode in ("residual", "camera"):
        if residual_image is None and not residual_is_empty(rig):
            raise ValueError("world mode %r needs the residual image" % world_mode)
        scene.world = _rig_world(
            scene, name + " world", residual_image, original=original_world,
            camera_sees_original=(world_mode == "camera"), strength=world_strength, rotation=rotation,
        )
    elif world_mode != "keep":
        raise ValueError("unknown world mode %r" % world_mode)
    return root


def beside_script(script_file, name):
    """The path of `name`, a file lightrig wrote beside the script `script_file` (for the scripts
    `lightrig export` writes: their residual image). Blender's Text editor runs a text with
    __file__ set to "<blend file>/<text name>", a path where nothing is, so the script's folder
    is then that of the file the text was opened from, or, for a text pasted in, the blend
    file's."""
    folders = [os.path.dirname(os.path.abspath(script_file))]
    text = bpy.data.texts.get(os.path.basename(script_file))
    if text is not None and text.filepath:
        folders.append(os.path.dirname(bpy.path.abspath(text.filepath)))
    if bpy.data.filepath:
        folders.append(bpy.path.abspath("//"))
    for path in (os.path.join(folder, name) for folder in folders):
        if os.path.isfile(path):
            return path
    raise FileNotFoundError(
        "lightrig: the rig's residual image %s is not beside this script (looked in %s): keep the two "
        "files together, and open the script from its file (Text > Open) to run it in Blender"
        % (name, ", ".join(dict.fromkeys(folders))))

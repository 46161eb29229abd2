"""Builds a lightrig rig in a Blender scene.

This one module is shared by the add-on and by the scripts that `lightrig export --format
blender` writes, which embed this file verbatim: a single source of truth for how a rig becomes
Blender lights. It needs only bpy and mathutils.

Conventions (lightrig's rig frame is Blender's world frame, so no axis change is needed):
- A rig light of irradiance E (RGB, at normal incidence) becomes a Sun light with strength
  Y(E) = 0.2126 R + 0.7152 G + 0.0722 B in W/m^2 and colour E / Y(E), so strength x colour = E;
  Cycles normalises the sun disk, so E holds for any angle (../shared/REFERENCE.md).
- The sun's angle is the light's angular diameter; a sun shines along its local -Z, so its
  rotation turns +Z towards the light's direction.
- A mirror ball is the exception: lightrig's camera looks along +X at it (Debevec's frame, the
  lat-long centre), Cycles' along +Y (the ball's centre shows -Y, its right +X, its top +Z), so
  Blender sees at Rz(90 deg).d what lightrig's rig puts at d (`texture_frame`).
"""

import math

import bpy
from mathutils import Matrix, Vector

REC709 = (0.2126, 0.7152, 0.0722)
TAG = "lightrig"  # custom property on every datablock the builder creates
ORIGINAL = "lightrig_original"  # on a world the builder made: the world it was made from


def luminance(rgb):
    """Rec. 709 luminance of a linear RGB triple."""
    return sum(w * c for w, c in zip(REC709, rgb))


def residual_is_empty(rig):
    """True when the rig's residual holds no light: lightrig then writes no residual image, and
    the world the builder makes is black."""
    return all(e <= 0.0 for e in rig["residual"]["energy"])


def sun_strength_and_colour(irradiance):
    """(strength in W/m^2, colour) of a Sun light with irradiance E at normal incidence."""
    y = luminance(irradiance)
    if y <= 0.0:
        return 0.0, (1.0, 1.0, 1.0)
    return y, tuple(c / y for c in irradiance)


def texture_frame(texture):
    """The rotation that takes directions of lightrig's rig frame to those of `texture`'s image
    as Blender maps it: None (the identity) for equirectangular, Rz(90 deg) for a mirror ball
    (module notes)."""
    if texture.projection == "MIRROR_BALL":
        return Matrix.Rotation(math.radians(90.0), 3, "Z")
    return None


def _remove_previous(name):
    """Deletes what an earlier build of the same name made, so a rebuild does not duplicate."""
    old = bpy.data.collections.get(name)
    if old is None or not old.get(TAG):
        return
    for obj in list(old.objects):
        data = obj.data
        bpy.data.objects.remove(obj, do_unlink=True)
        if data is not None and data.users == 0:
            bpy.data.lights.remove(data)
    bpy.data.collections.remove(old)


def _rig_world(name, residual_image, original=None, camera_sees_original=False, strength=1.0):
    """A world lit by the residual image (black for `residual_image` None: an empty residual).

    With an `original` world that has an Environment Texture, the world is a copy of it in which
    a second Environment Texture shows the residual through the same texture coordinates (the
    same Mapping), at the original Background's `strength`; with `camera_sees_original`, camera
    rays still see the original (Light Path "Is Camera Ray"). Without one, a new world shows
    the residual alone."""
    old = bpy.data.worlds.get(name)
    if old is not None and old.get(TAG) and old is not original:
        bpy.data.worlds.remove(old)
    try:
        source = environment_texture(lighting_background(original))
    except ValueError:  # no world, or none lit by a Background: the residual alone
        source = None
    world = original.copy() if source is not None else bpy.data.worlds.new(name)
    world.name = name
    world[TAG] = True
    if original is not None:
        world[ORIGINAL] = original.name  # so that a rebuild starts again from the original
    if bpy.app.version < (5, 0, 0):
        world.use_nodes = True  # always on, and deprecated, from Blender 5.0
    nodes, links = world.node_tree.nodes, world.node_tree.links
    if source is None:
        nodes.clear()
        output = nodes.new("ShaderNodeOutputWorld")
        original_shader = None
    else:
        source = world.node_tree.nodes[source.name]  # the copy's, which keeps node names
        output = world_output(world.node_tree)
        # What the output showed: a Background, or a mix of them (a backplate world).
        original_shader = output.inputs["Surface"].links[0].from_socket if output.inputs["Surface"].is_linked else None
    background = nodes.new("ShaderNodeBackground")
    background.inputs["Strength"].default_value = strength
    if residual_image is None:
        background.inputs["Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    else:
        texture = nodes.new("ShaderNodeTexEnvironment")
        texture.image = bpy.data.images.load(residual_image, check_existing=True)
        vector, frame = None, None
        if source is not None:
            vector = source.inputs["Vector"].links[0].from_socket if source.inputs["Vector"].is_linked else None
            frame = texture_frame(source)
        if frame is not None:
            # The residual is lat-long in the rig frame: turn the mirror ball's directions back.
            if vector is None:
                vector = nodes.new("ShaderNodeTexCoord").outputs["Generated"]
            turn = nodes.new("ShaderNodeMapping")
            turn.inputs["Rotation"].default_value = frame.transposed().to_euler("XYZ")
            links.new(vector, turn.inputs["Vector"])
            vector = turn.outputs["Vector"]
        if vector is not None:
            links.new(vector, texture.inputs["Vector"])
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


def source_world(world):
    """The world a rig should be made from: `world`, or, for a world this builder made, the
    world it was made from."""
    if world is not None and world.get(TAG) and world.get(ORIGINAL) in bpy.data.worlds:
        return bpy.data.worlds[world[ORIGINAL]]
    return world


def lighting_background(world):
    """The Background node that lights `world`'s scene: the one its output shows, or, behind a
    Mix Shader keyed by Light Path "Is Camera Ray" (a backplate for the camera, an HDRI for the
    rest), the one every ray but the camera's sees. Raises ValueError with a message for the
    user."""
    if world is None:
        raise ValueError("The scene has no world")
    if world.node_tree is None:
        raise ValueError("The world has no node tree")
    output = world_output(world.node_tree)
    shader = feed(output.inputs["Surface"]) if output is not None else None
    if shader is None:
        raise ValueError("The world's output is not connected")
    while shader.node.type == "MIX_SHADER" and _keyed_by_camera_ray(shader.node):
        shader = feed(shader.node.inputs[1])  # Fac 0: the rays that are not the camera's
        if shader is None:
            raise ValueError("The world's Light Path mix shows nothing to the rays that light the scene")
    if shader.node.type != "BACKGROUND":
        raise ValueError(
            'The world\'s output is not fed by a Background node, nor by a Light Path "Is Camera Ray" mix of one'
        )
    return shader.node


def world_output(tree):
    """The World Output node Cycles renders `tree` through, or None: Blender's own choice, the
    active one of those for Cycles, else of those for all renderers. The rig is Cycles' (its
    suns' angles are normalised as Cycles does, module notes)."""
    return tree.get_output_node("CYCLES")


def _keyed_by_camera_ray(mix):
    fac = feed(mix.inputs["Fac"])
    return fac is not None and fac.node.type == "LIGHT_PATH" and fac.identifier == "Is Camera Ray"


def feed(socket):
    """The output socket whose link feeds `socket`, through any Reroute nodes; None if nothing
    does."""
    while socket.is_linked:
        source = socket.links[0].from_socket
        if source.node.type != "REROUTE":
            return source
        socket = source.node.inputs[0]
    return None


def upstream(socket, node_type):
    """The first node of `node_type` found walking links upstream from `socket`."""
    seen = set()
    stack = [link.from_node for link in socket.links]
    while stack:
        node = stack.pop()
        if node.name in seen:
            continue
        seen.add(node.name)
        if node.type == node_type:
            return node
        for inp in node.inputs:
            stack.extend(link.from_node for link in inp.links)
    return None


def environment_texture(background):
    """The Environment Texture node with an image that feeds `background`'s colour, or None."""
    texture = upstream(background.inputs["Color"], "TEX_ENVIRONMENT")
    return texture if texture is not None and texture.image is not None else None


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
    rotation: a 3x3 rotation, or reflection, applied to the whole rig (what turns the world's
        texture coordinates).
    original_world: the world whose Environment Texture the rig came from; the residual world
        is made from a copy of it, keeping its texture coordinates.
    world_strength: that world's Background strength, given to the residual too.
    """
    if rig.get("schema") != "lightrig/1":
        raise ValueError("not a lightrig/1 rig file")
    scene = scene or bpy.context.scene
    stem = rig["source"]["path"].replace("\\", "/").rsplit("/", 1)[-1]
    name = name or "LightRig " + stem
    _remove_previous(name)

    collection = bpy.data.collections.new(name)
    collection[TAG] = True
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
            name + " world", residual_image, original=original_world,
            camera_sees_original=(world_mode == "camera"), strength=world_strength,
        )
    elif world_mode != "keep":
        raise ValueError("unknown world mode %r" % world_mode)
    return root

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
from collections import namedtuple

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


def _rig_world(name, residual_image, original=None, camera_sees_original=False, strength=1.0, rotation=None):
    """A world lit by the residual image (black for `residual_image` None: an empty residual),
    at `strength`, turned with the rig by `rotation`.

    With an `original` world, the world is a copy of it (its other nodes, its volume) whose
    output shows the residual; with `camera_sees_original`, camera rays still see what the
    original showed (Light Path "Is Camera Ray"). Without one, a new world shows the residual
    alone."""
    old = bpy.data.worlds.get(name)
    if old is not None and old.get(TAG) and old is not original:
        bpy.data.worlds.remove(old)
    shown = original is not None and original.node_tree is not None and world_output(original.node_tree) is not None
    world = original.copy() if shown else bpy.data.worlds.new(name)
    world.name = name
    world[TAG] = True
    if original is not None:
        world[ORIGINAL] = original.name  # so that a rebuild starts again from the original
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
        texture.image = bpy.data.images.load(residual_image, check_existing=True)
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
    world it was made from."""
    if world is not None and world.get(TAG) and world.get(ORIGINAL) in bpy.data.worlds:
        return bpy.data.worlds[world[ORIGINAL]]
    return world


# An output socket and the group nodes entered, outermost first, on the way to it from the
# world's own node tree: what a walk needs to leave a group again at its Group Input.
Fed = namedtuple("Fed", "socket path")


def lighting_background(world):
    """The Background node that lights `world`'s scene, as the Fed of its output: the one its
    output shows, or, behind a Mix Shader keyed by Light Path "Is Camera Ray" (a backplate for
    the camera, an HDRI for the rest), the one every ray but the camera's sees; inside node
    groups too. Raises ValueError with a message for the user."""
    if world is None:
        raise ValueError("The scene has no world")
    if world.node_tree is None:
        raise ValueError("The world has no node tree")
    output = world_output(world.node_tree)
    shader = feed(output.inputs["Surface"]) if output is not None else None
    if shader is None:
        raise ValueError("The world's output is not connected")
    while shader.socket.node.type == "MIX_SHADER" and _keyed_by_camera_ray(shader):
        shader = feed(shader.socket.node.inputs[1], shader.path)  # Fac 0: the rays not the camera's
        if shader is None:
            raise ValueError("The world's Light Path mix shows nothing to the rays that light the scene")
    if shader.socket.node.type != "BACKGROUND":
        raise ValueError(
            'The world\'s output is not fed by a Background node, nor by a Light Path "Is Camera Ray" mix of one'
        )
    return shader


def world_output(tree):
    """The World Output node Cycles renders `tree` through, or None: Blender's own choice, the
    active one of those for Cycles, else of those for all renderers. The rig is Cycles' (its
    suns' angles are normalised as Cycles does, module notes)."""
    return tree.get_output_node("CYCLES")


def _keyed_by_camera_ray(mix):
    fac = feed(mix.socket.node.inputs["Fac"], mix.path)
    return fac is not None and fac.socket.node.type == "LIGHT_PATH" and fac.socket.identifier == "Is Camera Ray"


def feed(socket, path=()):
    """The Fed of the output socket whose link feeds `socket`, reached with the group nodes of
    `path` entered; None if nothing does. The walk goes through Reroutes and muted nodes (as
    Blender does, along their internal links), into a node group at its active Group Output and
    out of it at its Group Input."""
    return _walk(socket, path)[1]


def value(socket, path=()):
    """The value `socket` takes when it is the same for every ray: its own, the one a node group
    is given for it, or what Value, Combine XYZ and Math nodes make of such values (a slider's
    angle in degrees made a rotation, say); None if other nodes set it."""
    last, fed = _walk(socket, path)
    node = fed.socket.node if fed is not None else None
    if node is None:
        result = last.default_value
    elif node.type == "VALUE":
        result = node.outputs[0].default_value
    elif node.type == "COMBXYZ":
        result = [value(s, fed.path) for s in node.inputs]
        result = None if None in result else Vector(result)
    elif node.type == "MATH" and node.operation in _MATH:
        operation, arity = _MATH[node.operation]
        args = [value(s, fed.path) for s in node.inputs[:arity]]
        if None in args:
            return None
        result = operation(*args)
        result = min(max(result, 0.0), 1.0) if node.use_clamp else result
    else:
        return None
    if result is None:
        return None
    # Blender's implicit conversions (a group's input may be of another type than the socket it
    # feeds): a float fills a vector, a vector is averaged into a float.
    vector = hasattr(result, "__len__")
    if socket.type == "VECTOR" and not vector:
        return Vector((result, result, result))
    if socket.type == "VALUE" and vector:
        return sum(result[:3]) / 3.0
    return result


# The Math operations `value` evaluates, as Blender defines them (a division by 0 gives 0).
_MATH = {
    "ADD": (lambda a, b: a + b, 2),
    "SUBTRACT": (lambda a, b: a - b, 2),
    "MULTIPLY": (lambda a, b: a * b, 2),
    "DIVIDE": (lambda a, b: a / b if b != 0.0 else 0.0, 2),
    "MULTIPLY_ADD": (lambda a, b, c: a * b + c, 3),
    "RADIANS": (math.radians, 1),
    "DEGREES": (math.degrees, 1),
}


def _walk(socket, path):
    """(the last input socket `feed`'s walk reaches, the Fed that feeds it or None)."""
    while socket.is_linked:
        link = socket.links[0]
        if link.is_muted:
            return socket, None
        source, node = link.from_socket, link.from_node
        if node.type == "REROUTE":
            socket = node.inputs[0]
        elif node.mute:
            through = next((l.from_socket for l in node.internal_links if l.to_socket == source), None)
            if through is None:
                return socket, None
            socket = through
        elif node.type == "GROUP" and node.node_tree is not None:
            inner = next((n for n in node.node_tree.nodes if n.type == "GROUP_OUTPUT" and n.is_active_output), None)
            if inner is None:
                return socket, None
            socket, path = _by_identifier(inner.inputs, source.identifier), path + (node,)
        elif node.type == "GROUP_INPUT" and path:
            socket, path = _by_identifier(path[-1].inputs, source.identifier), path[:-1]
        else:
            return socket, Fed(source, path)
    return socket, None


def _by_identifier(sockets, identifier):
    return next(s for s in sockets if s.identifier == identifier)


def environment_texture(background):
    """The Fed of the first Environment Texture found upstream of `background`'s (a Fed) colour,
    or None if there is none or it has no image."""
    stack = [feed(background.socket.node.inputs["Color"], background.path)]
    seen = set()
    while stack:
        fed = stack.pop()
        if fed is None:
            continue
        node = fed.socket.node
        key = (node.as_pointer(),) + tuple(group.as_pointer() for group in fed.path)
        if key in seen:
            continue
        seen.add(key)
        if node.type == "TEX_ENVIRONMENT":
            return fed if node.image is not None else None
        stack.extend(feed(socket, fed.path) for socket in node.inputs)
    return None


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
            camera_sees_original=(world_mode == "camera"), strength=world_strength, rotation=rotation,
        )
    elif world_mode != "keep":
        raise ValueError("unknown world mode %r" % world_mode)
    return root

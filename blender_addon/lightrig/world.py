"""Reading the world's HDRI set-up as Cycles renders it: the Background that lights the scene,
its Environment Texture and the image's file, the turns of the texture's coordinates, the
values of its settings, and what of it a rig cannot carry; and, from that, whether the button
reads the image's file or bakes the world (`plan`, bake.py).

The world's nodes are walked as Cycles evaluates them: from the World Output Cycles renders,
through Reroutes and muted nodes, into node groups and out of them again, with the settings
that constant nodes make evaluated (`feed`, `value`).

A mirror ball is read in lightrig's frame and shown in Cycles': lightrig's camera looks along
+X at it (Debevec's frame, the lat-long centre), Cycles' along +Y (the ball's centre shows -Y,
its right +X, its top +Z), so Blender sees at Rz(90 deg).d what lightrig's rig puts at d
(`texture_frame`).
"""

import math
import os
from collections import namedtuple

import bpy
from mathutils import Euler, Matrix, Vector

from . import bake, rig_builder


# An output socket and the group nodes entered, outermost first, on the way to it from the
# world's own node tree: what a walk needs to leave a group again at its Group Input.
Fed = namedtuple("Fed", "socket path")


# What a rig needs of a world: its Environment Texture node (None for a world that is baked),
# its Background's strength, the rotation (or reflection) that takes the rig's frame to the
# world's, what it cannot carry, and why the world is baked (lines for the user; empty if not).
Reading = namedtuple("Reading", "texture strength rotation left_out baked_because")


class NotAnImage(ValueError):
    """A world that lights the scene, though not from one Environment Texture: a bake sees it."""


# Where the lights are found (the Source option).
SOURCES = [
    ("AUTO", "Automatic", "The world's image file when the rig can carry the world as it is, else a bake of the world"),
    ("IMAGE", "Image File", "The file of the world's Environment Texture, read as it is"),
    ("BAKE", "Bake World", "The world as Cycles shows it to the rays that light the scene, rendered to a lat-long map"),
]

EEVEE_OUTPUT = "the world's separate EEVEE output, left as it is"


def plan(world, source="AUTO"):
    """The Reading the button works from, for `source` (SOURCES): the image's file (`read`), or
    a bake of the world when asked for, when the world is not lit by one image (a Sky Texture,
    two HDRIs mixed) or, for AUTO, when the image would leave out what the bake keeps (all
    but an EEVEE output). Raises ValueError with a message for the user."""
    try:
        reading = read(world)
    except NotAnImage as e:
        if source == "IMAGE":
            raise NotAnImage("%s (Source Bake World would bake it)" % e) from e
        return baked(world, [str(e)])
    beyond = _beyond_a_bake(world)
    kept = [note for note in reading.left_out if note not in beyond]
    if source == "BAKE":
        return baked(world, ["Source is Bake World"])
    if source == "AUTO" and kept:
        return baked(world, ["The image alone would leave out:"] + kept)
    return reading


def baked(world, because):
    """The Reading of `world` baked (bake.py): in the world's own frame at strength 1, leaving
    out only what a bake cannot see (`_beyond_a_bake`) and what the Light Path tells rays other
    than the camera's. Raises ValueError for a world with an image whose file is missing, which
    Cycles would bake as magenta (`missing_files`)."""
    missing = missing_files(world)
    if missing:
        raise ValueError("The world's image %s is not on disk: Cycles would bake it as magenta, its colour for a "
                         "missing image" % ", ".join(missing))
    notes = _beyond_a_bake(world)
    for name in sorted(bake.light_path_outputs(world.node_tree) - {"Is Camera Ray"}):
        notes.append("the Light Path's %s, baked as a camera ray sees it" % name)
    return Reading(None, 1.0, None, notes, because)


def read(world):
    """The Reading of `world`'s image, or raises ValueError (NotAnImage for a world a bake
    can see) with a message for the user."""
    texture, background = find_environment(world)
    notes = left_out(world, texture, background)
    strength = setting(background.socket.node, "Strength", background.path, notes)
    frame = coordinates_frame(texture, notes)
    node = texture.socket.node
    return Reading(node, strength, _product(frame, texture_frame(node)), notes, [])


def find_environment(world):
    """(Environment Texture, Background) that light `world`, each a Fed of its output, or
    raises ValueError (NotAnImage for a world lit otherwise) with a message for the user."""
    background = lighting_background(world)
    texture = environment_texture(background)
    if texture is None:
        sky = _upstream(background, "TEX_SKY") is not None
        raise NotAnImage(
            "No Environment Texture with an image feeds the world's Background"
            + (": a Sky Texture is procedural" if sky else "")
        )
    image = texture.socket.node.image
    if image.source == "MOVIE":
        raise NotAnImage("The world's Environment Texture shows a movie, which lightrig does not read")
    if not read_by_lightrig(image) and _in_memory_only(image):
        raise NotAnImage("The world's image %s is in Blender's memory alone (made or edited in Blender, not saved), "
                         "which lightrig does not read" % image.name)
    return texture, background


def left_out(world, texture, background):
    """What of the world's lighting the rig cannot carry, apart from the image's coordinates
    (`coordinates_frame`), as messages for the user: edits of the image not saved (to its file,
    which Cycles renders too, or to its packed copy, which lightrig reads), a colour space
    Blender converts it from, nodes that change the image's colours on its way to the
    Background, and an output of EEVEE's own, which the rig's world does not replace.
    `texture` and `background` are Fed."""
    notes = _eevee_apart(world)
    image = texture.socket.node.image
    if bake.unrendered_edits(image):
        notes.append(file_edits(image.name))
    if read_by_lightrig(image):  # else Blender decodes it for lightrig as Cycles renders it (image_file)
        if image.is_dirty and not bake.renders_from_file(image):
            notes.append("the packed image's unsaved edits (lightrig reads what was packed)")
        # Blender converts the file's values into the working space unless they are data
        # (Non-Color); lightrig converts them itself from a space it is told (`primaries_of`).
        working = working_space()
        space = image.colorspace_settings
        if not space.is_data and space.name not in (working, "scene_linear") and space.name not in LINEAR_PRIMARIES:
            notes.append("Blender's conversion of the image from %s to %s" % (space.name, working))
    colour = feed(background.socket.node.inputs["Color"], background.path)
    if colour.socket.node != texture.socket.node:
        notes.append("the %s node between the image and the Background" % colour.socket.node.name)
    return notes


# lightrig's --primaries for Blender's linear colour spaces that lightrig converts from as Blender
# does (to 1e-5 on the sample: the three working spaces Blender 5.0 offers, ACES2065-1, and
# Linear DCI-P3 D65, Display P3's primaries); from the others Blender converts (`left_out`).
LINEAR_PRIMARIES = {"Linear Rec.709": "rec709", "Linear Rec.2020": "rec2020", "ACEScg": "acescg",
                    "ACES2065-1": "aces2065-1", "Linear DCI-P3 D65": "display-p3"}


def working_space():
    """The blend file's working space: what Cycles renders in and Blender decodes images into
    (a choice of the file's from Blender 5.0, Linear Rec.709 before)."""
    return getattr(getattr(bpy.data, "colorspace", None), "working_space", "Linear Rec.709")


def working_primaries():
    """lightrig's --primaries for values in the working space, which lightrig converts to the
    rig's Rec. 709 and the builder back (rig_builder.sun_strength_and_colour). Raises
    ValueError for a space lightrig does not know."""
    space = working_space()
    if space not in LINEAR_PRIMARIES:
        raise ValueError("lightrig: the file's working space %s is none lightrig converts from (%s)"
                         % (space, ", ".join(LINEAR_PRIMARIES)))
    return LINEAR_PRIMARIES[space]


def primaries_of(texture):
    """lightrig's --primaries for the map it is handed of `texture` (None: a bake, in the
    working space): an OpenEXR or Radiance file in a linear space lightrig knows (ACEScg, say,
    which Blender 5.0 takes from a file's colorInteropID) is named as that space, which lightrig
    converts from as Blender does; anything else is in the working space, as Blender decodes it."""
    image = texture.image if texture is not None else None
    if image is not None and read_by_lightrig(image) and not image.colorspace_settings.is_data:
        return LINEAR_PRIMARIES.get(image.colorspace_settings.name) or working_primaries()
    return working_primaries()


def file_edits(name):
    """The note for an image `name` whose edits in Blender are not saved to its file."""
    return "the unsaved edits of %s (Cycles renders its file too: save it to light with them)" % name


def _beyond_a_bake(world):
    """What of `world` a bake leaves out as its image does: an output of EEVEE's own, which the
    rig's world does not replace, and the unsaved edits of images that Cycles renders from their
    files (bake.edited_images)."""
    return _eevee_apart(world) + [file_edits(name) for name in bake.edited_images(world)[1]]


def _eevee_apart(world):
    """[EEVEE_OUTPUT] if `world` has an output of EEVEE's own, else []."""
    tree = world.node_tree
    return [EEVEE_OUTPUT] if tree.get_output_node("EEVEE") != rig_builder.world_output(tree) else []


def setting(node, name, path, notes):
    """The value of `node`'s input `name`, reached with the group nodes of `path` entered: its
    own, the one a node group is given for it, or what constant nodes make (`value`). One that
    other nodes set is noted, and the input's own used."""
    socket = node.inputs[name]
    found = value(socket, path)
    if found is None:
        notes.append("the %s's linked %s (its own value is used)" % (node.name, name))
        return socket.default_value
    return found


def coordinates_frame(texture, notes):
    """The rotation, or reflection, that takes directions in the image's frame to the world's
    (None for the identity), from the nodes that feed the Vector of `texture` (a Fed); what of
    them the rig cannot carry goes to `notes`. Each Mapping or Vector Rotate node on the way
    turns the directions the texture looks up, d ↦ A·d, so what the image shows at t is seen
    from A⁻¹·t; the chain may start at a Texture Coordinate node, whose Object output is the
    direction in that object's space, M⁻¹·d, so that t is seen from M·t. The frame is the
    product of those inverses, the texture's nearest last."""
    frame = None
    fed = feed(texture.socket.node.inputs["Vector"], texture.path)
    while fed is not None:
        socket, node = fed.socket, fed.socket.node
        if node.type == "MAPPING":
            step = _mapping_inverse(node, fed.path, notes)
        elif node.type == "VECTOR_ROTATE":
            step = _vector_rotate_inverse(node, fed.path, notes)
        elif node.type == "TEX_COORD":
            if socket.identifier == "Object" and node.object is not None:
                frame = _product(_object_frame(node.object, notes), frame)
            elif socket.identifier not in ("Generated", "Object"):  # both the direction, for a world
                notes.append("the image's coordinates from the Texture Coordinate's %s output" % socket.name)
            break
        else:
            notes.append("the %s node on the image's Vector" % node.name)
            break
        frame = _product(step, frame)
        fed = feed(node.inputs["Vector"], fed.path)
    return frame


def _signs(values):
    return Matrix.Diagonal([math.copysign(1.0, v) for v in values])


def _uneven(magnitudes):
    return max(magnitudes) - min(magnitudes) > 1e-6 * max(magnitudes)


def _mapping_inverse(mapping, path, notes):
    """The Mapping feeds the texture R·S·d (Point, Vector and Normal types; plus its Location for
    Point) or S⁻¹·R⁻¹·d (Texture type). Of Scale only the signs count, a mirror: uneven
    magnitudes, like a Location, bend directions and are noted instead."""
    scale = setting(mapping, "Scale", path, notes)
    if _uneven([abs(v) for v in scale]):
        notes.append("the %s's uneven Scale" % mapping.name)
    if mapping.vector_type in ("POINT", "TEXTURE") and any(setting(mapping, "Location", path, notes)):
        notes.append("the %s's Location" % mapping.name)
    r = Euler(setting(mapping, "Rotation", path, notes), "XYZ").to_matrix()
    return r @ _signs(scale) if mapping.vector_type == "TEXTURE" else _signs(scale) @ r.transposed()


_AXES = {"X_AXIS": (1.0, 0.0, 0.0), "Y_AXIS": (0.0, 1.0, 0.0), "Z_AXIS": (0.0, 0.0, 1.0)}


def _vector_rotate_inverse(node, path, notes):
    """Vector Rotate feeds the texture R·(d − c) + c, or Rᵀ·(d − c) + c inverted; a Center c
    other than 0 bends directions."""
    if any(setting(node, "Center", path, notes)):
        notes.append("the %s's Center" % node.name)
    if node.rotation_type == "EULER_XYZ":
        r = Euler(setting(node, "Rotation", path, notes), "XYZ").to_matrix()
    else:
        axis = Vector(_AXES.get(node.rotation_type) or setting(node, "Axis", path, notes))
        if axis.length == 0.0:
            return None  # Blender leaves the vector as it is
        r = Matrix.Rotation(setting(node, "Angle", path, notes), 3, axis.normalized())
    return r if node.invert else r.transposed()


def _object_frame(obj, notes):
    """The object's rotation, with the mirror of a negative scale: its matrix M = T·R·S has
    columns R·S, which normalised are R·sign(S). Its location and uneven scale bend directions."""
    m = obj.matrix_world
    if m.translation.length > 0.0:
        notes.append("the %s object's location" % obj.name)
    columns = m.to_3x3().transposed()  # rows of the transpose: the columns of M
    lengths = [c.length for c in columns]
    if _uneven(lengths):
        notes.append("the %s object's uneven scale" % obj.name)
    if min(lengths) == 0.0:
        return None  # a flat object: no rotation to read
    return Matrix([c / n for c, n in zip(columns, lengths)]).transposed()


def _product(a, b):
    """a @ b for rotations that may be None (the identity)."""
    if a is None or b is None:
        return b if a is None else a
    return a @ b


def texture_frame(texture):
    """The rotation that takes directions of lightrig's rig frame to those of `texture`'s image
    as Blender maps it: None (the identity) for equirectangular, Rz(90 deg) for a mirror ball
    (module notes)."""
    if texture.projection == "MIRROR_BALL":
        return Matrix.Rotation(math.radians(90.0), 3, "Z")
    return None


# The image formats lightrig reads; Blender's others (PNG, JPEG, TIFF, ...) are at most 16-bit
# display-referred, which Blender decodes to linear light itself.
READ_BY_LIGHTRIG = {"OPEN_EXR", "HDR"}


def read_by_lightrig(image):
    """Whether lightrig reads `image`'s file itself: an OpenEXR or Radiance file, or a
    multilayer OpenEXR (whose Combined pass lightrig reads; Blender gives such an image a
    file_format of its own choosing, TARGA in 5.0, as it does an image sequence's until a frame
    is loaded: a sequence is judged by its files' extension)."""
    if image.source == "SEQUENCE":
        return os.path.splitext(image.filepath)[1].lower() in (".exr", ".hdr")
    return image.file_format in READ_BY_LIGHTRIG or image.type == "MULTILAYER"


def _in_memory_only(image):
    """Whether the pixels Cycles renders of `image` are in Blender's memory alone, not in a file
    or a packed copy: a generated image, or a packed one edited since. Blender cannot hand them
    over as they are: it saves a float image it made with sRGB's encoding, and before 4.4 an
    image saved to another path is marked saved, a generated one made a file."""
    return not bake.renders_from_file(image) and (image.packed_file is None or image.is_dirty)


def image_file(texture, folder, frame):
    """A file path of the pixels of `texture`'s image as Cycles renders them at the scene's
    `frame`: its own file (of an image sequence, the frame's), a packed image written out, or,
    for a format lightrig does not read, that file as Blender decodes it (in the image's colour
    space) saved as a linear OpenEXR. Edits not saved to a file are not what Cycles renders, nor
    what is decoded; an image whose pixels are in memory alone is baked (`find_environment`)."""
    image = texture.image
    on_disk = sequence_frame(texture, frame) if image.source == "SEQUENCE" else None
    if not read_by_lightrig(image):
        # A new image of the file: the user's own is left as it is, which saving it would not be.
        return _decoded(_from_file(image, on_disk or (_packed_out(image, folder) if image.packed_file else None)), folder)
    if on_disk is not None:
        return on_disk
    if image.packed_file is not None:
        return _packed_out(image, folder)
    return _on_disk(image)


def _packed_out(image, folder):
    """The path of `image`'s packed file, written out to `folder`."""
    ext = os.path.splitext(image.filepath)[1] or ".exr"
    path = os.path.join(folder, "packed" + ext)
    with open(path, "wb") as f:
        f.write(image.packed_file.data)
    return path


def sequence_frame(texture, frame):
    """The file of the image sequence of `texture` that Cycles renders at the scene's `frame`:
    the sequence's frame (Blender's BKE_image_user_frame_get) is the scene's counted from the
    Image User's Start Frame, held at its first and last (or, Cyclic, wrapped round its
    Frames), then moved by its Offset (0 for a sequence of no Frames). Raises ValueError if
    that file is not on disk."""
    user = texture.image_user
    count, number = user.frame_duration, 0
    if count > 0:
        number = frame - user.frame_start + 1
        if user.use_cyclic:
            number = number % count or count
        number = min(max(number, 0), count) + user.frame_offset
    kept = user.frame_current
    user.frame_current = number  # what filepath_from_user names the file of; put back below
    try:
        path = bpy.path.abspath(texture.image.filepath_from_user(image_user=user), library=texture.image.library)
    finally:
        user.frame_current = kept
    if not os.path.isfile(path):
        raise ValueError("Frame %d's image of the sequence, %s, is not on disk" % (frame, path))
    return path


def _decoded(image, folder):
    """`image`, one of lightrig's own (`_from_file`), as Blender decodes it, saved to `folder` as
    a linear OpenEXR (`image_file`), and removed."""
    path = os.path.join(folder, "decoded.exr")
    kept = image.file_format
    image.file_format = "OPEN_EXR"
    try:
        image.save(filepath=path)
    except RuntimeError as e:
        raise ValueError("Blender could not write the %s image for lightrig: %s" % (kept, e)) from e
    finally:
        bpy.data.images.remove(image)
    return path


def _on_disk(image):
    """The path of `image`'s file, or raises ValueError if there is none."""
    path = bpy.path.abspath(image.filepath, library=image.library)
    if not os.path.isfile(path):
        raise ValueError("The environment image %s is not on disk" % path)
    return path


def _from_file(image, path=None):
    """A new image of `image`'s file (or of `path`), read in `image`'s colour space, for the
    caller to remove."""
    copy = bpy.data.images.load(path or _on_disk(image), check_existing=False)
    copy.colorspace_settings.name = image.colorspace_settings.name
    copy.alpha_mode = image.alpha_mode
    return copy


def lighting_background(world):
    """The Background node that lights `world`'s scene, as the Fed of its output: the one its
    output shows, or, behind a Mix Shader keyed by Light Path "Is Camera Ray" (a backplate for
    the camera, an HDRI for the rest), the one every ray but the camera's sees; inside node
    groups too. Raises ValueError with a message for the user."""
    if world is None:
        raise ValueError("The scene has no world")
    if world.node_tree is None:
        raise ValueError("The world has no node tree")
    output = rig_builder.world_output(world.node_tree)
    shader = feed(output.inputs["Surface"]) if output is not None else None
    if shader is None:
        raise ValueError("The world's output is not connected")
    while shader.socket.node.type == "MIX_SHADER" and _keyed_by_camera_ray(shader):
        shader = feed(shader.socket.node.inputs[1], shader.path)  # Fac 0: the rays not the camera's
        if shader is None:
            raise ValueError("The world's Light Path mix shows nothing to the rays that light the scene")
    if shader.socket.node.type != "BACKGROUND":
        raise NotAnImage(
            'The world\'s output is not fed by a Background node, nor by a Light Path "Is Camera Ray" mix of one'
        )
    return shader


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
    texture = _upstream(background, "TEX_ENVIRONMENT")
    return texture if texture is not None and texture.socket.node.image is not None else None


def _upstream(background, node_type):
    """The Fed of the first node of `node_type` found walking upstream of `background`'s (a Fed)
    colour, or None."""
    start = feed(background.socket.node.inputs["Color"], background.path)
    return next((fed for fed in _feeding(start) if fed.socket.node.type == node_type), None)


def _feeding(start):
    """The Fed `start` and every Fed upstream of it, each node (in its groups) once."""
    stack = [start]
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
        yield fed
        stack.extend(feed(socket, fed.path) for socket in node.inputs)


def missing_files(world):
    """The files, not on disk, of the images that feed `world`'s output (in node groups too) and
    that Cycles reads from disk (bake.renders_from_file): it renders each as magenta, its colour
    for a missing image, and a bake would make lights of that."""
    output = rig_builder.world_output(world.node_tree) if world.node_tree is not None else None
    if output is None:
        return []
    images = (getattr(fed.socket.node, "image", None) for fed in _feeding(feed(output.inputs["Surface"])))
    paths = {bpy.path.abspath(image.filepath, library=image.library) for image in images
             if image is not None and image.source == "FILE" and bake.renders_from_file(image)}
    return sorted(path for path in paths if not os.path.isfile(path))

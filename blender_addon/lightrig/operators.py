"""Operators: Extract Lights (World properties) and File > Import > Light Rig (.json)."""

import json
import math
import os
import tempfile

import bpy
from bpy_extras.io_utils import ImportHelper
from mathutils import Euler, Matrix, Vector

from . import rig_builder
from .core import binary
from .preferences import binary_preference

WORLD_MODES = [
    ("camera", "Camera sees HDRI", "The camera still sees the original HDRI; every other ray sees only the residual"),
    ("residual", "Residual world", "Replace the world with the residual the lights leave"),
    ("keep", "Keep world", "Leave the world alone (light is then counted twice)"),
]


def find_environment(world):
    """(Environment Texture, Background) that light `world`, each a rig_builder.Fed of its
    output, or raises ValueError with a message for the user."""
    background = rig_builder.lighting_background(world)
    texture = rig_builder.environment_texture(background)
    if texture is None:
        raise ValueError("No Environment Texture with an image feeds the world's Background")
    return texture, background


def left_out(world, texture, background):
    """What of the world's lighting the rig cannot carry, apart from the image's coordinates
    (`coordinates_frame`), as messages for the user: edits of the image not saved to its file,
    a colour space Blender converts it from, nodes that change the image's colours on its way to
    the Background, and an output of EEVEE's own, which the rig's world does not replace.
    `texture` and `background` are rig_builder.Fed."""
    notes = []
    tree = world.node_tree
    if tree.get_output_node("EEVEE") != rig_builder.world_output(tree):
        notes.append("the world's separate EEVEE output, left as it is")
    image = texture.socket.node.image
    if image.file_format in READ_BY_LIGHTRIG:  # else Blender decodes it for lightrig (image_file)
        if image.is_dirty:
            notes.append("the image's unsaved edits (lightrig reads its file)")
        # lightrig reads the file's values as they are; Blender converts them into the working
        # space (a choice of the blend file's from Blender 5.0) unless they are data (Non-Color).
        working = getattr(getattr(bpy.data, "colorspace", None), "working_space", "Linear Rec.709")
        space = image.colorspace_settings
        if not space.is_data and space.name not in (working, "scene_linear"):
            notes.append("Blender's conversion of the image from %s to %s" % (space.name, working))
    colour = rig_builder.feed(background.socket.node.inputs["Color"], background.path)
    if colour.socket.node != texture.socket.node:
        notes.append("the %s node between the image and the Background" % colour.socket.node.name)
    return notes


def setting(node, name, path, notes):
    """The value of `node`'s input `name`, reached with the group nodes of `path` entered: its
    own, the one a node group is given for it, or what constant nodes make (rig_builder.value).
    One that other nodes set is noted, and the input's own used."""
    socket = node.inputs[name]
    value = rig_builder.value(socket, path)
    if value is None:
        notes.append("the %s's linked %s (its own value is used)" % (node.name, name))
        return socket.default_value
    return value


def coordinates_frame(texture, notes):
    """The rotation, or reflection, that takes directions in the image's frame to the world's
    (None for the identity), from the nodes that feed the Vector of `texture` (a
    rig_builder.Fed); what of them the rig cannot carry goes to `notes`. Each Mapping or Vector
    Rotate node on the way turns the directions the texture looks up, d ↦ A·d, so what the image
    shows at t is seen from A⁻¹·t; the chain may start at a Texture Coordinate node, whose Object
    output is the direction in that object's space, M⁻¹·d, so that t is seen from M·t. The
    frame is the product of those inverses, the texture's nearest last."""
    frame = None
    fed = rig_builder.feed(texture.socket.node.inputs["Vector"], texture.path)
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
        fed = rig_builder.feed(node.inputs["Vector"], fed.path)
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


# The image formats lightrig reads; Blender's others (PNG, JPEG, TIFF, ...) are at most 16-bit
# display-referred, which Blender decodes to linear light itself.
READ_BY_LIGHTRIG = {"OPEN_EXR", "HDR"}


def image_file(image, folder):
    """A file path of `image`'s pixels: its own file, a packed image written out, or, for a
    format lightrig does not read, the pixels as Blender decodes them (its edits and colour
    space included) saved as a linear OpenEXR copy."""
    if image.file_format not in READ_BY_LIGHTRIG:
        path = os.path.join(folder, "decoded.exr")
        kept = image.file_format
        image.file_format = "OPEN_EXR"  # what save writes; the image itself stays as it was
        try:
            image.save(filepath=path, save_copy=True)
        except RuntimeError as e:
            raise ValueError("Blender could not write the %s image for lightrig: %s" % (kept, e)) from e
        finally:
            image.file_format = kept
        return path
    if image.packed_file is not None:
        ext = os.path.splitext(image.filepath)[1] or ".exr"
        path = os.path.join(folder, "packed" + ext)
        with open(path, "wb") as f:
            f.write(image.packed_file.data)
        return path
    path = bpy.path.abspath(image.filepath, library=image.library)
    if not os.path.isfile(path):
        raise ValueError("The environment image %s is not on disk" % path)
    return path


def scaled_rig(rig, strength):
    """The rig with every light's irradiance and radiance scaled by the world's strength (the
    residual's world gets that strength as its own, build_rig)."""
    for light in rig["lights"]:
        light["irradiance"] = [e * strength for e in light["irradiance"]]
        light["radiance"] = [e * strength for e in light["radiance"]]
    return rig


# Scene properties of the last rig the button made: its picture (an image) and what it holds.
PICTURE, SUMMARY = "lightrig_picture", "lightrig_summary"


def summary(rig):
    """How many lights a rig has and how its energy splits, in a line."""
    lit = rig_builder.luminance(rig["energy"]["lights"])
    total = rig_builder.luminance(rig["energy"]["map"]) or 1.0
    return "%d lights, %.1f%% of the energy in lights, %.1f%% in the residual" % (
        len(rig["lights"]), 100 * lit / total, 100 * (1 - lit / total))


class Extraction:
    """One run of the binary on the world's HDRI, from its start to the rig built in the scene.
    What the rig needs of the world is read at the start, so that the run can go on in the
    background while Blender stays responsive (LIGHTRIG_OT_extract.invoke)."""

    def __init__(self, context, lights, lambda_):
        self.original = rig_builder.source_world(context.scene.world)
        texture, background = find_environment(self.original)
        exe = binary.find(binary_preference(context))
        self.left_out = left_out(self.original, texture, background)
        self.strength = setting(background.socket.node, "Strength", background.path, self.left_out)
        frame = coordinates_frame(texture, self.left_out)
        texture = texture.socket.node
        self.rotation = _product(frame, rig_builder.texture_frame(texture))
        projection = ["--projection", "mirrorball"] if texture.projection == "MIRROR_BALL" else []
        self.name = "LightRig " + bpy.path.display_name_from_filepath(texture.image.filepath or texture.image.name)
        self.timer = None
        self.folder = tempfile.TemporaryDirectory(prefix="lightrig-")
        try:
            source = image_file(texture.image, self.folder.name)
            self.rig_path = os.path.join(self.folder.name, "rig.json")
            script = os.path.join(self.folder.name, "rig.py")  # its side file is the residual image
            self.picture_path = os.path.join(self.folder.name, "lights.png")
            self.run = binary.Run(exe, ["extract", source, "-o", self.rig_path, "-o", script,
                                        "--overlay", self.picture_path,
                                        "--lights", str(lights), "--lambda", repr(lambda_)] + projection)
        except BaseException:
            self.folder.cleanup()
            raise

    def status(self):
        """The run's stage for the status bar."""
        stage = self.run.stage() or "starting"
        return "lightrig: %s, %.0f s (Esc to cancel)" % (stage, self.run.seconds())

    def build(self, context, world_mode):
        """Builds the finished run's rig into the scene: (its root empty, the rig). Raises
        ReferenceError, before anything is built, if the world was removed during the run."""
        self.original.name  # the check: reading a removed ID raises
        with open(self.rig_path, encoding="utf-8") as f:
            rig = scaled_rig(json.load(f), self.strength)
        residual = None if rig_builder.residual_is_empty(rig) else os.path.join(self.folder.name, "rig.residual.exr")
        root = rig_builder.build_rig(
            rig, residual_image=residual, world_mode=world_mode, name=self.name, rotation=self.rotation,
            scene=context.scene, original_world=self.original, world_strength=self.strength,
        )
        residual_image = residual and bpy.data.images.get(os.path.basename(residual))
        if residual_image and residual_image.packed_file is None:
            residual_image.pack()  # the temporary folder goes away
            residual_image.name = self.name + " residual"
        self._keep_picture(context.scene, rig)
        return root, rig

    def _keep_picture(self, scene, rig):
        """Packs the binary's picture of the rig on its map (each light's texels outlined, a
        cross where it points) as the image "NAME lights", which the panel shows with `summary`
        (scene[PICTURE], scene[SUMMARY])."""
        name = self.name + " lights"
        previous = bpy.data.images.get(name)
        if previous is not None and previous.get(rig_builder.TAG):
            bpy.data.images.remove(previous)
        picture = bpy.data.images.load(self.picture_path)
        picture.pack()
        picture.name = name
        picture[rig_builder.TAG] = True
        scene[PICTURE], scene[SUMMARY] = picture, summary(rig)

    def close(self, context):
        """Stops the run if it still goes, and removes its timer, status text and files."""
        self.run.cancel()
        if self.timer is not None:
            context.window_manager.event_timer_remove(self.timer)
            context.workspace.status_text_set(None)
        self.folder.cleanup()


class LIGHTRIG_OT_extract(bpy.types.Operator):
    """Find the lights in the world's HDRI and build them as Sun lights"""

    bl_idname = "lightrig.extract_lights"
    bl_label = "Extract Lights"
    bl_options = {"REGISTER", "UNDO"}

    lights: bpy.props.IntProperty(name="Lights", description="Number of lights to make", default=64, min=1, max=4096)
    lambda_: bpy.props.FloatProperty(
        name="λ",
        description="Threshold τ = μ + λσ of luminance. The default, -1, puts every texel of a real map in a light; "
        "0 is the original method's τ = μ, with the dimmer part of the map left to the world as a residual",
        default=-1.0,
    )
    world_mode: bpy.props.EnumProperty(name="World", items=WORLD_MODES, default="camera")

    def execute(self, context):
        """The whole run at once: for scripts and background Blender."""
        if not self._start(context):
            return {"CANCELLED"}
        return self._end(context, self._extraction.run.wait)

    def invoke(self, context, event):
        """The button: the run goes on in the background, its stage in the status bar."""
        if context.window is None:
            return self.execute(context)
        if not self._start(context):
            return {"CANCELLED"}
        self._extraction.timer = context.window_manager.event_timer_add(0.2, window=context.window)
        context.window_manager.modal_handler_add(self)
        context.workspace.status_text_set(self._extraction.status())
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        if event.type == "ESC":
            self._extraction.close(context)
            self.report({"WARNING"}, "lightrig: cancelled, no lights made")
            return {"CANCELLED"}
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        if self._extraction.run.finished():
            return self._end(context, self._extraction.run.check)
        context.workspace.status_text_set(self._extraction.status())
        return {"PASS_THROUGH"}

    def _start(self, context):
        """Starts the run; whether it started (else the reason is reported)."""
        try:
            self._extraction = Extraction(context, self.lights, self.lambda_)
        except (ValueError, binary.BinaryError) as e:
            self.report({"ERROR"}, str(e))
            return False
        return True

    def _end(self, context, outcome):
        """Builds the rig once `outcome()` has not raised, reports what it holds, closes the run."""
        try:
            outcome()
            root, rig = self._extraction.build(context, self.world_mode)
        except (ValueError, binary.BinaryError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        except ReferenceError:
            self.report({"ERROR"}, "lightrig: the world was removed while its lights were found")
            return {"CANCELLED"}
        finally:
            self._extraction.close(context)
        self.report({"INFO"}, "lightrig: %s (picture: image %r)" % (summary(rig), context.scene[PICTURE].name))
        if self._extraction.left_out:
            self.report({"WARNING"}, "lightrig: the lights leave out " + "; ".join(self._extraction.left_out))
        context.view_layer.objects.active = root
        return {"FINISHED"}


class LIGHTRIG_OT_import_rig(bpy.types.Operator, ImportHelper):
    """Import a rig file made by `lightrig extract` as Sun lights"""

    bl_idname = "lightrig.import_rig"
    bl_label = "Import Light Rig"
    bl_options = {"REGISTER", "UNDO"}
    filename_ext = ".json"
    filter_glob: bpy.props.StringProperty(default="*.json", options={"HIDDEN"})

    def execute(self, context):
        try:
            with open(self.filepath, encoding="utf-8") as f:
                rig = json.load(f)
            root = rig_builder.build_rig(rig, world_mode="keep", scene=context.scene)
        except (OSError, ValueError, KeyError, TypeError) as e:
            self.report({"ERROR"}, "Could not import %s: %s" % (self.filepath, e))
            return {"CANCELLED"}
        self.report({"INFO"}, "lightrig: imported %d lights" % len(rig["lights"]))
        context.view_layer.objects.active = root
        return {"FINISHED"}


def menu_import(self, context):
    self.layout.operator(LIGHTRIG_OT_import_rig.bl_idname, text="Light Rig (.json)")

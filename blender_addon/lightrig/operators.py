"""Operators: Extract Lights (World properties) and File > Import > Light Rig (.json)."""

import json
import os
import tempfile

import bpy
from bpy_extras.io_utils import ImportHelper

from . import bake, rig_builder, world
from .core import binary
from .preferences import binary_preference

WORLD_MODES = [
    ("camera", "Camera sees HDRI", "The camera still sees the original HDRI; every other ray sees only the residual"),
    ("residual", "Residual world", "Replace the world with the residual the lights leave"),
    ("keep", "Keep world", "Leave the world alone (light is then counted twice)"),
]


def scaled_rig(rig, strength):
    """The rig with every light's irradiance and radiance scaled by the world's strength (the
    residual's world gets that strength as its own, build_rig)."""
    for light in rig["lights"]:
        light["irradiance"] = [e * strength for e in light["irradiance"]]
        light["radiance"] = [e * strength for e in light["radiance"]]
    return rig


# Scene properties of the last rig the button made: its picture (an image), what it holds and,
# if measured, its errors.
PICTURE, SUMMARY, ERRORS = "lightrig_picture", "lightrig_summary", "lightrig_errors"


def summary(rig):
    """How many lights a rig has and how its energy splits, in a line; the lights' share from
    the lights themselves, so that a rig edited since (a light deleted, dimmed) says what it has."""
    energy = {part: rig_builder.luminance(rig["energy"][part]) for part in ("map", "residual")}
    energy["lights"] = sum(rig_builder.luminance(light["irradiance"]) for light in rig["lights"])
    total = energy["map"] or 1.0
    return "%d lights, %.1f%% of the energy in lights, %.1f%% in the residual" % (
        len(rig["lights"]), 100 * energy["lights"] / total, 100 * energy["residual"] / total)


def errors_line(errors):
    """A measured rig's errors (binary.Run.errors), in a line: occlusion first, the error a
    shadow edge sees."""
    return "Error: occlusion %g%%, unshadowed %g%%, render %g%%" % (errors["occlusion"], errors["unshadowed"], errors["render"])


def pack_residual(world, name):
    """Packs the residual image the rig's `world` loaded (from a temporary folder, which goes
    away) as the image "NAME residual"; nothing for a world without one (an empty residual).
    Found through the world, not by the file's name, which another image may have."""
    for image in rig_builder.residual_images(world):
        if image.packed_file is None:
            image.pack()
            image.name = name + " residual"


class Extraction:
    """One run of the binary on the world's HDRI (or on the world baked, world.plan), from its
    start to the rig built in the scene. What the rig needs of the world is read at the start,
    so that the run, and a bake before it, can go on in the background while Blender stays
    responsive (`advance`, at each of LIGHTRIG_OT_extract.modal's timer events)."""

    def __init__(self, context, lights, lambda_, source="AUTO", bake_size="1024", measure=True, target_error=None):
        self.original = rig_builder.source_world(context.scene.world)
        reading = world.plan(self.original, source)
        exe = binary.find(binary_preference(context))
        texture, self.strength, self.rotation, self.left_out, self.baked_because = reading
        # The values' primaries as Blender takes them: the image's colour space, not those a file
        # names in OpenEXR chromaticities or Radiance PRIMARIES=, which Blender does not read.
        primaries = ["--primaries", world.primaries_of(texture)]
        # As the texture node projects the image, whatever an OpenEXR file's envmap says.
        projection = ["--projection", "mirrorball" if texture.projection == "MIRROR_BALL" else "latlong"] if texture else []
        if texture is None:
            self.name = "LightRig " + self.original.name
        else:
            self.name = "LightRig " + bpy.path.display_name_from_filepath(texture.image.filepath or texture.image.name)
        # The program running (a bake's Blender, then the binary), and whether a bake is to come
        # or runs; a world with edits only this Blender renders (a packed image's) is baked here,
        # Blender waiting.
        self.timer, self.run, self.baking = None, None, bool(self.baked_because)
        self.unsaved = bake.edited_images(self.original)[0] if self.baking else []
        self.bake_here = bool(self.unsaved)
        self.bake_width, self.frame = int(bake_size), context.scene.frame_current
        self.folder = tempfile.TemporaryDirectory(prefix="lightrig-")
        try:
            if texture is None:
                self.map_path = os.path.join(self.folder.name, "baked.exr")
            else:
                self.map_path = world.image_file(texture, self.folder.name, self.frame)
        except BaseException:
            self.folder.cleanup()
            raise
        self.rig_path = os.path.join(self.folder.name, "rig.json")
        script = os.path.join(self.folder.name, "rig.py")  # its side file is the residual image
        self.picture_path = os.path.join(self.folder.name, "lights.png")
        # A target error (in %) picks the light count, each count tried a stage of its own.
        count = ["--lights", str(lights)] if target_error is None else ["--target-error", "%r%%" % target_error]
        self.command = [exe, "-v", "extract", self.map_path, "-o", self.rig_path, "-o", script, "--overlay", self.picture_path,
                        "--lambda", repr(lambda_)] + count + primaries + projection
        if measure:
            self.command.append("--measure")

    def advance(self):
        """Starts what comes next once what runs has ended: the bake, then the binary; whether
        the binary has ended (its `check` tells how). Raises what a failed bake raises."""
        if self.run is not None and not self.run.finished():
            return False
        if self.baking:
            if self.run is None and not self.bake_here:
                self.run = binary.Run(self._bake_command(), what="the Cycles bake", lightrig=False)
                return False
            if self.run is None:
                bake.bake(self.original, self.map_path, self.bake_width, self.frame)
            else:
                self.run.check()
            self.run, self.baking = None, False
        if self.run is None:
            self.run = binary.Run(self.command)
            return False
        return True

    def _bake_command(self):
        """The command that bakes the world in another Blender (bake.command), from a .blend file
        of its own that the world is written to (its images and node groups with it), or, for a
        world linked from a library, which cannot be written so, from that library."""
        name = self.original.name  # raises ReferenceError if the world was removed: writing it would crash
        linked = self.original.library
        if linked is not None:  # a path relative to the file that links it: its parent library's, or ours
            library = bpy.path.abspath(linked.filepath, library=linked.parent)
        else:
            library = os.path.join(self.folder.name, "world.blend")
            bpy.data.libraries.write(library, {self.original}, path_remap="ABSOLUTE")
        return bake.command(library, name, self.map_path, self.bake_width, self.frame)

    def complete(self):
        """The whole run at once, in this Blender: the bake if any, then the binary to its end."""
        if self.baked_because:
            bake.bake(self.original, self.map_path, self.bake_width, self.frame)
        self.run = binary.Run(self.command)
        self.run.wait()

    def status(self):
        """What runs or comes first, for the status bar."""
        if self.baking:
            size = "%d × %d" % (self.bake_width, self.bake_width // 2)
            if self.bake_here:
                return "lightrig: baking the world with Cycles, %s (Blender waits for it: %s has unsaved edits)" % (
                    size, ", ".join(self.unsaved))
            if self.run is None:
                return "lightrig: baking the world with Cycles, %s" % size
            return "lightrig: baking the world with Cycles, %s, %.0f s (Esc to cancel)" % (size, self.run.seconds())
        if self.run is None:
            return "lightrig: starting"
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
        if world_mode != "keep":
            pack_residual(context.scene.world, self.name)
        self._keep_picture(context.scene, rig)
        return root, rig

    def _keep_picture(self, scene, rig):
        """Packs the binary's picture of the rig on its map (each light's texels outlined, a
        cross where it points) as the image "NAME lights", which the panel shows with `summary`
        and the errors measured, if they were (scene[PICTURE], scene[SUMMARY], scene[ERRORS])."""
        previous = scene.get(PICTURE)  # this scene's last picture, removed unless another scene shows it
        if previous is not None and all(other.get(PICTURE) != previous for other in bpy.data.scenes if other != scene):
            bpy.data.images.remove(previous)
        picture = bpy.data.images.load(self.picture_path)
        picture.pack()
        picture.name = self.name + " lights"
        picture[rig_builder.TAG] = True
        scene[PICTURE], scene[SUMMARY] = picture, summary(rig)
        errors = self.run.errors()
        if errors is not None:
            scene[ERRORS] = errors_line(errors)
        elif ERRORS in scene:  # an earlier rig's, which this one's picture replaces
            del scene[ERRORS]

    def close(self, context):
        """Stops the run if it still goes, and removes its timer, status text and files."""
        if self.run is not None:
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
    use_target_error: bpy.props.BoolProperty(
        name="Target Error",
        description="Instead of a number of lights, make the fewest whose occlusion error (what a shadow edge sees, as "
        "`lightrig compare` measures it) is below Target Error; the status bar shows each count tried",
        default=False,
    )
    target_error: bpy.props.FloatProperty(
        name="Target Error", description="The occlusion error to get below", subtype="PERCENTAGE",
        default=5.0, min=0.1, max=99.0, precision=1,
    )
    lambda_: bpy.props.FloatProperty(
        name="λ",
        description="Threshold τ = μ + λσ of luminance. The default, -1, puts every texel of a real map in a light; "
        "0 is the original method's τ = μ, with the dimmer part of the map left to the world as a residual",
        default=-1.0,
    )
    world_mode: bpy.props.EnumProperty(name="World", items=WORLD_MODES, default="camera")
    source: bpy.props.EnumProperty(name="Source", items=world.SOURCES, default="AUTO")
    bake_size: bpy.props.EnumProperty(name="Bake Size", items=bake.SIZES, default="1024")
    measure: bpy.props.BoolProperty(
        name="Measure",
        description="Measure the rig's errors against the map as `lightrig compare` does (occlusion: what a shadow edge "
        "sees; unshadowed irradiance; a preview render), shown with its picture. Under 1 s more on a 1K map, about 5 s at 8K",
        default=True,
    )

    def execute(self, context):
        """The whole run at once: for scripts and background Blender."""
        if not self._start(context):
            return {"CANCELLED"}
        return self._end(context, self._extraction.complete)

    def invoke(self, context, event):
        """The button: the run (and a bake before it) goes on in the background, its stage in
        the status bar. It begins at the first timer event, once the status bar has said what
        comes first."""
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
        ended = self._guarded(context, self._extraction.advance)
        if ended is None:
            return {"CANCELLED"}
        if ended:
            return self._end(context, self._extraction.run.check)
        context.workspace.status_text_set(self._extraction.status())
        return {"PASS_THROUGH"}

    def _start(self, context):
        """Starts the run; whether it started (else the reason is reported)."""
        try:
            target = self.target_error if self.use_target_error else None
            self._extraction = Extraction(context, self.lights, self.lambda_, self.source, self.bake_size, self.measure, target)
        except (ValueError, binary.BinaryError) as e:
            self.report({"ERROR"}, str(e))
            return False
        return True

    def _guarded(self, context, step):
        """step()'s result, or None after reporting why it failed (and closing the run)."""
        try:
            return step()
        except (ValueError, binary.BinaryError) as e:
            self.report({"ERROR"}, str(e))
        except ReferenceError:
            self.report({"ERROR"}, "lightrig: the world was removed while its lights were found")
        self._extraction.close(context)
        return None

    def _end(self, context, outcome):
        """Builds the rig once `outcome()` has not raised, reports what it holds, closes the run."""
        def finish():
            outcome()
            return self._extraction.build(context, self.world_mode)

        built = self._guarded(context, finish)
        if built is None:
            return {"CANCELLED"}
        self._extraction.close(context)
        root, rig = built
        baked = " from the world baked by Cycles" if self._extraction.baked_because else ""
        errors = "; " + context.scene[ERRORS] if ERRORS in context.scene else ""
        self.report({"INFO"}, "lightrig: %s%s%s (picture: image %r)" % (summary(rig), baked, errors, context.scene[PICTURE].name))
        if self._extraction.left_out:
            self.report({"WARNING"}, "lightrig: the lights leave out " + "; ".join(self._extraction.left_out))
        context.view_layer.objects.active = root
        return {"FINISHED"}


class LIGHTRIG_OT_import_rig(bpy.types.Operator, ImportHelper):
    """Import a rig file made by `lightrig extract` (or edited since, or written by hand) as
    Sun lights, and its residual as the world"""

    bl_idname = "lightrig.import_rig"
    bl_label = "Import Light Rig"
    bl_options = {"REGISTER", "UNDO"}
    filename_ext = ".json"
    filter_glob: bpy.props.StringProperty(default="*.json", options={"HIDDEN"})
    world_mode: bpy.props.EnumProperty(name="World", items=WORLD_MODES, default="keep")

    def execute(self, context):
        try:
            with tempfile.TemporaryDirectory(prefix="lightrig-") as folder:
                # The binary reads the file as `lightrig export` does, so that an edited rig is
                # refused for what the command line refuses (two lights of one id, a negative
                # irradiance) and read as it reads it; beside a script it renders the residual.
                read, script = os.path.join(folder, "rig.json"), os.path.join(folder, "rig.py")
                export = binary.Run([binary.find(binary_preference(context)), "export", self.filepath, "-o", read, "-o", script],
                                    what="lightrig export")
                export.wait()
                with open(read, encoding="utf-8") as f:
                    rig = json.load(f)
                keeps_residual = self.world_mode != "keep" and not rig_builder.residual_is_empty(rig)
                # Named for its map; a rig that names none, for its file, so that two stay two.
                name = None if "source" in rig else "LightRig " + os.path.splitext(os.path.basename(self.filepath))[0]
                root = rig_builder.build_rig(
                    rig, residual_image=os.path.join(folder, "rig.residual.exr") if keeps_residual else None,
                    world_mode=self.world_mode, name=name, scene=context.scene, original_world=self._original_world(context.scene),
                )
                if keeps_residual:
                    pack_residual(context.scene.world, root.name)
        except (OSError, ValueError, KeyError, TypeError, binary.BinaryError) as e:
            self.report({"ERROR"}, "Could not import %s: %s" % (self.filepath, e))
            return {"CANCELLED"}
        self.report({"INFO"}, "lightrig: imported %s" % summary(rig))
        for note in export.notes():
            self.report({"WARNING"}, "lightrig: " + note)
        if self.world_mode == "keep" and not rig_builder.residual_is_empty(rig):
            self.report({"WARNING"}, "lightrig: the residual is not in the scene (World: Keep world); "
                        "import with World Residual or Camera to light the scene with it")
        context.view_layer.objects.active = root
        return {"FINISHED"}

    @staticmethod
    def _original_world(scene):
        """The world the rig's world is made from, as for the button (rig_builder.source_world):
        not an earlier rig's world, which would be nested in the new one; none for a rig's
        world made from none, which the new one replaces."""
        try:
            return rig_builder.source_world(scene.world)
        except ValueError:
            return None


def menu_import(self, context):
    self.layout.operator(LIGHTRIG_OT_import_rig.bl_idname, text="Light Rig (.json)")

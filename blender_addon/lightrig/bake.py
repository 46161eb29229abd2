"""Baking a world into a lat-long map: what Cycles shows the rays that light a scene, rendered
through an equirectangular camera, for the worlds a rig cannot be read from as one image file
(a Sky Texture, two HDRIs mixed, an image tinted by nodes, ...).

The camera looks along +X with +Z up, rotation (90°, 0, −90°): Cycles' equirectangular camera
then shows the default Environment Texture mapping, the lat-long frame lightrig reads, so the
bake needs no turn. Each pixel is the mean over its own rectangle of the image (a box filter
one pixel wide), sampled until the pixel is converged (adaptive sampling: the few pixels on a
sun's rim take the most samples). An image world baked at its own size with Closest
interpolation gives its file back to 2.6e-5 (tests/python/blender/test_addon.py).

The button bakes in a Blender of its own (`command`, this file run as its script), so that the
artist's Blender stays responsive and Esc stops the render; a world with a packed image edited
since it was packed (`edited_images`) is baked in the artist's Blender, which waits for it.
"""

import array
import math
import sys

import bpy

# Samples per pixel: at least the first, at most the second, more while the pixel's noise is
# above the threshold. A 0.545° sun baked so at 1024 × 512 holds 0.15% more energy than baked
# at 4096 × 2048 (at a fixed 64 samples a pixel 0.4% more, at 16 1.6% less).
MIN_SAMPLES, MAX_SAMPLES, NOISE_THRESHOLD = 16, 1024, 0.002

# Baked sizes (width; the height is half), with the time a sky takes on 2 cores.
SIZES = [
    ("1024", "1024 × 512", "About 5 s; a sky's 0.545° sun is 2 pixels wide"),
    ("2048", "2048 × 1024", "About 20 s; sharper edges"),
    ("4096", "4096 × 2048", "About 75 s"),
]


def bake(world, path, width, frame=1):
    """Renders what `world` shows the rays that light a scene (`_lighting_copy`) at `frame` (the
    artist's current one: a time-of-day animation) as a `width` × `width`/2 float OpenEXR at
    `path`, in Blender's world frame, which is lightrig's. Everything it makes for the render is
    removed again, and the artist's renders are kept (`_own_render_slot`)."""
    made = []  # (the bpy.data collection, the datablock), to remove in reverse
    try:
        scene = _bake_scene(_lighting_copy(world, made), width, made)
        scene.frame_current = frame
        scene.render.filepath = path
        with _own_render_slot(), _edits_kept():
            try:
                bpy.ops.render.render(write_still=True, scene=scene.name)
            except RuntimeError as e:
                raise ValueError("Cycles could not bake the world: %s" % e) from e
    finally:
        for collection, datablock in reversed(made):
            collection.remove(datablock)


def command(library, world_name, path, width, frame):
    """The command that bakes the world `world_name` of the .blend file `library` (written by
    `bpy.data.libraries.write`) as `bake` does: this file run as the script of a Blender in the
    background, or, where bpy is a Python module and there is no Blender binary, by the Python
    that imports it. It fails with the message of `_main`."""
    args = [library, world_name, path, str(width), str(frame)]
    if bpy.app.binary_path:
        return [bpy.app.binary_path, "--background", "--factory-startup", "--python-exit-code", "1", "--python", __file__,
                "--", *args]
    return [sys.executable, __file__, *args]


def renders_from_file(image):
    """Whether Cycles' final render reads `image` from its file, not from Blender's memory: an
    image on disk that is not packed (Cycles' blender/shader.cpp, `is_builtin`), so that its
    edits in Blender are not rendered until saved."""
    return image.packed_file is None and image.source not in ("GENERATED", "MOVIE")


def unrendered_edits(image):
    """Whether `image` has edits in Blender that Cycles does not render: unsaved, of an image it
    renders from its file (`renders_from_file`)."""
    return image.is_dirty and renders_from_file(image)


def edited_images(world):
    """The names of the images `world`'s nodes use (in node groups too) with edits not saved:
    (those Cycles renders with their edits, those it renders from their files). Of the first,
    packed images, another Blender gets what was packed, not the edits."""
    def of(tree):
        for node in tree.nodes:
            image = getattr(node, "image", None)
            if image is not None and image.is_dirty:
                yield image
            elif node.type == "GROUP" and node.node_tree is not None:
                yield from of(node.node_tree)
    images = {image.name: image for image in of(world.node_tree)} if world.node_tree is not None else {}
    in_memory = sorted(name for name, image in images.items() if not renders_from_file(image))
    return in_memory, sorted(name for name, image in images.items() if unrendered_edits(image))


def _main(library, world_name, path, width, frame):
    """`command`'s script: loads the world from `library` and bakes it; an error is its
    message on stderr and exit code 1."""
    with bpy.data.libraries.load(library) as (_, loaded):
        loaded.worlds = [world_name]
    # This Blender's scene at the artist's frame: without it the world's keys were rendered as at
    # its frame 1 (a sun keyed from 10° to 60° baked at 10° at frame 30, not at 41.8°).
    bpy.context.scene.frame_set(int(frame))
    try:
        if loaded.worlds[0] is None:  # libraries.load gives None for a name the file lacks
            raise ValueError("%s holds no world %s" % (library, world_name))
        bake(loaded.worlds[0], path, int(width), int(frame))
    except ValueError as e:
        print("lightrig: error: %s" % e, file=sys.stderr)
        sys.exit(1)


def _bake_scene(world, width, made):
    scene = bpy.data.scenes.new("lightrig bake")
    made.append((bpy.data.scenes, scene))
    scene.world = world
    world.cycles.sampling_method = "NONE"  # no importance map to build: nothing is shaded
    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.use_denoising = False
    cycles.use_adaptive_sampling = True
    cycles.adaptive_min_samples, cycles.samples = MIN_SAMPLES, MAX_SAMPLES
    cycles.adaptive_threshold = NOISE_THRESHOLD
    cycles.pixel_filter_type, cycles.filter_width = "BOX", 1.0
    render = scene.render
    render.resolution_x, render.resolution_y, render.resolution_percentage = width, width // 2, 100
    render.use_file_extension = False
    render.image_settings.file_format = "OPEN_EXR"
    render.image_settings.color_depth = "32"  # scene-linear floats: no view transform applies
    lens = bpy.data.cameras.new("lightrig bake")
    made.append((bpy.data.cameras, lens))
    lens.type, lens.panorama_type = "PANO", "EQUIRECTANGULAR"
    camera = bpy.data.objects.new("lightrig bake", lens)
    made.append((bpy.data.objects, camera))
    camera.rotation_euler = (math.pi / 2, 0.0, -math.pi / 2)  # module notes
    scene.collection.objects.link(camera)
    scene.camera = camera
    return scene


def _lighting_copy(world, made):
    """A copy of `world` in which Light Path's "Is Camera Ray" is 0 (in its node groups too,
    copied), so that the camera sees what the other rays see: the HDRI behind a backplate."""
    copy = world.copy()
    made.append((bpy.data.worlds, copy))
    _as_lit(copy.node_tree, made)
    return copy


def _as_lit(tree, made):
    for node in list(tree.nodes):
        if node.type == "LIGHT_PATH":
            for link in list(node.outputs["Is Camera Ray"].links):
                zero = tree.nodes.new("ShaderNodeValue")
                zero.outputs[0].default_value = 0.0
                tree.links.new(zero.outputs[0], link.to_socket)
        elif node.type == "GROUP" and node.node_tree is not None and light_path_outputs(node.node_tree):
            node.node_tree = node.node_tree.copy()
            made.append((bpy.data.node_groups, node.node_tree))
            _as_lit(node.node_tree, made)


def light_path_outputs(tree):
    """The names of the Light Path outputs that feed other nodes in `tree` and its node groups."""
    names = set()
    for node in tree.nodes:
        if node.type == "LIGHT_PATH":
            names.update(socket.name for socket in node.outputs if socket.is_linked)
        elif node.type == "GROUP" and node.node_tree is not None:
            names |= light_path_outputs(node.node_tree)
    return names


class _edits_kept:
    """Keeps the unsaved edits of the images Cycles renders from their files: a render without a
    window frees those images' pixels in Blender (Cycles' BlenderSync::sync_images; with a
    window it does not, the bake scene's interface being unlocked), edits and all, so that the
    edits of every such image, used by the world or not, were lost (measured in Blender 5.0.1;
    EEVEE keeps them). They are read before the render and put back after."""

    def __enter__(self):
        self.kept = []
        for image in bpy.data.images if bpy.app.background else ():
            if image.source == "FILE" and unrendered_edits(image):
                pixels = array.array("f", [0.0]) * len(image.pixels)
                image.pixels.foreach_get(pixels)
                self.kept.append((image, pixels))

    def __exit__(self, *exc):
        for image, pixels in self.kept:
            image.pixels.foreach_set(pixels)


SLOT = "lightrig bake"


class _own_render_slot:
    """Renders into the Render Result's slot "lightrig bake" (made once, kept: the bake can be
    looked at there), so that the artist's renders stay in their slots."""

    def __enter__(self):
        self.result = next((i for i in bpy.data.images if i.type == "RENDER_RESULT"), None)
        if self.result is not None:
            slots = self.result.render_slots
            self.active = slots.active_index
            slots.active = next((s for s in slots if s.name == SLOT), None) or slots.new(name=SLOT)

    def __exit__(self, *exc):
        if self.result is not None:
            self.result.render_slots.active_index = self.active


if __name__ == "__main__":
    _main(*(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]))

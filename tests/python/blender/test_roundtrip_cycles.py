"""Round trip in Blender Cycles: the canonical scene lit by the original HDRI and by each rig
lightrig writes, rendered for real and compared on 8×8 block means of luminance."""

import json
import math
import os
import pathlib
import runpy
import shutil
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import scene as canon  # noqa: E402
from conftest import ROOT, SHARED, lightrig, need, with_nodes  # noqa: E402

try:
    import bpy
    from mathutils import Vector
except ImportError:
    bpy = None

SAMPLES = int(os.environ.get("LIGHTRIG_ROUNDTRIP_SAMPLES", "128"))  # the reference gets twice this
OUT = ROOT / "target" / "roundtrip"
MAPS = ["blender-data_sunrise", "blender-data_interior", "blender-data_studio", "blender-data_forest"]


def build_scene():
    """Camera, sphere and plane of tests/python/scene.py, in an empty file."""
    bpy.ops.wm.read_homefile(use_empty=True)
    scene = bpy.context.scene
    material = with_nodes(bpy.data.materials.new("white"))
    nodes = material.node_tree.nodes
    nodes.clear()
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (canon.ALBEDO, canon.ALBEDO, canon.ALBEDO, 1.0)
    out = nodes.new("ShaderNodeOutputMaterial")
    material.node_tree.links.new(diffuse.outputs["BSDF"], out.inputs["Surface"])
    bpy.ops.mesh.primitive_uv_sphere_add(segments=96, ring_count=48, radius=canon.SPHERE_RADIUS, location=canon.SPHERE_CENTRE)
    bpy.ops.object.shade_smooth()
    bpy.context.object.data.materials.append(material)
    bpy.ops.mesh.primitive_plane_add(size=2.0 * canon.GROUND_HALF_SIZE)
    bpy.context.object.data.materials.append(material)
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    camera.data.sensor_fit = "HORIZONTAL"
    camera.data.angle = math.radians(canon.FOV_DEG)
    camera.location = canon.CAMERA
    direction = Vector(canon.TARGET) - Vector(canon.CAMERA)
    camera.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
    scene.collection.objects.link(camera)
    scene.camera = camera
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = SAMPLES
    scene.cycles.use_denoising = False
    scene.cycles.max_bounces = 4
    # Blender clamps indirect samples at 10 by default. Of this scene's emitters only USD sphere
    # lights are met by bounce rays, and the sun's are bright: the sunrise rig's USD render lost
    # 2% to the clamp (0.980 of the reference, 0.996 unclamped; every other render is unchanged).
    # A round trip measures energy, so nothing is clamped.
    scene.cycles.sample_clamp_indirect = 0.0
    scene.render.resolution_x = scene.render.resolution_y = canon.SIZE
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.view_settings.view_transform = "Standard"
    scene.world = None
    return scene


def hdri_world(scene, path):
    world = with_nodes(bpy.data.worlds.new("HDRI"))
    tree = world.node_tree
    tree.nodes.clear()
    texture = tree.nodes.new("ShaderNodeTexEnvironment")
    texture.image = bpy.data.images.load(str(path))
    background = tree.nodes.new("ShaderNodeBackground")
    output = tree.nodes.new("ShaderNodeOutputWorld")
    tree.links.new(texture.outputs["Color"], background.inputs["Color"])
    tree.links.new(background.outputs["Background"], output.inputs["Surface"])
    scene.world = world


def render(scene, path, seed=0):
    scene.cycles.seed = seed
    scene.render.filepath = str(path)
    bpy.ops.render.render(write_still=True)
    return canon.read_exr(path)


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    need(bpy is not None, "bpy==5.0.1 (pip)")
    folder = tmp_path_factory.mktemp("roundtrip")
    made = {}
    for name in MAPS:
        stem = folder / name
        lightrig("-q", "extract", SHARED / f"{name}.exr", "-o", f"{stem}.json", "-o", f"{stem}.gltf",
                 "-o", f"{stem}.usda", "-o", f"{stem}.py")
        lightrig("-q", "export", f"{stem}.json", "-o", f"{stem}.distant.usda", "--usd-lights", "distant")
        made[name] = stem
    return made


def rig_renders(name, stem, folder):
    """{variant: image} for every rig of one map, the reference (rendered twice, at twice the
    samples, to measure its own noise) and the add-on's button in its default world mode."""
    images = {}
    scene = build_scene()
    hdri_world(scene, SHARED / f"{name}.exr")
    scene.cycles.samples = 2 * SAMPLES
    images["reference"] = render(scene, folder / f"{name}.reference.exr", seed=1)
    images["reference (seed 2)"] = render(scene, folder / f"{name}.reference2.exr", seed=2)
    # Kept for the POV-Ray round trip (tests/python/tools): with all bounces, and direct only.
    OUT.mkdir(parents=True, exist_ok=True)
    shutil.copy(folder / f"{name}.reference.exr", OUT / f"{name}.cycles-reference.exr")
    scene.cycles.max_bounces = 0
    render(scene, OUT / f"{name}.cycles-reference-direct.exr", seed=1)

    scene = build_scene()
    bpy.ops.import_scene.gltf(filepath=f"{stem}.gltf")
    images["gltf"] = render(scene, folder / f"{name}.gltf.exr")

    for variant, usd in (("usda", f"{stem}.usda"), ("usda distant", f"{stem}.distant.usda")):
        scene = build_scene()
        # Blender drops a dome without a world; black, so that a stage without one (the default's
        # residual is empty) is lit by its lights alone, not by a new world's grey.
        scene.world = with_nodes(bpy.data.worlds.new("for the DomeLight"))
        next(n for n in scene.world.node_tree.nodes if n.type == "BACKGROUND").inputs["Color"].default_value = (0, 0, 0, 1)
        bpy.ops.wm.usd_import(filepath=usd)
        if variant == "usda distant":
            # Its test looks for a 4× deviation, not a per cent: an eighth of the samples will do.
            scene.cycles.samples = SAMPLES // 8
        images[variant] = render(scene, folder / f"{name}.{variant.replace(' ', '-')}.exr")

    scene = build_scene()
    runpy.run_path(f"{stem}.py", run_name="__main__")
    images["blender script"] = render(scene, folder / f"{name}.script.exr")

    scene = build_scene()
    hdri_world(scene, SHARED / f"{name}.exr")
    assert bpy.ops.lightrig.extract_lights() == {"FINISHED"}
    images["add-on"] = render(scene, folder / f"{name}.addon.exr")
    return images


EXPECTED = {
    "usda distant": "Blender's USD importer reads a normalized DistantLight as a sun of 4× its "
    "intensity (REFERENCE.md); only the lights are off, so the render is about 3–4× too bright",
}


# No known misses: USD sphere lights are capped at 8° across (src/units.rs) because Cycles
# shades a wide sphere light as a disk facing the point (−1.6% on sunrise and −1.1% on the
# interior before the cap).

_results = {}


@pytest.fixture
def results_of(outputs, addon, tmp_path_factory):
    """Renders a map's reference and rigs once, and returns their comparisons."""

    def get(name):
        if name not in _results:
            images = rig_renders(name, outputs[name], tmp_path_factory.mktemp(name))
            _results[name] = canon.record(OUT, name, "cycles", images, EXPECTED)
            print(name, json.dumps(_results[name]))
        return _results[name]

    return get


@pytest.mark.parametrize("name", MAPS)
def test_the_reference_noise_is_well_below_the_thresholds(results_of, name):
    mean, block = results_of(name)["reference (seed 2)"]
    assert abs(mean - 1) < 0.002 and block < 0.005, f"the reference's own noise is {(mean, block)}"


@pytest.mark.parametrize("name", MAPS)
def test_blenders_distant_light_deviation_shows(results_of, name):
    mean, _ = results_of(name)["usda distant"]
    assert mean > 2.5, f"the documented DistantLight deviation of Blender's importer shows: {mean}"


@pytest.mark.parametrize("variant", ["gltf", "usda", "blender script", "add-on"])
@pytest.mark.parametrize("name", MAPS)
def test_rig_renders_like_the_map_in_cycles(results_of, name, variant):
    mean, block = results_of(name)[variant]
    assert abs(mean - 1) < canon.THRESHOLDS["mean"], f"{variant}: mean luminance ratio {mean}"
    assert block < canon.THRESHOLDS["block"], f"{variant}: block error {block}"


def test_a_sky_texture_world_renders_like_the_rig_the_add_on_bakes_from_it(addon, tmp_path):
    """A procedural world, which only a bake can give lightrig: Blender's default Sky Texture
    with a low sun, the reference twice (its own noise), and the add-on's rig with its defaults,
    the camera still seeing the sky."""
    need(bpy is not None, "bpy==5.0.1 (pip)")
    images = {}
    for variant, seed in (("reference", 1), ("reference (seed 2)", 2), ("add-on", 0)):
        scene = build_scene()
        scene.world = with_nodes(bpy.data.worlds.new("Sky"))
        tree = scene.world.node_tree
        sky = tree.nodes.new("ShaderNodeTexSky")
        sky.sun_elevation, sky.sun_rotation = math.radians(25.0), math.radians(140.0)
        background = next(n for n in tree.nodes if n.type == "BACKGROUND")
        tree.links.new(sky.outputs["Color"], background.inputs["Color"])
        scene.cycles.samples = SAMPLES if variant == "add-on" else 2 * SAMPLES
        if variant == "add-on":
            assert bpy.ops.lightrig.extract_lights() == {"FINISHED"}
        images[variant] = render(scene, tmp_path / f"sky.{seed}.exr", seed=seed)
    results = canon.record(OUT, "blender sky texture", "cycles", images)
    print(json.dumps(results))
    mean, block = results["reference (seed 2)"]
    assert abs(mean - 1) < 0.002 and block < 0.005, f"the reference's own noise is {(mean, block)}"
    mean, block = results["add-on"]
    assert abs(mean - 1) < canon.THRESHOLDS["mean"], f"mean luminance ratio {mean}"
    assert block < canon.THRESHOLDS["block"], f"block error {block}"

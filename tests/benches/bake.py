"""The add-on's bake of a procedural world at each Bake Size: its time and what it keeps of the sun.

    target/venvs/bpy/bin/python tests/benches/bake.py     (the venv tests/run.sh makes)

Blender's default Sky Texture, sun at 30° elevation and 60° rotation, is baked by
blender_addon/lightrig/bake.py at 1024, 2048 and 4096 wide; for each, the seconds the bake took
and the energy (Rec. 709 luminance × solid angle) of the sun, the texels within 1° of its
direction, and of the whole sphere. The sun's energy should not depend on the size.
"""

import math
import pathlib
import sys
import tempfile
import time

import bpy
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path[:0] = [str(ROOT / "blender_addon"), str(ROOT / "tests" / "python")]
import scene as canon  # noqa: E402  (tests/python/scene.py: the tests' EXR reader)
from lightrig import bake  # noqa: E402

ELEVATION, ROTATION = math.radians(30.0), math.radians(60.0)


def sky_world():
    bpy.ops.wm.read_homefile(use_empty=True)
    world = bpy.data.worlds.new("Sky")
    bpy.context.scene.world = world
    tree = world.node_tree
    sky = tree.nodes.new("ShaderNodeTexSky")
    sky.sun_elevation, sky.sun_rotation = ELEVATION, ROTATION
    background = next(n for n in tree.nodes if n.type == "BACKGROUND")
    tree.links.new(sky.outputs["Color"], background.inputs["Color"])
    return world


def energies(path):
    """(the sun's energy, the sphere's) of a lat-long OpenEXR in lightrig's frame."""
    rgb = canon.read_exr(path)
    h, w = rgb.shape[:2]
    latitude = math.pi / 2 - (np.arange(h) + 0.5) / h * math.pi
    longitude = (0.5 - (np.arange(w) + 0.5) / w) * 2 * math.pi  # src/sphere.rs
    lat, lon = np.meshgrid(latitude, longitude, indexing="ij")
    d = np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], axis=-1)
    e, r = ELEVATION, ROTATION
    sun = np.array([math.cos(e) * math.sin(r), math.cos(e) * math.cos(r), math.sin(e)])
    energy = canon.luminance(rgb) * (math.pi / h) * (2 * math.pi / w) * np.cos(lat)
    return energy[d @ sun > math.cos(math.radians(1.0))].sum(), energy.sum()


def main():
    print("| bake size | seconds | sun energy | sphere energy |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for width in (1024, 2048, 4096):
            world = sky_world()
            path = pathlib.Path(folder) / f"sky{width}.exr"
            start = time.perf_counter()
            bake.bake(world, str(path), width)
            seconds = time.perf_counter() - start
            sun, total = energies(path)
            print(f"| {width} × {width // 2} | {seconds:.1f} | {sun:.2f} | {total:.2f} |")


main()

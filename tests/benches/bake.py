"""The add-on's bake of a procedural world at each Bake Size: its time and what it keeps of the sun.

    target/venvs/bpy/bin/python tests/benches/bake.py     (the venv tests/run.sh makes)

Blender's default Sky Texture, sun at 30° elevation and 60° rotation, is baked by
blender_addon/lightrig/bake.py at 1024, 2048 and 4096 wide; for each, the seconds the bake took
in this Blender and in a Blender of its own, as the button bakes (the world written to a .blend
file, bake.command run on it), and the energy (Rec. 709 luminance × solid angle) of the sun, the
texels within 1° of its direction, and of the whole sphere. The sun's energy should not depend
on the size, and the two bakes' pixels should be the same.
"""

import math
import pathlib
import subprocess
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
    print("| bake size | seconds | in a Blender of its own | sun energy | sphere energy |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for width in (1024, 2048, 4096):
            world = sky_world()
            here, there = pathlib.Path(folder) / f"here{width}.exr", pathlib.Path(folder) / f"there{width}.exr"
            start = time.perf_counter()
            bake.bake(world, str(here), width)
            middle = time.perf_counter()
            library = str(pathlib.Path(folder) / "world.blend")
            bpy.data.libraries.write(library, {world}, path_remap="ABSOLUTE")
            subprocess.run(bake.command(library, world.name, str(there), width, 1), check=True, capture_output=True)
            end = time.perf_counter()
            assert (canon.read_exr(here) == canon.read_exr(there)).all(), "the same pixels"
            sun, total = energies(here)
            print(f"| {width} × {width // 2} | {middle - start:.1f} | {end - middle:.1f} | {sun:.2f} | {total:.2f} |")


main()

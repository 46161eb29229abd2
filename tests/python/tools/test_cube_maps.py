"""Cube maps as OpenEXR's own exrenvmap writes them (`envmap` = cube-face map, tiled, half
float): lightrig finds the lights where they are, with the energy they have.

exrenvmap reads a lat-long map by OpenEXR's convention — its first and last pixel centres on the
seam and the poles, lightrig's (Blender's) half a pixel in — so the spots are drawn by that
convention, and land in exrenvmap's cube where they are meant to be: a face put in the wrong
place, turned or mirrored moves the spots on it.
"""

import json
import math
import re
import shutil
import subprocess

import numpy as np
import pytest

from conftest import ROOT, lightrig, need

try:
    import jsonschema
except ImportError:
    jsonschema = None

# Spots on every face of the cube and on its edges and corners: (azimuth, elevation) degrees,
# radiance. Distinct radiances give each spot its own rank by energy.
SPOTS = [
    ((-40.0, 25.0), 400.0),
    ((45.0, 35.26), 350.0),  # the corner (1, 1, 1)
    ((100.0, 80.0), 300.0),  # top face
    ((170.0, -60.0), 250.0),  # bottom face
    ((135.0, 0.0), 200.0),  # the edge between two side faces
    ((-100.0, -20.0), 160.0),
    ((-160.0, 50.0), 120.0),  # near the top face's edge, across the seam
    ((10.0, -85.0), 90.0),  # near the nadir
]
RADIUS = 3.0
SKY = 0.05


def direction(az, el):
    az, el = math.radians(az), math.radians(el)
    return np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])


def spots_map(width=1024, sub=4):
    """A lat-long map of the spots on a dim sky by OpenEXR's convention (`ImfEnvmap.h`: pixel x
    at longitude π − 2π·x/(W − 1), row y at latitude π/2 − π·y/(H − 1)), sub×sub samples a
    pixel weighted by their solid angle."""
    height = width // 2
    x = (np.arange(width * sub) + 0.5) / sub - 0.5
    y = (np.arange(height * sub) + 0.5) / sub - 0.5
    phi = (math.pi - 2 * math.pi * x / (width - 1))[None, :]
    elevation = np.clip(math.pi / 2 - math.pi * y / (height - 1), -math.pi / 2, math.pi / 2)[:, None]
    d = np.stack([np.cos(elevation) * np.cos(phi), np.cos(elevation) * np.sin(phi), np.sin(elevation) * np.ones_like(phi)], -1)
    radiance = np.full(d.shape[:2], SKY)
    for (az, el), value in SPOTS:
        radiance[d @ direction(az, el) >= math.cos(math.radians(RADIUS))] = value
    weight = np.cos(elevation) * np.ones_like(phi) + 1e-9
    texel = lambda a: a.reshape(height, sub, width, sub).sum(axis=(1, 3))
    mean = texel(radiance * weight) / texel(weight)
    return np.repeat(mean[:, :, None], 3, axis=2).astype(np.float32)


def spots_of(path):
    """lightrig info's format line, the map's energy and its bright spots: (direction, share)."""
    out = lightrig("info", path, "--spots", len(SPOTS)).stdout
    energy = float(re.search(r"energy\s+R ([\d.]+)", out).group(1))
    found = re.findall(r"azimuth\s+(-?[\d.]+)°\s+elevation\s+(-?[\d.]+)°.*?([\d.]+)% of the energy", out)
    return out.splitlines()[1], energy, [(direction(float(a), float(e)), float(share) / 100) for a, e, share in found]


# The energy the map holds: the sky's over the sphere and each spot's excess over its disk.
DISK = 2 * math.pi * (1 - math.cos(math.radians(RADIUS)))
ENERGY = 4 * math.pi * SKY + sum((value - SKY) * DISK for _, value in SPOTS)


@pytest.fixture(scope="module")
def cube(tmp_path_factory):
    need(shutil.which("exrenvmap"), "exrenvmap (apt package openexr)")
    import OpenEXR

    folder = tmp_path_factory.mktemp("cube")
    latlong, cube = folder / "spots.exr", folder / "spots_cube.exr"
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(header, {"RGB": spots_map()}) as f:
        f.write(str(latlong))
    subprocess.run(["exrenvmap", "-li", "-c", "-w", "256", str(latlong), str(cube)], check=True, capture_output=True)
    return cube


def test_exrenvmap_cube_maps_spots_are_found_where_they_are_with_their_energy(cube):
    line, energy, spots = spots_of(cube)
    assert line == "format      OpenEXR (256x1536, cube map)"
    assert energy == pytest.approx(ENERGY, rel=0.005)
    assert len(spots) == len(SPOTS)
    for ((az, el), value), (found, share) in zip(SPOTS, spots):
        # Measured: within 0.01° of where they were drawn; a face turned or mirrored is degrees off.
        assert math.degrees(math.acos(min(1.0, direction(az, el) @ found))) < 0.05, (az, el, found)
        # A spot is its disk at its radiance, to within the blur of exrenvmap's tent filter.
        assert share == pytest.approx(value * DISK / ENERGY, rel=0.015), (az, el)


def test_a_cube_maps_rig_says_so_and_holds_the_maps_energy(cube, tmp_path):
    lightrig("-q", "extract", cube, "--lights", 16, "-o", tmp_path / "cube.json")
    rig = json.loads((tmp_path / "cube.json").read_text())
    assert rig["source"]["projection"] == "cube"
    need(jsonschema is not None, "jsonschema (pip)")
    jsonschema.validate(rig, json.loads((ROOT / "src" / "rig.schema.json").read_text()))
    assert (rig["source"]["width"], rig["source"]["height"]) == (256, 1536)
    assert rig["energy"]["map"] == pytest.approx([ENERGY] * 3, rel=0.005)
    assert sum(light["irradiance"][1] for light in rig["lights"]) + rig["residual"]["energy"][1] == pytest.approx(ENERGY, rel=0.005)
    # --projection latlong overrides the file's envmap attribute, and is refused for its shape.
    done = subprocess.run([str(ROOT / "target/release/lightrig"), "info", str(cube), "--projection", "latlong"],
                          capture_output=True, text=True)
    assert done.returncode == 1 and "a lat-long map must be 2:1, this one is 256x1536" in done.stderr

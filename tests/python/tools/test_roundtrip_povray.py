"""Round trip in POV-Ray 3.7: the canonical scene (tests/python/scene.py) lit by lightrig's
include, rendered for real, against the Cycles references of the same scene lit by the map
(target/roundtrip/*.cycles-reference*.exr, written by the Cycles round trip, which runs first),
and against a POV-Ray reference lit by the map itself (sky_sphere + radiosity, with the
mirroring fix of REFERENCE.md).

POV-Ray has no importance sampling of a sky: its radiosity finds a sun of a few texels only by
chance, so its own reference is blotchy and misses the sun's shadow on sunny maps (measured
and reported, not held to the thresholds). The include is held to them against Cycles with
direct lighting only, since lightrig's lights are direct light and POV-Ray without radiosity
computes no bounces."""

import os
import pathlib
import shutil
import subprocess
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import scene as canon  # noqa: E402
from conftest import ROOT, SHARED, lightrig, need  # noqa: E402

OUT = ROOT / "target" / "roundtrip"
MAPS = ["blender-data_sunrise", "blender-data_interior", "blender-data_studio", "blender-data_forest"]
RADIOSITY = """global_settings { radiosity { pretrace_start 0.08 pretrace_end 0.01 count 800 nearest_count 10
  error_bound 0.4 recursion_limit 2 low_error_factor 0.5 gray_threshold 0 brightness 1 } }"""
# No known misses: studio missed by 1.4% with the seed's rigs (a fifth of the energy in 16 soft
# fill lights) and passes with every texel in a light.


def pov_scene(body):
    cam, target = canon.pov_from_rig(canon.CAMERA), canon.pov_from_rig(canon.TARGET)
    centre = canon.pov_from_rig(canon.SPHERE_CENTRE)
    return f"""#version 3.7;
global_settings {{ assumed_gamma 1.0 max_trace_level 5 }}
camera {{ location <{cam[0]}, {cam[1]}, {cam[2]}> right x up y look_at <{target[0]}, {target[1]}, {target[2]}> angle {canon.FOV_DEG} }}
#declare White = texture {{ pigment {{ rgb {canon.ALBEDO} }} finish {{ diffuse 1 ambient 0 emission 0 specular 0 phong 0 }} }}
sphere {{ <{centre[0]}, {centre[1]}, {centre[2]}>, {canon.SPHERE_RADIUS} texture {{ White }} }}
plane {{ y, 0 texture {{ White }} }}
{body}
"""


def pov_render(folder, name, text):
    home = folder / "home"
    (home / ".povray" / "3.7").mkdir(parents=True, exist_ok=True)
    (home / ".povray" / "3.7" / "povray.conf").write_text("")
    (folder / f"{name}.pov").write_text(text)
    done = subprocess.run(
        ["povray", "-D", "+FE", f"+W{canon.SIZE}", f"+H{canon.SIZE}", "-GS", "-GR", "+WT2", "+A0.05", "+AM2",
         f"+I{name}.pov", f"+O{name}.exr"],
        cwd=folder, capture_output=True, text=True, env={**os.environ, "HOME": str(home)}, timeout=300,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return canon.read_exr(folder / f"{name}.exr")


@pytest.mark.parametrize("name", MAPS)
def test_povray_round_trip(name, tmp_path):
    need(shutil.which("povray"), "povray (apt package povray)")
    direct, full = OUT / f"{name}.cycles-reference-direct.exr", OUT / f"{name}.cycles-reference.exr"
    need(direct.exists() and full.exists(), "the Cycles references (run tests/python/blender first)")
    hdri = tmp_path / f"{name}.exr"
    shutil.copy(SHARED / f"{name}.exr", hdri)
    lightrig("-q", "extract", hdri, "-o", tmp_path / "rig.json", "-o", tmp_path / "fill.inc")
    lightrig("-q", "export", tmp_path / "rig.json", "-o", tmp_path / "sky.inc", "--pov-residual", "sky")
    sky = f'sky_sphere {{ pigment {{ image_map {{ exr "{hdri.name}" map_type 1 interpolate 2 }} scale <-1, 1, 1> }} }}'
    include = pov_render(tmp_path, "fill", pov_scene('#include "fill.inc"'))
    images = {
        "reference": canon.read_exr(direct),
        "include (direct) vs Cycles direct": include,
    }
    results = canon.record(OUT, name, "povray", images)
    full_images = {
        "reference": canon.read_exr(full),
        "POV-Ray reference (sky_sphere + radiosity) vs Cycles": pov_render(tmp_path, "reference", pov_scene(RADIOSITY + "\n" + sky)),
        "include (sky residual + radiosity) vs Cycles": pov_render(tmp_path, "sky", pov_scene(RADIOSITY + '\n#include "sky.inc"')),
    }
    expected = {"POV-Ray reference (sky_sphere + radiosity) vs Cycles": "POV-Ray radiosity does not importance-sample the sky"}
    results.update(canon.record(OUT, name, "povray-radiosity", full_images, expected))
    print(name, results)
    mean, block = results["include (direct) vs Cycles direct"]
    assert abs(mean - 1) < canon.THRESHOLDS["mean"], f"mean luminance ratio {mean}"
    assert block < canon.THRESHOLDS["block"], f"block error {block}"

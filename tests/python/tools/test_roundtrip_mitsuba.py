"""Round trip in Mitsuba 3: the canonical scene (tests/python/scene.py) lit by the original map
as an `envmap` emitter and by lightrig's scene XML (directional emitters + the residual envmap),
path traced, compared in 8×8 blocks of luminance. Results go to target/roundtrip/."""

import os
import pathlib
import shutil
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import scene as canon  # noqa: E402
from conftest import ROOT, SHARED, gltf_from_rig, lightrig, need  # noqa: E402

try:
    import mitsuba as mi
except ImportError:
    mi = None

OUT = ROOT / "target" / "roundtrip"
MAPS = ["blender-data_sunrise", "blender-data_interior", "blender-data_studio", "blender-data_forest"]
SAMPLES = int(os.environ.get("LIGHTRIG_ROUNDTRIP_SAMPLES", "128"))


def scene_xml(emitters, samples, seed):
    """The canonical scene in Mitsuba's Y-up axes (as lightrig writes them) around `emitters`."""
    c, t = gltf_from_rig(canon.CAMERA), gltf_from_rig(canon.TARGET)
    centre = gltf_from_rig(canon.SPHERE_CENTRE)
    return f"""<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="5"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="{canon.FOV_DEG}"/><string name="fov_axis" value="x"/>
        <transform name="to_world"><lookat origin="{c[0]}, {c[1]}, {c[2]}" target="{t[0]}, {t[1]}, {t[2]}" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="{canon.SIZE}"/><integer name="height" value="{canon.SIZE}"/>
            <rfilter type="gaussian"/></film>
        <sampler type="independent"><integer name="sample_count" value="{samples}"/><integer name="seed" value="{seed}"/></sampler>
    </sensor>
    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="{canon.ALBEDO}"/></bsdf>
    <shape type="sphere"><point name="center" x="{centre[0]}" y="{centre[1]}" z="{centre[2]}"/>
        <float name="radius" value="{canon.SPHERE_RADIUS}"/><ref id="white"/></shape>
    <shape type="rectangle"><transform name="to_world"><rotate x="1" angle="-90"/><scale value="{canon.GROUND_HALF_SIZE}"/></transform>
        <ref id="white"/></shape>
    {emitters}
</scene>"""


def render(folder, xml):
    cwd = os.getcwd()
    os.chdir(folder)  # image file names are relative to the scene
    try:
        image = mi.render(mi.load_string(xml))
    finally:
        os.chdir(cwd)
    return np.array(image, dtype=np.float64)[..., :3]


def images_of(name, folder):
    hdri = folder / f"{name}.exr"
    shutil.copy(SHARED / f"{name}.exr", hdri)
    lightrig("-q", "extract", hdri, "-o", folder / "rig.xml")
    rig = (folder / "rig.xml").read_text()
    emitters = rig.split('<scene version="3.0.0">', 1)[1].rsplit("</scene>", 1)[0]
    # The map itself, oriented as lightrig orients the residual's lat-long (rotate y 90).
    envmap = f"""<emitter type="envmap"><string name="filename" value="{hdri.name}"/>
        <transform name="to_world"><rotate y="1" angle="90"/></transform></emitter>"""
    return {
        "reference": render(folder, scene_xml(envmap, 2 * SAMPLES, 1)),
        "reference (seed 2)": render(folder, scene_xml(envmap, 2 * SAMPLES, 2)),
        # Mitsuba picks one emitter uniformly per sample: a rig of ~80 emitters needs more
        # samples than one envmap for the same noise.
        "scene xml": render(folder, scene_xml(emitters, 8 * SAMPLES, 3)),
    }


@pytest.mark.parametrize("name", MAPS)
def test_mitsuba_round_trip(name, tmp_path):
    need(mi is not None, "mitsuba (pip)")
    mi.set_variant("scalar_rgb")  # llvm_ad_rgb aborts inside this machine's LLVM
    results = canon.record(OUT, name, "mitsuba", images_of(name, tmp_path))
    print(name, results)
    noise = results["reference (seed 2)"]
    assert abs(noise[0] - 1) < 0.002 and noise[1] < 0.005, f"the reference's own noise is {noise}"
    mean, block = results["scene xml"]
    assert abs(mean - 1) < canon.THRESHOLDS["mean"], f"mean luminance ratio {mean}"
    assert block < canon.THRESHOLDS["block"], f"block error {block}"

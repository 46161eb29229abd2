"""Units, checked by rendering: one light of irradiance E = 3 straight overhead on a plane of
albedo 0.8 must render 0.8·3/π = 0.76394 in every target (../shared/REFERENCE.md)."""

import json
import os
import shutil
import subprocess

import pytest

from conftest import lightrig, need

EXPECTED = 0.8 * 3 / 3.141592653589793


def one_light_rig(exported, folder):
    rig = json.loads(exported["json"].read_text())
    omega = 6.8e-5
    rig["lights"] = [{
        "id": "light-000", "direction": [0.0, 0.0, 1.0], "irradiance": [3.0, 3.0, 3.0],
        "solid_angle": omega, "angular_diameter": 0.009305,
        "radiance": [3.0 / omega] * 3, "component": 0, "texels": 1,
    }]
    rig["residual"]["coefficients"] = [[0.0, 0.0, 0.0]] * len(rig["residual"]["coefficients"])
    rig["residual"]["energy"] = [0.0, 0.0, 0.0]
    rig["energy"] = {"map": [3.0] * 3, "lights": [3.0] * 3, "residual": [0.0] * 3}
    path = folder / "one.json"
    path.write_text(json.dumps(rig))
    return path


def test_povray_plane_under_one_light(exported, tmp_path):
    need(shutil.which("povray"), "povray (apt package povray)")
    rig = one_light_rig(exported, tmp_path)
    lightrig("-q", "export", rig, "-o", tmp_path / "one.inc", "--pov-residual", "none")
    (tmp_path / "plane.pov").write_text(
        '#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n'
        'camera { orthographic location <0, 5, 0> look_at <0, 0, 0> right x*2 up z*2 }\n'
        'plane { y, 0 pigment { rgb 0.8 } finish { diffuse 1 ambient 0 } }\n#include "one.inc"\n'
    )
    home = tmp_path / "home"
    (home / ".povray" / "3.7").mkdir(parents=True)
    (home / ".povray" / "3.7" / "povray.conf").write_text("")
    subprocess.run(["povray", "-D", "+FE", "+W8", "+H8", "-GS", "-GR", "+WT1", "+Iplane.pov", "+Oplane.exr"],
                   cwd=tmp_path, check=True, capture_output=True, env={**os.environ, "HOME": str(home)})
    import numpy as np
    import OpenEXR

    with OpenEXR.File(str(tmp_path / "plane.exr")) as f:
        rgb = np.asarray(f.channels()["RGB"].pixels if "RGB" in f.channels() else f.channels()["R"].pixels)
    assert float(np.mean(rgb)) == pytest.approx(EXPECTED, rel=0.005)


def test_mitsuba_plane_under_one_light(exported, tmp_path):
    try:
        import mitsuba as mi
    except ImportError:
        mi = None
    need(mi is not None, "mitsuba (pip)")
    mi.set_variant("scalar_rgb")
    rig = one_light_rig(exported, tmp_path)
    lightrig("-q", "export", rig, "-o", tmp_path / "one.xml")
    body = (tmp_path / "one.xml").read_text().split('<scene version="3.0.0">', 1)[1].rsplit("</scene>", 1)[0]
    assert "envmap" not in body, "an empty residual has no envmap (it would only add noise)"
    scene_xml = f"""<scene version="3.0.0"><integrator type="direct"/>
        <sensor type="orthographic"><transform name="to_world"><lookat origin="0, 5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
            <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film>
            <sampler type="independent"><integer name="sample_count" value="16"/></sampler></sensor>
        <shape type="rectangle"><transform name="to_world"><rotate x="1" angle="-90"/><scale value="10"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf></shape>{body}</scene>"""
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        image = mi.render(mi.load_string(scene_xml))
    finally:
        os.chdir(cwd)
    import numpy as np

    assert float(np.mean(np.array(image))) == pytest.approx(EXPECTED, rel=0.005)

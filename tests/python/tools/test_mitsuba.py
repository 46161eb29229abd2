"""Mitsuba 3: the scene XML loads, renders, and its emitters carry the rig's values in Mitsuba's
own conventions (directional irradiance = E; the envmap oriented like the rig's lat-long)."""

import math

import pytest

from conftest import angle_deg, gltf_from_rig, need

try:
    import mitsuba as mi
except ImportError:
    mi = None


def variant():
    need(mi is not None, "mitsuba (pip)")
    mi.set_variant("scalar_rgb")
    return mi


def test_scene_loads_and_renders(exported):
    mi = variant()
    xml = exported["xml"].read_text()
    # Add a camera and a ground plane to the rig's emitters and render a tiny image.
    body = xml.split("<scene version=\"3.0.0\">", 1)[1].rsplit("</scene>", 1)[0]
    scene_xml = f"""<scene version="3.0.0">
        <integrator type="direct"/>
        <sensor type="perspective"><float name="fov" value="40"/>
            <transform name="to_world"><lookat origin="0, 5, 0.01" target="0, 0, 0" up="0, 1, 0"/></transform>
            <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/></film>
            <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
        </sensor>
        <shape type="rectangle"><transform name="to_world"><rotate x="1" angle="-90"/><scale value="10"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf></shape>
        {body}</scene>"""
    import os

    cwd = os.getcwd()
    os.chdir(exported["xml"].parent)  # the envmap's file name is relative to the scene
    try:
        scene = mi.load_string(scene_xml)
        image = mi.render(scene)
    finally:
        os.chdir(cwd)
    import numpy as np

    values = np.array(image)
    assert values.shape == (16, 16, 3)
    assert np.isfinite(values).all() and values.mean() > 0


@pytest.mark.parametrize("rig_of", ["exported", "hand_written"])
def test_directional_emitters_carry_irradiance_and_direction(request, rig_of):
    mi = variant()
    import os

    outputs = request.getfixturevalue(rig_of)
    cwd = os.getcwd()
    os.chdir(outputs["xml"].parent)
    try:
        scene = mi.load_file(str(outputs["xml"]))
    finally:
        os.chdir(cwd)
    rig = outputs["rig"]
    by_id = {l["id"]: l for l in rig["lights"]}
    found = 0
    for emitter in scene.emitters():
        name = emitter.id().removeprefix(outputs["xml"].stem + "_")
        if name not in by_id:
            continue
        found += 1
        params = mi.traverse(emitter)
        irradiance = params["irradiance.value"]
        for c in range(3):
            assert float(irradiance[c]) == pytest.approx(by_id[name]["irradiance"][c], rel=1e-5)
        # to_world's local +Z is the travel direction; the light is on the other side.
        to_world = params["to_world"]
        travel = to_world @ mi.Vector3f(0, 0, 1)
        towards = gltf_from_rig(by_id[name]["direction"])
        assert angle_deg([-float(t) for t in travel], towards) < 1e-3
    assert found == len(rig["lights"])


def test_a_rig_with_no_light_loads_as_a_scene_without_emitters(no_light):
    mi = variant()
    assert mi.load_file(str(no_light["xml"])).emitters() == []


def test_envmap_is_oriented_like_the_rig(exported, tmp_path):
    """A residual brightest towards the rig's +X must be brightest towards Mitsuba's +X."""
    mi = variant()
    import json

    from conftest import lightrig

    rig = json.loads(exported["json"].read_text())
    y1 = 0.488603
    # L(d) = 1 + 0.9 x: an l = 1 lobe along +X, non-negative everywhere.
    rig["residual"]["coefficients"] = [[1 / 0.282095] * 3, [0, 0, 0], [0, 0, 0], [0.9 / y1] * 3] + [[0, 0, 0]] * 5
    rig["residual"]["energy"] = [4 * math.pi] * 3
    rig["lights"] = []
    rig["energy"]["lights"] = [0, 0, 0]
    path = tmp_path / "lobe.json"
    path.write_text(json.dumps(rig))
    xml = tmp_path / "lobe.xml"
    lightrig("-q", "export", path, "-o", xml)
    import os

    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        scene = mi.load_file(str(xml))
    finally:
        os.chdir(cwd)
    envmap = [e for e in scene.emitters() if e.id().endswith("_residual")][0]

    def radiance_towards(d):
        si = mi.SurfaceInteraction3f()
        si.wi = mi.Vector3f(-d[0], -d[1], -d[2])
        return float(envmap.eval(si)[0])

    brightest = max([(1, 0, 0), (-1, 0, 0), (0, 0, 1), (0, 0, -1), (0, 1, 0), (0, -1, 0)], key=radiance_towards)
    assert brightest == (1, 0, 0)
    # And the rig's +Y (glTF/Mitsuba -Z) sits halfway: L = 1.
    assert radiance_towards((0, 0, -1)) == pytest.approx(radiance_towards((0, 0, 1)), rel=0.05)
    assert radiance_towards((1, 0, 0)) / radiance_towards((-1, 0, 0)) > 10


def test_a_residual_envmap_loads_from_a_scene_in_another_folder(with_residual, tmp_path):
    # Mitsuba looks for files beside the scene it loads, not beside an included one: a scene
    # elsewhere says where the rig is, as the XML's comment tells, and gets the same envmap.
    mi = variant()
    import numpy as np

    from conftest import lightrig

    rig, shot = tmp_path / "rig", tmp_path / "shot"
    rig.mkdir(), shot.mkdir()
    lightrig("-q", "export", with_residual["json"], "-o", rig / "sunrise.xml")
    (shot / "scene.xml").write_text(
        '<scene version="3.0.0"><default name="lightrig_folder" value="../rig"/>'
        '<include filename="../rig/sunrise.xml"/></scene>')
    (shot / "bare.xml").write_text('<scene version="3.0.0"><include filename="../rig/sunrise.xml"/></scene>')

    def envmap_values(scene):
        envmap = [e for e in scene.emitters() if e.id().endswith("_residual")][0]
        return np.array(mi.traverse(envmap)["data"])

    own = envmap_values(mi.load_file(str(rig / "sunrise.xml")))
    assert own.max() > 0
    assert np.array_equal(envmap_values(mi.load_file(str(shot / "scene.xml"))), own)
    assert np.array_equal(envmap_values(mi.load_file(str(shot / "bare.xml"), lightrig_folder=str(rig))), own)


def test_hostile_xml_loads(hostile):
    mi = variant()
    import os
    import xml.etree.ElementTree as ET

    ET.parse(hostile["xml"])
    cwd = os.getcwd()
    os.chdir(hostile["folder"])
    try:
        mi.load_file(str(hostile["xml"]))
    finally:
        os.chdir(cwd)


def test_renamed_lights_keep_their_ids(renamed):
    mi = variant()
    import os

    cwd = os.getcwd()
    os.chdir(renamed["folder"])
    try:
        ids = [e.id() for e in mi.load_file(str(renamed["xml"])).emitters()]
    finally:
        os.chdir(cwd)
    # The light named residual takes the next free id: the envmap has that one. A $ is a _
    # (Mitsuba reads $name as a scene parameter), so the second "Price" light is _2.
    lights = ["renamed_" + light["id"].replace("$", "_") for light in renamed["rig"]["lights"]]
    lights[lights.index("renamed_residual")] = "renamed_residual_2"
    lights[lights.index("renamed_Price _5 _{x}", lights.index("renamed_Price _5 _{x}") + 1)] = "renamed_Price _5 _{x}_2"
    assert sorted(ids) == sorted(lights + ["renamed_residual"])


def test_two_rigs_load_in_one_scene(exported, with_residual, tmp_path):
    """A scene may take the sun of one rig and the sky of another: their emitters' ids begin with
    each file's name, so the scene loads with both rigs' lights (Mitsuba refuses an id twice)."""
    mi = variant()
    from conftest import lightrig

    lightrig("-q", "export", exported["json"], "-o", tmp_path / "sun.xml")
    lightrig("-q", "export", with_residual["json"], "-o", tmp_path / "sky.xml")
    both = tmp_path / "both.xml"
    both.write_text('<scene version="3.0.0"><include filename="sun.xml"/><include filename="sky.xml"/></scene>')
    ids = sorted(e.id() for e in mi.load_file(str(both)).emitters())
    expected = ["sun_" + light["id"] for light in exported["rig"]["lights"]]
    expected += ["sky_" + light["id"] for light in with_residual["rig"]["lights"]] + ["sky_residual"]
    assert ids == sorted(expected)


@pytest.mark.parametrize("scale", [-1.0, -2.5, 0.5])
def test_a_pfm_map_holds_the_light_mitsuba_reads_in_it(scale, tmp_path):
    """A PFM's scale is its byte order (the sign) and its samples' unit (the magnitude), as
    Mitsuba reads it: lightrig's rig holds the light Mitsuba's bitmap of the file holds, Σ L·Ω,
    and both put the bright top rows above the horizon."""
    mi = variant()
    import json
    import struct

    import numpy as np
    from conftest import lightrig

    width, height = 16, 8
    rows = [[(3.0, 1.5, 0.75) if y < height // 2 else (0.1, 0.2, 0.3)] * width for y in range(height)]
    order = "<" if scale < 0 else ">"
    samples = b"".join(struct.pack(f"{order}3f", *texel) for row in reversed(rows) for texel in row)
    pfm = tmp_path / "map.pfm"
    pfm.write_bytes(f"PF\n{width} {height}\n{scale}\n".encode() + samples)

    seen = np.array(mi.Bitmap(str(pfm)), dtype=np.float64)
    assert np.allclose(seen[0, 0], np.array(rows[0][0]) * abs(scale)), "Mitsuba reads the top row first, scaled"
    theta = np.linspace(0.0, math.pi, height + 1)
    solid_angle = 2.0 * math.pi / width * (np.cos(theta[:-1]) - np.cos(theta[1:]))
    energy = (seen * solid_angle[:, None, None]).sum(axis=(0, 1))

    said = lightrig("extract", pfm, "--lights", "1", "-o", tmp_path / "rig.json").stderr
    rig = json.loads((tmp_path / "rig.json").read_text())
    assert np.allclose(rig["energy"]["map"], energy, rtol=1e-6), (rig["energy"]["map"], energy)
    assert rig["lights"][0]["direction"][2] > 0.5, "the bright rows are the sky in both"
    assert (f"PFM scale {scale:g}" in said) == (abs(scale) != 1), said

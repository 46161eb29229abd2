"""glTF and GLB: Khronos' validator finds nothing, and the lights read back as the rig."""

import json
import os
import shutil
import subprocess

import pytest

from conftest import ROOT, angle_deg, gltf_from_rig, need, rotate

NODE_MODULES = ROOT / "target" / "node" / "node_modules"
VALIDATE = """
const validator = require('gltf-validator');
const fs = require('fs');
(async () => {
  const out = {};
  for (const f of process.argv.slice(1)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(f)));
    out[f] = report.issues;
  }
  console.log(JSON.stringify(out));
})();
"""


def validate(*paths):
    need(shutil.which("node") and (NODE_MODULES / "gltf-validator").exists(), "node and the gltf-validator npm package")
    done = subprocess.run(
        ["node", "-e", VALIDATE, *map(str, paths)],
        capture_output=True, text=True, env={**os.environ, "NODE_PATH": str(NODE_MODULES)}, check=True,
    )
    return json.loads(done.stdout)


def test_validator_reports_no_errors_and_no_warnings(exported, hostile, hand_written):
    files = [exported["gltf"], exported["glb"], hostile["gltf"], hostile["glb"], hand_written["gltf"], hand_written["glb"]]
    for path, issues in validate(*files).items():
        assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, (path, issues["messages"][:5])


def test_a_rig_with_no_light_is_still_valid_gltf(no_light):
    """The LightRig node alone, as glTF refuses an empty array."""
    for path, issues in validate(no_light["gltf"], no_light["glb"]).items():
        assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, (path, issues["messages"][:5])
    doc = json.loads(no_light["gltf"].read_text())
    assert "extensionsUsed" not in doc and [node["name"] for node in doc["nodes"]] == ["LightRig"]


def read_lights(path):
    doc = json.loads(path.read_text())
    lights = doc["extensions"]["KHR_lights_punctual"]["lights"]
    out = []
    for node in doc["nodes"]:
        ext = node.get("extensions", {}).get("KHR_lights_punctual")
        if ext is None:
            continue
        light = lights[ext["light"]]
        shines = rotate(node["rotation"], (0.0, 0.0, -1.0))
        out.append((node["name"], light, shines))
    return doc, out


# A rig extract made, and one typed by hand (no map behind it, so no fill lights).
RIGS = ["exported", "hand_written"]


@pytest.mark.parametrize("rig_of", RIGS)
def test_lights_read_back_with_the_rig_values(request, rig_of):
    outputs = request.getfixturevalue(rig_of)
    rig = outputs["rig"]
    doc, lights = read_lights(outputs["gltf"])
    by_id = {l["id"]: l for l in rig["lights"]}
    assert sum(1 for name, _, _ in lights if name in by_id) == len(rig["lights"])
    for name, light, shines in lights:
        assert light["type"] == "directional"
        assert max(light["color"]) == pytest.approx(1.0) and min(light["color"]) >= 0.0
        if name not in by_id:
            continue
        source = by_id[name]
        # Standard units: lux = 683 x E, colour x intensity = 683 E per channel.
        for c in range(3):
            assert light["color"][c] * light["intensity"] / 683.0 == pytest.approx(source["irradiance"][c], rel=1e-5)
        towards = gltf_from_rig(source["direction"])
        assert angle_deg([-s for s in shines], towards) < 0.01


@pytest.mark.parametrize("rig_of", RIGS)
def test_the_file_alone_carries_the_whole_map_energy(request, rig_of):
    outputs = request.getfixturevalue(rig_of)
    rig = outputs["rig"]
    _, lights = read_lights(outputs["gltf"])
    total = [sum(l["color"][c] * l["intensity"] / 683.0 for _, l, _ in lights) for c in range(3)]
    for c in range(3):
        assert total[c] == pytest.approx(rig["energy"]["map"][c], rel=0.01)


def test_unitless_mode_writes_irradiance_as_is(exported, tmp_path):
    out = tmp_path / "u.gltf"
    from conftest import lightrig

    lightrig("-q", "export", exported["json"], "-o", out, "--gltf-units", "unitless", "--fill-lights", "0")
    _, lights = read_lights(out)
    rig = exported["rig"]
    assert len(lights) == len(rig["lights"])
    first = lights[0][1]
    assert first["intensity"] == pytest.approx(max(rig["lights"][0]["irradiance"]), rel=1e-6)

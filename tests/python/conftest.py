"""Shared fixtures for the tests that load lightrig's outputs in their real consumers.

Two virtual environments run these tests (tests/run.sh makes them): tools/ needs usd-core,
mitsuba, OpenEXR, numpy and jsonschema, plus povray, OpenEXR's exrenvmap and Node's
gltf-validator on the machine; blender/ needs bpy==5.0.1. A missing tool fails the test when CI=true; elsewhere it skips with a
loud message, and a skip never counts as a pass.
"""

import json
import math
import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
LIGHTRIG = ROOT / "target" / "release" / "lightrig"
SAMPLE = ROOT / "samples" / "sunrise.exr"
SHARED = ROOT.parent / "shared" / "hdri"
IN_CI = os.environ.get("CI") == "true"
FORMATS = ("json", "gltf", "glb", "usda", "inc", "py", "xml")
HOSTILE_NAMES = [
    'x"; import os; os.system("echo pwned") #',
    "q'uote\"s and \\back\\slashes\\",
    "new\nline\r\ttab",
    'tri"""ple\'\'\'quotes',
    "$(echo pwned)`echo pwned`",
    "#hash %percent %s {brace} <tag> & -- -->",
    os.fsdecode(b"bytes\xff\xfe not utf-8"),
]


def need(available, what):
    """Fails (CI) or skips loudly (elsewhere) when a tool the test needs is missing."""
    if available:
        return
    if IN_CI:
        pytest.fail(f"{what} is missing and CI=true: a skipped round trip is not a pass")
    pytest.skip(f"!!! NOT TESTED: {what} is missing (tests/run.sh installs it)")


def lightrig(*args, cwd=None):
    need(LIGHTRIG.exists(), f"the lightrig binary ({LIGHTRIG}; run cargo build --release)")
    done = subprocess.run([str(LIGHTRIG), *map(str, args)], cwd=cwd, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done


def write_all(command, given, folder, stem="sunrise", extra=(), formats=FORMATS):
    """Runs `lightrig command given` (extract a map, export a rig) writing each of `formats`
    into `folder`; returns {ext: path}."""
    outputs = {ext: folder / f"{stem}.{ext}" for ext in formats}
    args = ["-q", command, given]
    for path in outputs.values():
        args += ["-o", path]
    lightrig(*args, *extra)
    return outputs


@pytest.fixture(scope="session")
def exported(tmp_path_factory):
    folder = tmp_path_factory.mktemp("exported")
    outputs = write_all("extract", SAMPLE, folder)
    outputs["rig"] = json.loads(outputs["json"].read_text())
    return outputs


@pytest.fixture(scope="session")
def with_residual(tmp_path_factory):
    """Every format from the seed's threshold (λ = 0), which leaves a fifth of the sample's energy
    in the residual: the default puts every texel in a light and writes no residual image."""
    folder = tmp_path_factory.mktemp("with_residual")
    outputs = write_all("extract", SAMPLE, folder, extra=("--lambda", "0"))
    outputs["rig"] = json.loads(outputs["json"].read_text())
    return outputs


@pytest.fixture(scope="session", params=range(len(HOSTILE_NAMES)), ids=lambda i: "name%d" % i)
def hostile(tmp_path_factory, request):
    """Every format made from a map whose file name tries to inject code or break quoting."""
    folder = tmp_path_factory.mktemp("hostile")
    evil_map = folder / (HOSTILE_NAMES[request.param] + ".exr")
    shutil.copy(SAMPLE, evil_map)
    outputs = write_all("extract", evil_map, folder, stem="evil")
    outputs["map"] = evil_map
    # What the rig records: the path with invalid UTF-8 replaced, as Rust's to_string_lossy does.
    outputs["source"] = os.fsencode(str(evil_map)).decode("utf-8", "replace")
    outputs["folder"] = folder
    return outputs


# Ids an artist may give lights in an edited rig: two that meet as USD prim names, the USD
# DomeLight's and the Mitsuba envmap's names, some that try to break out of a comment, a
# string or an id, and two that meet as Mitsuba ids ($ would name a scene parameter there).
RENAMED_IDS = [
    "Key light",
    "Key_light",
    "Residual",
    "residual",
    'sun" -- --> #declare X = 1; // {brace} \\',
    "Sonne é ☀",
    "Price $5 ${x}",
    "Price _5 _{x}",
]


@pytest.fixture(scope="session")
def renamed(tmp_path_factory, with_residual):
    """Every format exported (lightrig export) from the residual rig with its first lights
    renamed to RENAMED_IDS."""
    folder = tmp_path_factory.mktemp("renamed")
    rig = json.loads(with_residual["json"].read_text())
    for light, name in zip(rig["lights"], RENAMED_IDS):
        light["id"] = name
    assert len(rig["lights"]) > len(RENAMED_IDS)
    edited = folder / "edited.json"
    edited.write_text(json.dumps(rig, indent=2))
    outputs = write_all("export", edited, folder, stem="renamed", formats=[ext for ext in FORMATS if ext != "json"])
    outputs["rig"], outputs["folder"] = rig, folder
    return outputs


# A rig typed by hand, as README.md's "The rig file" allows: its schema, frame and lights alone,
# no map behind it and no residual.
HAND_WRITTEN = {
    "schema": "lightrig/1",
    "frame": "blender-z-up",
    "lights": [
        {"id": "key", "direction": [0.0, 0.6, 0.8], "irradiance": [3.0, 2.5, 2.0], "angular_diameter": 0.02},
        {"id": "fill", "direction": [0.6, -0.8, 0.0], "irradiance": [0.5, 0.5, 0.625], "angular_diameter": 0.3},
    ],
}


def export_typed(tmp_path_factory, rig, stem):
    """Every format exported (lightrig export) from `rig`, typed as JSON by hand; "json" is the
    rig as lightrig writes it back, "typed" the file typed."""
    folder = tmp_path_factory.mktemp(stem)
    typed = folder / "typed.json"
    typed.write_text(json.dumps(rig, indent=2))
    outputs = write_all("export", typed, folder, stem=stem)
    outputs["rig"] = json.loads(outputs["json"].read_text())
    outputs["typed"], outputs["folder"] = typed, folder
    return outputs


@pytest.fixture(scope="session")
def hand_written(tmp_path_factory):
    """Every format exported from HAND_WRITTEN."""
    return export_typed(tmp_path_factory, HAND_WRITTEN, "hand")


@pytest.fixture(scope="session")
def no_light(tmp_path_factory):
    """Every format exported from HAND_WRITTEN with its lights deleted: a rig with no light and
    no residual to make fill lights of (all lights deleted from an edited rig, or typed with
    none), which every writer still writes as a file its tool opens."""
    return export_typed(tmp_path_factory, dict(HAND_WRITTEN, lights=[]), "none")


def with_nodes(datablock):
    """A new world or material with its node tree: Blender 5.0 makes one for each, 4.2 to 4.5
    only when use_nodes is set."""
    if datablock.node_tree is None:
        datablock.use_nodes = True
    return datablock


# Independent re-statements of ../shared/REFERENCE.md, to check the writers against.

def luminance(rgb):
    return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]


def gltf_from_rig(d):
    """(x, y, z)_gltf = (x, z, -y)_blender."""
    return (d[0], d[2], -d[1])


def rotate(q_xyzw, v):
    """Rotates vector v by the unit quaternion (x, y, z, w)."""
    x, y, z, w = q_xyzw
    # v' = v + 2w (q x v) + 2 q x (q x v)
    cx, cy, cz = y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0]
    ccx, ccy, ccz = y * cz - z * cy, z * cx - x * cz, x * cy - y * cx
    return (v[0] + 2 * (w * cx + ccx), v[1] + 2 * (w * cy + ccy), v[2] + 2 * (w * cz + ccz))


def angle_deg(a, b):
    dot = sum(x * y for x, y in zip(a, b))
    na = math.sqrt(sum(x * x for x in a))
    nb = math.sqrt(sum(x * x for x in b))
    return math.degrees(math.acos(max(-1.0, min(1.0, dot / (na * nb)))))


@pytest.fixture(scope="session")
def addon(tmp_path_factory):
    """The add-on, built as an extension zip with the binary inside and installed into bpy."""
    try:
        import bpy
    except ImportError:
        bpy = None
    need(bpy is not None, "bpy==5.0.1 (pip)")
    need(LIGHTRIG.exists(), "the lightrig binary (cargo build --release)")
    import sys

    sys.path.insert(0, str(ROOT / "blender_addon"))
    import build

    zip_path = build.build(tmp_path_factory.mktemp("addon") / "lightrig.zip", binary=LIGHTRIG)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.extensions.package_install_files(filepath=str(zip_path), repo="user_default", enable_on_install=True)
    assert hasattr(bpy.ops.lightrig, "extract_lights")
    return next(a.module for a in bpy.context.preferences.addons if a.module.endswith("lightrig"))

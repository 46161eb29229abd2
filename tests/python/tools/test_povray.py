"""POV-Ray: the include parses cleanly in real POV-Ray and the scene renders, with each of the
residual forms and with area lights."""

import functools
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import scene as canon
from conftest import ROOT, lightrig, need

SCENE = ROOT / "samples" / "scene.pov"


def render(folder, include, width=48, height=36, before="", scene_text=None):
    """Renders the sample scene (or `scene_text`, which includes sunrise.inc) in `folder`,
    including `include` by its path from there after the lines `before`."""
    need(shutil.which("povray"), "povray (apt package povray)")
    home = folder / "home"
    (home / ".povray" / "3.7").mkdir(parents=True, exist_ok=True)
    (home / ".povray" / "3.7" / "povray.conf").write_text("")
    scene = folder / "scene.pov"
    line = '#include "sunrise.inc"'
    scene.write_text((scene_text or SCENE.read_text()).replace(line, '%s#include "%s"' % (before, os.path.relpath(include, folder))))
    out = folder / "render.exr"
    done = subprocess.run(
        ["povray", "-D", "+FE", f"+W{width}", f"+H{height}", "-GS", "-GR", "+WT1", f"+I{scene.name}", f"+O{out.name}"],
        cwd=folder, capture_output=True, text=True, env={**os.environ, "HOME": str(home)}, timeout=120,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert "Parse Error" not in done.stderr and "Parse Warning" not in done.stderr, done.stderr[-2000:]
    assert out.exists() and out.stat().st_size > 0
    return done


def blocked_scene(rig, scale):
    """The ground 3000·scale units out, seen from above, and a ball in front of the rig's sun."""
    sun = max(rig["lights"], key=lambda light: light["irradiance"][1])["direction"]
    return "\n".join([
        "#version 3.7;",
        "global_settings { assumed_gamma 1.0 }",
        '#include "sunrise.inc"',
        "#declare K = %r;" % scale,
        "#declare P = <3000, 0, 0> * K;",
        "camera { orthographic location P + <0, 100, 0> * K look_at P sky z right x * 10 * K up z * 10 * K }",
        "plane { y, 0 pigment { rgb 1 } finish { diffuse 1 ambient 0 } }",
        "sphere { P + 300 * K * <%r, %r, %r>, 100 * K pigment { rgb 1 } }" % (sun[0], sun[2], sun[1]),  # POV-Ray's <x, z, y>
    ])


@pytest.mark.parametrize("extra", [[], ["--pov-area-lights"], ["--pov-residual", "sky"], ["--pov-residual", "none"]])
def test_include_parses_and_renders(exported, tmp_path, extra):
    include = tmp_path / "rig.inc"
    lightrig("-q", "export", exported["json"], "-o", include, *extra)
    render(tmp_path, include)


def test_a_sky_include_renders_from_another_folder(with_residual, tmp_path):
    # POV-Ray looks for the sky's image where it renders, not beside the include: a scene in
    # another folder says where the rig is, and renders what the rig's own folder renders.
    rig, shot = tmp_path / "rig", tmp_path / "shot"
    rig.mkdir(), shot.mkdir()
    include = rig / "sunrise.inc"
    lightrig("-q", "export", with_residual["json"], "-o", include, "--pov-residual", "sky")
    assert (rig / "sunrise.residual.exr").is_file()
    render(rig, include)
    render(shot, include, before='#declare LightRig_Folder = "../rig/";\n')
    here, there = (canon.read_exr(folder / "render.exr") for folder in (rig, shot))
    assert here.max() > 0 and np.array_equal(here, there)


def test_a_scene_larger_than_the_light_distance_declares_a_farther_one(exported, with_residual, tmp_path):
    """A parallel light is shadowed only by what is nearer the origin than the light: with the
    rig at its default 1000 units, a blocker 3000 units out casts no shadow. Declared farther
    before the #include, the lights move out, and the scene renders as the same scene 1000
    times smaller does at the default; the sample scene, area lights and soft fill lights and
    all, renders the same at either distance."""
    include = tmp_path / "one.inc"
    lightrig("-q", "export", exported["json"], "-o", include, "--pov-area-lights", "--fill-lights", "0")
    blocked = functools.partial(blocked_scene, exported["rig"])
    def rendered(before, scene_text=None, size=(48, 36)):
        render(tmp_path, include, *size, before=before, scene_text=scene_text)
        return canon.read_exr(tmp_path / "render.exr")

    farther = "#declare LightRig_Distance = 100000;\n"
    small = rendered("", blocked(0.001), (8, 8))
    large, declared = (rendered(before, blocked(1.0), (8, 8)) for before in ("", farther))
    assert large.mean() > 1.5 * small.mean() > 0, "at 1000 units the ball 3000 out casts no shadow"
    assert np.allclose(declared, small, rtol=1e-2, atol=1e-4)
    lightrig("-q", "export", with_residual["json"], "-o", include, "--pov-area-lights")  # and 16 fill lights
    near, moved = rendered(""), rendered(farther)
    # The same light, but POV-Ray's adaptive area-light sampling splits a few shadow edges
    # otherwise at another scale (measured: 15% of pixels differ, by 1.4% at most, the means by
    # 3e-4; the lights alone, 0.5% of pixels by one half-float step).
    assert near.max() > 0 and np.abs(near - moved).max() < 5e-3 and moved.mean() == pytest.approx(near.mean(), rel=1e-3)


@pytest.mark.parametrize("residual", ["fill", "sky"])
def test_a_declared_transform_turns_lights_and_sky_together(with_residual, tmp_path, residual):
    """The rig turned 90° about y lights the sample scene (a sphere on a plane, both round the
    y axis) as the rig unturned does a camera turned -90°: lights, fill lights and sky alike."""
    include = tmp_path / "sunrise.inc"
    lightrig("-q", "export", with_residual["json"], "-o", include, "--pov-residual", residual)
    camera = "  angle 40\n}"
    assert camera in SCENE.read_text()
    turned_camera = SCENE.read_text().replace(camera, "  angle 40\n  rotate y * -90\n}", 1)

    def rendered(before="", scene_text=None):
        render(tmp_path, include, before=before, scene_text=scene_text)
        return canon.read_exr(tmp_path / "render.exr")

    turned = rendered("#declare LightRig_Transform = transform { rotate y * 90 }\n")
    seen_turned = rendered(scene_text=turned_camera)
    still = rendered()
    assert np.abs(still - turned).mean() > 0.1, "the turn changes the picture (measured: by 0.32 on average)"
    # The sky's pictures are equal; turned fill lights sample their disks along other axes
    # (measured: pixels by 0.0085 at most, the means 8e-4 apart).
    assert np.abs(turned - seen_turned).max() < 0.015 and turned.mean() == pytest.approx(seen_turned.mean(), rel=2e-3)


def test_hostile_source_name_parses(hostile):
    render(hostile["folder"], hostile["inc"])


def test_a_rig_written_by_hand_parses_and_renders(hand_written):
    render(hand_written["folder"], hand_written["inc"])


def test_a_rig_with_no_light_parses_and_leaves_the_scene_dark(no_light):
    render(no_light["folder"], no_light["inc"])
    assert canon.read_exr(no_light["folder"] / "render.exr").max() == 0


def test_renamed_lights_light_the_scene_as_before(renamed, with_residual, tmp_path):
    """A light's id, whatever an artist renamed it to, stays in its comment."""
    render(renamed["folder"], renamed["inc"])
    shutil.copy(with_residual["inc"], tmp_path / "before.inc")
    render(tmp_path, tmp_path / "before.inc")
    assert (canon.read_exr(renamed["folder"] / "render.exr") == canon.read_exr(tmp_path / "render.exr")).all()


def test_two_rigs_add_and_one_rig_twice_counts_once(exported, with_residual, tmp_path):
    """A scene may take the sun of one rig and the sky of another: both rigs light it, and a rig
    included twice (by two include files of the scene, say) lights it once."""
    one, other = tmp_path / "one.inc", tmp_path / "other.inc"
    lightrig("-q", "export", exported["json"], "-o", one, "--pov-residual", "none")
    lightrig("-q", "export", with_residual["json"], "-o", other, "--fill-lights", "16")
    both = tmp_path / "both.inc"

    def rendered(*includes):
        both.write_text("".join('#include "%s"\n' % include.name for include in includes))
        render(tmp_path, both)
        return canon.read_exr(tmp_path / "render.exr")

    a, b = rendered(one), rendered(other)
    assert a.mean() > 0.05 and b.mean() > 0.05
    # Lights add; the renders are half floats (measured: 2e-4 apart at most).
    assert np.allclose(rendered(one, other), a + b, rtol=2e-3, atol=1e-3)
    assert np.array_equal(rendered(one, one), a) and np.array_equal(rendered(one, other, other, one), rendered(one, other))


def test_a_rigs_default_distance_stays_in_its_file(exported, tmp_path):
    """Each rig stands at the distance it was written with, whichever rig the scene includes
    first: a rig written 100000 units out is shadowed by the ball 3000 out after a rig at the
    default 1000 units as it is alone, and neither leaves its defaults to the scene."""
    near, far = tmp_path / "near.inc", tmp_path / "far.inc"
    lightrig("-q", "export", exported["json"], "-o", near, "--pov-residual", "none")
    lightrig("-q", "export", exported["json"], "-o", far, "--pov-residual", "none", "--distance", "100000")
    both = tmp_path / "both.inc"

    def rendered(*lines):
        both.write_text("\n".join(lines) + "\n")
        render(tmp_path, both, 8, 8, scene_text=blocked_scene(exported["rig"], 1.0))
        return canon.read_exr(tmp_path / "render.exr")

    lit, shadowed = rendered('#include "near.inc"'), rendered('#include "far.inc"')
    assert lit.mean() > 1.5 * shadowed.mean() > 0
    after = rendered(
        '#include "near.inc"',
        '#ifdef (LightRig_Distance) #error "near.inc left its LightRig_Distance to the scene" #end',
        '#include "far.inc"',
        '#ifdef (LightRig_Transform) #error "far.inc left its LightRig_Transform to the scene" #end',
    )
    assert np.allclose(after, lit + shadowed, rtol=2e-3, atol=1e-3)


def cap_shadow_profile(x, diameter):
    """The ground's light at (x, 0, 0) beside the unit ball resting on it at the origin, under
    a cap of uniform radiance of angular `diameter` straight above, as a share of the unshadowed
    ground's: a midpoint rule over the cap, cosine-weighted, each direction blocked or not."""
    theta_edges = np.linspace(0.0, diameter / 2, 241)
    theta = (theta_edges[1:] + theta_edges[:-1]) / 2
    phi = (np.arange(480) + 0.5) / 480 * 2 * np.pi
    t, p = np.meshgrid(theta, phi, indexing="ij")
    d = np.stack([np.sin(t) * np.cos(p), np.cos(t), np.sin(t) * np.sin(p)], -1).reshape(-1, 3)  # POV-Ray's y up
    weight = (np.cos(t) * np.sin(t) * np.diff(theta_edges)[:, None]).reshape(-1)  # cos·dΩ
    shares = []
    for xi in x:
        to_ground = np.array([xi, -1.0, 0.0])  # the point, from the ball's centre
        b = d @ to_ground
        disc = b * b - (to_ground @ to_ground - 1.0)
        blocked = (disc > 0) & (-b - np.sqrt(np.maximum(disc, 0.0)) > 0)
        shares.append(weight[~blocked].sum() / weight.sum())
    return np.array(shares)


@pytest.mark.parametrize("degrees", [60, 170])
def test_a_wide_area_light_casts_about_the_shadow_of_its_cap(tmp_path, degrees):
    """A light straight above as a circular area light: the ball's shadow on the ground beside
    it is that of a cap of the light's width within 0.05 RMS (measured: 0.014 at 60°, 0.029 at
    170°, where the disk subtending 170°, 23 times as wide as it is far, gave 0.079; a light
    of 181° or more gave a disk of negative size)."""
    rig = {"schema": "lightrig/1", "frame": "blender-z-up",
           "lights": [{"id": "wide", "direction": [0.0, 0.0, 1.0], "irradiance": [1.0, 1.0, 1.0],
                       "angular_diameter": np.radians(degrees)}]}
    (tmp_path / "wide.json").write_text(json.dumps(rig))
    include = tmp_path / "wide.inc"
    lightrig("-q", "export", tmp_path / "wide.json", "-o", include, "--pov-area-lights")
    width = 300
    render(tmp_path, include, width, 3, scene_text="\n".join([
        "#version 3.7;",
        "global_settings { assumed_gamma 1.0 }",
        # The ground from x = 1.05 (the ball's rim is at 1) to 4, seen from straight above.
        "camera { orthographic location <2.525, 10, 0> look_at <2.525, 0, 0> sky z right x * 2.95 up z * 0.0295 }",
        "#declare F = finish { diffuse 1 ambient 0 specular 0 phong 0 };",
        "sphere { <0, 1, 0>, 1 pigment { rgb 1 } finish { F } }",
        "plane { y, 0 pigment { rgb 1 } finish { F } }",
        '#include "sunrise.inc"',
    ]))
    row = canon.luminance(canon.read_exr(tmp_path / "render.exr")).mean(axis=0)
    x = 4.0 - (np.arange(width) + 0.5) / width * 2.95  # left-handed: from above, z up, +x is left
    expected = cap_shadow_profile(x, np.radians(degrees))
    # Unshadowed, ground of albedo 1 under E = 1 renders E/π (POV-Ray's diffuse has no 1/π).
    error = np.sqrt(np.mean((row * np.pi - expected) ** 2))
    assert error < 0.05, f"RMS {error:.3f}"

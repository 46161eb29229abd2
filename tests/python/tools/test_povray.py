"""POV-Ray: the include parses cleanly in real POV-Ray and the scene renders, with each of the
residual forms and with area lights."""

import os
import shutil
import subprocess

import numpy as np
import pytest

import scene as canon
from conftest import ROOT, lightrig, need

SCENE = ROOT / "samples" / "scene.pov"


def render(folder, include, width=48, height=36, before=""):
    """Renders the sample scene in `folder`, including `include` by its path from there after
    the lines `before`."""
    need(shutil.which("povray"), "povray (apt package povray)")
    home = folder / "home"
    (home / ".povray" / "3.7").mkdir(parents=True, exist_ok=True)
    (home / ".povray" / "3.7" / "povray.conf").write_text("")
    scene = folder / "scene.pov"
    line = '#include "sunrise.inc"'
    scene.write_text(SCENE.read_text().replace(line, '%s#include "%s"' % (before, os.path.relpath(include, folder))))
    out = folder / "render.exr"
    done = subprocess.run(
        ["povray", "-D", "+FE", f"+W{width}", f"+H{height}", "-GS", "-GR", "+WT1", f"+I{scene.name}", f"+O{out.name}"],
        cwd=folder, capture_output=True, text=True, env={**os.environ, "HOME": str(home)}, timeout=120,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert "Parse Error" not in done.stderr and "Parse Warning" not in done.stderr, done.stderr[-2000:]
    assert out.exists() and out.stat().st_size > 0
    return done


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


def test_hostile_source_name_parses(hostile):
    render(hostile["folder"], hostile["inc"])


def test_include_guard_allows_a_second_include(exported, tmp_path):
    include = tmp_path / "rig.inc"
    shutil.copy(exported["inc"], include)
    twice = tmp_path / "twice.inc"
    twice.write_text('#include "rig.inc"\n#include "rig.inc"\n')
    render(tmp_path, twice)

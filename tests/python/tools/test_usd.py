"""USDA: usd-core opens every output, UsdValidation finds no error, and the lights read back
through the UsdLux API with the rig's values."""

import math

import pytest

from conftest import angle_deg, gltf_from_rig, lightrig, luminance, need

try:
    from pxr import Gf, Usd, UsdGeom, UsdLux, UsdValidation
except ImportError:  # reported by need() in each test
    Usd = None


def open_stage(path):
    need(Usd is not None, "usd-core (pxr)")
    stage = Usd.Stage.Open(str(path))
    assert stage is not None
    return stage


def validation_errors(stage):
    registry = UsdValidation.ValidationRegistry()
    context = UsdValidation.ValidationContext(registry.GetOrLoadAllValidators())
    return [e.GetMessage() for e in context.Validate(stage)]


def test_stage_metadata_and_validation(exported, hostile, hand_written):
    for path in (exported["usda"], hostile["usda"], hand_written["usda"]):
        stage = open_stage(path)
        assert UsdGeom.GetStageUpAxis(stage) == "Y"
        assert UsdGeom.GetStageMetersPerUnit(stage) == 1
        assert stage.GetDefaultPrim().GetPath() == "/LightRig"
        assert validation_errors(stage) == []


@pytest.mark.parametrize("rig_of", ["exported", "hand_written"])
def test_sphere_lights_subtend_the_light_and_give_its_irradiance(request, rig_of):
    outputs = request.getfixturevalue(rig_of)
    rig = outputs["rig"]
    stage = open_stage(outputs["usda"])
    distance = 1000.0
    for item in rig["lights"]:
        prim = stage.GetPrimAtPath("/LightRig/" + item["id"].replace("-", "_"))
        light = UsdLux.SphereLight(prim)
        assert light, item["id"]
        assert light.GetNormalizeAttr().Get() is False
        radiance = [light.GetIntensityAttr().Get() * c for c in light.GetColorAttr().Get()]
        # The light's core, at most 8° across (src/units.rs: Cycles shades wider spheres as disks).
        diameter = min(item["angular_diameter"], math.radians(8.0))
        # A uniform sphere of half-angle a gives L·π·sin²a at normal incidence: that must be E.
        projected = math.pi * math.sin(diameter / 2) ** 2
        for c in range(3):
            assert radiance[c] * projected == pytest.approx(item["irradiance"][c], rel=1e-5)
        position = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default()).ExtractTranslation()
        assert angle_deg(tuple(position), gltf_from_rig(item["direction"])) < 1e-4
        assert position.GetLength() == pytest.approx(distance, rel=1e-6)
        # The sphere subtends that diameter: 2·asin(r/D) = θ.
        r = light.GetRadiusAttr().Get()
        assert 2 * math.asin(r / distance) == pytest.approx(diameter, rel=1e-5)
    assert any(item["angular_diameter"] > math.radians(8.0) for item in rig["lights"]), "the cap is exercised"


def test_sphere_lights_at_the_nearest_and_farthest_distance_read_back_without_a_warning(exported, tmp_path, capfd):
    """--distance's bounds (1e-30, 1e30) keep the 32-bit radius normal and finite, and numbers
    from 1e15 on are written with an exponent, which USD reads without a warning (a 28-digit
    radius was "an integer literal out of range")."""
    for distance in (1e-30, 1e30):
        out = tmp_path / f"at-{distance:g}.usda"
        lightrig("-q", "export", exported["json"], "-o", out, "--distance", distance)
        capfd.readouterr()
        stage = open_stage(out)
        assert capfd.readouterr().err == ""
        for item in exported["rig"]["lights"]:
            prim = stage.GetPrimAtPath("/LightRig/" + item["id"].replace("-", "_"))
            position = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default()).ExtractTranslation()
            assert position.GetLength() == pytest.approx(distance, rel=1e-6)
            r = UsdLux.SphereLight(prim).GetRadiusAttr().Get()
            assert 2 * math.asin(r / distance) == pytest.approx(min(item["angular_diameter"], math.radians(8.0)), rel=1e-5)


def test_distant_lights_follow_the_usdlux_spec(exported, tmp_path):
    out = tmp_path / "distant.usda"
    lightrig("-q", "export", exported["json"], "-o", out, "--usd-lights", "distant")
    rig = exported["rig"]
    stage = open_stage(out)
    assert validation_errors(stage) == []
    for item in rig["lights"]:
        prim = stage.GetPrimAtPath("/LightRig/" + item["id"].replace("-", "_"))
        light = UsdLux.DistantLight(prim)
        assert light.GetNormalizeAttr().Get() is True
        assert light.GetIntensityAttr().Get() == pytest.approx(luminance(item["irradiance"]), rel=1e-5)
        assert light.GetAngleAttr().Get() == pytest.approx(math.degrees(item["angular_diameter"]), rel=1e-5)
        # A DistantLight shines along its local -Z.
        xf = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
        shines = xf.TransformDir(Gf.Vec3d(0, 0, -1))
        assert angle_deg([-s for s in shines], gltf_from_rig(item["direction"])) < 1e-3


def test_usda_written_to_a_usd_file_as_the_hint_says_is_the_same_stage(with_residual, tmp_path):
    """-o x.usd is refused with a hint: .usda, or --format usda for the text in a .usd. USD
    reads that file as the .usda it is, residual image and all."""
    out = tmp_path / "sunrise.usd"
    lightrig("-q", "export", with_residual["json"], "-o", out, "--format", "usda")
    stage, usda = open_stage(out), open_stage(with_residual["usda"])
    assert stage.GetRootLayer().GetFileFormat().formatId == "usd"
    assert validation_errors(stage) == []
    assert stage.GetRootLayer().ExportToString() == usda.GetRootLayer().ExportToString()
    dome = UsdLux.DomeLight(stage.GetPrimAtPath("/LightRig/Residual"))
    assert dome.GetTextureFileAttr().Get().resolvedPath == str(tmp_path / "sunrise.residual.exr")


def test_dome_light_points_at_the_residual_image(with_residual):
    stage = open_stage(with_residual["usda"])
    dome = UsdLux.DomeLight(stage.GetPrimAtPath("/LightRig/Residual"))
    assert dome.GetTextureFormatAttr().Get() == "latlong"
    asset = dome.GetTextureFileAttr().Get()
    assert asset.resolvedPath and asset.resolvedPath.endswith("sunrise.residual.exr")
    xf = UsdGeom.Xformable(dome.GetPrim()).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
    # The dome's image centre (+Z unrotated) must face the rig's +X, which is USD's +X, and its
    # top (+Y unrotated) the stage's up.
    assert angle_deg(tuple(xf.TransformDir(Gf.Vec3d(0, 0, 1))), (1, 0, 0)) < 1e-6
    assert angle_deg(tuple(xf.TransformDir(Gf.Vec3d(0, 1, 0))), (0, 1, 0)) < 1e-6


def test_two_rigs_referenced_by_one_stage_each_light_it(exported, with_residual, tmp_path):
    """A stage takes a rig by reference at a prim of its own: the rig's default prim arrives
    there, so two rigs are two sets of lights, and the residual's image is found beside its
    rig, not beside the stage (README's USD example)."""
    scene = tmp_path / "scene.usda"
    scene.write_text("\n".join([
        '#usda 1.0', '(', '    defaultPrim = "World"', '    metersPerUnit = 1', '    upAxis = "Y"', ')', '',
        'def Xform "World"', '{',
        '    def Xform "Sun" (', '        prepend references = @%s@' % exported["usda"], '    )', '    {', '    }',
        '    def Xform "Sky" (', '        prepend references = @%s@' % with_residual["usda"], '    )', '    {', '    }',
        '}', '',
    ]))
    stage = open_stage(scene)
    lights = [p for p in stage.Traverse() if p.HasAPI(UsdLux.LightAPI)]
    counts = {root: sum(1 for p in lights if p.GetPath().pathString.startswith(root + "/")) for root in ("/World/Sun", "/World/Sky")}
    assert counts == {"/World/Sun": len(exported["rig"]["lights"]), "/World/Sky": len(with_residual["rig"]["lights"]) + 1}
    dome = UsdLux.DomeLight(stage.GetPrimAtPath("/World/Sky/Residual"))
    assert dome.GetTextureFileAttr().Get().resolvedPath == str(with_residual["usda"].parent / "sunrise.residual.exr")
    assert validation_errors(stage) == []


@pytest.mark.parametrize("lights", ["sphere", "distant"])
def test_a_z_up_stage_puts_every_light_and_the_dome_where_the_rig_has_them(with_residual, tmp_path, lights):
    """With --usd-up-axis z the stage is the rig frame itself (right-handed, z up): each light at
    its direction, and the dome's top up and its centre at +X, as in the Y-up stage turned."""
    out = tmp_path / "z-up.usda"
    lightrig("-q", "export", with_residual["json"], "-o", out, "--usd-lights", lights, "--usd-up-axis", "z")
    stage = open_stage(out)
    assert UsdGeom.GetStageUpAxis(stage) == "Z" and validation_errors(stage) == []
    now = Usd.TimeCode.Default()
    for item in with_residual["rig"]["lights"]:
        xf = UsdGeom.Xformable(stage.GetPrimAtPath("/LightRig/" + item["id"].replace("-", "_"))).ComputeLocalToWorldTransform(now)
        towards = xf.ExtractTranslation() if lights == "sphere" else -xf.TransformDir(Gf.Vec3d(0, 0, -1))
        assert angle_deg(tuple(towards), item["direction"]) < 1e-4, item["id"]
    dome = UsdGeom.Xformable(stage.GetPrimAtPath("/LightRig/Residual")).ComputeLocalToWorldTransform(now)
    assert angle_deg(tuple(dome.TransformDir(Gf.Vec3d(0, 0, 1))), (1, 0, 0)) < 1e-6
    assert angle_deg(tuple(dome.TransformDir(Gf.Vec3d(0, 1, 0))), (0, 0, 1)) < 1e-6


def test_an_empty_residual_gets_no_dome_light(exported):
    assert all(e == 0 for e in exported["rig"]["residual"]["energy"])
    stage = open_stage(exported["usda"])
    assert not [p for p in stage.Traverse() if p.IsA(UsdLux.DomeLight)]
    assert not validation_errors(stage)
    assert not exported["usda"].with_name("sunrise.residual.exr").exists()


def test_hostile_source_name_is_kept_as_data(hostile):
    stage = open_stage(hostile["usda"])
    data = stage.GetRootLayer().customLayerData
    assert data["lightrig_source"] == hostile["source"]


def test_a_rig_written_by_hand_names_no_map(hand_written, exported):
    hand, extracted = open_stage(hand_written["usda"]), open_stage(exported["usda"])
    assert dict(hand.GetRootLayer().customLayerData) == {"lightrig_schema": "lightrig/1"}
    assert extracted.GetRootLayer().customLayerData["lightrig_source"].endswith("sunrise.exr")


def test_a_rig_with_no_light_is_a_valid_stage_without_lights(no_light, exported):
    lights = lambda stage: [p for p in stage.Traverse() if p.HasAPI(UsdLux.LightAPI)]
    stage = open_stage(no_light["usda"])
    assert stage.GetDefaultPrim().GetPath() == "/LightRig" and lights(stage) == []
    assert validation_errors(stage) == []
    assert len(lights(open_stage(exported["usda"]))) == 64, "a light is found where there is one"


def test_renamed_lights_are_each_their_own_prim(renamed):
    """Ids that meet as prim names, or name the DomeLight, still give a prim per light: a stage
    refuses a name twice."""
    stage = open_stage(renamed["usda"])
    lights = [p for p in stage.Traverse() if p.IsA(UsdLux.SphereLight)]
    assert len(lights) == len(renamed["rig"]["lights"])
    names = [p.GetName() for p in lights[:3]]
    assert names == ["Key_light", "Key_light_2", "Residual_2"]
    assert [p.GetName() for p in stage.Traverse() if p.IsA(UsdLux.DomeLight)] == ["Residual"]
    assert validation_errors(stage) == []

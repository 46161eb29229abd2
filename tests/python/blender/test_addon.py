"""The Blender add-on, installed as an extension from the repo into headless bpy 5.0.1: the
Extract Lights button, its world modes, a rotated or flipped Mapping, an object's and a Vector
Rotate's turns, mirror-ball, backplate and node-group worlds, several world outputs, 8-bit
images, what it cannot carry, re-runs, errors, the run in the background with its stage shown
and Esc, bakes in a Blender of its own, the panel's picture of the rig, the importer, and the
zip's one platform."""

import contextlib
import importlib
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import time

import pytest

import scene as canon  # tests/python/scene.py, beside conftest
from conftest import HAND_WRITTEN, LIGHTRIG, ROOT, SAMPLE, angle_deg, lightrig, luminance, with_nodes

try:
    import bpy
    from mathutils import Color, Euler, Matrix, Vector
except ImportError:
    bpy = None

SUNRISE = str(SAMPLE)


def empty_scene():
    # read_homefile, not read_factory_settings: the latter would also disable the add-on.
    bpy.ops.wm.read_homefile(use_empty=True)


def world_with_hdri(strength=1.0, rotation=None, image=SUNRISE, projection="EQUIRECTANGULAR"):
    empty_scene()
    scene = bpy.context.scene
    world = with_nodes(bpy.data.worlds.new("HDRI"))
    scene.world = world
    tree = world.node_tree
    tree.nodes.clear()
    out = tree.nodes.new("ShaderNodeOutputWorld")
    bg = tree.nodes.new("ShaderNodeBackground")
    bg.inputs["Strength"].default_value = strength
    tex = tree.nodes.new("ShaderNodeTexEnvironment")
    tex.image = bpy.data.images.load(str(image))
    tex.projection = projection
    tree.links.new(tex.outputs["Color"], bg.inputs["Color"])
    tree.links.new(bg.outputs["Background"], out.inputs["Surface"])
    if rotation is not None:
        coords = tree.nodes.new("ShaderNodeTexCoord")
        mapping = tree.nodes.new("ShaderNodeMapping")
        mapping.inputs["Rotation"].default_value = rotation
        tree.links.new(coords.outputs["Generated"], mapping.inputs["Vector"])
        tree.links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
    return scene


_rigs = {}


def rig_of(tmp_path, lights, *options):
    """The rig the binary makes of the sample with `lights` lights and `options`, as
    tmp_path/rig.json and parsed. Each set of arguments runs the binary once, as its rigs are
    the same bytes every run (tests/samples.rs checks the sample's)."""
    key = (str(lights), *map(str, options))
    path = tmp_path / "rig.json"
    if key not in _rigs:
        lightrig("-q", "extract", SUNRISE, "-o", path, "--lights", lights, *options)
        _rigs[key] = path.read_bytes()
    path.write_bytes(_rigs[key])
    return json.loads(_rigs[key])


def rig_suns():
    bpy.context.view_layer.update()
    return sorted((o for o in bpy.data.objects if o.type == "LIGHT" and o.data.type == "SUN"), key=lambda o: o.name)


def towards(obj):
    return tuple(obj.matrix_world.to_3x3() @ Vector((0.0, 0.0, 1.0)))


@pytest.mark.oldest_blender
def test_button_builds_the_rig_the_binary_finds(addon, tmp_path):
    world_with_hdri()
    assert bpy.ops.lightrig.extract_lights(lights=16) == {"FINISHED"}
    rig = rig_of(tmp_path, 16)
    suns = rig_suns()
    assert len(suns) == 16
    by_id = {l["id"]: l for l in rig["lights"]}
    total = [0.0, 0.0, 0.0]
    for obj in suns:
        item = by_id[obj.name]
        assert angle_deg(towards(obj), item["direction"]) < 0.5
        for c in range(3):
            total[c] += obj.data.energy * obj.data.color[c]
    for c in range(3):
        assert total[c] == pytest.approx(rig["energy"]["lights"][c], rel=1e-5)
    # All under one empty, in a collection named after the map.
    assert len({o.parent.name for o in suns}) == 1
    assert bpy.data.collections.get("LightRig sunrise") is not None


class Layout:
    """Stands in for a panel's UILayout, which only a window has: records what is drawn (its
    keyword arguments, the positional ones under "args"), each call's result (a row, a box, an
    operator's properties) a Layout of its own. An icon must be one of Blender's, as the real
    layout would refuse it."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        def draw(*args, **kwargs):
            if "icon" in kwargs:
                assert kwargs["icon"] in bpy.types.UILayout.bl_rna.functions["label"].parameters["icon"].enum_items
            child = Layout()
            self.calls.append((name, {**kwargs, "args": args}, child))
            return child

        return draw

    def drawn(self, kind):
        """(keyword arguments, result) of every `kind` call in this layout and those in it."""
        for name, kwargs, child in self.calls:
            if name == kind:
                yield kwargs, child
            yield from child.drawn(kind)


def draw_panel(addon):
    layout = Layout()
    panels = importlib.import_module(addon + ".panels")
    panels.LIGHTRIG_PT_world.draw(type("Panel", (), {"layout": layout})(), bpy.context)
    return layout


def labels(layout):
    return [kwargs.get("text") for kwargs, _ in layout.drawn("label")]


@pytest.mark.oldest_blender
def test_the_panel_shows_the_rig_drawn_on_its_map(addon, tmp_path):
    import numpy as np

    scene = world_with_hdri()
    assert bpy.ops.lightrig.extract_lights(lights=16) == {"FINISHED"}
    picture = scene["lightrig_picture"]
    assert picture.name == "LightRig sunrise lights" and picture.packed_file is not None
    # The command line's overlay of the same rig, pixel for pixel.
    lightrig("-q", "extract", SUNRISE, "-o", tmp_path / "rig.json", "--lights", 16, "--overlay", tmp_path / "o.png")
    made = bpy.data.images.load(str(tmp_path / "o.png"))
    assert tuple(picture.size) == tuple(made.size) == (1024, 512)
    pixels = [np.empty(1024 * 512 * 4, np.float32) for _ in range(2)]
    picture.pixels.foreach_get(pixels[0])
    made.pixels.foreach_get(pixels[1])
    assert np.array_equal(*pixels)
    bpy.data.images.remove(made)
    # With the errors the command line measures for the same rig.
    measured = lightrig("extract", SUNRISE, "-o", tmp_path / "m.json", "--lights", 16, "--measure").stderr
    (line,) = [line for line in measured.splitlines() if line.startswith("errors")]
    unshadowed, occlusion, render = re.findall(r"([0-9.]+)%", line)
    errors = "Error: occlusion %s%%, unshadowed %s%%, render %s%%" % (occlusion, unshadowed, render)
    layout = draw_panel(addon)
    assert labels(layout)[-3:] == ["16 lights, 100.0% of the energy in lights, 0.0% in the residual", errors,
                                   "Image Editor: LightRig sunrise lights"]
    assert 1.0 < float(occlusion) < 10.0
    assert [kwargs["icon_value"] for kwargs, _ in layout.drawn("template_icon")] == [picture.preview.icon_id]
    # A second run replaces the picture with its own; unmeasured, it says no errors.
    scene.lightrig.measure = False
    _, op = the_button(draw_panel(addon))
    assert op.measure is False
    assert bpy.ops.lightrig.extract_lights(lights=8, measure=False) == {"FINISHED"}
    assert [i.name for i in bpy.data.images if "lights" in i.name] == ["LightRig sunrise lights"]
    assert scene["lightrig_summary"].startswith("8 lights") and "lightrig_errors" not in scene
    assert not any(label.startswith("Error") for label in labels(draw_panel(addon)))


def the_button(layout):
    """(the button's row, its operator's properties) in a drawn panel."""
    (row,) = [child for name, _, child in layout.calls if name == "row" and any(child.drawn("operator"))]
    (_, op), = row.drawn("operator")
    return row, op


@pytest.mark.oldest_blender
def test_the_panel_says_before_the_click_why_the_button_cannot_run(addon):
    scene = world_with_hdri()
    scene.world.node_tree.nodes.remove(nodes_of(scene, "TEX_ENVIRONMENT")[0])
    scene.lightrig.source = "IMAGE"
    layout = draw_panel(addon)
    row, _ = the_button(layout)
    assert row.enabled is False
    assert [(k["text"], k["icon"]) for k, _ in layout.drawn("label")] == [
        ("No Environment Texture with an image feeds the world's Background (Source Bake World would bake it)", "ERROR")]
    scene.lightrig.source = "AUTO"  # a bake would see the Background's colour, but not without an output
    scene.world.node_tree.nodes.remove(nodes_of(scene, "BACKGROUND")[0])
    row, _ = the_button(layout := draw_panel(addon))
    assert row.enabled is False
    assert [(k["text"], k["icon"]) for k, _ in layout.drawn("label")] == [("The world's output is not connected", "ERROR")]


def test_the_panel_names_before_the_click_what_the_lights_will_leave_out(addon):
    scene = world_with_hdri()
    scene.lightrig.lights, scene.lightrig.world_mode = 12, "residual"
    tree = scene.world.node_tree
    hue = tree.nodes.new("ShaderNodeHueSaturation")
    tree.links.new(nodes_of(scene, "TEX_ENVIRONMENT")[0].outputs["Color"], hue.inputs["Color"])
    tree.links.new(hue.outputs["Color"], nodes_of(scene, "BACKGROUND")[0].inputs["Color"])
    hue_note = "the Hue/Saturation/Value node between the image and the Background"
    layout = draw_panel(addon)
    row, op = the_button(layout)
    assert row.enabled is True and (op.lights, op.world_mode, op.source) == (12, "residual", "AUTO")
    assert labels(layout)[-3:] == [
        "The world will be baked by Cycles, 1024 × 512", "The image alone would leave out:", hue_note]
    scene.lightrig.source, scene.lightrig.bake_size = "IMAGE", "2048"
    layout = draw_panel(addon)
    _, op = the_button(layout)
    assert (op.source, op.bake_size) == ("IMAGE", "2048")
    assert labels(layout)[-2:] == ["The lights will leave out", hue_note]


def test_the_panels_options_are_kept_with_the_scene_and_saved_with_the_file(addon, tmp_path):
    scene = world_with_hdri()
    scene.lightrig.lights, scene.lightrig.lambda_, scene.lightrig.world_mode = 7, 0.5, "keep"
    scene.lightrig.source, scene.lightrig.bake_size, scene.lightrig.measure = "BAKE", "4096", False
    scene.lightrig.use_target_error, scene.lightrig.target_error = True, 7.5
    path = tmp_path / "options.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path))
    empty_scene()
    assert bpy.context.scene.lightrig.lights == 64, "a new file starts from the defaults"
    bpy.ops.wm.open_mainfile(filepath=str(path))
    options = bpy.context.scene.lightrig
    assert (options.lights, options.lambda_, options.world_mode) == (7, 0.5, "keep")
    assert (options.source, options.bake_size, options.measure) == ("BAKE", "4096", False)
    assert (options.use_target_error, options.target_error) == (True, 7.5)


@pytest.mark.oldest_blender
def test_default_world_shows_the_hdri_to_the_camera_and_the_residual_to_the_rest(addon):
    scene = world_with_hdri()
    bpy.ops.lightrig.extract_lights(lights=16, lambda_=0.0)  # λ = 0 leaves a residual
    tree = scene.world.node_tree
    kinds = {n.type for n in tree.nodes}
    assert {"LIGHT_PATH", "MIX_SHADER"} <= kinds
    images = sorted(n.image.name for n in tree.nodes if n.type == "TEX_ENVIRONMENT")
    assert len(images) == 2 and any("residual" in name for name in images)
    residual = next(n.image for n in tree.nodes if n.type == "TEX_ENVIRONMENT" and "residual" in n.image.name)
    assert residual.packed_file is not None, "the residual image must survive the temporary folder"


def test_an_empty_residual_leaves_only_the_camera_seeing_the_hdri(addon):
    scene = world_with_hdri()
    bpy.ops.lightrig.extract_lights(lights=16)  # the default: every texel in a light
    tree = scene.world.node_tree
    assert {"LIGHT_PATH", "MIX_SHADER"} <= {n.type for n in tree.nodes}
    assert [n.image.name for n in tree.nodes if n.type == "TEX_ENVIRONMENT"] == ["sunrise.exr"]
    mix = next(n for n in tree.nodes if n.type == "MIX_SHADER")
    # Every ray but the camera's sees the black background that stands for the empty residual.
    lit = mix.inputs[1].links[0].from_node
    assert lit.type == "BACKGROUND" and tuple(lit.inputs["Color"].default_value)[:3] == (0.0, 0.0, 0.0)
    assert not lit.inputs["Color"].is_linked
    assert sorted(i.name for i in bpy.data.images) == ["LightRig sunrise lights", "sunrise.exr"], "no residual image"


def test_world_strength_scales_the_lights(addon, tmp_path):
    world_with_hdri(strength=2.0)
    bpy.ops.lightrig.extract_lights(lights=8, world_mode="residual")
    rig = rig_of(tmp_path, 8)
    total = sum(o.data.energy * o.data.color[1] for o in rig_suns())
    assert total == pytest.approx(2.0 * rig["energy"]["lights"][1], rel=1e-5)


def render_max(scene, direction):
    """The brightest pixel of a 16×16, 20° world-only render looking along `direction`."""
    cam_data = bpy.data.cameras.new("probe")
    cam_data.angle = math.radians(20)
    cam = bpy.data.objects.new("probe", cam_data)
    scene.collection.objects.link(cam)
    cam.rotation_mode = "QUATERNION"
    cam.rotation_quaternion = Vector((0.0, 0.0, -1.0)).rotation_difference(Vector(direction))
    scene.camera = cam
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.render.resolution_x = scene.render.resolution_y = 16
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "OPEN_EXR"
    out = pathlib.Path(bpy.app.tempdir or "/tmp") / "lightrig_probe.exr"
    scene.render.filepath = str(out)
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(str(out), check_existing=False)
    pixels = list(image.pixels)
    bpy.data.images.remove(image)
    bpy.data.objects.remove(cam)
    return max(pixels[i] for i in range(0, len(pixels), 4))


def test_a_rotated_mapping_rotates_the_rig_with_what_the_camera_sees(addon, tmp_path):
    rig = rig_of(tmp_path, 4)
    sun = rig["lights"][0]["direction"]
    scene = world_with_hdri(rotation=(0.0, 0.0, math.radians(90.0)))
    bpy.ops.lightrig.extract_lights(lights=4)
    brightest = rig_suns()[0]
    assert brightest.name == "light-000"
    moved = towards(brightest)
    # The rig turned by the Mapping's 90° about Z ...
    turn = math.degrees(math.atan2(moved[1], moved[0]) - math.atan2(sun[1], sun[0]))
    assert abs((turn + 180.0) % 360.0 - 180.0) == pytest.approx(90.0, abs=0.5)
    assert moved[2] == pytest.approx(sun[2], abs=1e-4)
    # ... and in the direction that puts it on the sun the camera sees.
    assert render_max(scene, moved) > 100.0
    assert render_max(scene, sun) < 100.0


def test_a_mirroring_mapping_mirrors_the_rig_with_what_the_camera_sees(addon, tmp_path):
    rig = rig_of(tmp_path, 4)
    sun = Vector(rig["lights"][0]["direction"])
    scene = world_with_hdri(rotation=(0.0, 0.0, math.radians(30.0)))
    nodes_of(scene, "MAPPING")[0].inputs["Scale"].default_value = (-1.0, 1.0, 1.0)  # a flipped HDRI
    op = driven(addon, 4)
    assert until_done(op) == {"FINISHED"}
    assert op.reports[-1][0] == {"INFO"}, "a mirror is carried, not left out: %s" % op.reports
    moved = towards(rig_suns()[0])
    # Point type: the texture sees S·R·d, so the image's t is seen from d = S·Rᵀ·t.
    turned = Euler((0.0, 0.0, math.radians(30.0))).to_matrix().transposed() @ sun
    mirrored = Vector((-turned.x, turned.y, turned.z))
    assert angle_deg(moved, mirrored) < 0.5
    assert render_max(scene, moved) > 100.0
    assert render_max(scene, turned) < 100.0


def vector_chain(scene, turn_type, invert):
    """Rewires world_with_hdri's Mapping (20° about X) to be fed by a Vector Rotate of
    `turn_type` (30°) fed by a Texture Coordinate's Object output, the object an empty turned
    25° about Y and 50° about Z: (the empty, the Vector Rotate)."""
    tree = scene.world.node_tree
    coords, mapping = nodes_of(scene, "TEX_COORD")[0], nodes_of(scene, "MAPPING")[0]
    empty = bpy.data.objects.new("Turn", None)
    scene.collection.objects.link(empty)
    empty.rotation_euler = (0.0, math.radians(25.0), math.radians(50.0))
    coords.object = empty
    turn = tree.nodes.new("ShaderNodeVectorRotate")
    turn.rotation_type, turn.invert = turn_type, invert
    if turn_type == "EULER_XYZ":  # each type has only its own inputs
        turn.inputs["Rotation"].default_value = (math.radians(10.0), math.radians(-35.0), math.radians(60.0))
    else:
        turn.inputs["Angle"].default_value = math.radians(30.0)
    if turn_type == "AXIS_ANGLE":
        turn.inputs["Axis"].default_value = (1.0, -2.0, 0.5)
    tree.links.new(coords.outputs["Object"], turn.inputs["Vector"])
    tree.links.new(turn.outputs["Vector"], mapping.inputs["Vector"])
    bpy.context.view_layer.update()
    return empty, turn


@pytest.mark.parametrize("turn_type,invert", [("Z_AXIS", False), ("AXIS_ANGLE", True), ("EULER_XYZ", False)])
def test_an_object_and_a_vector_rotate_before_the_mapping_turn_the_rig_too(addon, tmp_path, turn_type, invert):
    rig = rig_of(tmp_path, 4)
    sun = Vector(rig["lights"][0]["direction"])
    scene = world_with_hdri(rotation=(math.radians(20.0), 0.0, 0.0))
    empty, turn = vector_chain(scene, turn_type, invert)
    op = driven(addon, 4)
    assert until_done(op) == {"FINISHED"}
    assert op.reports[-1][0] == {"INFO"}, "turns are carried, not left out: %s" % op.reports
    moved = towards(rig_suns()[0])
    # The texture looks up t = Rm·Rv·M⁻¹·d, so the image's t is seen from d = M·Rv⁻¹·Rm⁻¹·t.
    if turn_type == "EULER_XYZ":
        rv = Euler(turn.inputs["Rotation"].default_value).to_matrix()
    else:
        axis = Vector((0.0, 0.0, 1.0)) if turn_type == "Z_AXIS" else Vector(turn.inputs["Axis"].default_value)
        rv = Matrix.Rotation(math.radians(30.0), 3, axis.normalized())
    rv = rv.transposed() if invert else rv
    rm = Euler((math.radians(20.0), 0.0, 0.0)).to_matrix()
    seen = empty.matrix_world.to_3x3() @ rv.transposed() @ rm.transposed() @ sun
    assert angle_deg(moved, seen) < 0.5
    assert render_max(scene, moved) > 100.0
    assert render_max(scene, sun) < 100.0


def bent_by_object(scene):
    empty, turn = vector_chain(scene, "Z_AXIS", False)
    empty.location, empty.scale = (0.0, 0.0, 0.5), (1.0, 2.0, 1.0)
    turn.inputs["Center"].default_value = (0.1, 0.0, 0.0)
    bpy.context.view_layer.update()
    return ["Turn object's location", "Turn object's uneven scale", "Vector Rotate's Center"]


def fed_by_window(scene):
    coords = nodes_of(scene, "TEX_COORD")[0]
    scene.world.node_tree.links.new(coords.outputs["Window"], nodes_of(scene, "MAPPING")[0].inputs["Vector"])
    return ["Texture Coordinate's Window output"]


def fed_by_vector_math(scene):
    tree = scene.world.node_tree
    maths = tree.nodes.new("ShaderNodeVectorMath")
    tree.links.new(nodes_of(scene, "TEX_COORD")[0].outputs["Generated"], maths.inputs[0])
    tree.links.new(maths.outputs["Vector"], nodes_of(scene, "MAPPING")[0].inputs["Vector"])
    return ["Vector Math node on the image's Vector"]


@pytest.mark.parametrize("bend", [bent_by_object, fed_by_window, fed_by_vector_math], ids=lambda f: f.__name__)
def test_image_coordinates_the_rig_cannot_follow_are_reported(addon, bend):
    scene = world_with_hdri(rotation=(math.radians(20.0), 0.0, 0.0))
    expected = bend(scene)
    op = driven(addon, 4, source="IMAGE")
    assert until_done(op) == {"FINISHED"}
    kind, message = op.reports[-1]
    assert kind == {"WARNING"}, op.reports
    for what in expected:
        assert what in message, message


def mirror_ball_image(path, size, radiance):
    """Writes a size×size mirror-ball EXR whose pixels show radiance(t), t (…, 3) the directions
    Cycles looks up there (mirrorball_to_direction: the ball's normal n = (2u − 1, −√…, 2v − 1)
    reflects a view along +Y, t = 2(n·I)n − I with I = −Y). Outside the ball it is black.
    Written with OpenEXR: Blender saves a float image it made with sRGB's encoding (5000 as
    36.6), 4.2 without saying so, 5.0 tagged as sRGB, which it decodes again."""
    import numpy as np
    import OpenEXR

    c = (np.arange(size) + 0.5) / size * 2.0 - 1.0
    x, z = np.meshgrid(c, -c)  # rows from the top, as OpenEXR stores them
    inside = x * x + z * z < 1.0
    n = np.stack([x, -np.sqrt(np.clip(1.0 - x * x - z * z, 0.0, None)), z], axis=-1)
    t = 2.0 * -n[..., 1:2] * n - np.array([0.0, -1.0, 0.0])
    value = np.where(inside, radiance(t), 0.0)
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(header, {"RGB": np.stack([value] * 3, axis=-1).astype(np.float32)}) as f:
        f.write(str(path))


@pytest.mark.parametrize("source", ["IMAGE", "BAKE"])
@pytest.mark.parametrize("rotation", [pytest.param(None, id="plain", marks=pytest.mark.oldest_blender),
                                      pytest.param((math.radians(30.0), 0.0, 0.0), id="mapping")])
def test_a_mirror_ball_world_gives_the_lights_and_residual_cycles_shows(addon, tmp_path, rotation, source):
    import numpy as np

    sun_seen = Vector((0.5, -0.6, 0.4)).normalized()  # in the image's frame, off every axis
    path = tmp_path / "ball.exr"
    # A 3° sun, and a sky brightest along +X for the residual to keep.
    mirror_ball_image(path, 128, lambda t: np.where(
        t @ np.array(sun_seen) > math.cos(math.radians(3.0)), 5000.0, 0.05 + 0.5 * np.clip(t[..., 0], 0.0, None) ** 2))
    scene = world_with_hdri(rotation=rotation, image=path, projection="MIRROR_BALL")
    # The Mapping feeds R·d to the texture, so the image's t is seen from d = Rᵀ·t.
    sun = Euler(rotation).to_matrix().transposed() @ sun_seen if rotation else sun_seen
    assert render_max(scene, sun) > 100.0, "the test's mirror-ball frame is not the one Cycles uses"
    assert bpy.ops.lightrig.extract_lights(lights=1, lambda_=3.0, world_mode="residual", source=source) == {"FINISHED"}
    (light,) = rig_suns()
    assert angle_deg(towards(light), sun) < 1.0
    # The residual world (lat-long in the rig frame) turned the same way: brightest along +X,
    # which the 30° about X leaves where it is; a residual left unturned puts it on ±Y.
    axes = [tuple(float(i == k) * s for i in range(3)) for k in range(3) for s in (1.0, -1.0)]
    seen = {axis: render_max(scene, axis) for axis in axes}
    assert max(seen, key=seen.get) == (1.0, 0.0, 0.0), seen


def test_an_image_is_read_as_its_texture_projects_it_whatever_its_envmap_says(addon, tmp_path):
    """Cycles projects an Environment Texture's image as the node says and reads no OpenEXR
    envmap attribute: the sample map saved with a header that calls it a cube map (one copied
    from a cube map's) lights the scene as without it, and the button reads it so."""
    import OpenEXR

    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    for name, extra in (("plain.exr", {}), ("tagged.exr", {"envmap": OpenEXR.ENVMAP_CUBE})):
        with OpenEXR.File({**header, **extra}, {"RGB": canon.read_exr(SUNRISE).astype("float32")}) as f:
            f.write(str(tmp_path / name))
    suns = []
    for image in (tmp_path / "plain.exr", tmp_path / "tagged.exr"):
        world_with_hdri(image=image)
        assert bpy.ops.lightrig.extract_lights(lights=8, source="IMAGE") == {"FINISHED"}
        suns.append([(towards(o), o.data.energy) for o in rig_suns()])
    assert len(suns[1]) == len(suns[0]) == 8
    for (d0, e0), (d1, e1) in zip(*suns):
        assert (d1, e1) == (d0, e0)


def nodes_of(scene, kind):
    return [n for n in scene.world.node_tree.nodes if n.type == kind]


def backplate_mix(tree, key="Is Camera Ray"):
    """A Mix Shader in `tree` keyed by Light Path `key` that shows the camera a grey Background
    ("Backplate"); its input 1 is for every other ray."""
    plate = tree.nodes.new("ShaderNodeBackground")
    plate.name = "Backplate"
    plate.inputs["Color"].default_value = (0.5, 0.5, 0.5, 1.0)
    plate.inputs["Strength"].default_value = 7.0
    path, mix = tree.nodes.new("ShaderNodeLightPath"), tree.nodes.new("ShaderNodeMixShader")
    tree.links.new(path.outputs[key], mix.inputs["Fac"])
    tree.links.new(plate.outputs["Background"], mix.inputs[2])
    return mix


def with_backplate(scene, key="Is Camera Ray"):
    """Rewires world_with_hdri's world the way artists show a backplate: a Mix Shader keyed by
    Light Path `key` shows the camera a grey Background and every other ray the HDRI's (through
    a Reroute)."""
    tree = scene.world.node_tree
    out, hdri = nodes_of(scene, "OUTPUT_WORLD")[0], nodes_of(scene, "BACKGROUND")[0]
    mix, reroute = backplate_mix(tree, key), tree.nodes.new("NodeReroute")
    tree.links.new(hdri.outputs["Background"], reroute.inputs[0])
    tree.links.new(reroute.outputs[0], mix.inputs[1])
    tree.links.new(mix.outputs["Shader"], out.inputs["Surface"])
    return scene


def with_grouped_backplate(scene):
    """world_with_hdri's world with the backplate mix inside a node group, given the HDRI's
    Background."""
    group = bpy.data.node_groups.new("Backplate", "ShaderNodeTree")
    group.interface.new_socket("Lighting", in_out="INPUT", socket_type="NodeSocketShader")
    group.interface.new_socket("Shader", in_out="OUTPUT", socket_type="NodeSocketShader")
    mix = backplate_mix(group)
    group.links.new(group.nodes.new("NodeGroupInput").outputs["Lighting"], mix.inputs[1])
    group.links.new(mix.outputs["Shader"], group.nodes.new("NodeGroupOutput").inputs["Shader"])
    tree = scene.world.node_tree
    node = tree.nodes.new("ShaderNodeGroup")
    node.node_tree = group
    tree.links.new(nodes_of(scene, "BACKGROUND")[0].outputs["Background"], node.inputs["Lighting"])
    tree.links.new(node.outputs["Shader"], nodes_of(scene, "OUTPUT_WORLD")[0].inputs["Surface"])
    return scene


def camera_sees(scene):
    """The Background node camera rays see in the scene's world, following its Light Path
    mixes."""
    node = scene.world.node_tree.get_output_node("CYCLES").inputs["Surface"].links[0].from_node
    while node.type != "BACKGROUND":
        node = node.inputs[2 if node.type == "MIX_SHADER" else 0].links[0].from_node
    return node


def test_a_backplate_world_is_lit_by_the_hdri_the_other_rays_see(addon, tmp_path):
    scene = with_backplate(world_with_hdri(strength=1.5, rotation=(0.0, 0.0, math.radians(40.0))))
    assert bpy.ops.lightrig.extract_lights(lights=16, lambda_=0.0) == {"FINISHED"}
    rig = rig_of(tmp_path, 16, "--lambda", 0)
    total = sum(o.data.energy * o.data.color[1] for o in rig_suns())
    assert total == pytest.approx(1.5 * rig["energy"]["lights"][1], rel=1e-5), "the HDRI's strength, not the plate's"
    assert camera_sees(scene).name == "Backplate", "the camera still sees the backplate"
    residual = next(n for n in nodes_of(scene, "TEX_ENVIRONMENT") if "residual" in n.image.name)
    assert residual.inputs["Vector"].links[0].from_node.type == "MAPPING", "the residual turns with the HDRI"
    root = rig_suns()[0].parent
    assert root.matrix_world.to_euler("XYZ").z == pytest.approx(math.radians(-40.0), abs=1e-6)


def datablock_counts():
    return [len(c) for c in (bpy.data.scenes, bpy.data.objects, bpy.data.cameras, bpy.data.worlds, bpy.data.node_groups)]


@pytest.mark.parametrize("backplate", [with_backplate, with_grouped_backplate], ids=lambda f: f.__name__)
def test_an_image_world_baked_is_its_image_and_the_bake_leaves_nothing_behind(addon, tmp_path, backplate):
    import numpy as np

    bake = importlib.import_module(addon + ".bake")
    scene = backplate(world_with_hdri())  # the bake sees the HDRI, not the camera's plate
    nodes_of(scene, "TEX_ENVIRONMENT")[0].interpolation = "Closest"  # each pixel shows one texel
    before = datablock_counts()
    bake.bake(scene.world, str(tmp_path / "baked.exr"), 1024)
    baked, image = canon.read_exr(tmp_path / "baked.exr"), canon.read_exr(SUNRISE)
    assert baked.shape == image.shape == (512, 1024, 3)
    assert np.abs(baked - image).sum() / image.sum() < 1e-3, "same frame, same linear values"
    assert datablock_counts() == before, "its scene, camera, world and node group copies are removed"
    paths = [n for t in (scene.world.node_tree, *bpy.data.node_groups) for n in t.nodes if n.type == "LIGHT_PATH"]
    assert [p.outputs["Is Camera Ray"].is_linked for p in paths] == [True], "the world itself is left as it was"
    # The artist's render slot stays the active one; the bake has a slot of its own.
    slots = next(i for i in bpy.data.images if i.type == "RENDER_RESULT").render_slots
    slots.active_index = 2
    bake.bake(scene.world, str(tmp_path / "again.exr"), 256)
    assert slots.active_index == 2 and [s.name for s in slots].count("lightrig bake") == 1


def test_a_multilayer_render_of_blenders_is_read_from_its_combined_pass(addon, tmp_path):
    """What an artist gets saving a panorama Blender rendered as a multilayer OpenEXR: lightrig
    reads its Combined pass, the same pixels as a plain OpenEXR of the same render."""
    bake = importlib.import_module(addon + ".bake")
    scene = world_with_hdri()
    made = []
    try:
        panorama = bake._bake_scene(scene.world, 256, made)
        panorama.cycles.adaptive_min_samples = panorama.cycles.samples = 4
        settings = panorama.render.image_settings
        for media, format, name in (("IMAGE", "OPEN_EXR", "plain.exr"), ("MULTI_LAYER_IMAGE", "OPEN_EXR_MULTILAYER", "layers.exr")):
            if hasattr(settings, "media_type"):  # Blender 5.0 and later: the kind of file before its format
                settings.media_type = media
            settings.file_format, settings.color_depth = format, "32"
            panorama.render.filepath = str(tmp_path / name)
            bpy.ops.render.render(write_still=True, scene=panorama.name)
    finally:
        for collection, datablock in reversed(made):
            collection.remove(datablock)
    channels = __import__("OpenEXR").File(str(tmp_path / "layers.exr"), separate_channels=True).channels()
    assert set(channels) == {"ViewLayer.Combined." + c for c in "RGBA"}, list(channels)
    rigs = []
    for name in ("plain.exr", "layers.exr"):
        lightrig("-q", "extract", tmp_path / name, "-o", tmp_path / (name + ".json"), "--lights", 8)
        rigs.append(json.loads((tmp_path / (name + ".json")).read_text()))
    assert rigs[1]["lights"] == rigs[0]["lights"] and rigs[1]["energy"] == rigs[0]["energy"]
    # And as a world's image, which Blender loads as a MULTILAYER image: its file is read.
    world_with_hdri(image=tmp_path / "layers.exr")
    assert bpy.ops.lightrig.extract_lights(lights=8, source="IMAGE") == {"FINISHED"}
    total = sum(o.data.energy * o.data.color[1] for o in rig_suns())
    assert total == pytest.approx(rigs[0]["energy"]["lights"][1], rel=1e-5)


def sky_world(elevation, rotation):
    """A new world, a Sky Texture (Blender's default model) on its Background: (scene, texture)."""
    empty_scene()
    scene = bpy.context.scene
    scene.world = with_nodes(bpy.data.worlds.new("Sky"))
    tree = scene.world.node_tree
    sky = tree.nodes.new("ShaderNodeTexSky")
    sky.sun_elevation, sky.sun_rotation = elevation, rotation
    tree.links.new(sky.outputs["Color"], nodes_of(scene, "BACKGROUND")[0].inputs["Color"])
    return scene, sky


@pytest.mark.oldest_blender
def test_a_sky_texture_world_is_baked_and_its_sun_becomes_a_light(addon):
    scene, sky = sky_world(elevation=math.radians(30.0), rotation=math.radians(60.0))
    assert labels(draw_panel(addon))[-2:] == [
        "The world will be baked by Cycles, 1024 × 512",
        "No Environment Texture with an image feeds the world's Background: a Sky Texture is procedural",
    ]
    op = driven(addon, 16)
    # The status bar says what Blender is waiting for before the bake begins, at the first timer.
    assert op._extraction.status() == "lightrig: baking the world with Cycles, 1024 × 512"
    assert until_done(op) == {"FINISHED"}
    kind, message = op.reports[-1]
    assert kind == {"INFO"} and "16 lights" in message and "from the world baked by Cycles" in message
    sun = max(rig_suns(), key=lambda o: o.data.energy)
    # Blender's sun is `sun_elevation` above the horizon, `sun_rotation` clockwise from +Y.
    e, r = sky.sun_elevation, sky.sun_rotation
    assert angle_deg(towards(sun), (math.cos(e) * math.sin(r), math.cos(e) * math.cos(r), math.sin(e))) < 0.2
    assert 0.4 < math.degrees(sun.data.angle) < 0.8, "about the sky's 0.545° disc"
    assert sun.parent.name == "LightRig Sky"
    assert camera_sees(scene).name == "Background", "the camera still sees the sky"


def test_an_animated_sky_is_baked_as_it_is_at_the_current_frame(addon, tmp_path):
    import numpy as np

    scene, sky = sky_world(elevation=math.radians(10.0), rotation=0.0)
    sky.keyframe_insert("sun_elevation", frame=1)
    sky.sun_elevation = math.radians(60.0)
    sky.keyframe_insert("sun_elevation", frame=50)
    scene.frame_set(30)  # a time-of-day animation, between its keys
    expected = math.degrees(sky.sun_elevation)
    assert 20.0 < expected < 50.0
    importlib.import_module(addon + ".bake").bake(scene.world, str(tmp_path / "sky.exr"), 512, scene.frame_current)
    luminance = canon.luminance(canon.read_exr(tmp_path / "sky.exr"))
    row = np.unravel_index(luminance.argmax(), luminance.shape)[0]
    assert abs(90.0 - (row + 0.5) / 256 * 180.0 - expected) < 0.5, "the sun where the frame puts it"


def added_backgrounds(scene):
    """world_with_hdri's world with its Background added to a second one of the same image."""
    tree = scene.world.node_tree
    out, first = nodes_of(scene, "OUTPUT_WORLD")[0], nodes_of(scene, "BACKGROUND")[0]
    second, add = tree.nodes.new("ShaderNodeBackground"), tree.nodes.new("ShaderNodeAddShader")
    tree.links.new(nodes_of(scene, "TEX_ENVIRONMENT")[0].outputs["Color"], second.inputs["Color"])
    tree.links.new(first.outputs["Background"], add.inputs[0])
    tree.links.new(second.outputs["Background"], add.inputs[1])
    tree.links.new(add.outputs["Shader"], out.inputs["Surface"])


def multiplied_colour(scene):
    """world_with_hdri's world with the image multiplied by 2 on its way to the Background."""
    tree = scene.world.node_tree
    mix = tree.nodes.new("ShaderNodeMix")
    mix.data_type, mix.blend_type, mix.clamp_result = "RGBA", "MULTIPLY", False
    socket = {s.identifier: s for s in (*mix.inputs, *mix.outputs)}  # a Mix has A, B, Result of each type
    socket["Factor_Float"].default_value = 1.0
    socket["B_Color"].default_value = (2.0, 2.0, 2.0, 1.0)
    tree.links.new(nodes_of(scene, "TEX_ENVIRONMENT")[0].outputs["Color"], socket["A_Color"])
    tree.links.new(socket["Result_Color"], nodes_of(scene, "BACKGROUND")[0].inputs["Color"])


@pytest.mark.parametrize("doubled", [added_backgrounds, multiplied_colour], ids=lambda f: f.__name__)
def test_a_world_the_image_alone_cannot_give_is_baked_with_what_its_nodes_do(addon, tmp_path, doubled):
    scene = world_with_hdri(rotation=(0.0, 0.0, math.radians(40.0)))
    doubled(scene)
    with pytest.raises(RuntimeError) if doubled is added_backgrounds else contextlib.nullcontext():
        bpy.ops.lightrig.extract_lights(lights=16, source="IMAGE")  # one Background, or a warning
    assert bpy.ops.lightrig.extract_lights(lights=16) == {"FINISHED"}
    image = rig_of(tmp_path, 16)
    suns = [o for o in rig_suns() if o.parent.name == "LightRig HDRI"]  # a bake is named after its world
    assert len(suns) == 16
    total = sum(o.data.energy * o.data.color[1] for o in suns)
    # Cycles' bilinear lookup of the image loses 0.2% of its energy at the bake's size.
    assert total == pytest.approx(2.0 * image["energy"]["lights"][1], rel=5e-3)
    brightest = max(image["lights"], key=lambda l: sum(l["irradiance"]))
    turned = Euler((0.0, 0.0, math.radians(-40.0))).to_matrix() @ Vector(brightest["direction"])
    assert angle_deg(towards(max(suns, key=lambda o: o.data.energy)), turned) < 1.0, "the Mapping's turn is baked in"
    assert suns[0].parent.matrix_world.to_3x3() == Matrix.Identity(3), "a bake is in the world's own frame"


def test_a_bake_of_an_image_whose_file_is_missing_is_refused(addon, tmp_path):
    """Cycles renders an image whose file is not on disk as magenta: a bake would make lights of
    that. An image on a node that feeds nothing is no matter."""
    shown, unused = tmp_path / "shown.exr", tmp_path / "unused.exr"
    for copy in (shown, unused):
        copy.write_bytes(pathlib.Path(SUNRISE).read_bytes())
    scene = world_with_hdri(image=shown)
    multiplied_colour(scene)  # a world that Automatic bakes
    aside = scene.world.node_tree.nodes.new("ShaderNodeTexImage")
    aside.image = bpy.data.images.load(str(unused))
    unused.unlink()
    assert bpy.ops.lightrig.extract_lights(lights=4) == {"FINISHED"}
    assert len(rig_suns()) == 4
    shown.unlink()
    said = "The world's image %s is not on disk: Cycles would bake it as magenta, its colour for a missing image" % shown
    for source in ("AUTO", "BAKE"):
        with pytest.raises(RuntimeError, match=re.escape(said)):
            bpy.ops.lightrig.extract_lights(lights=4, source=source)
        scene.lightrig.source = source  # and the panel says so before the click
        row, _ = the_button(layout := draw_panel(addon))
        assert row.enabled is False and [(k["text"], k["icon"]) for k, _ in layout.drawn("label")][0] == (said, "ERROR")
    assert len(rig_suns()) == 4, "the rig made before is left as it was"


def test_of_two_world_outputs_the_one_cycles_renders_is_read_and_rewired(addon):
    scene = world_with_hdri()
    tree = scene.world.node_tree
    # The HDRI's output made anew, so that an inactive output comes first among the nodes.
    tree.nodes.remove(nodes_of(scene, "OUTPUT_WORLD")[0])
    unused, grey = tree.nodes.new("ShaderNodeOutputWorld"), tree.nodes.new("ShaderNodeBackground")
    unused.name, grey.name = "Unused output", "Grey"
    tree.links.new(grey.outputs["Background"], unused.inputs["Surface"])
    used = tree.nodes.new("ShaderNodeOutputWorld")
    tree.links.new(nodes_of(scene, "BACKGROUND")[0].outputs["Background"], used.inputs["Surface"])
    used.is_active_output = True
    assert bpy.ops.lightrig.extract_lights(lights=8, lambda_=0.0) == {"FINISHED"}
    assert len(rig_suns()) == 8
    assert camera_sees(scene).inputs["Color"].links[0].from_node.image.name == "sunrise.exr"
    mix = scene.world.node_tree.get_output_node("CYCLES").inputs["Surface"].links[0].from_node
    assert mix.type == "MIX_SHADER", "the output Cycles renders is the one rewired"
    lit = mix.inputs[1].links[0].from_node
    assert "residual" in lit.inputs["Color"].links[0].from_node.image.name, "other rays see the residual"
    unused = scene.world.node_tree.nodes["Unused output"]
    assert unused.inputs["Surface"].links[0].from_node.name == "Grey", "the unused output is left alone"


def grouped_world(strength, angle, rotation_from="euler"):
    """A world whose HDRI is a node group's, the way HDRI add-ons package one: the group's
    Rotation and Strength inputs feed its Mapping and Background, and a muted Hue/Saturation
    node, which Blender bypasses, sits between its texture and Background. The Mapping's
    Rotation is the group's input itself ("euler"), an angle in degrees that Math and Combine
    XYZ make a turn about Z ("degrees"), or that angle times a noise texture ("noise"), which is
    not the same for every ray. (the scene, the group)"""
    empty_scene()
    scene = bpy.context.scene
    scene.world = with_nodes(bpy.data.worlds.new("Grouped"))
    group = bpy.data.node_groups.new("HDRI controls", "ShaderNodeTree")
    rotation_socket = "NodeSocketVector" if rotation_from == "euler" else "NodeSocketFloat"
    group.interface.new_socket("Rotation", in_out="INPUT", socket_type=rotation_socket)
    group.interface.new_socket("Strength", in_out="INPUT", socket_type="NodeSocketFloat")
    group.interface.new_socket("Shader", in_out="OUTPUT", socket_type="NodeSocketShader")
    inner = group.nodes
    given, out = inner.new("NodeGroupInput"), inner.new("NodeGroupOutput")
    coords, mapping = inner.new("ShaderNodeTexCoord"), inner.new("ShaderNodeMapping")
    tex, hue, bg = inner.new("ShaderNodeTexEnvironment"), inner.new("ShaderNodeHueSaturation"), inner.new("ShaderNodeBackground")
    tex.image = bpy.data.images.load(SUNRISE)
    hue.inputs["Hue"].default_value, hue.mute = 0.2, True
    group.links.new(coords.outputs["Generated"], mapping.inputs["Vector"])
    if rotation_from == "euler":
        group.links.new(given.outputs["Rotation"], mapping.inputs["Rotation"])
    else:
        radians, combine = inner.new("ShaderNodeMath"), inner.new("ShaderNodeCombineXYZ")
        radians.operation = "RADIANS"
        group.links.new(given.outputs["Rotation"], radians.inputs[0])
        group.links.new(combine.outputs["Vector"], mapping.inputs["Rotation"])
        if rotation_from == "degrees":
            group.links.new(radians.outputs[0], combine.inputs["Z"])
        else:
            noise, times = inner.new("ShaderNodeTexNoise"), inner.new("ShaderNodeMath")
            times.operation = "MULTIPLY"
            group.links.new(radians.outputs[0], times.inputs[0])
            group.links.new(noise.outputs["Fac"], times.inputs[1])
            group.links.new(times.outputs[0], combine.inputs["Z"])
    group.links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
    group.links.new(tex.outputs["Color"], hue.inputs["Color"])
    group.links.new(hue.outputs["Color"], bg.inputs["Color"])
    group.links.new(given.outputs["Strength"], bg.inputs["Strength"])
    group.links.new(bg.outputs["Background"], out.inputs["Shader"])
    tree = scene.world.node_tree
    tree.nodes.clear()
    node, output = tree.nodes.new("ShaderNodeGroup"), tree.nodes.new("ShaderNodeOutputWorld")
    node.node_tree = group
    node.inputs["Rotation"].default_value = (0.0, 0.0, angle) if rotation_from == "euler" else math.degrees(angle)
    node.inputs["Strength"].default_value = strength
    tree.links.new(node.outputs["Shader"], output.inputs["Surface"])
    return scene, group


@pytest.mark.parametrize("rotation_from", ["euler", "degrees"])
def test_an_hdri_inside_a_node_group_is_found_with_the_values_the_group_is_given(addon, tmp_path, rotation_from):
    rig = rig_of(tmp_path, 4, "--lambda", 0)
    sun = rig["lights"][0]["direction"]
    scene, group = grouped_world(strength=1.5, angle=math.radians(40.0), rotation_from=rotation_from)
    inside = len(group.nodes)
    op = driven(addon, 4, lambda_=0.0)
    assert until_done(op) == {"FINISHED"}
    assert op.reports[-1][0] == {"INFO"}, "a group, and a muted node in it, hide nothing: %s" % op.reports
    total = sum(o.data.energy * o.data.color[1] for o in rig_suns())
    assert total == pytest.approx(1.5 * rig["energy"]["lights"][1], rel=1e-5), "the group's Strength"
    moved = towards(rig_suns()[0])
    turn = math.degrees(math.atan2(moved[1], moved[0]) - math.atan2(sun[1], sun[0]))
    assert abs((turn + 180.0) % 360.0 - 180.0) == pytest.approx(40.0, abs=0.5), "the group's Rotation"
    assert render_max(scene, moved) > 100.0, "the camera still sees the group's HDRI"
    residual = next(n for n in nodes_of(scene, "TEX_ENVIRONMENT") if "residual" in n.image.name)
    assert residual.inputs["Vector"].links[0].from_node.type == "MAPPING", "the residual turns with the rig"
    assert len(group.nodes) == inside, "the group, which other worlds may share, is left as it was"


def test_settings_are_read_with_blenders_implicit_conversions(addon):
    value = importlib.import_module(addon + ".world").value
    tree = world_with_hdri().world.node_tree
    number, combine = tree.nodes.new("ShaderNodeValue"), tree.nodes.new("ShaderNodeCombineXYZ")
    mapping, maths = tree.nodes.new("ShaderNodeMapping"), tree.nodes.new("ShaderNodeMath")
    number.outputs[0].default_value = 0.25
    combine.inputs["X"].default_value, combine.inputs["Z"].default_value = 3.0, 6.0
    tree.links.new(number.outputs[0], mapping.inputs["Rotation"])
    tree.links.new(combine.outputs["Vector"], maths.inputs[0])
    assert tuple(value(mapping.inputs["Rotation"])) == (0.25, 0.25, 0.25), "a float fills a vector"
    assert value(maths.inputs[0]) == pytest.approx(3.0), "a vector is averaged into a float"
    maths.operation, maths.inputs[1].default_value = "DIVIDE", 0.0
    tree.links.new(maths.outputs[0], mapping.inputs["Location"])
    assert tuple(value(mapping.inputs["Location"])) == (0.0, 0.0, 0.0), "Blender's division by 0"


def test_a_rotation_that_differs_by_ray_is_reported(addon):
    grouped_world(strength=1.0, angle=math.radians(40.0), rotation_from="noise")
    op = driven(addon, 4, source="IMAGE")
    assert until_done(op) == {"FINISHED"}
    kind, message = op.reports[-1]
    assert kind == {"WARNING"} and "Mapping's linked Rotation" in message, op.reports


def test_a_mix_keyed_by_another_ray_is_baked_as_the_camera_sees_it_and_reported(addon):
    with_backplate(world_with_hdri(), key="Is Shadow Ray")
    with pytest.raises(RuntimeError, match="Is Camera Ray"):
        bpy.ops.lightrig.extract_lights(lights=8, source="IMAGE")
    assert rig_suns() == []
    op = driven(addon, 8)
    assert until_done(op) == {"FINISHED"} and len(rig_suns()) == 8
    kind, message = op.reports[-1]
    assert kind == {"WARNING"} and "the Light Path's Is Shadow Ray, baked as a camera ray sees it" in message, op.reports


def test_what_the_lights_cannot_carry_is_reported(addon):
    scene = world_with_hdri()
    tree = scene.world.node_tree
    texture, background = nodes_of(scene, "TEX_ENVIRONMENT")[0], nodes_of(scene, "BACKGROUND")[0]
    hue, path = tree.nodes.new("ShaderNodeHueSaturation"), tree.nodes.new("ShaderNodeLightPath")
    tree.links.new(texture.outputs["Color"], hue.inputs["Color"])
    tree.links.new(hue.outputs["Color"], background.inputs["Color"])
    tree.links.new(path.outputs["Is Camera Ray"], background.inputs["Strength"])  # differs by ray
    texture.image.colorspace_settings.name = "sRGB"  # a space Blender converts from, lightrig not
    texture.image.pixels[0] = 5.0  # an edit in Blender, not saved
    coords, mapping = tree.nodes.new("ShaderNodeTexCoord"), tree.nodes.new("ShaderNodeMapping")
    mapping.inputs["Scale"].default_value = (1.0, 2.0, 1.0)
    mapping.inputs["Location"].default_value = (0.0, 0.0, 0.5)
    tree.links.new(coords.outputs["Generated"], mapping.inputs["Vector"])
    tree.links.new(mapping.outputs["Vector"], texture.inputs["Vector"])
    eevee = tree.nodes.new("ShaderNodeOutputWorld")
    eevee.target = "EEVEE"
    tree.links.new(background.outputs["Background"], eevee.inputs["Surface"])
    op = driven(addon, 8, source="IMAGE")
    assert until_done(op) == {"FINISHED"} and len(rig_suns()) == 8
    kind, message = op.reports[-1]
    assert kind == {"WARNING"}, op.reports
    for what in (
        "unsaved edits", "sRGB to Linear Rec.709", "uneven Scale", "Location", hue.name, "linked Strength",
        "separate EEVEE output",
    ):
        assert what in message, message


def test_a_run_on_a_rigs_world_reads_the_world_it_was_made_from_renamed_or_saved(addon, tmp_path):
    world_with_hdri()
    assert bpy.ops.lightrig.extract_lights(lights=8) == {"FINISHED"}
    first = [(o.name, o.data.energy) for o in rig_suns()]
    bpy.data.worlds["HDRI"].name = "Studio HDRI"
    bpy.ops.wm.save_as_mainfile(filepath=str(tmp_path / "shot.blend"))
    empty_scene()
    bpy.ops.wm.open_mainfile(filepath=str(tmp_path / "shot.blend"))
    assert bpy.context.scene.world.name.startswith("LightRig "), "the rig's world is the scene's"
    assert bpy.ops.lightrig.extract_lights(lights=8) == {"FINISHED"}
    assert [(o.name, o.data.energy) for o in rig_suns()] == first, "made again from Studio HDRI"
    # Gone, the world it was made from cannot be found again: the rig's own world is no map.
    bpy.data.worlds.remove(bpy.data.worlds["Studio HDRI"])
    message = "The world %s is a light rig's residual, made from no world now in the file" % (
        bpy.context.scene.world.name)
    assert any(text.startswith(message) for text in labels(draw_panel(addon)))
    with pytest.raises(RuntimeError, match=re.escape(message)):
        bpy.ops.lightrig.extract_lights(lights=8)
    assert [(o.name, o.data.energy) for o in rig_suns()] == first, "the rig is left as it was"


def test_a_run_in_one_scene_leaves_another_scenes_rig_and_world_alone(addon):
    a = world_with_hdri()
    b = bpy.data.scenes.new("B")
    b.world = a.world  # two shots lit by one HDRI world
    assert bpy.ops.lightrig.extract_lights(lights=8) == {"FINISHED"}
    a_world, (a_rig,), a_picture = a.world, a.collection.children, a["lightrig_picture"]
    for _ in range(2):  # the second run in B replaces B's first only
        with bpy.context.temp_override(scene=b):
            assert bpy.ops.lightrig.extract_lights(lights=6) == {"FINISHED"}
    assert a.world == a_world and list(a.collection.children) == [a_rig] and len(a_rig.objects) == 9
    assert a["lightrig_picture"] == a_picture and a_picture.name in bpy.data.images, "A's picture of its rig too"
    pictures = [i for i in bpy.data.images if i.name.startswith(a_picture.name)]
    assert sorted(pictures, key=lambda i: i.name) == [a_picture, b["lightrig_picture"]], "B's first one replaced"
    (b_rig,) = b.collection.children
    assert b.world not in (a_world, None) and b_rig != a_rig and len(b_rig.objects) == 7
    assert sorted(w.name for w in bpy.data.worlds) == ["HDRI", a_world.name, b.world.name]


def test_a_second_run_replaces_the_first(addon):
    world_with_hdri()
    bpy.ops.lightrig.extract_lights(lights=8)
    bpy.ops.lightrig.extract_lights(lights=8)
    assert len(rig_suns()) == 8
    assert sum(1 for c in bpy.data.collections if c.name.startswith("LightRig")) == 1


@contextlib.contextmanager
def binary_preference(addon, path):
    """The add-on's binary preference set to `path` for the duration."""
    prefs = bpy.context.preferences.addons[addon].preferences
    prefs.binary = str(path)
    try:
        yield
    finally:
        prefs.binary = ""


@pytest.mark.oldest_blender
def test_a_wrong_binary_path_is_reported_before_the_click_and_makes_no_lights(addon):
    world_with_hdri()
    missing = "lightrig binary not found at /nonexistent/lightrig (see the add-on's preferences)"
    assert labels(draw_preferences(addon, "/nonexistent/lightrig")) == [missing]
    with binary_preference(addon, "/nonexistent/lightrig"):
        assert missing in labels(draw_panel(addon))
        with pytest.raises(RuntimeError, match="not found"):
            bpy.ops.lightrig.extract_lights(lights=8)
    assert rig_suns() == []


def test_a_scene_without_world_or_texture_is_reported(addon):
    empty_scene()
    bpy.context.scene.world = None
    with pytest.raises(RuntimeError, match="no world"):
        bpy.ops.lightrig.extract_lights()
    world = with_nodes(bpy.data.worlds.new("Plain"))
    bpy.context.scene.world = world
    with pytest.raises(RuntimeError, match="Environment Texture"):
        bpy.ops.lightrig.extract_lights(source="IMAGE")
    tree = world.node_tree
    background = tree.get_output_node("CYCLES").inputs["Surface"].links[0].from_node
    tree.links.new(tree.nodes.new("ShaderNodeTexSky").outputs["Color"], background.inputs["Color"])
    with pytest.raises(RuntimeError, match=r"a Sky Texture is procedural \(Source Bake World would bake it\)"):
        bpy.ops.lightrig.extract_lights(source="IMAGE")
    assert rig_suns() == []


@pytest.mark.oldest_blender
def test_file_import_reads_a_rig_file(addon, tmp_path):
    rig = rig_of(tmp_path, 12)
    empty_scene()
    assert bpy.ops.lightrig.import_rig(filepath=str(tmp_path / "rig.json")) == {"FINISHED"}
    assert [o.name for o in rig_suns()] == sorted(light["id"] for light in rig["lights"])
    broken = tmp_path / "broken.json"
    broken.write_text("{]")
    with pytest.raises(RuntimeError, match="Could not import"):
        bpy.ops.lightrig.import_rig(filepath=str(broken))


def test_file_import_reads_an_edited_rig_as_the_command_line_does(addon, tmp_path, capfd):
    """An artist's edits, saved with a byte-order mark: a direction typed to three decimals is
    the unit vector it means, a light dimmed by its radiance is pointed out, and a copied light
    (two of one id) is refused with the command line's message, building nothing."""
    rig = rig_of(tmp_path, 12)
    rig["lights"][0]["direction"] = [0.707, 0.0, 0.707]
    rig["lights"][1]["radiance"] = [r / 2 for r in rig["lights"][1]["radiance"]]
    edited = tmp_path / "edited.json"
    edited.write_bytes(b"\xef\xbb\xbf" + json.dumps(rig).encode())  # as some editors save it
    empty_scene()
    capfd.readouterr()
    assert bpy.ops.lightrig.import_rig(filepath=str(edited)) == {"FINISHED"}
    assert "light-001: radiance is not irradiance / solid_angle" in capfd.readouterr().out
    sun = next(o for o in rig_suns() if o.name == "light-000")
    assert towards(sun) == pytest.approx((math.sqrt(0.5), 0.0, math.sqrt(0.5)), abs=1e-6)
    # With its brightest light deleted, the import says what share of the map the rest holds.
    kept = dict(rig, lights=rig["lights"][1:])
    edited.write_text(json.dumps(kept))
    capfd.readouterr()
    assert bpy.ops.lightrig.import_rig(filepath=str(edited)) == {"FINISHED"}
    share = sum(luminance(light["irradiance"]) for light in kept["lights"]) / luminance(rig["energy"]["map"])
    assert "imported 11 lights, %.1f%% of the energy in lights" % (100 * share) in capfd.readouterr().out
    assert share < 0.95
    # A light added by hand, by its id, direction, irradiance and size alone, is a sun too.
    rim = {"id": "rim", "direction": [0.0, 0.6, 0.8], "irradiance": [0.5, 0.5, 0.6], "angular_diameter": 0.1}
    edited.write_text(json.dumps(dict(rig, lights=rig["lights"] + [rim])))
    empty_scene()
    assert bpy.ops.lightrig.import_rig(filepath=str(edited)) == {"FINISHED"}
    sun = next(o for o in rig_suns() if o.name == "rim")
    assert towards(sun) == pytest.approx((0.0, 0.6, 0.8), abs=1e-6)
    assert sun.data.angle == pytest.approx(0.1, rel=1e-6) and sun.data.energy == pytest.approx(luminance(rim["irradiance"]), rel=1e-6)
    rig["lights"][2]["id"] = rig["lights"][3]["id"]
    edited.write_text(json.dumps(rig))
    empty_scene()
    with pytest.raises(RuntimeError, match="light-003: two lights have this id"):
        bpy.ops.lightrig.import_rig(filepath=str(edited))
    assert not rig_suns()


def test_file_import_reads_a_rig_written_by_hand(addon, tmp_path, capfd):
    """A rig typed by hand, its schema, frame and lights alone, is its suns and nothing else, in
    a rig named for its file: a second one is a second rig, not the first one's rebuild."""
    typed = tmp_path / "typed.json"
    typed.write_text(json.dumps(HAND_WRITTEN))
    empty_scene()
    capfd.readouterr()
    assert bpy.ops.lightrig.import_rig(filepath=str(typed)) == {"FINISHED"}
    assert "imported 2 lights, 100.0% of the energy in lights, 0.0% in the residual" in capfd.readouterr().out
    suns = {sun.name: sun for sun in rig_suns()}
    assert sorted(suns) == ["fill", "key"]
    for light in HAND_WRITTEN["lights"]:
        sun = suns[light["id"]]
        assert towards(sun) == pytest.approx(tuple(light["direction"]), abs=1e-6)
        assert sun.data.energy == pytest.approx(luminance(light["irradiance"]), rel=1e-6)
        assert sun.data.angle == pytest.approx(light["angular_diameter"], rel=1e-6)
        assert sun.parent.name == "LightRig typed" and sun.users_collection[0].name == "LightRig typed"
    rim = tmp_path / "rim.json"
    rim.write_text(json.dumps(dict(HAND_WRITTEN, lights=[dict(HAND_WRITTEN["lights"][0], id="rim")])))
    assert bpy.ops.lightrig.import_rig(filepath=str(rim)) == {"FINISHED"}
    assert bpy.ops.lightrig.import_rig(filepath=str(typed)) == {"FINISHED"}
    assert sorted((sun.parent.name, sun.name) for sun in rig_suns()) == [("LightRig rim", "rim"), ("LightRig typed", "fill"), ("LightRig typed", "key")]


def test_file_import_of_a_rig_with_no_light_makes_an_empty_rig(addon, no_light, capfd):
    """All its lights deleted, a rig still imports: a rig of no lights, said so, not an error."""
    empty_scene()
    capfd.readouterr()
    assert bpy.ops.lightrig.import_rig(filepath=str(no_light["typed"])) == {"FINISHED"}
    assert "imported 0 lights, 0.0% of the energy in lights, 0.0% in the residual" in capfd.readouterr().out
    assert rig_suns() == [] and [o.name for o in bpy.data.collections["LightRig typed"].objects] == ["LightRig typed"]


@pytest.mark.oldest_blender
def test_file_import_builds_the_rigs_residual_as_the_world_when_asked(addon, tmp_path, capfd):
    import numpy as np

    rig = rig_of(tmp_path, 12, "--lambda", "0")  # τ = μ leaves the dimmer part to the residual
    assert rig["energy"]["residual"][1] > 0.1 * rig["energy"]["map"][1]
    lightrig("-q", "export", tmp_path / "rig.json", "-o", tmp_path / "cli.py")  # and cli.residual.exr
    scene = world_with_hdri()
    capfd.readouterr()
    assert bpy.ops.lightrig.import_rig(filepath=str(tmp_path / "rig.json")) == {"FINISHED"}
    assert "the residual is not in the scene (World: Keep world)" in capfd.readouterr().out
    assert scene.world.name == "HDRI", "Keep world leaves the world alone"
    assert bpy.ops.lightrig.import_rig(filepath=str(tmp_path / "rig.json"), world_mode="residual") == {"FINISHED"}
    assert len(rig_suns()) == 12
    image = next(i for i in bpy.data.images if i.name.endswith(" residual"))
    assert image.packed_file is not None and image in [n.image for n in nodes_of(scene, "TEX_ENVIRONMENT")]
    pixels = np.empty(len(image.pixels), dtype=np.float32)
    image.pixels.foreach_get(pixels)
    written = canon.read_exr(tmp_path / "cli.residual.exr")  # what `lightrig export` writes beside a script
    assert pixels.reshape(-1, 4)[:, :3].mean(axis=0) == pytest.approx(written.reshape(-1, 3).mean(axis=0), rel=1e-6)
    # Imported again, the rig's world is made from the HDRI's again, not from the first import's.
    nodes = len(scene.world.node_tree.nodes)
    assert bpy.ops.lightrig.import_rig(filepath=str(tmp_path / "rig.json"), world_mode="camera") == {"FINISHED"}
    assert sorted(w.name for w in bpy.data.worlds) == ["HDRI", scene.world.name]
    assert scene.world["lightrig_original"] == bpy.data.worlds["HDRI"] and len(scene.world.node_tree.nodes) == nodes + 2


def test_import_packs_its_own_residual_beside_a_scripts_of_the_same_name(addon, tmp_path):
    """Another scene shows the residual of a script the artist exported as rig.py (the image
    rig.residual.exr, which is also the name of the import's temporary file): the import packs
    the image its own world shows, and leaves the script's alone."""
    import runpy

    rig_of(tmp_path, 12, "--lambda", "0")
    lightrig("-q", "export", tmp_path / "rig.json", "-o", tmp_path / "rig.py")
    empty_scene()
    runpy.run_path(str(tmp_path / "rig.py"), run_name="__main__")
    scripts = nodes_of(bpy.context.scene, "TEX_ENVIRONMENT")[0].image
    imported = bpy.data.scenes.new("Imported")
    bpy.context.window.scene = imported
    assert bpy.ops.lightrig.import_rig(filepath=str(tmp_path / "rig.json"), world_mode="residual") == {"FINISHED"}
    own = nodes_of(imported, "TEX_ENVIRONMENT")[0].image
    assert own != scripts and own.packed_file is not None and own.name.endswith(" residual")
    assert scripts.packed_file is None and scripts.name == "rig.residual.exr"
    assert scripts.filepath == str(tmp_path / "rig.residual.exr")


@pytest.mark.oldest_blender
def test_a_packed_hdri_works_too(addon, tmp_path):
    scene = world_with_hdri()
    texture = next(n for n in scene.world.node_tree.nodes if n.type == "TEX_ENVIRONMENT")
    texture.image.pack()
    texture.image.filepath = "//not/on/disk/sunrise.exr"
    assert bpy.ops.lightrig.extract_lights(lights=8) == {"FINISHED"}
    assert len(rig_suns()) == 8


def assert_read_alike(plain, other):
    """Blender shows the two files' pixels alike, and the button (reading the file) makes the
    same rig of each."""
    pixels, totals = [], []
    for image in (plain, other):
        scene = world_with_hdri(image=image)
        pixels.append(nodes_of(scene, "TEX_ENVIRONMENT")[0].image.pixels[:4096])
        assert bpy.ops.lightrig.extract_lights(lights=8, source="IMAGE") == {"FINISHED"}
        totals.append([sum(o.data.energy * o.data.color[c] for o in rig_suns()) for c in range(3)])
    assert pixels[1] == pixels[0] and max(pixels[0]) > 0
    assert totals[1] == pytest.approx(totals[0], rel=1e-6)


@pytest.mark.parametrize("line", [
    b"PRIMARIES= 0.713 0.293 0.165 0.830 0.128 0.044 0.32168 0.33767",  # ACEScg's
    b"EXPOSURE=4",  # its writer multiplied the pixels by 4
    b"COLORCORR= 2 1 0.5",  # and each channel by these
], ids=["primaries", "exposure", "colorcorr"])
def test_a_radiance_header_line_blender_ignores_leaves_the_rig_as_blender_reads_it(addon, tmp_path, line):
    """Blender shows a Radiance file's values as they are, PRIMARIES=, EXPOSURE= or COLORCORR=
    line or not (measured: the same pixels, "Linear Rec.709"), so the rig is the one the file
    without the line gives; lightrig on its own would convert the first from ACEScg (it reads
    the other two as stored too)."""
    from conftest import SHARED

    plain = (SHARED / "blender-data_sunrise.hdr").read_bytes()
    first = plain.index(b"\n") + 1
    lined = tmp_path / "lined.hdr"
    lined.write_bytes(plain[:first] + line + b"\n" + plain[first:])
    assert_read_alike(SHARED / "blender-data_sunrise.hdr", lined)


def test_an_exr_of_lower_case_channels_is_read_as_blender_reads_it(addon, tmp_path):
    """Blender shows an OpenEXR's r, g, b as its R, G, B (measured), and lightrig reads them so:
    the file renamed so gives the rig the file as written gives."""
    import OpenEXR

    with OpenEXR.File(str(SUNRISE), separate_channels=True) as plain:
        channels = {name.lower(): plain.channels()[name].pixels for name in "RGB"}
    lower = tmp_path / "lower.exr"
    with OpenEXR.File({"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}, channels) as f:
        f.write(str(lower))
    assert_read_alike(SUNRISE, lower)


def test_a_file_working_in_acescg_gets_the_light_the_map_holds(addon, tmp_path):
    """In an ACEScg working space the world's image is converted by Blender, so the button
    bakes it; the bake's values are ACEScg, which lightrig converts to the rig's Rec. 709 and
    the builder back: the suns hold the map's light, in the file's working space."""
    rig = rig_of(tmp_path, 8)
    world_with_hdri()
    assert bpy.ops.wm.set_working_color_space(working_space="ACEScg") == {"FINISHED"}
    try:
        assert bpy.ops.lightrig.extract_lights(lights=8) == {"FINISHED"}
        lights = [Color([o.data.energy * c for c in o.data.color]).from_scene_linear_to_rec709_linear() for o in rig_suns()]
        assert [sum(light[c] for light in lights) for c in range(3)] == pytest.approx(rig["energy"]["map"], rel=5e-3)
    finally:
        bpy.ops.wm.set_working_color_space(working_space="Linear Rec.709")


@pytest.mark.parametrize("space", ["ACES2065-1", "Linear DCI-P3 D65"])
def test_an_image_in_another_linear_space_lightrig_converts_from_is_read_as_blender_decodes_it(addon, space):
    """ACES2065-1 and Linear DCI-P3 D65 (Display P3's primaries) are linear spaces that lightrig
    converts from as Blender does: the image is read, not baked, and its rig holds the light of
    Blender's decoding of it, which Cycles renders."""
    import numpy as np
    scene = world_with_hdri()
    image = nodes_of(scene, "TEX_ENVIRONMENT")[0].image
    image.colorspace_settings.name = space
    assert importlib.import_module(addon + ".world").plan(scene.world, "AUTO").baked_because == []
    width, height = image.size
    pixels = np.empty(width * height * 4, np.float32)
    image.pixels.foreach_get(pixels)
    # Σ L·Ω of what Blender decodes, below zero clamped as lightrig clamps; a row's solid angle
    # is the same counted from the top or, as Blender stores rows, from the bottom.
    edges = np.cos(np.linspace(0.0, math.pi, height + 1))
    omega = 2.0 * math.pi / width * (edges[:-1] - edges[1:])
    decoded = (np.clip(pixels.reshape(height, width, 4)[..., :3], 0.0, None) * omega[:, None, None]).sum(axis=(0, 1))
    assert bpy.ops.lightrig.extract_lights(lights=8) == {"FINISHED"}
    total = [sum(o.data.energy * o.data.color[c] for o in rig_suns()) for c in range(3)]
    assert total == pytest.approx(decoded, rel=1e-3)


def test_an_exr_blender_writes_in_acescg_is_read_by_lightrig_in_its_primaries(addon, tmp_path):
    """Blender 5.0 tags the OpenEXR files it writes with a colorInteropID and no chromaticities
    (lin_ap1_scene in an ACEScg file: measured); lightrig on its own reads the primaries from
    it, so the sample world baked in ACEScg holds the sample's light in Rec. 709. In a Rec. 709
    file Blender reads that image as ACEScg and converts it, and the button has lightrig convert
    it too rather than bake the world."""
    import OpenEXR

    rig = rig_of(tmp_path, 8)
    scene = world_with_hdri()
    assert bpy.ops.wm.set_working_color_space(working_space="ACEScg") == {"FINISHED"}
    try:
        importlib.import_module(addon + ".bake").bake(scene.world, str(tmp_path / "baked.exr"), 512)
    finally:
        bpy.ops.wm.set_working_color_space(working_space="Linear Rec.709")
    with OpenEXR.File(str(tmp_path / "baked.exr")) as f:
        assert f.header().get("colorInteropID") == "lin_ap1_scene" and "chromaticities" not in f.header()
    said = lightrig("info", tmp_path / "baked.exr").stdout
    assert "primaries   ACEScg (AP1), converted to linear Rec. 709" in said, said
    energy = next(line for line in said.splitlines() if line.startswith("energy")).split()
    assert [float(energy[i]) for i in (2, 4, 6)] == pytest.approx(rig["energy"]["map"], rel=5e-3)
    scene = world_with_hdri(image=tmp_path / "baked.exr")
    space = nodes_of(scene, "TEX_ENVIRONMENT")[0].image.colorspace_settings
    assert space.name == "ACEScg"
    plan = importlib.import_module(addon + ".world").plan
    assert plan(scene.world, "AUTO").baked_because == []
    # A space lightrig does not convert from is Blender's to apply: the world would be baked.
    space.name = "sRGB"
    assert plan(scene.world, "AUTO").baked_because == [
        "The image alone would leave out:", "Blender's conversion of the image from sRGB to Linear Rec.709"]
    space.name = "ACEScg"
    assert bpy.ops.lightrig.extract_lights(lights=8) == {"FINISHED"}
    total = [sum(o.data.energy * o.data.color[c] for o in rig_suns()) for c in range(3)]
    assert total == pytest.approx(rig["energy"]["map"], rel=5e-3)


@pytest.mark.oldest_blender
def test_an_8_bit_world_image_is_read_as_blender_decodes_it(addon, tmp_path):
    made = bpy.data.images.new("grey", 64, 32, alpha=False)
    made.pixels = [0.5, 0.5, 0.5, 1.0] * (64 * 32)  # stored as the byte 128
    made.filepath_raw, made.file_format = str(tmp_path / "grey.png"), "PNG"
    made.save()
    scene = world_with_hdri(image=tmp_path / "grey.png")
    image = nodes_of(scene, "TEX_ENVIRONMENT")[0].image
    assert image.colorspace_settings.name == "sRGB"
    op = driven(addon, 8)
    assert until_done(op) == {"FINISHED"} and op.reports[-1][0] == {"INFO"}, op.reports
    # sRGB's decoding of 128/255 (IEC 61966-2-1), over the whole sphere: E = 4π·L.
    linear = ((128 / 255 + 0.055) / 1.055) ** 2.4
    for c in range(3):
        total = sum(o.data.energy * o.data.color[c] for o in rig_suns())
        assert total == pytest.approx(4 * math.pi * linear, rel=2e-3)
    assert image.file_format == "PNG" and not image.is_dirty, "the user's image is left as it was"


def test_the_zip_is_for_one_platform_and_blender_on_another_refuses_it(addon, tmp_path, capfd):
    import build  # blender_addon/, on sys.path since the add-on was built (conftest)

    installed = pathlib.Path(importlib.import_module(addon).__file__).parent
    manifest = (installed / "blender_manifest.toml").read_text()
    assert 'platforms = ["%s"]' % build.this_platform() in manifest
    capfd.readouterr()
    windows = build.build(tmp_path / "windows.zip", binary=LIGHTRIG, platform_name="windows-x64")
    bpy.ops.extensions.package_install_files(filepath=str(windows), repo="user_default", enable_on_install=True)
    assert "isn't one of (windows-x64)" in capfd.readouterr().out
    assert not (installed / "bin" / "lightrig.exe").exists() and (installed / "bin" / "lightrig").exists()


def test_a_failing_binary_shows_its_message(addon, tmp_path):
    world_with_hdri()
    fake = tmp_path / "lightrig"
    fake.write_text("#!/bin/sh\necho 'lightrig: error: something specific went wrong' >&2\nexit 1\n")
    fake.chmod(0o755)
    with binary_preference(addon, fake), pytest.raises(RuntimeError, match="something specific went wrong"):
        bpy.ops.lightrig.extract_lights(lights=8)
    assert rig_suns() == []


def driven(addon, lights, world_mode="camera", lambda_=-1.0, source="AUTO", bake_size="1024", measure=True, target_error=None):
    """The button's operator as Blender's event loop drives it after invoke: headless bpy has no
    window, so no event loop, and an operator's Python class cannot be made outside one; its own
    modal methods are put on a plain object and given events by hand."""
    operator = importlib.import_module(addon + ".operators").LIGHTRIG_OT_extract
    methods = {name: getattr(operator, name) for name in ("modal", "_start", "_guarded", "_end")}
    Driven = type("Driven", (), {**methods, "report": lambda self, kind, message: self.reports.append((kind, message))})
    op = Driven()
    op.lights, op.lambda_, op.world_mode, op.reports = lights, lambda_, world_mode, []
    op.source, op.bake_size, op.measure = source, bake_size, measure
    op.use_target_error, op.target_error = target_error is not None, target_error
    assert op._start(bpy.context)
    return op


def event(kind):
    return type("Event", (), {"type": kind})()


def until_done(op, seen=None):
    """Timer events until the operator ends; what it returned."""
    while True:
        outcome = op.modal(bpy.context, event("TIMER"))
        if outcome != {"PASS_THROUGH"}:
            return outcome
        if seen is not None:
            seen.add(op._extraction.run.stage())
        time.sleep(0.01)


def test_the_button_runs_in_the_background_and_shows_what_it_does(addon):
    world_with_hdri()
    op = driven(addon, 256)
    assert op.modal(bpy.context, event("MOUSEMOVE")) == {"PASS_THROUGH"}, "Blender stays usable"
    stages = set()
    assert until_done(op, stages) == {"FINISHED"}
    assert {"refine", "descent", "measuring"} <= stages, stages
    assert op._extraction.status().startswith("lightrig: writing, ")
    assert len(rig_suns()) == 256
    assert op.reports[-1][0] == {"INFO"} and "256 lights" in op.reports[-1][1]
    assert "; Error: occlusion " in op.reports[-1][1], op.reports
    assert not os.path.exists(op._extraction.folder.name), "the temporary folder is removed"


def test_a_target_error_makes_the_fewest_lights_that_meet_it(addon, tmp_path):
    # The panel hands the target over, and the count it no longer sets is greyed out.
    scene = world_with_hdri()
    scene.lightrig.use_target_error, scene.lightrig.target_error = True, 2.5
    layout = draw_panel(addon)
    _, op = the_button(layout)
    assert (op.use_target_error, op.target_error) == (True, 2.5)
    def row_of(prop):
        """The row that draws `prop` itself."""
        (row,) = [row for _, row in layout.drawn("row") if any(
            name == "prop" and kwargs["args"][1:] == (prop,) for name, kwargs, _ in row.calls)]
        return row

    assert row_of("lights").enabled is False and row_of("target_error").enabled is True
    # The count the command line finds for 5%, each count tried shown in the status bar.
    op = driven(addon, 64, target_error=5.0)
    stages = set()
    assert until_done(op, stages) == {"FINISHED"}
    assert {"trying 1 light", "trying 2 lights"} <= stages, stages
    found = lightrig("extract", SUNRISE, "-o", tmp_path / "rig.json", "--target-error", "5%").stderr
    n = len(json.loads((tmp_path / "rig.json").read_text())["lights"])
    assert ("%d lights: occlusion error " % n) in found and 1 < n < 64
    assert len(rig_suns()) == n
    occlusion = float(re.search(r"occlusion ([0-9.]+)%", scene["lightrig_errors"]).group(1))
    assert occlusion < 5.0 and "%d lights" % n in op.reports[-1][1]


def test_esc_stops_the_run_and_makes_nothing(addon):
    world_with_hdri()
    op = driven(addon, 1024)
    assert op.modal(bpy.context, event("TIMER")) == {"PASS_THROUGH"}  # the run begins
    process = op._extraction.run._process
    assert op.modal(bpy.context, event("ESC")) == {"CANCELLED"}
    assert process.returncode < 0, "the binary was stopped by a signal, not waited for"
    assert rig_suns() == [] and not os.path.exists(op._extraction.folder.name)
    assert op.reports == [({"WARNING"}, "lightrig: cancelled, no lights made")]


def test_esc_before_a_bake_makes_nothing(addon):
    sky_world(elevation=0.5, rotation=0.0)
    op = driven(addon, 8)
    assert op.modal(bpy.context, event("ESC")) == {"CANCELLED"}
    assert op._extraction.run is None and not os.path.exists(op._extraction.folder.name)


@pytest.mark.oldest_blender
def test_the_button_bakes_in_a_blender_of_its_own_and_esc_stops_it(addon):
    sky_world(elevation=0.5, rotation=0.0)
    op = driven(addon, 8)
    assert op.modal(bpy.context, event("TIMER")) == {"PASS_THROUGH"}
    bake_run = op._extraction.run
    assert bake_run.what == "the Cycles bake" and not bake_run.finished()
    assert op.modal(bpy.context, event("MOUSEMOVE")) == {"PASS_THROUGH"}, "Blender stays usable"
    assert re.fullmatch(r"lightrig: baking the world with Cycles, 1024 × 512, \d+ s \(Esc to cancel\)", op._extraction.status())
    assert op.modal(bpy.context, event("ESC")) == {"CANCELLED"}
    assert bake_run.finished(), "the bake's Blender is stopped"
    assert rig_suns() == [] and not os.path.exists(op._extraction.folder.name)


def grouped_backplate_world():
    """An image (Closest: each pixel one texel) behind a backplate in a node group: the image
    and the group go to the other Blender in the .blend file it reads."""
    scene = with_grouped_backplate(world_with_hdri())
    nodes_of(scene, "TEX_ENVIRONMENT")[0].interpolation = "Closest"


def object_turned_world():
    """An image turned by an empty's rotation (a Texture Coordinate's Object output)."""
    vector_chain(world_with_hdri(rotation=(math.radians(20.0), 0.0, 0.0)), "Z_AXIS", False)


def animated_sky_world():
    """A sky whose sun is keyed to rise, at a frame between its keys."""
    scene, sky = sky_world(elevation=math.radians(10.0), rotation=0.0)
    sky.keyframe_insert("sun_elevation", frame=1)
    sky.sun_elevation = math.radians(60.0)
    sky.keyframe_insert("sun_elevation", frame=50)
    scene.frame_set(30)


@pytest.mark.parametrize("make_world", [grouped_backplate_world, object_turned_world, animated_sky_world],
                         ids=lambda f: f.__name__)
def test_a_bake_in_a_blender_of_its_own_is_the_bake_in_this_one(addon, make_world, tmp_path):
    make_world()
    op = driven(addon, 8, source="BAKE", bake_size="256")
    assert op.modal(bpy.context, event("TIMER")) == {"PASS_THROUGH"}
    run = op._extraction.run
    assert run.what == "the Cycles bake" and not op._extraction.bake_here
    run.wait()
    there = canon.read_exr(op._extraction.map_path)
    scene = bpy.context.scene
    importlib.import_module(addon + ".bake").bake(scene.world, str(tmp_path / "here.exr"), 256, scene.frame_current)
    assert there.shape == (128, 256, 3) and (there == canon.read_exr(tmp_path / "here.exr")).all(), "the same pixels"
    assert op.modal(bpy.context, event("ESC")) == {"CANCELLED"}


@pytest.mark.oldest_blender
def test_a_world_whose_packed_image_has_unsaved_edits_is_baked_in_this_blender(addon, tmp_path):
    import numpy as np

    scene = world_with_hdri()
    image = nodes_of(scene, "TEX_ENVIRONMENT")[0].image
    image.pack()
    pixels = np.empty(len(image.pixels), dtype=np.float32)
    image.pixels.foreach_get(pixels)
    pixels[np.arange(len(pixels)) % 4 != 3] *= 2.0  # painted brighter, not saved
    image.pixels.foreach_set(pixels)
    assert image.is_dirty
    op = driven(addon, 8, source="BAKE", bake_size="256")
    assert op._extraction.status() == (
        "lightrig: baking the world with Cycles, 256 × 128 (Blender waits for it: sunrise.exr has unsaved edits)")
    assert until_done(op) == {"FINISHED"}, op.reports
    total = sum(o.data.energy * o.data.color[1] for o in rig_suns())
    # The edits are in the bake (another Blender would read the packed file: 1×).
    assert total == pytest.approx(2.0 * rig_of(tmp_path, 8)["energy"]["map"][1], rel=5e-3)  # 1.9992× measured


def brightened(image):
    """`image`'s colours doubled in Blender, as a painter's edit not saved; its pixels after."""
    import numpy as np

    pixels = np.empty(len(image.pixels), dtype=np.float32)
    image.pixels.foreach_get(pixels)
    pixels[np.arange(len(pixels)) % 4 != 3] *= 2.0
    image.pixels.foreach_set(pixels)
    assert image.is_dirty
    image.pixels.foreach_get(pixels)  # as stored: an 8-bit image's in bytes
    return pixels


def grey_png(path, value):
    made = bpy.data.images.new("grey", 64, 32, alpha=False)
    made.pixels = [value, value, value, 1.0] * (64 * 32)
    made.filepath_raw, made.file_format = str(path), "PNG"
    made.save()
    bpy.data.images.remove(made)
    return path


@pytest.mark.oldest_blender
def test_a_world_image_made_in_blender_is_baked(addon, tmp_path):
    """A generated image's pixels are in Blender's memory alone, and Blender does not hand them
    over as they are (it saves a float image it made with sRGB's encoding; before 4.4 a copy
    saved elsewhere marks the image saved, and a file): the button bakes the world, and Source
    Image File says why it cannot run."""
    import numpy as np

    scene = world_with_hdri()
    sunrise = canon.read_exr(SUNRISE)
    made = bpy.data.images.new("made", sunrise.shape[1], sunrise.shape[0], float_buffer=True)
    rgba = np.concatenate([sunrise[::-1], np.ones(sunrise.shape[:2] + (1,))], axis=-1)  # rows from the bottom
    made.pixels.foreach_set(rgba.astype(np.float32).ravel())
    nodes_of(scene, "TEX_ENVIRONMENT")[0].image = made
    world = importlib.import_module(addon + ".world")
    why = "The world's image made is in Blender's memory alone (made or edited in Blender, not saved), which lightrig does not read"
    assert world.plan(scene.world, "AUTO").baked_because == [why]
    with pytest.raises(ValueError, match=re.escape(why + " (Source Bake World would bake it)")):
        world.plan(scene.world, "IMAGE")
    op = driven(addon, 8)
    assert until_done(op) == {"FINISHED"}, op.reports
    total = [sum(o.data.energy * o.data.color[c] for o in rig_suns()) for c in range(3)]
    assert total == pytest.approx(rig_of(tmp_path, 8)["energy"]["map"], rel=5e-3)
    assert made.source == "GENERATED" and made.is_dirty, "the image is left as it was"


@pytest.mark.parametrize("kind", ["exr", pytest.param("png", marks=pytest.mark.oldest_blender)])
def test_edits_not_saved_to_the_image_file_are_left_out_as_cycles_leaves_them_out(addon, tmp_path, kind):
    if kind == "exr":
        scene, energy = world_with_hdri(), rig_of(tmp_path, 8)["energy"]["map"][1]
    else:  # sRGB's decoding of 128/255 over the whole sphere, as in the 8-bit test
        scene = world_with_hdri(image=grey_png(tmp_path / "grey.png", 0.5))
        energy = 4 * math.pi * ((128 / 255 + 0.055) / 1.055) ** 2.4
    image = nodes_of(scene, "TEX_ENVIRONMENT")[0].image
    bake = importlib.import_module(addon + ".bake")
    bake.bake(scene.world, str(tmp_path / "file.exr"), 64)
    edited = brightened(image)
    bake.bake(scene.world, str(tmp_path / "edited.exr"), 64)
    assert (canon.read_exr(tmp_path / "edited.exr") == canon.read_exr(tmp_path / "file.exr")).all(), (
        "Cycles renders the file, not the edits")
    assert importlib.import_module(addon + ".world").plan(scene.world, "AUTO").baked_because == [], (
        "a bake would give what the file gives: the file is read")
    op = driven(addon, 8)
    assert until_done(op) == {"FINISHED"}, op.reports
    assert sum(o.data.energy * o.data.color[1] for o in rig_suns()) == pytest.approx(energy, rel=5e-3)
    assert op.reports[-1] == ({"WARNING"}, "lightrig: the lights leave out the unsaved edits of %s "
                              "(Cycles renders its file too: save it to light with them)" % image.name)
    assert image.is_dirty and list(image.pixels) == pytest.approx(list(edited), abs=1e-6), "the edits are kept"


def test_a_bake_in_this_blender_keeps_the_unsaved_edits_of_every_image_on_disk(addon, tmp_path):
    sky_world(elevation=0.5, rotation=0.0)
    other = bpy.data.images.load(str(grey_png(tmp_path / "other.png", 0.25)), check_existing=False)
    edited = brightened(other)
    # A script's run (execute) bakes here; without a window Cycles frees the pixels of the images
    # it reads from files, and so did the bake, the edits of one the world does not use too.
    run = importlib.import_module(addon + ".operators").Extraction(bpy.context, 8, -1.0, "BAKE", "256")
    run.complete()
    run.folder.cleanup()
    assert other.is_dirty and list(other.pixels) == pytest.approx(list(edited), abs=1e-6)


def sunrise_sequence(folder, count):
    """folder/sky.0001.exr … sky.<count>.exr: the sample map times 1, 2, … count (written with
    OpenEXR: an OpenEXR file Blender 5.0 saves is read back by it as sRGB)."""
    import OpenEXR

    import numpy as np

    sunrise = canon.read_exr(SUNRISE).astype(np.float32)
    for k in range(1, count + 1):
        header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
        with OpenEXR.File(header, {"RGB": sunrise * k}) as f:
            f.write(str(folder / ("sky.%04d.exr" % k)))
    return folder / "sky.0001.exr"


@pytest.mark.parametrize("frame, cyclic, offset, shown", [
    (11, False, 0, 2), (30, False, 0, 4), (15, True, 0, 2), (11, False, 1, 3),
], ids=["within", "held-at-the-last", "cyclic", "offset"])
def test_an_image_sequence_world_is_read_at_the_frame_cycles_renders(addon, tmp_path, frame, cyclic, offset, shown):
    scene = world_with_hdri(image=sunrise_sequence(tmp_path, 4))
    texture = nodes_of(scene, "TEX_ENVIRONMENT")[0]
    texture.image.source = "SEQUENCE"
    user = texture.image_user
    user.frame_duration, user.frame_start, user.frame_offset, user.use_cyclic = 4, 10, offset, cyclic
    scene.frame_set(frame)
    # What Cycles renders at this frame: the sequence's frame `shown`, the map times `shown`.
    bake = importlib.import_module(addon + ".bake")
    bake.bake(scene.world, str(tmp_path / "baked.exr"), 64, frame)
    baked = canon.luminance(canon.read_exr(tmp_path / "baked.exr")).mean()
    user.frame_start, user.frame_offset = frame, 0  # the sequence's first frame shown: the map itself
    bake.bake(scene.world, str(tmp_path / "first.exr"), 64, frame)
    user.frame_start, user.frame_offset = 10, offset
    assert baked / canon.luminance(canon.read_exr(tmp_path / "first.exr")).mean() == pytest.approx(shown, rel=1e-2)
    kept = user.frame_current
    op = driven(addon, 8)
    assert os.path.basename(op._extraction.map_path) == "sky.%04d.exr" % shown
    assert until_done(op) == {"FINISHED"}, op.reports
    total = sum(o.data.energy * o.data.color[1] for o in rig_suns())
    assert total == pytest.approx(shown * rig_of(tmp_path, 8)["energy"]["map"][1], rel=5e-3)
    assert user.frame_current == kept, "the Image User is left as it was"


@pytest.mark.oldest_blender
def test_an_8_bit_image_sequence_is_decoded_at_the_frame_cycles_renders(addon, tmp_path):
    for number, value in ((1, 0.25), (2, 0.5)):
        grey_png(tmp_path / ("grey.%04d.png" % number), value)
    scene = world_with_hdri(image=tmp_path / "grey.0001.png")
    texture = nodes_of(scene, "TEX_ENVIRONMENT")[0]
    texture.image.source = "SEQUENCE"
    texture.image_user.frame_duration = 2
    scene.frame_set(2)
    assert bpy.ops.lightrig.extract_lights(lights=8) == {"FINISHED"}
    linear = ((128 / 255 + 0.055) / 1.055) ** 2.4  # frame 2's grey, as in the 8-bit test
    assert sum(o.data.energy * o.data.color[1] for o in rig_suns()) == pytest.approx(4 * math.pi * linear, rel=2e-3)


def grey_movie(path, greys):
    """A movie at `path` whose frame i is a uniform grey greys[i - 1] (an H.264 MPEG-4: what Blender
    reads as a movie), rendered by Cycles from a world of that colour."""
    empty_scene()
    scene = bpy.context.scene
    scene.render.engine, scene.cycles.samples = "CYCLES", 1
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 32, 16, 100
    scene.frame_start, scene.frame_end = 1, len(greys)
    if hasattr(scene.render.image_settings, "media_type"):  # Blender 5.0 and later
        scene.render.image_settings.media_type = "VIDEO"
    else:
        scene.render.image_settings.file_format = "FFMPEG"
    scene.render.ffmpeg.format, scene.render.ffmpeg.codec = "MPEG4", "H264"
    scene.render.filepath = str(path)
    scene.world = with_nodes(bpy.data.worlds.new("Grey"))
    colour = scene.world.node_tree.nodes["Background"].inputs["Color"]
    for frame, grey in enumerate(greys, start=1):
        colour.default_value = (grey, grey, grey, 1.0)
        colour.keyframe_insert("default_value", frame=frame)
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    scene.camera = camera
    bpy.ops.render.render(animation=True)
    return path


def test_a_movie_world_is_baked_at_the_current_frame(addon, tmp_path):
    movie = grey_movie(tmp_path / "sky.mp4", (0.1, 0.4))
    scene = world_with_hdri(image=movie)
    assert nodes_of(scene, "TEX_ENVIRONMENT")[0].image.source == "MOVIE"
    nodes_of(scene, "TEX_ENVIRONMENT")[0].image_user.frame_duration = 2
    world = importlib.import_module(addon + ".world")
    reading = world.plan(scene.world, "AUTO")
    assert reading.baked_because == ["The world's Environment Texture shows a movie, which lightrig does not read"]
    with pytest.raises(ValueError, match="shows a movie, which lightrig does not read .Source Bake World would bake it"):
        world.plan(scene.world, "IMAGE")
    bake = importlib.import_module(addon + ".bake")
    means = []
    for frame in (1, 2):
        scene.frame_set(frame)
        bake.bake(scene.world, str(tmp_path / ("frame%d.exr" % frame)), 32, frame)
        means.append(canon.luminance(canon.read_exr(tmp_path / ("frame%d.exr" % frame))).mean())
    assert means[1] > 3 * means[0], "each frame's own picture: %s" % means


def test_a_frame_before_an_image_sequence_starts_is_reported(addon, tmp_path):
    scene = world_with_hdri(image=sunrise_sequence(tmp_path, 2))
    texture = nodes_of(scene, "TEX_ENVIRONMENT")[0]
    texture.image.source = "SEQUENCE"
    texture.image_user.frame_duration, texture.image_user.frame_start = 2, 10
    scene.frame_set(5)
    with pytest.raises(RuntimeError, match="Frame 5's image of the sequence, .*sky.0000.exr, is not on disk"):
        bpy.ops.lightrig.extract_lights(lights=8)
    assert rig_suns() == []


@pytest.mark.parametrize("kind", ["image", "sky", "overridden sky"])
def test_a_world_linked_from_a_library_is_read_or_baked(addon, tmp_path, kind):
    import shutil

    # The library: its world's image beside it, by a path relative to the library file.
    library = tmp_path / "assets"
    library.mkdir()
    shutil.copy(SUNRISE, library / "sunrise.exr")
    if kind == "image":
        scene = world_with_hdri(image=library / "sunrise.exr")
        nodes_of(scene, "TEX_ENVIRONMENT")[0].image.filepath = "//sunrise.exr"
    else:
        scene = sky_world(elevation=0.5, rotation=0.0)[0]
    bpy.data.libraries.write(str(library / "worlds.blend"), {scene.world}, path_remap="RELATIVE_ALL")
    empty_scene()
    bpy.ops.wm.save_as_mainfile(filepath=str(tmp_path / "shot.blend"))  # the library's path relative to it
    with bpy.data.libraries.load(str(library / "worlds.blend"), link=True, relative=True) as (_, linked):
        linked.worlds = ["HDRI" if kind == "image" else "Sky"]
    world = linked.worlds[0]
    if kind == "overridden sky":  # a library override: a local world, written as such
        world = world.override_create(remap_local_usages=True)
    bpy.context.scene.world = world
    assert (world.library is not None) != (kind == "overridden sky")
    assert bpy.data.libraries[0].filepath == "//assets/worlds.blend"
    op = driven(addon, 8, bake_size="256")
    assert until_done(op) == {"FINISHED"}, op.reports
    assert len(rig_suns()) == 8
    if kind == "image":
        total = sum(o.data.energy * o.data.color[1] for o in rig_suns())
        assert total == pytest.approx(rig_of(tmp_path, 8)["energy"]["map"][1], rel=5e-3)
    else:
        assert "from the world baked by Cycles" in op.reports[-1][1], op.reports
        sun = max(rig_suns(), key=lambda o: o.data.energy)
        assert math.degrees(math.asin(towards(sun)[2])) == pytest.approx(math.degrees(0.5), abs=1.0)


def test_the_bake_script_names_a_world_its_file_does_not_hold(addon, tmp_path):
    library = tmp_path / "worlds.blend"
    bpy.data.libraries.write(str(library), {sky_world(elevation=0.5, rotation=0.0)[0].world})
    command = importlib.import_module(addon + ".bake").command(str(library), "Nope", str(tmp_path / "x.exr"), 16, 1)
    failed = subprocess.run(command, capture_output=True, text=True)
    assert failed.returncode == 1 and failed.stderr.endswith(
        "lightrig: error: %s holds no world Nope\n" % library), failed.stderr


def test_a_failed_bake_shows_its_message(addon, monkeypatch):
    sky_world(elevation=0.5, rotation=0.0)
    bake = importlib.import_module(addon + ".bake")
    failing = [sys.executable, "-c", "import sys; sys.exit('lightrig: error: Cycles could not bake the world: out of memory')"]
    monkeypatch.setattr(bake, "command", lambda *args: failing)
    op = driven(addon, 8)
    assert until_done(op) == {"CANCELLED"}
    assert op.reports == [({"ERROR"}, "the Cycles bake failed: lightrig: error: Cycles could not bake the world: out of memory")]
    assert rig_suns() == [] and not os.path.exists(op._extraction.folder.name)


@pytest.mark.parametrize("baked", [False, True], ids=["image", "baked"])
def test_a_world_removed_during_the_run_is_reported(addon, baked):
    scene = sky_world(elevation=0.5, rotation=0.0)[0] if baked else world_with_hdri()
    op = driven(addon, 8)  # a bake begins at the first timer event, after the world is gone
    world = scene.world
    scene.world = None
    bpy.data.worlds.remove(world)
    assert until_done(op) == {"CANCELLED"}
    assert op.reports[-1] == ({"ERROR"}, "lightrig: the world was removed while its lights were found")
    assert rig_suns() == [] and not os.path.exists(op._extraction.folder.name)
    assert "lightrig bake" not in bpy.data.scenes, "nothing of a bake is left"


def test_a_failure_in_the_background_shows_its_message(addon, tmp_path):
    world_with_hdri()
    fake = tmp_path / "lightrig"
    fake.write_text("#!/bin/sh\necho 'lightrig:   0.000 s  reading' >&2\nsleep 0.2\necho 'lightrig: error: bad map' >&2\nexit 1\n")
    fake.chmod(0o755)
    with binary_preference(addon, fake):
        op = driven(addon, 8)
    assert until_done(op) == {"CANCELLED"}
    assert op.reports == [({"ERROR"}, "lightrig failed: lightrig: error: bad map")]


def test_a_usage_error_shows_what_was_wrong(addon, tmp_path):
    """A binary that refuses the add-on's command line (one older than the add-on, without an
    option it passes) says so as clap does, ending in a hint to try --help; the button shows the
    line that says what was wrong."""
    world_with_hdri()
    older = tmp_path / "lightrig"
    older.write_text('#!/bin/sh\nexec "%s" "$@" --an-option-it-lacks\n' % LIGHTRIG)
    older.chmod(0o755)
    with binary_preference(addon, older):
        op = driven(addon, 8)
    assert until_done(op) == {"CANCELLED"}
    assert op.reports == [({"ERROR"}, "lightrig failed: error: unexpected argument '--an-option-it-lacks' found")]


def manifest_version():
    import tomllib

    with open(ROOT / "blender_addon" / "lightrig" / "blender_manifest.toml", "rb") as f:
        return tomllib.load(f)["version"]


def test_the_addon_and_its_binary_are_of_one_version():
    """The add-on passes its own version's options, and names a binary of another version
    (below): the two are released together."""
    said = subprocess.run([str(LIGHTRIG), "--version"], capture_output=True, text=True, check=True).stdout
    assert said == "lightrig %s\n" % manifest_version()


def draw_preferences(addon, path):
    layout = Layout()
    preferences = importlib.import_module(addon + ".preferences").LIGHTRIG_AP_preferences
    preferences.draw(type("Preferences", (), {"layout": layout, "binary": str(path)})(), bpy.context)
    return layout


@pytest.mark.oldest_blender
@pytest.mark.parametrize("version", ["0.0.9", None])
def test_a_binary_of_another_version_is_named_before_the_click_and_in_its_usage_error(addon, tmp_path, version):
    """A binary on PATH or in the preferences older than the add-on (or one that does not say
    its version) refuses an option the add-on passes: the preferences and the panel say so before
    the click, and the button's error says why the option was refused."""
    world_with_hdri()
    older = tmp_path / "lightrig"
    answer = 'echo "lightrig %s"' % version if version else "exit 2"
    older.write_text('#!/bin/sh\n[ "$1" = --version ] && { %s; exit; }\nexec "%s" "$@" --an-option-it-lacks\n' % (answer, LIGHTRIG))
    older.chmod(0o755)
    ours = manifest_version()
    why = ("%s is lightrig %s, this add-on %s: use the binary of the add-on's version" % (older, version, ours) if version
           else "%s does not say its version as lightrig %s does" % (older, ours))
    assert labels(draw_preferences(addon, older)) == [why]
    bundled = importlib.import_module(addon + ".core.binary").BUNDLED
    assert labels(draw_preferences(addon, "")) == ["Runs %s, lightrig %s" % (bundled, ours)]
    with binary_preference(addon, older):
        assert why in labels(draw_panel(addon))
        op = driven(addon, 8)
    assert why not in labels(draw_panel(addon))
    assert until_done(op) == {"CANCELLED"}
    assert op.reports == [({"ERROR"}, "lightrig failed: error: unexpected argument '--an-option-it-lacks' found (%s)" % why)]


def test_invoked_without_a_window_the_button_runs_at_once(addon):
    world_with_hdri()
    assert bpy.ops.lightrig.extract_lights("INVOKE_DEFAULT", lights=8) == {"FINISHED"}
    assert len(rig_suns()) == 8

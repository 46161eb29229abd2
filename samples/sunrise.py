# Light rig for Blender, written by lightrig. Run: blender --python THIS_FILE
# (or open it in the Text editor and press Run Script).

"""Builds a lightrig rig in a Blender scene.

This one module is shared by the add-on and by the scripts that `lightrig export --format
blender` writes, which embed this file verbatim: a single source of truth for how a rig becomes
Blender lights. It needs only bpy and mathutils.

Conventions (lightrig's rig frame is Blender's world frame, so no axis change is needed):
- A rig light of irradiance E (linear Rec. 709 RGB, at normal incidence) becomes a Sun light
  with strength Y(E) = 0.2126 R + 0.7152 G + 0.0722 B in W/m^2 and colour E / Y(E) in scene
  linear, so strength x colour = E; Cycles normalises the sun disk, so E holds for any angle
  (../shared/REFERENCE.md).
- The sun's angle is the light's angular diameter; a sun shines along its local -Z, so its
  rotation turns +Z towards the light's direction.
- A rig may be turned as a whole (`build_rig`'s rotation: how the add-on follows the world's
  texture coordinates); the residual world turns with it.
"""

import math
import os

import bpy
from mathutils import Color, Matrix, Vector

REC709 = (0.2126, 0.7152, 0.0722)
TAG = "lightrig"  # custom property on every datablock the builder creates
RIG = "lightrig_rig"  # on a rig's collection: the rig's name, which Blender numbers if another scene has it
ORIGINAL = "lightrig_original"  # on a world the builder made: the world it was made from


def luminance(rgb):
    """Rec. 709 luminance of a linear RGB triple."""
    return sum(w * c for w, c in zip(REC709, rgb))


def residual_is_empty(rig):
    """True when the rig's residual holds no light: lightrig then writes no residual image, and
    the world the builder makes is black."""
    return all(e <= 0.0 for e in rig["residual"]["energy"])


def sun_strength_and_colour(irradiance):
    """(strength in W/m^2, colour) of a Sun light with irradiance E at normal incidence: E is
    linear Rec. 709, as every rig is, and the colour is in the file's scene linear space (its
    working space, a choice from Blender 5.0), as Blender converts the residual's image."""
    y = luminance(irradiance)
    if y <= 0.0:
        return 0.0, (1.0, 1.0, 1.0)
    return y, tuple(Color([c / y for c in irradiance]).from_rec709_linear_to_scene_linear())


def _remove_previous(name, scene):
    """Deletes what an earlier build of the same name made in `scene`, so a rebuild does not
    duplicate; a rig that other scenes show too is only taken out of this one."""
    for old in [c for c in scene.collection.children if c.get(TAG) and c.get(RIG, c.name) == name]:
        if old.users > 1:
            scene.collection.children.unlink(old)
            continue
        for obj in list(old.objects):
            data = obj.data
            bpy.data.objects.remove(obj, do_unlink=True)
            if data is not None and data.users == 0:
                bpy.data.lights.remove(data)
        bpy.data.collections.remove(old)


def _shown_elsewhere(world, scene):
    return any(other.world == world for other in bpy.data.scenes if other != scene)


def _rig_world(scene, name, residual_image, original=None, camera_sees_original=False, strength=1.0, rotation=None):
    """A world for `scene` lit by the residual image (black for `residual_image` None: an empty
    residual), at `strength`, turned with the rig by `rotation`. It replaces an earlier build's
    world that no other scene shows.

    With an `original` world, the world is a copy of it (its other nodes, its volume) whose
    output shows the residual; with `camera_sees_original`, camera rays still see what the
    original showed (Light Path "Is Camera Ray"). Without one, a new world shows the residual
    alone."""
    for old in {scene.world, bpy.data.worlds.get(name)} - {None, original}:
        if old.get(TAG) and not _shown_elsewhere(old, scene):
            images = residual_images(old)
            bpy.data.worlds.remove(old)
            for image in images:
                if image.users == 0:
                    bpy.data.images.remove(image)
    shown = original is not None and original.node_tree is not None and world_output(original.node_tree) is not None
    world = original.copy() if shown else bpy.data.worlds.new(name)
    world.name = name
    world[TAG] = True
    if original is not None:
        world[ORIGINAL] = original  # so that a rebuild starts again from it: a reference, kept through a rename
    if bpy.app.version < (5, 0, 0):
        world.use_nodes = True  # always on, and deprecated, from Blender 5.0
    nodes, links = world.node_tree.nodes, world.node_tree.links
    if shown:
        output = world_output(world.node_tree)
        # What the output showed: a Background, or a mix of them (a backplate world).
        surface = output.inputs["Surface"]
        original_shader = surface.links[0].from_socket if surface.is_linked else None
    else:
        nodes.clear()
        output = nodes.new("ShaderNodeOutputWorld")
        original_shader = None
    background = nodes.new("ShaderNodeBackground")
    background.inputs["Strength"].default_value = strength
    if residual_image is None:
        background.inputs["Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    else:
        texture = nodes.new("ShaderNodeTexEnvironment")
        # Not check_existing: that would give back the pixels an earlier build read from this
        # path, where a re-export has since written another residual.
        texture.image = bpy.data.images.load(residual_image)
        texture.image[TAG] = True
        if rotation is not None:
            links.new(_residual_lookup(nodes, links, rotation), texture.inputs["Vector"])
        links.new(texture.outputs["Color"], background.inputs["Color"])
    if camera_sees_original and original_shader is not None:
        path = nodes.new("ShaderNodeLightPath")
        mix = nodes.new("ShaderNodeMixShader")
        links.new(path.outputs["Is Camera Ray"], mix.inputs["Fac"])
        links.new(background.outputs["Background"], mix.inputs[1])
        links.new(original_shader, mix.inputs[2])
        links.new(mix.outputs["Shader"], output.inputs["Surface"])
    else:
        links.new(background.outputs["Background"], output.inputs["Surface"])
    return world


def residual_images(world):
    """The residual images this builder loaded that `world`'s nodes show."""
    nodes = world.node_tree.nodes if world is not None and world.node_tree is not None else ()
    return [node.image for node in nodes if node.type == "TEX_ENVIRONMENT" and node.image is not None and node.image.get(TAG)]


def _residual_lookup(nodes, links, rotation):
    """The Vector at which the residual, a lat-long image in the rig's frame, shows what the
    world's direction d sees: the rig is put in the world by `rotation` F, so d is F⁻¹·d = Fᵀ·d
    in the rig. A Mapping of Point type feeds R·S·d (Generated coordinates are d, for a world):
    R·S = Fᵀ, with S = −1 along X where F is a reflection."""
    turn_back = Matrix(rotation).transposed()
    signs = (-1.0 if turn_back.determinant() < 0.0 else 1.0, 1.0, 1.0)
    mapping = nodes.new("ShaderNodeMapping")
    mapping.inputs["Rotation"].default_value = (turn_back @ Matrix.Diagonal(signs)).to_euler("XYZ")
    mapping.inputs["Scale"].default_value = signs
    links.new(nodes.new("ShaderNodeTexCoord").outputs["Generated"], mapping.inputs["Vector"])
    return mapping.outputs["Vector"]


def source_world(world):
    """The world a rig should be made from: `world`, or, for a world this builder made, the
    world it was made from (named, in files made before it was kept by reference). Raises
    ValueError for a world this builder made from none, or from one no longer in the file: its
    light is the rig's residual, not a map to find lights in."""
    if world is None or not world.get(TAG):
        return world
    original = world.get(ORIGINAL)
    if isinstance(original, str):
        original = bpy.data.worlds.get(original)
    if original is None:
        raise ValueError("The world %s is a light rig's residual, made from no world now in the file: "
                         "choose a world with an HDRI" % world.name)
    return original


def world_output(tree):
    """The World Output node Cycles renders `tree` through, or None: Blender's own choice, the
    active one of those for Cycles, else of those for all renderers. The rig is Cycles' (its
    suns' angles are normalised as Cycles does, module notes)."""
    return tree.get_output_node("CYCLES")


def build_rig(
    rig, residual_image=None, world_mode="residual", name=None, rotation=None, scene=None,
    original_world=None, world_strength=1.0,
):
    """Creates the rig's Sun lights in a collection, all parented to one empty, and returns the
    empty.

    rig: the parsed rig file (schema lightrig/1).
    residual_image: path of the residual's lat-long EXR, for the world modes that use it (None
        for an empty residual, which lightrig writes no image for).
    world_mode: "residual" (the world becomes the residual), "camera" (camera rays see the
        current world, every other ray the residual) or "keep" (the world is left alone).
    rotation: a 3x3 rotation, or reflection, applied to the whole rig and its residual (what
        turns the world's texture coordinates).
    original_world: the world whose Environment Texture the rig came from; the residual world
        is made from a copy of it.
    world_strength: that world's Background strength, given to the residual too.
    """
    if rig.get("schema") != "lightrig/1":
        raise ValueError("not a lightrig/1 rig file")
    scene = scene or bpy.context.scene
    if not name:
        # Named after its map; a rig written by hand names none (its callers name it for its
        # file).
        source = rig.get("source")
        name = "LightRig " + source["path"].replace("\\", "/").rsplit("/", 1)[-1] if source else "LightRig"
    _remove_previous(name, scene)

    collection = bpy.data.collections.new(name)
    collection[TAG], collection[RIG] = True, name
    scene.collection.children.link(collection)

    root = bpy.data.objects.new(name, None)
    root[TAG] = True
    root.empty_display_type = "SPHERE"
    collection.objects.link(root)
    if rotation is not None:
        root.matrix_world = Matrix(rotation).to_4x4()

    up = Vector((0.0, 0.0, 1.0))
    for item in rig["lights"]:
        strength, colour = sun_strength_and_colour(item["irradiance"])
        light = bpy.data.lights.new(item["id"], type="SUN")
        light[TAG] = True
        light.energy = strength
        light.color = colour
        light.angle = min(float(item["angular_diameter"]), math.pi)
        obj = bpy.data.objects.new(item["id"], light)
        obj[TAG] = True
        obj.rotation_mode = "QUATERNION"
        obj.rotation_quaternion = up.rotation_difference(Vector(item["direction"]))
        collection.objects.link(obj)
        obj.parent = root

    if world_mode in ("residual", "camera"):
        if residual_image is None and not residual_is_empty(rig):
            raise ValueError("world mode %r needs the residual image" % world_mode)
        scene.world = _rig_world(
            scene, name + " world", residual_image, original=original_world,
            camera_sees_original=(world_mode == "camera"), strength=world_strength, rotation=rotation,
        )
    elif world_mode != "keep":
        raise ValueError("unknown world mode %r" % world_mode)
    return root


def beside_script(script_file, name):
    """The path of `name`, a file lightrig wrote beside the script `script_file` (for the scripts
    `lightrig export` writes: their residual image). Blender's Text editor runs a text with
    __file__ set to "<blend file>/<text name>", a path where nothing is, so the script's folder
    is then that of the file the text was opened from, or, for a text pasted in, the blend
    file's."""
    folders = [os.path.dirname(os.path.abspath(script_file))]
    text = bpy.data.texts.get(os.path.basename(script_file))
    if text is not None and text.filepath:
        folders.append(os.path.dirname(bpy.path.abspath(text.filepath)))
    if bpy.data.filepath:
        folders.append(bpy.path.abspath("//"))
    for path in (os.path.join(folder, name) for folder in folders):
        if os.path.isfile(path):
            return path
    raise FileNotFoundError(
        "lightrig: the rig's residual image %s is not beside this script (looked in %s): keep the two "
        "files together, and open the script from its file (Text > Open) to run it in Blender"
        % (name, ", ".join(dict.fromkeys(folders))))


# The rig, as data.
RIG_JSON = "{\n  \"schema\": \"lightrig/1\",\n  \"generator\": \"lightrig 0.1.0\",\n  \"frame\": \"blender-z-up\",\n  \"source\": {\n    \"path\": \"samples/sunrise.exr\",\n    \"sha256\": \"b97206217e29763d62d9a65ad2d7058460acfb4824659e7a59f5bde374f21937\",\n    \"format\": \"exr\",\n    \"width\": 1024,\n    \"height\": 512,\n    \"projection\": \"latlong\"\n  },\n  \"parameters\": {\n    \"method\": \"sis\",\n    \"lambda\": -1.0,\n    \"lights_requested\": 64,\n    \"epsilon\": null,\n    \"sh_order\": 2,\n    \"threshold\": {\n      \"mean\": 0.697995862255195,\n      \"sigma\": 108.01713954412068,\n      \"lambda\": -1.0,\n      \"tau\": -107.31914368186548\n    },\n    \"components\": 1,\n    \"components_in_residual\": 0\n  },\n  \"lights\": [\n    {\n      \"id\": \"light-000\",\n      \"direction\": [\n        0.8009619108903687,\n        -0.5826841168180058,\n        0.13761990157993004\n      ],\n      \"irradiance\": [\n        1.2231534093623349,\n        1.2553730512434778,\n        0.8753005048953493\n      ],\n      \"solid_angle\": 0.00011193596635928706,\n      \"angular_diameter\": 0.006890628183288134,\n      \"radiance\": [\n        10927.260014322044,\n        11215.099954683354,\n        7819.653801762419\n      ],\n      \"component\": 0,\n      \"texels\": 3\n    },\n    {\n      \"id\": \"light-001\",\n      \"direction\": [\n        0.8038210913171568,\n        -0.5772551054106712,\n        0.143694803075859\n      ],\n      \"irradiance\": [\n        1.1910882976564643,\n        1.1910882976564643,\n        0.9776700741524532\n      ],\n      \"solid_angle\": 0.00007451753613966869,\n      \"angular_diameter\": 0.006887625409357347,\n      \"radiance\": [\n        15984.0,\n        15984.0,\n        13120.0\n      ],\n      \"component\": 0,\n      \"texels\": 2\n    },\n    {\n      \"id\": \"light-002\",\n      \"direction\": [\n        0.8045221155170698,\n        -0.5777585380809349,\n        0.13761990160772294\n      ],\n      \"irradiance\": [\n        1.1521508337726247,\n        1.1324610473850034,\n        1.1420076104820318\n      ],\n      \"solid_angle\": 0.0000372912620977675,\n      \"angular_diameter\": 0.006890628167498271,\n      \"radiance\": [\n        30896.0,\n        30368.0,\n        30623.999999999996\n      ],\n      \"component\": 0,\n      \"texels\": 1\n    },\n    {\n      \"id\": \"light-003\",\n      \"direction\": [\n        0.8002639888863677,\n        -0.5821763922174029,\n        0.14369480309464264\n      ],\n      \"irradiance\": [\n        1.211953221033703,\n        1.1708195291510932,\n        0.4211731151793049\n      ],\n      \"solid_angle\": 0.00022348341204846253,\n      \"angular_diameter\": 0.006887625421092073,\n      \"radiance\": [\n        5423.01198073211,\n        5238.95495607164,\n        1884.5833402971905\n      ],\n      \"component\": 0,\n      \"texels\": 6\n    },\n    {\n      \"id\": \"light-004\",\n      \"direction\": [\n        0.8023217907049129,\n        -0.5761938476718146,\n        0.15582167392635543\n      ],\n      \"irradiance\": [\n        0.3493243772085688,\n        0.26749618096464467,\n        0.11061026196665265\n      ],\n      \"solid_angle\": 0.012924645920973627,\n      \"angular_diameter\": 0.012226171839498541,\n      \"radiance\": [\n        27.027771541632593,\n        20.696596456121245,\n        8.558088371856941\n      ],\n      \"component\": 0,\n      \"texels\": 349\n    },\n    {\n      \"id\": \"light-005\",\n      \"direction\": [\n        0.7937329824771859,\n        -0.5924904836777413,\n        0.13763349621072302\n      ],\n      \"irradiance\": [\n        0.34846027526199946,\n        0.24538678861735966,\n        0.08732058829389733\n      ],\n      \"solid_angle\": 0.00529265287378773,\n      \"angular_diameter\": 0.012709563383240913,\n      \"radiance\": [\n        65.83849036988157,\n        46.363665720957556,\n        16.498453682152338\n      ],\n      \"component\": 0,\n      \"texels\": 142\n    },\n    {\n      \"id\": \"light-006\",\n      \"direction\": [\n        0.8073797539117843,\n        -0.57700876103237,\n        0.1232835052439538\n      ],\n      \"irradiance\": [\n        0.2695807097625139,\n        0.1753296655317161,\n        0.05114540969603816\n      ],\n      \"solid_angle\": 0.0029266607067810445,\n      \"angular_diameter\": 0.016877087206463772,\n      \"radiance\": [\n        92.1120474053921,\n        59.90775258829251,\n        17.475688103350944\n      ],\n      \"component\": 0,\n      \"texels\": 78\n    },\n    {\n      \"id\": \"light-007\",\n      \"direction\": [\n        0.868554211380752,\n        -0.48921294639734736,\n        0.07927341906330455\n      ],\n      \"irradiance\": [\n        0.1328222978299466,\n        0.10957309230886562,\n        0.057288993081591896\n      ],\n      \"solid_angle\": 0.03307603726816628,\n      \"angular_diameter\": 0.14013571051964283,\n      \"radiance\": [\n        4.015665381952515,\n        3.3127636004426444,\n        1.7320391985629167\n      ],\n      \"component\": 0,\n      \"texels\": 881\n    },\n    {\n      \"id\": \"light-008\",\n      \"direction\": [\n        0.7301140381473841,\n        -0.6792979815938723,\n        0.07407930549493047\n      ],\n      \"irradiance\": [\n        0.12746231662005889,\n        0.10643830479529338,\n        0.055739624857289095\n      ],\n      \"solid_angle\": 0.02827631777296383,\n      \"angular_diameter\": 0.1413484125686732,\n      \"radiance\": [\n        4.507740988182377,\n        3.7642208455113453,\n        1.971247646346091\n      ],\n      \"component\": 0,\n      \"texels\": 753\n    },\n    {\n      \"id\": \"light-009\",\n      \"direction\": [\n        0.704610370980437,\n        -0.6770937391866582,\n        0.21229294256060594\n      ],\n      \"irradiance\": [\n        0.09411627988201104,\n        0.10328015243328079,\n        0.07896087573568093\n      ],\n      \"solid_angle\": 0.025593136977172172,\n      \"angular_diameter\": 0.16203244095334948,\n      \"radiance\": [\n        3.6774030462134504,\n        4.035462808853859,\n        3.0852363196473407\n      ],\n      \"component\": 0,\n      \"texels\": 698\n    },\n    {\n      \"id\": \"light-010\",\n      \"direction\": [\n        0.8479310559278619,\n        -0.4696794036371308,\n        0.24579296611605952\n      ],\n      \"irradiance\": [\n        0.09029114302954479,\n        0.09995000065438679,\n        0.07983235121756473\n      ],\n      \"solid_angle\": 0.027377017967156227,\n      \"angular_diameter\": 0.1631021431008156,\n      \"radiance\": [\n        3.2980634756446316,\n        3.6508724498152145,\n        2.91603531521725\n      ],\n      \"component\": 0,\n      \"texels\": 754\n    },\n    {\n      \"id\": \"light-011\",\n      \"direction\": [\n        0.6023033482866635,\n        -0.7931656515417871,\n        0.09010508230375448\n      ],\n      \"irradiance\": [\n        0.10901972431131846,\n        0.0964160808237943,\n        0.05631692804934906\n      ],\n      \"solid_angle\": 0.04320563066812359,\n      \"angular_diameter\": 0.17066514871339886,\n      \"radiance\": [\n        2.5232758468157583,\n        2.231562861896343,\n        1.3034627010062088\n      ],\n      \"component\": 0,\n      \"texels\": 1152\n    },\n    {\n      \"id\": \"light-012\",\n      \"direction\": [\n        0.8212678185462016,\n        -0.5702993591363963,\n        -0.016667668972564196\n      ],\n      \"irradiance\": [\n        0.1348680173626465,\n        0.08957697814393205,\n        0.03281141048534222\n      ],\n      \"solid_angle\": 0.03711226206502386,\n      \"angular_diameter\": 0.13620897808818352,\n      \"radiance\": [\n        3.6340554269191725,\n        2.4136760509770467,\n        0.8841123838760843\n      ],\n      \"component\": 0,\n      \"texels\": 989\n    },\n    {\n      \"id\": \"light-013\",\n      \"direction\": [\n        0.43262198152935316,\n        -0.8850887451477004,\n        0.17162789490780625\n      ],\n      \"irradiance\": [\n        0.08364574070459631,\n        0.08702267477289276,\n        0.0690456617582218\n      ],\n      \"solid_angle\": 0.052020259682053226,\n      \"angular_diameter\": 0.21639578136806,\n      \"radiance\": [\n        1.60794546616717,\n        1.6728612141648962,\n        1.327284065481939\n      ],\n      \"component\": 0,\n      \"texels\": 1404\n    },\n    {\n      \"id\": \"light-014\",\n      \"direction\": [\n        0.9158307547698968,\n        -0.3585176595164247,\n        0.1808842625339913\n      ],\n      \"irradiance\": [\n        0.08383349515316181,\n        0.08572945943128557,\n        0.061994819794678864\n      ],\n      \"solid_angle\": 0.04786919394398613,\n      \"angular_diameter\": 0.16308501480031384,\n      \"radiance\": [\n        1.751303672488388,\n        1.7909108628735513,\n        1.2950880239851492\n      ],\n      \"component\": 0,\n      \"texels\": 1289\n    },\n    {\n      \"id\": \"light-015\",\n      \"direction\": [\n        0.7432263907388507,\n        -0.5789042089039984,\n        0.33538701379531205\n      ],\n      \"irradiance\": [\n        0.07101856494507387,\n        0.08490757418096466,\n        0.07741741555647452\n      ],\n      \"solid_angle\": 0.033064759354924006,\n      \"angular_diameter\": 0.18847343652089124,\n      \"radiance\": [\n        2.147862749664857,\n        2.5679175000050383,\n        2.3413875396902144\n      ],\n      \"component\": 0,\n      \"texels\": 936\n    },\n    {\n      \"id\": \"light-016\",\n      \"direction\": [\n        0.912260147575622,\n        -0.2256539944714033,\n        0.3418504028437062\n      ],\n      \"irradiance\": [\n        0.06457077112279425,\n        0.0779512829699751,\n        0.07807236810068761\n      ],\n      \"solid_angle\": 0.048948986528926645,\n      \"angular_diameter\": 0.22385813910158647,\n      \"radiance\": [\n        1.319144188708296,\n        1.5925004478674833,\n        1.5949741483319653\n      ],\n      \"component\": 0,\n      \"texels\": 1390\n    },\n    {\n      \"id\": \"light-017\",\n      \"direction\": [\n        0.8046182247993494,\n        -0.3998686656157322,\n        0.4389698880099154\n      ],\n      \"irradiance\": [\n        0.06345299575614022,\n        0.07771747800740765,\n        0.07995583370489016\n      ],\n      \"solid_angle\": 0.051487585738663744,\n      \"angular_diameter\": 0.22952911862102826,\n      \"radiance\": [\n        1.2323940780251277,\n        1.509441099100652,\n        1.5529147960194347\n      ],\n      \"component\": 0,\n      \"texels\": 1536\n    },\n    {\n      \"id\": \"light-018\",\n      \"direction\": [\n        0.2120458175362079,\n        -0.966314290909123,\n        0.1458535650925274\n      ],\n      \"irradiance\": [\n        0.07246276722454505,\n        0.07614644067717793,\n        0.06486851593054636\n      ],\n      \"solid_angle\": 0.10069683554606278,\n      \"angular_diameter\": 0.26755310853045683,\n      \"radiance\": [\n        0.7196131520081152,\n        0.7561949714134313,\n        0.6441961713967953\n      ],\n      \"component\": 0,\n      \"texels\": 2701\n    },\n    {\n      \"id\": \"light-019\",\n      \"direction\": [\n        0.98541029658813,\n        -0.05261975780206877,\n        0.16185706183835585\n      ],\n      \"irradiance\": [\n        0.06941418839265334,\n        0.0715975246959442,\n        0.05783691815620563\n      ],\n      \"solid_angle\": 0.156557529915025,\n      \"angular_diameter\": 0.22912856004414928,\n      \"radiance\": [\n        0.44337815262114444,\n        0.4573240567528455,\n        0.3694291688658979\n      ],\n      \"component\": 0,\n      \"texels\": 4192\n    },\n    {\n      \"id\": \"light-020\",\n      \"direction\": [\n        0.6330157549296589,\n        -0.5781986694646779,\n        0.5147595095188727\n      ],\n      \"irradiance\": [\n        0.054348314990433744,\n        0.0702884870823837,\n        0.07956209735320116\n      ],\n      \"solid_angle\": 0.06156679193046907,\n      \"angular_diameter\": 0.24668768127832558,\n      \"radiance\": [\n        0.8827537262589941,\n        1.1416623292921375,\n        1.2922891522926065\n      ],\n      \"component\": 0,\n      \"texels\": 1939\n    },\n    {\n      \"id\": \"light-021\",\n      \"direction\": [\n        -0.07005989749838293,\n        -0.9623286852744761,\n        0.26270727485247514\n      ],\n      \"irradiance\": [\n        0.052430468649770925,\n        0.0694702824570748,\n        0.08529877959068285\n      ],\n      \"solid_angle\": 0.12923243827538372,\n      \"angular_diameter\": 0.34995816289986803,\n      \"radiance\": [\n        0.4057067199958411,\n        0.5375607191519465,\n        0.6600415555800174\n      ],\n      \"component\": 0,\n      \"texels\": 3591\n    },\n    {\n      \"id\": \"light-022\",\n      \"direction\": [\n        0.5701318355643521,\n        -0.7825349003067438,\n        0.2501775766889135\n      ],\n      \"irradiance\": [\n        0.060280247689783156,\n        0.069278093409339,\n        0.0601678948482686\n      ],\n      \"solid_angle\": 0.02857415272025932,\n      \"angular_diameter\": 0.1729344799523231,\n      \"radiance\": [\n        2.1096075281715683,\n        2.4245021046667903,\n        2.1056755536134952\n      ],\n      \"component\": 0,\n      \"texels\": 786\n    },\n    {\n      \"id\": \"light-023\",\n      \"direction\": [\n        0.9021400443280209,\n        0.3548435735002339,\n        0.2454167450795091\n      ],\n      \"irradiance\": [\n        0.05136448575835565,\n        0.06753174353501415,\n        0.08115558899898882\n      ],\n      \"solid_angle\": 0.17089001346915422,\n      \"angular_diameter\": 0.3442979253876648,\n      \"radiance\": [\n        0.3005704354258652,\n        0.3951766528896885,\n        0.4748995412399418\n      ],\n      \"component\": 0,\n      \"texels\": 4661\n    },\n    {\n      \"id\": \"light-024\",\n      \"direction\": [\n        0.5525406226211546,\n        -0.736959120148758,\n        0.3893457532617962\n      ],\n      \"irradiance\": [\n        0.055000031598124215,\n        0.06725825400524668,\n        0.06930314906254786\n      ],\n      \"solid_angle\": 0.04277950964435491,\n      \"angular_diameter\": 0.21281065446932726,\n      \"radiance\": [\n        1.2856629740584673,\n        1.5722072217375669,\n        1.6200080281119575\n      ],\n      \"component\": 0,\n      \"texels\": 1240\n    },\n    {\n      \"id\": \"light-025\",\n      \"direction\": [\n        0.9315725621644354,\n        0.04340119460019833,\n        0.3609555342831921\n      ],\n      \"irradiance\": [\n        0.0477749189229368,\n        0.06364174569455121,\n        0.07590313145717814\n      ],\n      \"solid_angle\": 0.0741635343601809,\n      \"angular_diameter\": 0.26676695934064804,\n      \"radiance\": [\n        0.6441834162179251,\n        0.8581271947675819,\n        1.0234562323924417\n      ],\n      \"component\": 0,\n      \"texels\": 2136\n    },\n    {\n      \"id\": \"light-026\",\n      \"direction\": [\n        0.6430068763071937,\n        -0.35282470887867345,\n        0.6797476604052011\n      ],\n      \"irradiance\": [\n        0.045731511505221534,\n        0.06230677752917737,\n        0.08344818437590244\n      ],\n      \"solid_angle\": 0.11165734347918645,\n      \"angular_diameter\": 0.32559282529285105,\n      \"radiance\": [\n        0.409570119440878,\n        0.5580177316397618,\n        0.7473595714862915\n      ],\n      \"component\": 0,\n      \"texels\": 4203\n    },\n    {\n      \"id\": \"light-027\",\n      \"direction\": [\n        0.2616703631674567,\n        -0.8875899025868766,\n        0.37909469247884486\n      ],\n      \"irradiance\": [\n        0.046200516244632714,\n        0.06179431634738664,\n        0.07509744708257651\n      ],\n      \"solid_angle\": 0.07345198128455559,\n      \"angular_diameter\": 0.2678726072856977,\n      \"radiance\": [\n        0.628989381044063,\n        0.8412886251222178,\n        1.0224019253020056\n      ],\n      \"component\": 0,\n      \"texels\": 2123\n    },\n    {\n      \"id\": \"light-028\",\n      \"direction\": [\n        0.8066531422422987,\n        -0.13596611414145576,\n        0.575172951307603\n      ],\n      \"irradiance\": [\n        0.045036553237835134,\n        0.06017929573304284,\n        0.07779884703879127\n      ],\n      \"solid_angle\": 0.09382676364027534,\n      \"angular_diameter\": 0.2955606851369542,\n      \"radiance\": [\n        0.4799968739250332,\n        0.6413873120868335,\n        0.8291754294869011\n      ],\n      \"component\": 0,\n      \"texels\": 3144\n    },\n    {\n      \"id\": \"light-029\",\n      \"direction\": [\n        0.7363703803629447,\n        -0.6554888649680168,\n        -0.16760969789088223\n      ],\n      \"irradiance\": [\n        0.08291782864267114,\n        0.05505741008736312,\n        0.016451570807823612\n      ],\n      \"solid_angle\": 0.11752875544968842,\n      \"angular_diameter\": 0.254299117626489,\n      \"radiance\": [\n        0.7055109902713682,\n        0.46845905818284644,\n        0.1399791118767201\n      ],\n      \"component\": 0,\n      \"texels\": 3230\n    },\n    {\n      \"id\": \"light-030\",\n      \"direction\": [\n        -0.9710367993105763,\n        -0.16200734350369525,\n        0.1756164998955041\n      ],\n      \"irradiance\": [\n        0.044635186374393836,\n        0.05942936583722308,\n        0.08080917947920961\n      ],\n      \"solid_angle\": 0.2142719184832902,\n      \"angular_diameter\": 0.43540693392146834,\n      \"radiance\": [\n        0.20831094755832258,\n        0.27735489679604297,\n        0.37713378426446226\n      ],\n      \"component\": 0,\n      \"texels\": 5811\n    },\n    {\n      \"id\": \"light-031\",\n      \"direction\": [\n        -0.11988568008432086,\n        0.982327946100941,\n        0.1437331903904823\n      ],\n      \"irradiance\": [\n        0.04807850158678357,\n        0.05902932410239236,\n        0.07337255083451023\n      ],\n      \"solid_angle\": 0.24575795990124946,\n      \"angular_diameter\": 0.4474873354144631,\n      \"radiance\": [\n        0.19563354776424124,\n        0.2401929285468985,\n        0.2985561520123003\n      ],\n      \"component\": 0,\n      \"texels\": 6628\n    },\n    {\n      \"id\": \"light-032\",\n      \"direction\": [\n        0.7667169417434049,\n        0.23156966014393607,\n        0.5987659173203349\n      ],\n      \"irradiance\": [\n        0.037785501251458874,\n        0.058046268319791955,\n        0.09271278307728513\n      ],\n      \"solid_angle\": 0.17366941440103884,\n      \"angular_diameter\": 0.4146724849301216,\n      \"radiance\": [\n        0.2175714208617315,\n        0.3342342606496676,\n        0.5338463505335027\n      ],\n      \"component\": 0,\n      \"texels\": 5966\n    },\n    {\n      \"id\": \"light-033\",\n      \"direction\": [\n        0.29046363283312404,\n        0.8965233746229676,\n        0.33447977032405135\n      ],\n      \"irradiance\": [\n        0.033593229758634796,\n        0.057647009073359144,\n        0.09862320880479612\n      ],\n      \"solid_angle\": 0.23399948274235063,\n      \"angular_diameter\": 0.4737263781266704,\n      \"radiance\": [\n        0.1435611282766092,\n        0.2463552841987793,\n        0.4214676359493794\n      ],\n      \"component\": 0,\n      \"texels\": 6636\n    },\n    {\n      \"id\": \"light-034\",\n      \"direction\": [\n        0.8983411295998622,\n        -0.3090481145159453,\n        -0.3122058259920572\n      ],\n      \"irradiance\": [\n        0.07473205004831011,\n        0.053350722455051604,\n        0.014272410641988267\n      ],\n      \"solid_angle\": 0.3698302523928008,\n      \"angular_diameter\": 0.43651344978528084,\n      \"radiance\": [\n        0.20207121933588162,\n        0.14425732375832578,\n        0.038591787853064496\n      ],\n      \"component\": 0,\n      \"texels\": 11584\n    },\n    {\n      \"id\": \"light-035\",\n      \"direction\": [\n        -0.42385823281296725,\n        -0.88404409075393,\n        0.19700315753745115\n      ],\n      \"irradiance\": [\n        0.04297407196662819,\n        0.056753167628055184,\n        0.07222387033292467\n      ],\n      \"solid_angle\": 0.18434202703017874,\n      \"angular_diameter\": 0.40571500420639295,\n      \"radiance\": [\n        0.23312140296467979,\n        0.3078688486959303,\n        0.3917927533752293\n      ],\n      \"component\": 0,\n      \"texels\": 5010\n    },\n    {\n      \"id\": \"light-036\",\n      \"direction\": [\n        -0.7671091228788537,\n        0.5562223109364661,\n        0.31962530314812837\n      ],\n      \"irradiance\": [\n        0.03128430778003829,\n        0.057243307306664215,\n        0.09935480925254007\n      ],\n      \"solid_angle\": 0.15323430281252023,\n      \"angular_diameter\": 0.4021651308624444,\n      \"radiance\": [\n        0.20415995117173044,\n        0.37356718604123845,\n        0.6483849074844497\n      ],\n      \"component\": 0,\n      \"texels\": 4362\n    },\n    {\n      \"id\": \"light-037\",\n      \"direction\": [\n        0.3907142865843086,\n        -0.7450703871995775,\n        0.5405667991813653\n      ],\n      \"irradiance\": [\n        0.04233974140205645,\n        0.05665169858423564,\n        0.07097416164952496\n      ],\n      \"solid_angle\": 0.07705342405835029,\n      \"angular_diameter\": 0.27888724233519935,\n      \"radiance\": [\n        0.5494855279889159,\n        0.7352262313655908,\n        0.9211032801836075\n      ],\n      \"component\": 0,\n      \"texels\": 2470\n    },\n    {\n      \"id\": \"light-038\",\n      \"direction\": [\n        0.6962743748624799,\n        0.6655757573460422,\n        0.26872087031547265\n      ],\n      \"irradiance\": [\n        0.040970973591351025,\n        0.055356581475814695,\n        0.07683791923561112\n      ],\n      \"solid_angle\": 0.1933810644597757,\n      \"angular_diameter\": 0.4022853990965316,\n      \"radiance\": [\n        0.21186652222546434,\n        0.2862564730960469,\n        0.3973394160915575\n      ],\n      \"component\": 0,\n      \"texels\": 5329\n    },\n    {\n      \"id\": \"light-039\",\n      \"direction\": [\n        0.44497405791520056,\n        -0.04814618930173119,\n        0.8942483056949012\n      ],\n      \"irradiance\": [\n        0.03384149513520231,\n        0.055201706605635524,\n        0.09800103160448452\n      ],\n      \"solid_angle\": 0.27052177077736184,\n      \"angular_diameter\": 0.517533923541059,\n      \"radiance\": [\n        0.1250971226380656,\n        0.20405642934766338,\n        0.36226670897086105\n      ],\n      \"component\": 0,\n      \"texels\": 18392\n    },\n    {\n      \"id\": \"light-040\",\n      \"direction\": [\n        -0.47290730360575345,\n        0.8241685602629053,\n        0.31161653754334917\n      ],\n      \"irradiance\": [\n        0.03148306863493593,\n        0.05591329361316407,\n        0.09554536411174336\n      ],\n      \"solid_angle\": 0.1706827578733902,\n      \"angular_diameter\": 0.4150300264263366,\n      \"radiance\": [\n        0.18445371417240386,\n        0.3275860685040001,\n        0.5597833389979403\n      ],\n      \"component\": 0,\n      \"texels\": 4824\n    },\n    {\n      \"id\": \"light-041\",\n      \"direction\": [\n        -0.7767333421516225,\n        -0.5549604323054274,\n        0.29783255994827607\n      ],\n      \"irradiance\": [\n        0.03182544869400642,\n        0.05500384762389312,\n        0.09110210229610151\n      ],\n      \"solid_angle\": 0.1969770559080866,\n      \"angular_diameter\": 0.4524887826219483,\n      \"radiance\": [\n        0.16156931855483112,\n        0.27923987070635786,\n        0.4625010861092957\n      ],\n      \"component\": 0,\n      \"texels\": 5550\n    },\n    {\n      \"id\": \"light-042\",\n      \"direction\": [\n        0.011588144883736091,\n        -0.7899984814897979,\n        0.612999277440004\n      ],\n      \"irradiance\": [\n        0.03453868205399127,\n        0.05323626022837051,\n        0.0861240291930878\n      ],\n      \"solid_angle\": 0.16837750860545886,\n      \"angular_diameter\": 0.4069499504422133,\n      \"radiance\": [\n        0.20512645863481743,\n        0.31617203906439423,\n        0.5114936662644956\n      ],\n      \"component\": 0,\n      \"texels\": 5812\n    },\n    {\n      \"id\": \"light-043\",\n      \"direction\": [\n        0.33928388449218866,\n        -0.5356872581118506,\n        0.7732564951039849\n      ],\n      \"irradiance\": [\n        0.03654380102523578,\n        0.05274072694482086,\n        0.08057705922008533\n      ],\n      \"solid_angle\": 0.15504481395192865,\n      \"angular_diameter\": 0.39099627975202156,\n      \"radiance\": [\n        0.23569831259603508,\n        0.3401644053774867,\n        0.5197017376219245\n      ],\n      \"component\": 0,\n      \"texels\": 6820\n    },\n    {\n      \"id\": \"light-044\",\n      \"direction\": [\n        -0.9486388662996397,\n        0.3023480984048393,\n        0.09311245210342042\n      ],\n      \"irradiance\": [\n        0.048855117655446256,\n        0.0500955084936009,\n        0.0514458945896238\n      ],\n      \"solid_angle\": 0.19375337147989075,\n      \"angular_diameter\": 0.3825760421097251,\n      \"radiance\": [\n        0.25215105823599476,\n        0.2585529640644225,\n        0.26552257747402996\n      ],\n      \"component\": 0,\n      \"texels\": 5188\n    },\n    {\n      \"id\": \"light-045\",\n      \"direction\": [\n        -0.6931596885248744,\n        0.7181627991708971,\n        -0.06141530827994594\n      ],\n      \"irradiance\": [\n        0.06169802093333519,\n        0.048608054033594854,\n        0.02162296586990919\n      ],\n      \"solid_angle\": 0.2775579989114272,\n      \"angular_diameter\": 0.49380481005843535,\n      \"radiance\": [\n        0.22228875109098886,\n        0.175127556129652,\n        0.07790431533125945\n      ],\n      \"component\": 0,\n      \"texels\": 7491\n    },\n    {\n      \"id\": \"light-046\",\n      \"direction\": [\n        -0.4357089012057015,\n        -0.6712934671887223,\n        0.5996022300824638\n      ],\n      \"irradiance\": [\n        0.025353431555097193,\n        0.05083062061261821,\n        0.10229602046655563\n      ],\n      \"solid_angle\": 0.26037667622766225,\n      \"angular_diameter\": 0.5196782379442818,\n      \"radiance\": [\n        0.09737212995579234,\n        0.19521956170979804,\n        0.3928770500822906\n      ],\n      \"component\": 0,\n      \"texels\": 9096\n    },\n    {\n      \"id\": \"light-047\",\n      \"direction\": [\n        0.4801392767969765,\n        0.5685169592281077,\n        0.6680230100429945\n      ],\n      \"irradiance\": [\n        0.025011748196651022,\n        0.050520870937340694,\n        0.10413311546041924\n      ],\n      \"solid_angle\": 0.27363560533504006,\n      \"angular_diameter\": 0.5343328118583996,\n      \"radiance\": [\n        0.09140531315735238,\n        0.18462827918714314,\n        0.3805539682342085\n      ],\n      \"component\": 0,\n      \"texels\": 10207\n    },\n    {\n      \"id\": \"light-048\",\n      \"direction\": [\n        -0.8915406603533851,\n        0.1414856657372521,\n        0.4302755597608778\n      ],\n      \"irradiance\": [\n        0.024147805747708657,\n        0.050728930326463806,\n        0.10045902818356811\n      ],\n      \"solid_angle\": 0.18265278283623637,\n      \"angular_diameter\": 0.43707066173437414,\n      \"radiance\": [\n        0.13220606537026705,\n        0.2777342317962195,\n        0.5499999869897307\n      ],\n      \"component\": 0,\n      \"texels\": 5485\n    },\n    {\n      \"id\": \"light-049\",\n      \"direction\": [\n        -0.1238800331280225,\n        0.7930373888515705,\n        0.5964439934106831\n      ],\n      \"irradiance\": [\n        0.02125126270022483,\n        0.050108631248802035,\n        0.11243489156470886\n      ],\n      \"solid_angle\": 0.2668474812448156,\n      \"angular_diameter\": 0.5321700826410889,\n      \"radiance\": [\n        0.07963823604813472,\n        0.18778004204892812,\n        0.421345148322974\n      ],\n      \"component\": 0,\n      \"texels\": 9145\n    },\n    {\n      \"id\": \"light-050\",\n      \"direction\": [\n        0.4302859527523644,\n        -0.8881750342584692,\n        -0.16124238705736477\n      ],\n      \"irradiance\": [\n        0.06562896336053069,\n        0.04656938111936697,\n        0.01618493937497515\n      ],\n      \"solid_angle\": 0.18083241755876756,\n      \"angular_diameter\": 0.3470220308401541,\n      \"radiance\": [\n        0.3629269809391469,\n        0.2575278357058556,\n        0.08950242215124571\n      ],\n      \"component\": 0,\n      \"texels\": 4971\n    },\n    {\n      \"id\": \"light-051\",\n      \"direction\": [\n        -0.6841932845799489,\n        -0.18123136767209216,\n        0.7064239100620845\n      ],\n      \"irradiance\": [\n        0.02002059443873504,\n        0.048629083359038566,\n        0.11317128509699918\n      ],\n      \"solid_angle\": 0.319905059739241,\n      \"angular_diameter\": 0.5809702888086122,\n      \"radiance\": [\n        0.0625829252436773,\n        0.15201098538008995,\n        0.35376522393627235\n      ],\n      \"component\": 0,\n      \"texels\": 12850\n    },\n    {\n      \"id\": \"light-052\",\n      \"direction\": [\n        -0.5508304132341921,\n        0.41066455042748556,\n        0.726595129957833\n      ],\n      \"irradiance\": [\n        0.019490017033078438,\n        0.048433270820271296,\n        0.11519712131219051\n      ],\n      \"solid_angle\": 0.3009543961224981,\n      \"angular_diameter\": 0.563749677425882,\n      \"radiance\": [\n        0.06476069891049333,\n        0.16093225898769528,\n        0.38277268182951407\n      ],\n      \"component\": 0,\n      \"texels\": 12488\n    },\n    {\n      \"id\": \"light-053\",\n      \"direction\": [\n        -0.0786344607140836,\n        -0.32919253874431914,\n        0.9409829403465694\n      ],\n      \"irradiance\": [\n        0.025739935268203003,\n        0.04819776710424636,\n        0.097510804606012\n      ],\n      \"solid_angle\": 0.3438595708741259,\n      \"angular_diameter\": 0.5992021039624879,\n      \"radiance\": [\n        0.07485595123256124,\n        0.14016700765874496,\n        0.2835774044565043\n      ],\n      \"component\": 0,\n      \"texels\": 30081\n    },\n    {\n      \"id\": \"light-054\",\n      \"direction\": [\n        -0.022217946116961342,\n        0.3113846454007359,\n        0.9500241920493403\n      ],\n      \"irradiance\": [\n        0.02145705876346929,\n        0.045371843016389135,\n        0.10115044186439169\n      ],\n      \"solid_angle\": 0.3830295040950672,\n      \"angular_diameter\": 0.68840564189455,\n      \"radiance\": [\n        0.056019336719668696,\n        0.11845521697756194,\n        0.2640800272119151\n      ],\n      \"component\": 0,\n      \"texels\": 45503\n    },\n    {\n      \"id\": \"light-055\",\n      \"direction\": [\n        -0.13083648943637766,\n        -0.9709785672747053,\n        -0.20020598124213304\n      ],\n      \"irradiance\": [\n        0.051288800768503326,\n        0.03978013182204737,\n        0.014963172047038287\n      ],\n      \"solid_angle\": 0.3569817209086076,\n      \"angular_diameter\": 0.5132229727095695,\n      \"radiance\": [\n        0.1436734649549017,\n        0.11143464634770936,\n        0.04191579336038069\n      ],\n      \"component\": 0,\n      \"texels\": 9910\n    },\n    {\n      \"id\": \"light-056\",\n      \"direction\": [\n        -0.8040525763514743,\n        -0.582924040602437,\n        -0.11704280136037867\n      ],\n      \"irradiance\": [\n        0.04708183302359771,\n        0.039468280938095054,\n        0.022124101791757698\n      ],\n      \"solid_angle\": 0.410269100419279,\n      \"angular_diameter\": 0.534252853733022,\n      \"radiance\": [\n        0.11475841825641248,\n        0.09620095907237472,\n        0.05392583006896627\n      ],\n      \"component\": 0,\n      \"texels\": 11247\n    },\n    {\n      \"id\": \"light-057\",\n      \"direction\": [\n        0.9147887728396519,\n        0.23149548653737154,\n        -0.33101562017426\n      ],\n      \"irradiance\": [\n        0.0480367261015935,\n        0.03736711932971834,\n        0.009003234408016645\n      ],\n      \"solid_angle\": 0.3996300848207439,\n      \"angular_diameter\": 0.5568893187002288,\n      \"radiance\": [\n        0.12020297751892382,\n        0.09350426994624178,\n        0.02252892049419926\n      ],\n      \"component\": 0,\n      \"texels\": 11546\n    },\n    {\n      \"id\": \"light-058\",\n      \"direction\": [\n        0.324953737021265,\n        0.1480197631491438,\n        -0.9340745251387526\n      ],\n      \"irradiance\": [\n        0.04288112357978451,\n        0.039320962539540046,\n        0.004741357763559601\n      ],\n      \"solid_angle\": 0.8869679317940752,\n      \"angular_diameter\": 0.80519970985571,\n      \"radiance\": [\n        0.048345742887286366,\n        0.04433188746745929,\n        0.005345579691893966\n      ],\n      \"component\": 0,\n      \"texels\": 78473\n    },\n    {\n      \"id\": \"light-059\",\n      \"direction\": [\n        0.47984859686140924,\n        0.828768321423238,\n        -0.2879034447439718\n      ],\n      \"irradiance\": [\n        0.04220660955352321,\n        0.03486650114217476,\n        0.011666106252276709\n      ],\n      \"solid_angle\": 0.5621687426126423,\n      \"angular_diameter\": 0.7244872253266658,\n      \"radiance\": [\n        0.07507818623527657,\n        0.06202141545638946,\n        0.020751965322830378\n      ],\n      \"component\": 0,\n      \"texels\": 16131\n    },\n    {\n      \"id\": \"light-060\",\n      \"direction\": [\n        0.3924554507770508,\n        -0.6629625829226728,\n        -0.6375416322091286\n      ],\n      \"irradiance\": [\n        0.04178502602011924,\n        0.03449392978404013,\n        0.006390604318272683\n      ],\n      \"solid_angle\": 0.44216641877923496,\n      \"angular_diameter\": 0.5332769968350249,\n      \"radiance\": [\n        0.09450067722348153,\n        0.07801119288812902,\n        0.014452939090029327\n      ],\n      \"component\": 0,\n      \"texels\": 16822\n    },\n    {\n      \"id\": \"light-061\",\n      \"direction\": [\n        -0.2651471707795271,\n        0.8065524509832518,\n        -0.5283655189738649\n      ],\n      \"irradiance\": [\n        0.041769575169621084,\n        0.034107543410332,\n        0.008582203800451245\n      ],\n      \"solid_angle\": 0.7163560209357912,\n      \"angular_diameter\": 0.7339119154503975,\n      \"radiance\": [\n        0.05830840245476906,\n        0.047612559137531346,\n        0.011980361090900204\n      ],\n      \"component\": 0,\n      \"texels\": 25101\n    },\n    {\n      \"id\": \"light-062\",\n      \"direction\": [\n        -0.8545842874348417,\n        0.19304266469818504,\n        -0.482099808417\n      ],\n      \"irradiance\": [\n        0.0434186787382131,\n        0.03336879271217202,\n        0.008990932551972556\n      ],\n      \"solid_angle\": 0.6057195833417992,\n      \"angular_diameter\": 0.6830174956332078,\n      \"radiance\": [\n        0.0716811540063953,\n        0.05508950615080653,\n        0.014843390901065017\n      ],\n      \"component\": 0,\n      \"texels\": 20423\n    },\n    {\n      \"id\": \"light-063\",\n      \"direction\": [\n        -0.3694695898526988,\n        -0.5180101824855992,\n        -0.7714646284926577\n      ],\n      \"irradiance\": [\n        0.034867165694024656,\n        0.0357229235303003,\n        0.00595214761519918\n      ],\n      \"solid_angle\": 0.7850143675644812,\n      \"angular_diameter\": 0.7472030280300642,\n      \"radiance\": [\n        0.044415958655891305,\n        0.0455060760749274,\n        0.007582214875462481\n      ],\n      \"component\": 0,\n      \"texels\": 40627\n    }\n  ],\n  \"residual\": {\n    \"sh_order\": 2,\n    \"basis\": \"real-orthonormal-no-condon-shortley, z-up, index l*(l+1)+m\",\n    \"coefficients\": [\n      [\n        0.0,\n        0.0,\n        0.0\n      ],\n      [\n        0.0,\n        0.0,\n        0.0\n      ],\n      [\n        0.0,\n        0.0,\n        0.0\n      ],\n      [\n        0.0,\n        0.0,\n        0.0\n      ],\n      [\n        0.0,\n        0.0,\n        0.0\n      ],\n      [\n        0.0,\n        0.0,\n        0.0\n      ],\n      [\n        0.0,\n        0.0,\n        0.0\n      ],\n      [\n        0.0,\n        0.0,\n        0.0\n      ],\n      [\n        0.0,\n        0.0,\n        0.0\n      ]\n    ],\n    \"energy\": [\n      0.0,\n      0.0,\n      0.0\n    ]\n  },\n  \"energy\": {\n    \"map\": [\n      8.80038985723694,\n      8.903261436404167,\n      7.378106820381997\n    ],\n    \"lights\": [\n      8.800389857236942,\n      8.903261436404168,\n      7.378106820381999\n    ],\n    \"residual\": [\n      0.0,\n      0.0,\n      0.0\n    ]\n  },\n  \"clamped\": {\n    \"pixels\": 570,\n    \"non_finite\": 0,\n    \"energy_fraction\": 1.094459364964264e-8\n  }\n}\n"
RESIDUAL_IMAGE = None
WORLD_MODE = "residual"
RIG_NAME = None


if __name__ == "__main__":
    import json

    residual = RESIDUAL_IMAGE and beside_script(globals().get("__file__", ""), RESIDUAL_IMAGE)
    build_rig(json.loads(RIG_JSON), residual_image=residual, world_mode=WORLD_MODE, name=RIG_NAME)

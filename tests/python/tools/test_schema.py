"""The rig file and its JSON Schema agree, and the schema refuses broken rigs."""

import copy
import json

import pytest

from conftest import HAND_WRITTEN, ROOT, need

try:
    import jsonschema
except ImportError:
    jsonschema = None

SCHEMA = json.loads((ROOT / "src" / "rig.schema.json").read_text())


def test_rigs_validate_against_the_schema(exported):
    need(jsonschema is not None, "jsonschema (pip)")
    jsonschema.validate(exported["rig"], SCHEMA)
    jsonschema.validate(json.loads((ROOT / "samples" / "sunrise.rig.json").read_text()), SCHEMA)
    converted = copy.deepcopy(exported["rig"])
    converted["source"]["primaries"] = "ACEScg (AP1)"  # a map converted from other primaries
    jsonschema.validate(converted, SCHEMA)


def test_a_light_added_by_hand_validates_with_four_fields(exported):
    """An artist adds a light by its id, direction, irradiance and size; lightrig derives the rest."""
    need(jsonschema is not None, "jsonschema (pip)")
    rig = copy.deepcopy(exported["rig"])
    rig["lights"].append({"id": "rim", "direction": [0.0, 0.6, 0.8], "irradiance": [0.5, 0.5, 0.6], "angular_diameter": 0.1})
    jsonschema.validate(rig, SCHEMA)
    rig["lights"][-1].pop("irradiance")
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(rig, SCHEMA)


def test_a_rig_written_by_hand_needs_its_schema_frame_and_lights_alone(hand_written):
    need(jsonschema is not None, "jsonschema (pip)")
    jsonschema.validate(HAND_WRITTEN, SCHEMA)
    jsonschema.validate(hand_written["rig"], SCHEMA)
    for required in ("schema", "frame", "lights"):
        rig = copy.deepcopy(HAND_WRITTEN)
        rig.pop(required)
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate(rig, SCHEMA)


def test_renamed_lights_validate_against_the_schema(renamed):
    need(jsonschema is not None, "jsonschema (pip)")
    jsonschema.validate(renamed["rig"], SCHEMA)


@pytest.mark.parametrize(
    "break_it",
    [
        lambda r: r.update(schema="lightrig/2"),
        lambda r: r.pop("lights"),
        lambda r: r["lights"][0].update(irradiance=[-1, 0, 0]),
        lambda r: r["lights"][0].pop("angular_diameter"),
        lambda r: r["lights"][0].update(angular_diameter=7.0),
        lambda r: r["lights"][0].update(id=""),
        lambda r: r["lights"][0].update(id="sun\nlight_source { 0 }"),
        lambda r: r["source"].update(primaries=["ACEScg"]),
    ],
)
def test_the_schema_refuses_broken_rigs(exported, break_it):
    need(jsonschema is not None, "jsonschema (pip)")
    rig = copy.deepcopy(exported["rig"])
    break_it(rig)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(rig, SCHEMA)

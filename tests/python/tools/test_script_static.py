"""The Blender script is code we wrote plus data: whatever the map's name, its module level is
only imports of bpy/mathutils/stdlib, function definitions, constant assignments and the final
`if __name__ == "__main__"` call, and the rig round-trips through its JSON string literal."""

import ast
import json

ALLOWED_IMPORTS = {"math", "bpy", "mathutils", "json", "os"}


def check(path, expected_rig_path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    constants = {}
    for node in tree.body:
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant):
            continue  # docstring
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            names = {a.name for a in node.names} if isinstance(node, ast.Import) else {node.module}
            assert names <= ALLOWED_IMPORTS, names
        elif isinstance(node, ast.FunctionDef):
            continue
        elif isinstance(node, ast.Assign):
            constants[node.targets[0].id] = ast.literal_eval(node.value)  # raises unless pure data
        elif isinstance(node, ast.If):
            assert ast.unparse(node.test) == "__name__ == '__main__'"
        else:
            raise AssertionError("unexpected top-level statement: " + ast.dump(node)[:200])
    rig = json.loads(expected_rig_path.read_text(encoding="utf-8"))
    assert json.loads(constants["RIG_JSON"]) == rig
    image = constants["RESIDUAL_IMAGE"]
    if all(e <= 0 for e in rig["residual"]["energy"]):
        assert image is None, "an empty residual has no image"
    else:
        assert image.replace(".", "").replace("_", "").replace("-", "").isalnum()


def test_the_sample_script_is_code_plus_data(exported):
    check(exported["py"], exported["json"])


def test_a_script_with_a_residual_is_code_plus_data(with_residual):
    check(with_residual["py"], with_residual["json"])


def test_a_hostile_name_stays_data(hostile):
    check(hostile["py"], hostile["json"])

"""The package's types against what it does: each answer TypedDict has the fields of its JSON
Schema object, the required ones required (docs/schema/), the stubs name what the package holds,
the namespace holds the interface only, the exceptions form the documented hierarchy, and the
version is the program's."""

import ast
import json
import os
import pathlib
import subprocess
import typing

import pytest

import regrasp

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCHEMAS = ROOT / "docs" / "schema"
PACKAGE = ROOT / "examples" / "python" / "regrasp"
PROGRAM = os.environ.get("REGRASP_PROGRAM", "regrasp")


def schema_node(pointer):
    # "answer#/$defs/grasp_answer": that node of docs/schema/answer.schema.json.
    name, path = pointer.split("#")
    node = json.loads((SCHEMAS / f"{name}.schema.json").read_text())
    for key in path.strip("/").split("/"):
        node = node[int(key)] if isinstance(node, list) else node[key]
    return name, node


def schema_object(pointer):
    # The fields of the object schema there and its required ones, its allOf parts merged in.
    name, node = schema_node(pointer)
    if "$ref" in node:
        return schema_object(f"{name}{node['$ref']}")
    properties, required = dict(node.get("properties", {})), set(node.get("required", []))
    for part in node.get("allOf", []):
        inner = schema_object(f"{name}{part['$ref']}")
        properties.update(inner[0])
        required |= inner[1]
    return properties, required


# Each TypedDict and the schema object it types.
TYPED = {
    "GraspAnswer": "answer#/$defs/grasp_answer",
    "GraspDegenerate": "answer#/$defs/grasp_degenerate",
    "GraspQuality": "answer#/$defs/grasp_quality",
    "MotionQuality": "answer#/$defs/motion_quality",
    "RegraspAnswer": "answer#/$defs/regrasp_answer",
    "RegraspWitness": "answer#/$defs/regrasp_witness",
    "RegraspCertificate": "answer#/$defs/regrasp_certificate",
    "CertificateStage": "answer#/$defs/regrasp_certificate/properties/stages/items",
    "RegraspDegenerate": "answer#/$defs/regrasp_degenerate",
    "SignChange": "answer#/$defs/sign_change",
    "RootOf": "answer#/$defs/root_of",
    "MoveAnswer": "answer#/$defs/move_answer",
    "CollisionWitness": "answer#/$defs/motion_fields/properties/witness",
    "CollisionCertificate": "answer#/$defs/motion_fields/properties/certificate",
    "MotionDegenerate": "answer#/$defs/motion_fields/properties/degenerate",
    "OrderCollision": "answer#/$defs/collision/oneOf/1/properties/orders/items",
    "Explanation": "explain#/$defs/explanation",
    "Quantity": "explain#/$defs/quantity",
    "Vector": "explain#/$defs/vector",
    "ExplainedFinger": "explain#/$defs/finger",
    "Contact": "explain#/$defs/finger/properties/contacts/items",
    "Margin": "explain#/$defs/margin",
    "MappingCandidate": "explain#/$defs/candidate",
    "ExplainedMapping": "explain#/$defs/explanation/properties/mapping",
    "FailingInterval": "explain#/$defs/explanation/properties/failing_interval",
    "TouchAt": "explain#/$defs/explanation/properties/failing_interval/properties/touch_at",
}


@pytest.mark.parametrize("name", sorted(TYPED))
def test_each_answer_type_has_its_schemas_fields(name):
    properties, required = schema_object(TYPED[name])
    typed = getattr(regrasp, name)
    assert set(typed.__annotations__) == set(properties), name
    assert set(typed.__required_keys__) == required, name


def test_a_collision_is_the_motion_fields_or_one_per_order():
    motion, _ = schema_object("answer#/$defs/motion_fields")
    assert set(regrasp.Collision.__annotations__) == set(motion) | {"orders"}
    assert not regrasp.Collision.__required_keys__


def test_answers_are_of_their_types():
    # Every field an answer holds is one its TypedDict names, its required ones present.
    grasp = regrasp.check_grasp("P1", {"factor": 25}, [0.1, 0.35, 0.55, 0.8])
    regrasp_answer = regrasp.check_regrasp("P1", {"factor": 25}, [0.1, 0.3, 0.55, 0.8], [0.15, 0.35, 0.6, 0.85])
    for answer, typed in ((grasp, regrasp.GraspAnswer), (regrasp_answer, regrasp.RegraspAnswer)):
        assert set(answer) <= set(typed.__annotations__)
        assert typed.__required_keys__ <= set(answer)


def stub_names(path):
    tree = ast.parse(path.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.ImportFrom):
            names |= {alias.asname for alias in node.names if alias.asname}
    return names


def test_the_stub_names_the_interface():
    assert stub_names(PACKAGE / "__init__.pyi") == set(regrasp.__all__)
    assert {n for n in dir(regrasp._regrasp) if not n.startswith("_")} | {"__version__"} == stub_names(
        PACKAGE / "_regrasp.pyi")


def test_the_namespace_holds_the_interface_only():
    public = {name for name in dir(regrasp) if not name.startswith("_")}
    # Submodules appear once imported (strategies by the other tests).
    assert public - {"answers", "strategies"} == set(regrasp.__all__) - {"__version__"}
    for leak in ("json", "math", "numbers", "Fraction"):
        assert not hasattr(regrasp, leak)


def test_exceptions_form_the_documented_hierarchy():
    assert issubclass(regrasp.InputError, regrasp.Error) and issubclass(regrasp.InputError, ValueError)
    assert issubclass(regrasp.InputTypeError, regrasp.InputError) and issubclass(regrasp.InputTypeError, TypeError)
    assert issubclass(regrasp.InternalError, regrasp.Error) and issubclass(regrasp.InternalError, RuntimeError)
    assert not issubclass(regrasp.Error, (ValueError, RuntimeError))
    assert [e.__module__ for e in (regrasp.Error, regrasp.InputError, regrasp.InternalError)] == ["regrasp"] * 3
    with pytest.raises(regrasp.InputError, match="grasp"):
        regrasp.check_grasp("P1", {"factor": 25}, [0.1, 0.2, 0.3])
    with pytest.raises(regrasp.InputTypeError, match=r"grasp\[1\]: object is not a JSON value"):
        regrasp.check_grasp("P1", {"factor": 25}, [0.1, object(), 0.3, 0.4])
    with pytest.raises(TypeError):
        regrasp.check_grasp("P1", {"factor": 25}, [0.1, {1, 2}, 0.3, 0.4])


def test_the_version_is_the_programs():
    text = subprocess.run([PROGRAM, "--version"], capture_output=True, text=True, check=True).stdout.strip()
    assert text.startswith(f"regrasp {regrasp.__version__} (commit ")
    assert regrasp.version() == text
    assert typing.get_type_hints(regrasp.CacheInfo) == {"bytes": int, "limit": int}

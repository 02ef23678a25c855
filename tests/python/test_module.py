"""The Python module against the program: the same answers, field for field, the same errors,
and the graph and grasp sampling it shares with `regrasp graph` (docs/python.md)."""

import functools
import json
import os
import pathlib
import subprocess
from fractions import Fraction

import pytest

import regrasp

PROGRAM = os.environ.get("REGRASP_PROGRAM", "regrasp")

RECTANGLE = [[0, 0], [4, 0], [4, 2], [0, 2]]
# Fingers 0 and 1 exactly 2r apart (centres (3.98, -0.1) and (4.1, 0.06), r = 1/10).
TOUCHING = [{"edge": 0, "lambda": "199/200"}, {"edge": 1, "lambda": "3/100"}, {"edge": 2, "lambda": "3/4"},
            {"edge": 3, "lambda": "1/2"}]


def program_answers(lines, *args):
    run = subprocess.run([PROGRAM, "check", *args], input="".join(json.dumps(q) + "\n" for q in lines),
                         capture_output=True, text=True, check=False)
    return [json.loads(line) for line in run.stdout.splitlines()]


def test_answers_are_the_programs_field_for_field():
    queries = [
        {"id": "touch", "query": "grasp", "polygon": RECTANGLE, "radius": "1/10", "grasp": TOUCHING},
        {"id": "p1", "query": "grasp", "polygon": "P1", "radius": {"factor": 25}, "grasp": [0.1, 0.35, 0.55, 0.8]},
        {"id": "seq", "query": "regrasp", "polygon": "P1", "radius": {"factor": 25}, "method": "sequential",
         "mapping": "thesis", "from": [0.1, 0.3, 0.55, 0.8], "to": [0.15, 0.35, 0.6, 0.85]},
    ]
    for backend in ("exact", "sampled"):
        expected = program_answers(queries, "--backend", backend)
        assert [regrasp.check(q, backend=backend) for q in queries] == expected
    touch = regrasp.check(queries[0])
    assert touch["verdict"] == "invalid" and touch["overlapping_fingers"] == [0, 1]


def test_the_helpers_build_the_queries_check_reads():
    assert regrasp.check_grasp("P1", {"factor": 25}, [0.1, 0.35, 0.55, 0.8]) == regrasp.check(
        {"query": "grasp", "polygon": "P1", "radius": {"factor": 25}, "grasp": [0.1, 0.35, 0.55, 0.8]})
    a = regrasp.check_regrasp("P1", {"factor": 25}, [0.1, 0.3, 0.55, 0.8], [0.15, 0.35, 0.6, 0.85],
                              method="sequential", order=[0, 1, 2, 3])
    assert a["order"] == [0, 1, 2, 3] and a["method"] == "sequential"
    # A Fraction is its exact text.
    assert regrasp.check_grasp(RECTANGLE, Fraction(1, 10), TOUCHING) == regrasp.check_grasp(RECTANGLE, "1/10",
                                                                                             TOUCHING)
    # In the open workspace (200 × 120, obstacles near (47, 35), (100, 20), (145, 85)): clear at
    # (20, 100); into the first obstacle at (47, 37).
    grasp = [0.1, 0.35, 0.55, 0.8]
    assert regrasp.check_move("P1", {"factor": 25}, grasp, [20, 100, 0], [24, 100, 0.1], "open")["verdict"] == "valid"
    into = regrasp.check_move("P1", {"factor": 25}, grasp, [20, 37, 0], [47, 37, 0], "open")
    assert into["verdict"] == "invalid" and into["witness"]["reason"] == "collision"


def test_errors_are_input_errors_with_the_programs_message():
    bad = {"query": "grasp", "polygon": [[0, 0], [1, 0], [2, 0], [1, 1]], "radius": 0.1, "grasp": [0.1, 0.2, 0.3, 0.4]}
    expected = program_answers([bad])[0]["error"]
    assert expected.startswith("line 1: ")
    with pytest.raises(regrasp.InputError) as raised:
        regrasp.check(bad)
    assert str(raised.value) == expected[len("line 1: "):]
    assert isinstance(raised.value, ValueError)
    with pytest.raises(regrasp.InputError, match="backend"):
        regrasp.check_grasp("P1", {"factor": 25}, [0.1, 0.35, 0.55, 0.8], backend="fast")
    with pytest.raises(regrasp.InputError, match="missing field \"t\""):
        regrasp.explain({"query": "regrasp", "polygon": "P1", "radius": {"factor": 25}, "method": "parallel",
                         "from": [0.1, 0.3, 0.55, 0.8], "to": [0.15, 0.35, 0.6, 0.85]})


def test_explain_gives_the_state_at_an_instant():
    e = regrasp.explain({"query": "regrasp", "polygon": "P1", "radius": {"factor": 25}, "method": "parallel",
                         "from": ["1/10", "3/10", "11/20", "4/5"], "to": ["3/20", "7/20", "3/5", "17/20"],
                         "t": "1/2"})
    assert [f["parameter"] for f in e["fingers"]] == pytest.approx([0.125, 0.325, 0.575, 0.825], abs=1e-16)
    assert len(e["mapping"]["candidates"]) == 24 and len(e["margins"]) == 6


def test_graphs_and_sampled_grasps_are_the_programs_and_repeat():
    graph = regrasp.grasp_graph("P1", {"factor": 25}, grasps=8, seed=3)
    run = subprocess.run([PROGRAM, "graph", "--polygon", "P1", "--grasps", "8", "--seed", "3", "--json", "--full"],
                         capture_output=True, text=True, check=True)
    program = json.loads(run.stdout)
    for key in ("grasp_list", "edge_list", "parallel", "sequential", "combined", "attempts"):
        assert graph[key] == program[key], key
    assert regrasp.grasp_graph("P1", {"factor": 25}, grasps=8, seed=3, threads=2) == graph
    # An edge is the regrasp check answers valid, with the graph's mapping.
    edge = graph["edge_list"][0]
    start, goal = (graph["grasp_list"][k]["exact"] for k in (edge["i"], edge["j"]))
    method = "parallel" if edge["parallel"] else "sequential"
    a = regrasp.check_regrasp("P1", {"factor": 25}, start, goal, method=method, mapping="thesis")
    assert a["verdict"] == "valid" and a["mapping"] == edge[method + "_mapping"]
    grasps = regrasp.sample_grasps("P1", {"factor": 25}, 5, seed=3)
    assert grasps == [g["parameters"] for g in graph["grasp_list"][:5]]
    assert all(regrasp.check_grasp("P1", {"factor": 25}, g)["verdict"] == "valid" for g in grasps)
    assert regrasp.version() == subprocess.run([PROGRAM, "--version"], capture_output=True, text=True,
                                               check=True).stdout.strip()


def test_a_query_of_jsons_own_types_is_sent_as_the_walk_would_send_it():
    # _dumps sends a plain query as json writes it, and walks it (_plain) only when json refuses:
    # both must give the same text wherever both apply, and the walk must still name a bad field.
    plain = [
        {"query": "grasp", "polygon": "P1", "radius": {"factor": 25}, "grasp": [0.03, 0.3, 0.52, 0.74]},
        {"query": "regrasp", "polygon": RECTANGLE, "radius": "1/10", "method": "sequential", "order": (3, 2, 1, 0),
         "from": [0.1, 0.3, 0.5, 0.7], "to": TOUCHING, "quality": True, "id": None},
        {"nested": [[1, 2.5, True], {"k": [None, "x"]}], 1: "int key"},
    ]
    for q in plain:
        assert regrasp._dumps(q) == json.dumps(regrasp._plain(q, ""), allow_nan=False)
    assert regrasp._dumps({"grasp": [Fraction(1, 3)]}) == '{"grasp": ["1/3"]}'
    with pytest.raises(regrasp.InputError, match=r"grasp\[1\]: inf is not a finite number"):
        regrasp._dumps({"grasp": [0.1, float("inf")]})
    with pytest.raises(regrasp.InputTypeError, match=r"grasp\[0\]: bytes is not a JSON value"):
        regrasp._dumps({"grasp": [b"x"]})


def _text_path(query, backend="exact"):
    # The answer through JSON text, as check sent every query before it sent plain ones as objects.
    try:
        return json.loads(regrasp._regrasp.answer(regrasp._dumps(query), backend, 0.95, 0.1))
    except regrasp.InputError as e:
        return ("error", str(e))


def _object_path(query, backend="exact"):
    try:
        return regrasp.check(query, backend=backend)
    except regrasp.InputError as e:
        return ("error", str(e))


def _taken_as_objects(query):
    # answer_object declines (None) a query it cannot carry before it answers or refuses it.
    try:
        return regrasp._regrasp.answer_object(query, "exact", 0.95, 0.1) is not None
    except regrasp.InputError:
        return True


CASES = sorted((pathlib.Path(__file__).resolve().parents[2] / "tests" / "data" / "conformance").glob("**/*cases.jsonl"))


def test_a_plain_query_sent_as_objects_is_answered_as_its_text_is():
    # Every conformance query (grasps, regrasps, moves, among obstacles, exact contacts), both backends.
    queries = [json.loads(line) for path in CASES for line in path.read_text().splitlines() if line.strip()]
    assert len(queries) > 100
    for backend in ("exact", "sampled"):
        for q in queries:
            assert regrasp._regrasp.answer_object(q, backend, 0.95, 0.1) is not None
            # The same values with every dict's keys in the text's order (json.dumps keeps a dict's).
            assert json.dumps(_object_path(q, backend)) == json.dumps(_text_path(q, backend)), q


def test_what_objects_cannot_carry_as_the_text_does_goes_as_text():
    grasp = {"query": "grasp", "polygon": "P1", "radius": {"factor": 25}}
    declined = [
        dict(grasp, grasp=[0.1, float("nan"), 0.5, 0.7]),  # the walk's message
        dict(grasp, grasp=[2**70, 0.3, 0.5, 0.7]),  # beyond 64 bits: the text reads a double
        dict(grasp, grasp=[Fraction(1, 10), 0.3, 0.5, 0.7]),
        {**grasp, 1: "an int key, written as \"1\""},
        dict(grasp, id="\ud800"),  # a lone surrogate
        dict(grasp, nested=functools.reduce(lambda inner, _: [inner], range(70), [])),  # deeper than 64
    ]
    for q in declined:
        assert not _taken_as_objects(q), q
    for q in declined:
        assert _object_path(q) == _text_path(q)
    # What json writes as it is: bools (not ints), None, tuples, big unsigned and negative ints, -0.0.
    carried = [dict(grasp, grasp=(True, None, 0.5, 0.7)), dict(grasp, grasp=[2**64 - 1, -(2**63), -0.0, 0.7]),
               dict(grasp, grasp=[0.1, 0.3, 0.5, 0.7], id="é ✓"), dict(grasp, grasp=[0, 0.3, "1/2", 0.7])]
    for q in carried:
        assert _taken_as_objects(q), q
        assert _object_path(q) == _text_path(q)


def test_check_many_answers_as_check_does_and_names_the_query_it_refuses():
    q = {"query": "regrasp", "polygon": "P1", "radius": {"factor": 75}, "method": "parallel",
         "from": [0.03, 0.30, 0.52, 0.74], "to": [0.05, 0.32, 0.535, 0.76]}
    fraction = dict(q, id="f", **{"from": [Fraction(3, 100), 0.3, 0.52, 0.74]})
    batch = [q, fraction, dict(q, method="sequential"), q]
    assert regrasp.check_many(batch) == [regrasp.check(one) for one in batch]
    assert regrasp.check_many(iter(batch), backend="sampled") == [regrasp.check(one, "sampled") for one in batch]
    assert regrasp.check_many([]) == []
    with pytest.raises(regrasp.InputError, match=r"^queries\[2\]: missing field \"radius\""):
        regrasp.check_many([q, q, {"query": "grasp", "polygon": "P1"}, q])
    with pytest.raises(regrasp.InputError, match=r"^queries\[1\]: grasp: expected an array of four"):
        regrasp.check_many([q, {"query": "grasp", "polygon": "P1", "radius": 0.1, "grasp": [Fraction(1, 2)]}])
    with pytest.raises(regrasp.InputTypeError, match=r"^queries\[0\]: grasp\[0\]: bytes is not a JSON value"):
        regrasp.check_many([{"query": "grasp", "grasp": [b"x"]}])

"""The Hypothesis strategies, and the example docs/python.md gives: a deliberately naive double
implementation of the parallel regrasp test, checked against the oracle, has false accepts."""

from hypothesis import find, given, settings

import regrasp
from regrasp.strategies import convex_polygons, radii, regrasps, simple_polygons, valid_grasps


@given(convex_polygons())
def test_polygons_are_strictly_convex_and_counter_clockwise(polygon):
    n = len(polygon)
    assert 3 <= n <= 8
    for k in range(n):
        (ax, ay), (bx, by), (cx, cy) = polygon[k], polygon[(k + 1) % n], polygon[(k + 2) % n]
        assert (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) > 0


@given(simple_polygons())
def test_simple_polygons_have_a_reflex_vertex_and_are_accepted(polygon):
    n = len(polygon)
    assert 5 <= n <= 10
    turns = [(bx - ax) * (cy - by) - (by - ay) * (cx - bx)
             for (ax, ay), (bx, by), (cx, cy) in ((polygon[k], polygon[(k + 1) % n], polygon[(k + 2) % n])
                                                  for k in range(n))]
    assert any(t < 0 for t in turns)
    assert regrasp.check_grasp(polygon, {"factor": 25}, [0.1, 0.35, 0.6, 0.85])["verdict"] in ("valid", "invalid")


@settings(max_examples=30, deadline=None)
@given(regrasps(method="parallel", shape="simple"))
def test_regrasps_of_simple_polygons_agree_as_the_model_says(query):
    # Exact valid ⇒ sampled valid, sampled invalid ⇒ exact invalid (docs/model.md §8).
    exact = regrasp.check(query)["verdict"]
    sampled = regrasp.check(query, backend="sampled")["verdict"]
    assert exact in ("valid", "invalid")
    assert exact == "invalid" or sampled == "valid"


@given(convex_polygons(), radii())
def test_valid_grasps_are_valid(polygon, radius):
    def valid(grasp):
        return regrasp.check_grasp(polygon, radius, grasp)["verdict"] == "valid"

    # A radius too large for the polygon leaves no valid grasp: the oracle says so.
    try:
        grasp = find(valid_grasps(polygon, radius), lambda g: True, settings=settings(max_examples=1, database=None))
    except regrasp.InputError:
        return
    assert len(grasp) == 4 and grasp == sorted(grasp) and valid(grasp)


@given(regrasps())
def test_every_drawn_regrasp_is_answered(query):
    answer = regrasp.check(query)
    assert answer["verdict"] in ("valid", "invalid", "degenerate")
    assert regrasp.check(query) == answer


def naive_parallel_valid(query, samples=4):
    """A deliberately naive implementation: the regrasp's state at t = 0, 1/4, ..., 1 in double
    (explain's doubles), each in form closure (four cofactors of one sign) and feasible (every
    margin positive)."""
    for k in range(samples + 1):
        state = regrasp.explain({**query, "t": f"{k}/{samples}"}, backend="sampled")
        signs = {c["value"] > 0 for c in state["cofactors"] if c["value"] != 0}
        if len(signs) != 1 or any(c["value"] == 0 for c in state["cofactors"]):
            return False
        if any(m["value"] <= 0 for m in state["margins"]):
            return False
    return True


def test_the_naive_checker_has_false_accepts():
    # A regrasp the naive checker accepts and the oracle refuses: the loss lies between samples.
    def false_accept(query):
        return naive_parallel_valid(query) and regrasp.check(query)["verdict"] == "invalid"

    found = find(regrasps(polygon="P1", radius={"factor": 25}, method="parallel"), false_accept,
                 settings=settings(max_examples=300, database=None, derandomize=True))
    answer = regrasp.check(found)
    assert answer["verdict"] == "invalid" and "witness" in answer
    assert naive_parallel_valid(found)

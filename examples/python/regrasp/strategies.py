"""Hypothesis strategies for property tests against the oracle (docs/python.md).

Another project's tests draw cases here and ask :func:`regrasp.check` for the truth::

    from hypothesis import given
    import regrasp
    from regrasp.strategies import regrasps

    @given(regrasps(method="parallel"))
    def test_my_checker_agrees(query):
        assert my_checker(query) == (regrasp.check(query)["verdict"] == "valid")

Polygons are convex with integer vertices on a grid (counter-clockwise, no three collinear), or
with ``simple_polygons`` simple and not convex (star-shaped, with a reflex vertex: the fingers
then move on the finger locus and may pass its notches); radii are relative, ``{"factor": K}``
(r = d_P / K); grasps are four parameters in [0, 1).
"""

import math

from hypothesis import assume
from hypothesis import strategies as st

import regrasp

__all__ = ["convex_polygons", "simple_polygons", "radii", "grasps", "valid_grasps", "regrasps"]


def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _strict_hull(points):
    """The convex hull, counter-clockwise, without collinear vertices (Andrew's monotone chain)."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and _cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and _cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _accepted(polygon, radius):
    # The oracle's own validation of the polygon and radius (docs/model.md §1).
    try:
        regrasp.check_grasp(polygon, radius, [0.1, 0.35, 0.6, 0.85], backend="sampled")
    except regrasp.InputError:
        return False
    return True


@st.composite
def convex_polygons(draw, min_vertices=3, max_vertices=8, grid=20):
    """Convex polygons as ``[[x, y], ...]``: the strict hull of random points of an integer grid,
    kept when it has between ``min_vertices`` and ``max_vertices`` vertices and the oracle
    accepts it."""
    points = draw(st.lists(st.tuples(st.integers(0, grid), st.integers(0, grid)), min_size=max(3, min_vertices),
                           max_size=3 * max_vertices, unique=True))
    hull = _strict_hull(points)
    assume(min_vertices <= len(hull) <= max_vertices)
    polygon = [list(p) for p in hull]
    assume(_accepted(polygon, {"factor": 25}))
    return polygon


@st.composite
def simple_polygons(draw, min_vertices=5, max_vertices=10, grid=40):
    """Simple polygons that are not convex, as ``[[x, y], ...]``: one vertex in each of ``n``
    equal sectors about the grid's centre, at its own distance (so the polygon is star-shaped
    about the centre, hence simple), rounded to the integer grid; kept when some vertex is reflex
    and the oracle accepts the polygon."""
    n = draw(st.integers(min_vertices, max_vertices))
    within = draw(st.lists(st.floats(0.2, 0.8, allow_nan=False), min_size=n, max_size=n))
    reach = draw(st.lists(st.floats(0.3, 1, allow_nan=False), min_size=n, max_size=n))
    half = grid / 2
    polygon = []
    for k in range(n):
        angle = 2 * math.pi * (k + within[k]) / n
        polygon.append([round(half + half * reach[k] * math.cos(angle)), round(half + half * reach[k] * math.sin(angle))])
    assume(any(_cross(polygon[k], polygon[(k + 1) % n], polygon[(k + 2) % n]) < 0 for k in range(n)))
    assume(_accepted(polygon, {"factor": 25}))
    return polygon


def radii(min_factor=10, max_factor=40):
    """Relative radii ``{"factor": K}``, K an integer in [min_factor, max_factor] (1 ≤ min ≤ max:
    a factor the oracle refuses is refused here, when the strategy is made)."""
    if not 1 <= min_factor <= max_factor:
        raise regrasp.InputError(f"radii: need 1 <= min_factor <= max_factor, got {min_factor} and {max_factor}")
    return st.integers(min_factor, max_factor).map(lambda k: {"factor": k})


def grasps():
    """Any grasp: four sorted parameters in [0, 1) (most are not valid)."""
    parameter = st.floats(0, 1, exclude_max=True, allow_nan=False)
    return st.lists(parameter, min_size=4, max_size=4).map(sorted)


@st.composite
def valid_grasps(draw, polygon, radius, count=1, backend="exact"):
    """``count`` valid grasps of one polygon and radius, drawn as ``regrasp graph`` draws them
    from a seed the strategy chooses (a list of grasps when ``count`` > 1)."""
    seed = draw(st.integers(0, 2**32 - 1))
    found = regrasp.sample_grasps(polygon, radius, count, seed, backend)
    return found[0] if count == 1 else found


def regrasps(polygon=None, radius=None, method=None, mapping="thesis", shape="convex"):
    """Regrasp queries between two valid grasps (dicts for :func:`regrasp.check`), on a drawn
    polygon and radius unless given; ``method`` "parallel", "sequential" or either (None),
    ``mapping`` "thesis" or "given", and the drawn polygon's ``shape`` "convex" or "simple"
    (another value is refused when the strategy is made, not drawn into every case)."""
    if shape not in ("convex", "simple"):
        raise regrasp.InputError(f'regrasps: shape "{shape}" is not a shape; use "convex" or "simple"')
    if method not in (None, "parallel", "sequential"):
        raise regrasp.InputError(f'regrasps: method "{method}" is not a method; use "parallel", "sequential" or None')
    if mapping not in ("thesis", "given"):
        raise regrasp.InputError(f'regrasps: mapping "{mapping}" is not a mapping rule; use "thesis" or "given"')
    return _regrasps(polygon, radius, method, mapping, shape)


@st.composite
def _regrasps(draw, polygon, radius, method, mapping, shape):
    if polygon is None:
        polygon = draw(convex_polygons() if shape == "convex" else simple_polygons())
    if radius is None:
        radius = draw(radii())
    start, goal = draw(valid_grasps(polygon, radius, count=2))
    if method is None:
        method = draw(st.sampled_from(["parallel", "sequential"]))
    return {"query": "regrasp", "polygon": polygon, "radius": radius, "method": method, "from": start, "to": goal,
            "mapping": mapping}

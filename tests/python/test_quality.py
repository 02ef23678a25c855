# The certified grasp quality (docs/model.md section 15) against an independent computation:
# scipy's ConvexHull (Qhull) of the unit-force wrenches, from the contacts and normals `explain`
# reports in double, on random grasps and regrasps of random convex polygons and of the L.
import math
import random

import pytest

import regrasp

spatial = pytest.importorskip("scipy.spatial", reason="the cross-check needs python3-scipy")

L_SHAPE = [[1, 1], [1, 3], [0, 3], [0, 0], [4, 0], [4, 1]]


def random_polygon(rng):
    # A convex polygon of 3-8 vertices on an ellipse, counter-clockwise.
    n = rng.randint(3, 8)
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    a, b = rng.uniform(1, 4), rng.uniform(1, 4)
    points = [[round(a * math.cos(t), 3), round(b * math.sin(t), 3)] for t in angles]
    return points


def frame(vertices):
    mx = sum(v[0] for v in vertices) / len(vertices)
    my = sum(v[1] for v in vertices) / len(vertices)
    rho = max(math.hypot(v[0] - mx, v[1] - my) for v in vertices)
    return mx, my, rho


def scipy_epsilon(explanation, vertices):
    """Ferrari-Canny epsilon of the state `explain` describes, by Qhull."""
    mx, my, rho = frame(vertices)
    wrenches = []
    for finger in explanation["fingers"]:
        for c in finger.get("contacts", [finger]):
            (px, py), (nx, ny) = c["contact"]["value"], c["normal"]["value"]
            wrenches.append([nx, ny, ((px - mx) * ny - (py - my) * nx) / rho])
    try:
        hull = spatial.ConvexHull(wrenches)
    except spatial.QhullError:
        return 0.0  # flat: no form closure
    distance = min(-e[3] for e in hull.equations)  # unit outward normals: n.x + d <= 0 inside
    return max(0.0, distance)


def valid_grasps(rng, polygon, radius, count):
    found = []
    while len(found) < count:
        grasp = sorted(round(rng.random(), 4) for _ in range(4))
        if regrasp.check_grasp(polygon, radius, grasp)["verdict"] == "valid":
            found.append(grasp)
    return found


def test_a_grasps_epsilon_is_qhulls():
    rng = random.Random(7)
    checked = closed = 0
    for _ in range(60):
        vertices = random_polygon(rng)
        radius = {"factor": rng.choice([25, 75])}
        try:
            regrasp.check_grasp(vertices, radius, [0.1, 0.3, 0.5, 0.7])
        except regrasp.InputError:
            continue  # a sliver the generator made (collinear vertices)
        for _ in range(4):
            grasp = sorted(round(rng.random(), 4) for _ in range(4))
            q = regrasp.check_grasp(vertices, radius, grasp, quality=True)["quality"]
            query = {"query": "grasp", "polygon": vertices, "radius": radius, "grasp": grasp}
            expected = scipy_epsilon(regrasp.explain(query), vertices)
            assert q["lower"] - 1e-9 <= expected <= q["upper"] + 1e-9, (vertices, grasp, q, expected)
            assert q["upper"] - q["lower"] <= 1e-12, (vertices, grasp, q, expected)
            checked += 1
            closed += expected > 0
    assert checked >= 150 and closed >= 10  # both kinds of grasp were met


def test_a_notch_fingers_two_contacts_count():
    # The L listed from its reflex vertex: s = 0 is the notch, both contacts (notch_state_test.cpp).
    radius = "1/5"
    grasp = [0.0, 0.3, 0.45, 0.7]
    query = {"query": "grasp", "polygon": L_SHAPE, "radius": radius, "grasp": grasp, "quality": True}
    answer = regrasp.check(query)
    explanation = regrasp.explain({k: v for k, v in query.items() if k != "quality"})
    assert len(explanation["fingers"][0]["contacts"]) == 2
    expected = scipy_epsilon(explanation, L_SHAPE)
    q = answer["quality"]
    assert q["lower"] - 1e-9 <= expected <= q["upper"] + 1e-9


@pytest.mark.parametrize("method", ["parallel", "sequential"])
def test_a_regrasps_least_epsilon_bounds_qhulls_along_it(method):
    rng = random.Random(11 if method == "parallel" else 12)
    order = [0, 1, 2, 3] if method == "sequential" else None
    shapes = [random_polygon(rng) for _ in range(3)] + [L_SHAPE]
    lost = kept = 0
    for vertices in shapes:
        radius = {"factor": 25}
        for start in valid_grasps(rng, vertices, radius, 2):
            goal = [round((s + rng.uniform(-0.02, 0.02)) % 1, 4) for s in start]
            answer = regrasp.check_regrasp(vertices, radius, start, goal, method=method, order=order, quality=True)
            q = answer["quality"]
            assert q["lower"] <= q["epsilon_min"] <= q["upper"]
            if q["form_closure_lost"]:
                assert q["upper"] == 0 and answer["verdict"] == "invalid"
                lost += 1
                continue
            kept += 1
            assert q["converged"] and q["upper"] - q["lower"] <= 1e-9 * q["upper"]
            base = {"query": "regrasp", "polygon": vertices, "radius": radius, "method": method, "from": start,
                    "to": goal}
            if order:
                base["order"] = order
            # Every state along the motion has an epsilon at least the least one's lower bound...
            for stage in range(4 if order else 1):
                for k in range(9):
                    state = regrasp.explain(dict(base, t=f"{k}/8", stage=stage))
                    assert q["lower"] <= scipy_epsilon(state, vertices) + 1e-9
            # ... and the instant named has the upper bound's.
            at = regrasp.explain(dict(base, t=q["t_exact"], stage=q["stage"]))
            assert scipy_epsilon(at, vertices) == pytest.approx(q["upper"], abs=1e-9)
    assert kept >= 3

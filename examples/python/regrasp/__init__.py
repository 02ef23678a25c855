"""regrasp: an exact oracle for grasps and regrasps of a convex polygon by four disc fingers.

The functions mirror ``regrasp check`` (docs/cli.md): a query is the JSON object a ``check`` line
holds, given as a dict, and its answer the dict of the answer line, field for field. Errors are
:class:`InputError` (a ``ValueError``) with the message ``check`` writes. Numbers may be Python
floats (taken exactly), ints, :class:`fractions.Fraction` or exact strings such as ``"1/3"``.

>>> import regrasp
>>> regrasp.check_grasp("P1", {"factor": 25}, [0.1, 0.35, 0.55, 0.8])["verdict"]
'valid'

See docs/python.md for the whole interface and :mod:`regrasp.strategies` for Hypothesis
strategies that draw polygons, grasps and regrasps.
"""

import json
from fractions import Fraction

from . import _regrasp
from ._regrasp import InputError

__all__ = [
    "InputError",
    "check",
    "explain",
    "check_grasp",
    "check_regrasp",
    "check_move",
    "grasp_graph",
    "sample_grasps",
    "version",
]


def _encode(value):
    # A Fraction as its exact text, which the oracle reads exactly.
    if isinstance(value, Fraction):
        return f"{value.numerator}/{value.denominator}"
    raise TypeError(f"{type(value).__name__} is not a JSON value or a Fraction")


def _dumps(value):
    return json.dumps(value, default=_encode, allow_nan=True)


def check(query, backend="exact", overlap=0.95, sd=0.1):
    """The answer to one query (a dict with the fields of a ``check`` line)."""
    return json.loads(_regrasp.answer(_dumps(query), backend, overlap, sd))


def explain(query, backend="exact", overlap=0.95):
    """What a verdict rests on (``regrasp explain``): one state's quantities, in double and, with
    the exact backend, as certified enclosures. A regrasp query needs ``"t"`` (and ``"stage"``
    for a sequential regrasp in an ``"order"``)."""
    return json.loads(_regrasp.explain(_dumps(query), backend, overlap))


def check_grasp(polygon, radius, grasp, backend="exact", overlap=0.95):
    """A static grasp: four parameters in [0, 1), or exact contacts
    ``{"edge": i, "lambda": l}`` / ``{"vertex": j, "direction": [dx, dy]}``."""
    return check({"query": "grasp", "polygon": polygon, "radius": radius, "grasp": list(grasp)}, backend, overlap)


def check_regrasp(polygon, radius, start, goal, method="parallel", order=None, mapping="given",
                  interpolation="shortest", environment=None, placement=None, backend="exact", overlap=0.95,
                  sd=0.1):
    """A regrasp from grasp ``start`` to grasp ``goal`` (the query's ``from`` and ``to``):
    ``method`` "parallel" or "sequential" (all 24 orders, or the one ``order``), among obstacles
    when ``environment`` and ``placement`` are given."""
    query = {"query": "regrasp", "polygon": polygon, "radius": radius, "method": method, "from": list(start),
             "to": list(goal), "mapping": mapping, "interpolation": interpolation}
    if order is not None:
        query["order"] = list(order)
    if environment is not None:
        query["environment"] = environment
    if placement is not None:
        query["placement"] = list(placement)
    return check(query, backend, overlap, sd)


def check_move(polygon, radius, grasp, start, goal, environment, rotation="direct", backend="exact", overlap=0.95,
               sd=0.1):
    """Whether the body, fingers at ``grasp``, moves from placement ``start`` to ``goal``
    (``[x, y, theta]``) among ``environment`` without a collision."""
    query = {"query": "move", "polygon": polygon, "radius": radius, "grasp": list(grasp), "from": list(start),
             "to": list(goal), "environment": environment, "rotation": rotation}
    return check(query, backend, overlap, sd)


def grasp_graph(polygon, radius, grasps=50, seed=1, backend="exact", overlap=0.95, threads=1, mapping="thesis",
                interpolation="shortest"):
    """A grasp graph over ``grasps`` seeded random valid grasps (``regrasp graph --json
    --full``): the statistics, ``grasp_list`` (each grasp's parameters and their exact texts) and
    ``edge_list`` (each pair joined by either method, with its mappings and valid orders). The
    same seed gives the same graph whatever ``threads``."""
    return json.loads(_regrasp.grasp_graph(_dumps(polygon), _dumps(radius), grasps, seed, backend, overlap, threads,
                                           mapping, interpolation))


def sample_grasps(polygon, radius, count, seed=1, backend="exact", overlap=0.95):
    """``count`` valid grasps drawn from the seed as ``regrasp graph`` draws them (four sorted
    uniform parameters, kept when ``backend`` says valid), as lists of four floats."""
    return json.loads(_regrasp.sample_grasps(_dumps(polygon), _dumps(radius), count, seed, backend, overlap))


def version():
    """The program's version text (as ``regrasp --version`` prints it)."""
    return _regrasp.version()

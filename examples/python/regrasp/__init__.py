"""regrasp: an exact oracle for grasps and regrasps of a polygon by four disc fingers, and for
the body's motions among obstacles.

The functions mirror ``regrasp check`` (docs/cli.md): a query is the JSON object a ``check`` line
holds, given as a dict, and its answer the dict of the answer line, field for field (typed as the
TypedDicts of the package's stubs: :class:`GraspAnswer`, :class:`RegraspAnswer`,
:class:`MoveAnswer`, ...). Numbers may be Python floats (taken exactly), ints,
:class:`fractions.Fraction`, exact strings such as ``"1/3"`` or numpy scalars and arrays.

Errors derive from :class:`Error`: :class:`InputError` (also a ``ValueError``) for a query the
oracle refuses, with the message ``check`` writes, :class:`InputTypeError` (an ``InputError`` and
a ``TypeError``) for a value that is not JSON, and :class:`InternalError` (also a
``RuntimeError``) for a bug. Out of memory is ``MemoryError``, Ctrl-C ``KeyboardInterrupt``.

>>> import regrasp
>>> regrasp.check_grasp("P1", {"factor": 25}, [0.1, 0.35, 0.55, 0.8])["verdict"]
'valid'

See docs/python.md for the whole interface and :mod:`regrasp.strategies` for Hypothesis
strategies that draw polygons, grasps and regrasps.
"""

import json as _json
import math as _math
import numbers as _numbers
from fractions import Fraction as _Fraction

from . import _regrasp
from ._regrasp import Error, InputError, InternalError, __version__
from .answers import *  # noqa: F403 (the names of answers.__all__)
from .answers import __all__ as _answer_types

for _exception in (Error, InputError, InternalError):
    _exception.__module__ = __name__
del _exception


class InputTypeError(InputError, TypeError):
    """A value in a query that is not JSON, a number or a Fraction (an object, a set, bytes)."""


__all__ = [
    "Error",
    "InputError",
    "InputTypeError",
    "InternalError",
    "__version__",
    "check",
    "check_many",
    "explain",
    "check_grasp",
    "check_regrasp",
    "check_move",
    "grasp_graph",
    "sample_grasps",
    "version",
    "set_cache_bytes",
    "cache_info",
    *_answer_types,
]


def _plain(value, where):
    # The query as JSON's own types: a Fraction as its exact text (read exactly), numpy scalars
    # and arrays (or anything registered as a number, or with .tolist()) as Python's, and NaN or
    # an infinity refused here, naming the field, rather than as a JSON parse error.
    if isinstance(value, (str, bool)) or value is None:
        return value
    if isinstance(value, _Fraction):
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, _numbers.Integral):
        return int(value)
    if isinstance(value, _numbers.Real):
        number = float(value)
        if not _math.isfinite(number):
            raise InputError(f"{where or 'the query'}: {number} is not a finite number")
        return number
    if isinstance(value, dict):
        return {key: _plain(item, f"{where}.{key}" if where else str(key)) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(item, f"{where}[{k}]") for k, item in enumerate(value)]
    if hasattr(value, "tolist") and hasattr(value, "shape"):
        return _plain(value.tolist(), where)
    raise InputTypeError(f"{where or 'the query'}: {type(value).__name__} is not a JSON value, a number or a Fraction")


def _dumps(value, where=""):
    # A query of JSON's own types goes as it is (its walk by _plain cost most of a call's time in
    # Python); anything json refuses — a Fraction, numpy values, NaN or an infinity, another type —
    # takes the walk, which converts it or names the field at fault.
    try:
        return _json.dumps(value, allow_nan=False)
    except (TypeError, ValueError):
        return _json.dumps(_plain(value, where), allow_nan=False)


def check(query, backend="exact", overlap=0.95, sd=0.1):
    """The answer to one query (a dict with the fields of a ``check`` line)."""
    # A query of plain Python values goes to the oracle as objects; one holding numpy values,
    # Fractions or anything the module declines goes as the JSON text json.dumps makes of it.
    answer = _regrasp.answer_object(query, backend, overlap, sd)
    if answer is None:
        answer = _json.loads(_regrasp.answer(_dumps(query), backend, overlap, sd))
    return answer


def check_many(queries, backend="exact", overlap=0.95, sd=0.1):
    """The answers to a list of queries, in order, as ``[check(q) for q in queries]`` gives them
    but without a Python call between them: a query the oracle refuses raises
    :class:`InputError` naming its index (``"queries[3]: ..."``), and nothing is returned."""
    queries = list(queries)
    answers = []
    while len(answers) < len(queries):
        answers.extend(_regrasp.answer_many(queries, len(answers), backend, overlap, sd))
        if len(answers) < len(queries):  # not plain: the JSON text
            k = len(answers)
            try:
                answers.append(check(queries[k], backend, overlap, sd))
            except InputError as e:
                raise type(e)(f"queries[{k}]: {e}") from e
    return answers


def explain(query, backend="exact", overlap=0.95):
    """What a verdict rests on (``regrasp explain``): one state's quantities, in double and, with
    the exact backend, as certified enclosures. A regrasp query gives ``"t"`` (and ``"stage"``
    for a sequential regrasp in an ``"order"``); without it, an invalid regrasp is explained at
    its witness's instant (a conformance scorecard's line as it is), a valid one refused."""
    answer = _regrasp.explain_object(query, backend, overlap)
    if answer is None:
        answer = _json.loads(_regrasp.explain(_dumps(query), backend, overlap))
    return answer


def check_grasp(polygon, radius, grasp, backend="exact", overlap=0.95, quality=False):
    """A static grasp: four parameters in [0, 1), or exact contacts
    ``{"edge": i, "lambda": l}`` / ``{"vertex": j, "direction": [dx, dy]}``. With ``quality``
    the answer's ``"quality"`` holds the grasp's certified Ferrari-Canny epsilon (exact backend)."""
    query = {"query": "grasp", "polygon": polygon, "radius": radius, "grasp": list(grasp)}
    if quality:
        query["quality"] = True
    return check(query, backend, overlap)


def check_regrasp(polygon, radius, start, goal, method="parallel", order=None, mapping="given",
                  interpolation="shortest", environment=None, placement=None, backend="exact", overlap=0.95,
                  sd=0.1, quality=False):
    """A regrasp from grasp ``start`` to grasp ``goal`` (the query's ``from`` and ``to``):
    ``method`` "parallel" or "sequential" (all 24 orders, or the one ``order``), among obstacles
    when ``environment`` and ``placement`` are given. With ``quality`` the answer's ``"quality"``
    holds the least certified epsilon over the motion and an instant where it is reached."""
    query = {"query": "regrasp", "polygon": polygon, "radius": radius, "method": method, "from": list(start),
             "to": list(goal), "mapping": mapping, "interpolation": interpolation}
    if order is not None:
        query["order"] = list(order)
    if environment is not None:
        query["environment"] = environment
    if placement is not None:
        query["placement"] = list(placement)
    if quality:
        query["quality"] = True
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
    return _json.loads(_regrasp.grasp_graph(_dumps(polygon, "polygon"), _dumps(radius, "radius"), grasps, seed, backend,
                                           overlap, threads, mapping, interpolation))


def sample_grasps(polygon, radius, count, seed=1, backend="exact", overlap=0.95):
    """``count`` valid grasps drawn from the seed as ``regrasp graph`` draws them (four sorted
    uniform parameters, kept when ``backend`` says valid), as lists of four floats."""
    return _json.loads(_regrasp.sample_grasps(_dumps(polygon, "polygon"), _dumps(radius, "radius"), count, seed, backend,
                                             overlap))


def version():
    """The program's version text (as ``regrasp --version`` prints it: ``__version__`` and the
    commit it was built from)."""
    return _regrasp.version()


def set_cache_bytes(limit):
    """Bounds the memory the module keeps between calls: the checkers of the problems met, for
    each (backend, overlap, sd) asked, least recently used dropped first (default 1 GiB, as
    ``regrasp check --cache-bytes``). Setting it drops everything kept."""
    _regrasp.set_cache_bytes(int(limit))


def cache_info():
    """What the module keeps between calls: ``{"bytes": held, "limit": limit}`` (approximate: the
    heap's growth while each problem's checker was built and first used)."""
    held, limit = _regrasp.cache_bytes()
    return {"bytes": held, "limit": limit}

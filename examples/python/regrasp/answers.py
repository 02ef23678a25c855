"""The types of the answers and arguments (docs/python.md, "Types"), importable at run time as
``regrasp.GraspAnswer`` and so on. Each answer TypedDict is one answer object of
docs/schema/answer.schema.json or explain.schema.json, field for field, the fields a schema does
not require NotRequired (tests/python/test_types.py compares them with the schemas)."""

import sys
from fractions import Fraction
from typing import Any, Literal, Mapping, Protocol, Sequence, SupportsFloat, TypedDict, Union

if sys.version_info >= (3, 11):
    from typing import NotRequired
else:
    from typing_extensions import NotRequired

__all__ = [
    "Number",
    "RadiusFactor",
    "Polygon",
    "Radius",
    "Grasp",
    "Placement",
    "Environment",
    "Query",
    "Backend",
    "Verdict",
    "Order",
    "GraspDegenerate",
    "GraspQuality",
    "MotionQuality",
    "GraspAnswer",
    "SignChange",
    "RootOf",
    "RegraspWitness",
    "CertificateStage",
    "RegraspCertificate",
    "RegraspDegenerate",
    "CollisionWitness",
    "CollisionCertificate",
    "MotionDegenerate",
    "OrderCollision",
    "Collision",
    "RegraspAnswer",
    "MoveAnswer",
    "Answer",
    "Quantity",
    "Vector",
    "Contact",
    "ExplainedFinger",
    "Margin",
    "MappingCandidate",
    "ExplainedMapping",
    "TouchAt",
    "FailingInterval",
    "Explanation",
    "CacheInfo",
]


class _ArrayLike(Protocol):
    """A numpy array, or anything with .tolist() and .shape."""

    @property
    def shape(self) -> tuple[int, ...]:
        ...

    def tolist(self) -> Any:
        ...


# A number: a float (taken exactly), an int, a Fraction, an exact text ("1/3", "0.1") or a numpy
# scalar.
Number = Union[int, float, Fraction, str, SupportsFloat]


class RadiusFactor(TypedDict):
    """r = d_P / factor, d_P the polygon's diameter."""

    factor: Number


# A built-in name ("P1"-"P4", "L", "U", "star", "comb"), a vertex list or {"vertices": [...]}.
Polygon = Union[str, Sequence[Sequence[Number]], Mapping[str, Any], _ArrayLike]


Radius = Union[Number, RadiusFactor]


# Four parameters in [0, 1), or exact contacts {"edge": i, "lambda": l} / {"vertex": j,
# "direction": [dx, dy]}.
Grasp = Union[Sequence[Union[Number, Mapping[str, Any]]], _ArrayLike]


# x, y, theta (radians).
Placement = Union[Sequence[Number], _ArrayLike]


# A built-in name ("open", "cluttered", "narrow_passage", "slot") or {"bounds": ..., "obstacles": ...}.
Environment = Union[str, Mapping[str, Any]]


Query = Mapping[str, Any]


Backend = Literal["exact", "sampled"]


Verdict = Literal["valid", "invalid", "degenerate"]


# A permutation of the fingers 0-3.
Order = list[int]


class GraspDegenerate(TypedDict):
    condition: str  # the sign that stayed unsettled
    precision: int  # the last precision tried, in bits
    enclosure: str  # its last enclosure, containing 0
    zero_nearby: NotRequired[dict[str, Any] | None]


class GraspQuality(TypedDict):
    """A grasp's certified Ferrari-Canny epsilon (docs/model.md section 15)."""

    epsilon: float  # the middle of the bounds
    lower: float  # certified: lower <= epsilon of the grasp <= upper (0 without form closure)
    upper: float
    precision: int  # bits of the enclosures


class MotionQuality(TypedDict):
    """A regrasp's least epsilon over its motion (docs/model.md section 15)."""

    epsilon_min: float  # the middle of the bounds
    lower: float  # certified: lower <= the least epsilon of any state <= the state's at (stage, t) <= upper
    upper: float
    stage: int  # where the upper bound is reached
    t: float
    t_exact: str
    order: NotRequired[Order]  # a sequential regrasp's order
    form_closure_lost: bool  # the witness shows a loss of form closure: 0 at the witness's instant
    converged: bool  # upper - lower within 1e-9 of upper
    enclosures: int  # t-ranges and instants enclosed


class GraspAnswer(TypedDict):
    id: str | None  # the query's "id", or None
    backend: Backend
    verdict: Verdict
    form_closure: bool | None  # None when degenerate
    feasible: bool | None  # no two fingers' discs overlap; None when degenerate
    failing_cofactor: NotRequired[int]  # an invalid grasp's cofactor of the wrong sign
    overlapping_fingers: NotRequired[list[int]]  # two fingers whose discs overlap
    degenerate: NotRequired[GraspDegenerate]
    contacts: NotRequired[list[int]]  # each finger's number of contacts, when one is at a notch
    separating_pair: NotRequired[list[int]]  # two wrenches with every wrench on one side
    quality: NotRequired[GraspQuality]  # asked for with quality=True (exact backend)


class SignChange(TypedDict):
    t_exact: str  # an exact instant at which the sign is already wrong
    sign: int  # -1 or 1: the sign there
    enclosure: str
    precision: int


class RootOf(TypedDict):
    polynomial: list[str]  # exact coefficients, lowest degree first, in the stage's t
    interval: list[str]  # (lo, hi]: the polynomial's one zero in it is the instant


class RegraspWitness(TypedDict):
    stage: int  # 0-3: the stage of a sequential regrasp (0 for a parallel one)
    t: float  # the failing instant in the stage, as a double
    t_exact: str  # the same, exactly
    reason: Literal["form_closure", "finger_overlap"]
    cofactor: NotRequired[int]
    fingers: NotRequired[list[int]]  # the two fingers that overlap
    order: NotRequired[Order]
    enclosure: NotRequired[str]
    precision: NotRequired[int]
    sign_change: NotRequired[SignChange]
    root_of: NotRequired[RootOf]  # an irrational instant
    contacts: NotRequired[list[int]]
    separating_pair: NotRequired[list[int]]


class CertificateStage(TypedDict):
    stage: int
    cofactor_sign: int  # -1 or 1 (0 only on an across_notch part)
    across_notch: NotRequired[bool]
    distances: str  # "above 2r"
    precision: int
    ranges: list[list[str]]  # exact [lo, hi] ranges of t the sign is certified on


class RegraspCertificate(TypedDict):
    stages: list[CertificateStage]
    order: NotRequired[Order]


class RegraspDegenerate(TypedDict):
    stage: int
    t_range: list[str]  # the exact range of t left unsettled
    condition: str
    precision: int
    enclosure: str
    order: NotRequired[Order]
    zero_nearby: dict[str, Any] | None


class CollisionWitness(TypedDict):
    t: float  # the motion's instant of a collision
    reason: Literal["collision"]
    part: Literal["polygon", "finger"]
    finger: NotRequired[int]
    obstacle: int | Literal["bounds"]
    stage: NotRequired[int]
    stage_t: NotRequired[float]
    first_contact: NotRequired[list[float]]  # an interval of t holding the first contact
    t_exact: NotRequired[str]
    sample: NotRequired[int]  # the sampled backend: the colliding sample


class CollisionCertificate(TypedDict):
    checks: int
    least_clearance: float
    clearances: list[list[float]]
    swept: NotRequired[list[list[float]]]
    reach: NotRequired[float]
    out_of_reach: NotRequired[int]
    separations: NotRequired[list[list[float]]]


class MotionDegenerate(TypedDict):
    open: list[float]  # the range of t left unsettled
    reason: str


class OrderCollision(TypedDict):
    verdict: Verdict
    order: Order
    sd: NotRequired[float]
    witness: NotRequired[CollisionWitness]
    certificate: NotRequired[CollisionCertificate]
    degenerate: NotRequired[MotionDegenerate]


class Collision(TypedDict):
    """A regrasp's collision answer among obstacles: the motion's fields, or "orders" (one per
    valid order of a sequential regrasp)."""

    verdict: NotRequired[Verdict]
    sd: NotRequired[float]
    witness: NotRequired[CollisionWitness]
    certificate: NotRequired[CollisionCertificate]
    degenerate: NotRequired[MotionDegenerate]
    orders: NotRequired[list[OrderCollision]]


class RegraspAnswer(TypedDict):
    id: str | None
    backend: Backend
    verdict: Verdict
    method: Literal["parallel", "sequential"]
    mapping: Order  # the finger mapping used
    order: NotRequired[Order]
    valid_orders: NotRequired[list[Order]]
    witness: NotRequired[RegraspWitness]
    certificate: NotRequired[RegraspCertificate]
    degenerate: NotRequired[RegraspDegenerate]
    collision: NotRequired[Collision]
    sd: NotRequired[float]
    quality: NotRequired[MotionQuality]  # asked for with quality=True (exact backend)


class MoveAnswer(TypedDict):
    id: str | None
    backend: Backend
    verdict: Verdict
    sd: NotRequired[float]
    witness: NotRequired[CollisionWitness]
    certificate: NotRequired[CollisionCertificate]
    degenerate: NotRequired[MotionDegenerate]


Answer = Union[GraspAnswer, RegraspAnswer, MoveAnswer]


class Quantity(TypedDict):
    value: float
    enclosure: NotRequired[str]  # the exact backend's certified enclosure


class Vector(TypedDict):
    value: list[float]
    enclosure: NotRequired[list[str]]


class Contact(TypedDict):
    feature: str  # "edge i" or "arc j"
    contact: Vector
    normal: Vector
    wrench: list[float]


class ExplainedFinger(TypedDict):
    finger: int
    feature: str
    parameter: NotRequired[float]
    contact: Vector
    normal: Vector
    centre: Vector
    wrench: list[float]
    contacts: NotRequired[list[Contact]]


class Margin(TypedDict):
    fingers: list[int]
    value: float  # |c_i - c_j| - 2r
    enclosure: NotRequired[str]


class MappingCandidate(TypedDict):
    mapping: Order
    largest: float
    sum: float
    keeps_cyclic_order: bool


class ExplainedMapping(TypedDict):
    rule: Literal["given", "thesis"]
    chosen: Order
    candidates: NotRequired[list[MappingCandidate]]


class TouchAt(TypedDict):
    polynomial: list[str]
    interval: list[str]


class FailingInterval(TypedDict):
    stage: int
    holds: NotRequired[list[str | None]]
    fails: NotRequired[list[str]]
    holds_t: NotRequired[list[float | None]]
    fails_t: NotRequired[list[float]]
    zero_between: NotRequired[list[str]]
    touch_at: NotRequired[TouchAt]


class Explanation(TypedDict):
    id: str | None
    backend: Backend
    query: Literal["grasp", "regrasp"]
    radius: Quantity
    L: Quantity
    precision: NotRequired[int]
    fingers: list[ExplainedFinger]
    cofactors: list[Quantity]
    margins: list[Margin]
    method: NotRequired[Literal["parallel", "sequential"]]
    order: NotRequired[Order]
    stage: NotRequired[int]
    t: NotRequired[str]
    mapping: NotRequired[ExplainedMapping]
    quality: NotRequired[GraspQuality]  # the state's epsilon (exact backend)
    answer: dict[str, Any]  # the query's answer as `check` gives it
    failing_interval: NotRequired[FailingInterval]


class CacheInfo(TypedDict):
    bytes: int
    limit: int

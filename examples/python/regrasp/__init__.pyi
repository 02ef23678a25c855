# The types of the regrasp package's functions (docs/python.md, "Types"); the answers' and
# arguments' types are regrasp.answers's, at run time too.
from typing import Any, Iterable, Literal, Sequence

__version__: str

class Error(Exception):
    """The base of the module's own exceptions."""

class InputError(Error, ValueError):
    """A query the oracle refuses, with the message `regrasp check` writes after `line N: `."""

class InputTypeError(InputError, TypeError):
    """A value in a query that is not JSON, a number or a Fraction."""

class InternalError(Error, RuntimeError):
    """A bug (the program's exit status 3): please report it."""

from .answers import (
    Number as Number,
    RadiusFactor as RadiusFactor,
    Polygon as Polygon,
    Radius as Radius,
    Grasp as Grasp,
    Placement as Placement,
    Environment as Environment,
    Query as Query,
    Backend as Backend,
    Verdict as Verdict,
    Order as Order,
    GraspDegenerate as GraspDegenerate,
    GraspQuality as GraspQuality,
    MotionQuality as MotionQuality,
    GraspAnswer as GraspAnswer,
    SignChange as SignChange,
    RootOf as RootOf,
    RegraspWitness as RegraspWitness,
    CertificateStage as CertificateStage,
    RegraspCertificate as RegraspCertificate,
    RegraspDegenerate as RegraspDegenerate,
    CollisionWitness as CollisionWitness,
    CollisionCertificate as CollisionCertificate,
    MotionDegenerate as MotionDegenerate,
    OrderCollision as OrderCollision,
    Collision as Collision,
    RegraspAnswer as RegraspAnswer,
    MoveAnswer as MoveAnswer,
    Answer as Answer,
    Quantity as Quantity,
    Vector as Vector,
    Contact as Contact,
    ExplainedFinger as ExplainedFinger,
    Margin as Margin,
    MappingCandidate as MappingCandidate,
    ExplainedMapping as ExplainedMapping,
    TouchAt as TouchAt,
    FailingInterval as FailingInterval,
    Explanation as Explanation,
    CacheInfo as CacheInfo,
)

def check(query: Query, backend: Backend = ..., overlap: float = ..., sd: float = ...) -> Answer: ...
def check_many(
    queries: Iterable[Query], backend: Backend = ..., overlap: float = ..., sd: float = ...
) -> list[Answer]: ...
def explain(query: Query, backend: Backend = ..., overlap: float = ...) -> Explanation: ...
def check_grasp(
    polygon: Polygon, radius: Radius, grasp: Grasp, backend: Backend = ..., overlap: float = ..., quality: bool = ...
) -> GraspAnswer: ...
def check_regrasp(
    polygon: Polygon,
    radius: Radius,
    start: Grasp,
    goal: Grasp,
    method: Literal["parallel", "sequential"] = ...,
    order: Sequence[int] | None = ...,
    mapping: Literal["given", "thesis"] = ...,
    interpolation: Literal["shortest", "direct"] = ...,
    environment: Environment | None = ...,
    placement: Placement | None = ...,
    backend: Backend = ...,
    overlap: float = ...,
    sd: float = ...,
    quality: bool = ...,
) -> RegraspAnswer: ...
def check_move(
    polygon: Polygon,
    radius: Radius,
    grasp: Grasp,
    start: Placement,
    goal: Placement,
    environment: Environment,
    rotation: Literal["direct", "shortest"] = ...,
    backend: Backend = ...,
    overlap: float = ...,
    sd: float = ...,
) -> MoveAnswer: ...
def grasp_graph(
    polygon: Polygon,
    radius: Radius,
    grasps: int = ...,
    seed: int = ...,
    backend: Backend = ...,
    overlap: float = ...,
    threads: int = ...,
    mapping: Literal["given", "thesis"] = ...,
    interpolation: Literal["shortest", "direct"] = ...,
) -> dict[str, Any]: ...
def sample_grasps(
    polygon: Polygon, radius: Radius, count: int, seed: int = ..., backend: Backend = ..., overlap: float = ...
) -> list[list[float]]: ...
def version() -> str: ...
def set_cache_bytes(limit: int) -> None: ...
def cache_info() -> CacheInfo: ...

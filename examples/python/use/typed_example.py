"""The package used with its types (docs/python.md, "Types"): `python3 -m mypy --strict` checks
this file against the stubs (tests/python/test_packaging.py runs both)."""

import regrasp

RECTANGLE = [[0, 0], [4, 0], [4, 2], [0, 2]]


def form_closure_at_start(grasp: list[float]) -> bool:
    answer: regrasp.GraspAnswer = regrasp.check_grasp("P1", {"factor": 25}, grasp)
    return answer["verdict"] == "valid" and answer["form_closure"] is True


def first_failure(start: list[float], goal: list[float]) -> str:
    """Where a parallel regrasp of P1 fails, or why it holds."""
    answer = regrasp.check_regrasp("P1", {"factor": 25}, start, goal)
    if answer["verdict"] == "invalid" and "witness" in answer:
        witness = answer["witness"]
        return f"{witness['reason']} at t = {witness['t_exact']}"
    if "certificate" in answer:
        return f"{len(answer['certificate']['stages'])} certified stage(s)"
    return answer["verdict"]


def collides(x: float) -> bool:
    answer = regrasp.check_move(RECTANGLE, "1/10", [0.1, 0.35, 0.6, 0.85], [x, 1, 0], [x + 1, 1, 0], "open")
    return answer["verdict"] == "invalid"


def refused() -> str:
    try:
        regrasp.check_grasp("P1", {"factor": 25}, [0.1, 0.2, 0.3])
    except regrasp.InputError as e:
        return str(e)
    return ""


if __name__ == "__main__":
    print(regrasp.__version__, form_closure_at_start([0.1, 0.35, 0.55, 0.8]))
    print(first_failure([0.1, 0.3, 0.55, 0.8], [0.15, 0.35, 0.6, 0.85]))
    print(collides(20), refused())

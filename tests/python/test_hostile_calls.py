"""The module's calls given what a careless or hostile script gives them (issue: hardening round
two): NaN where an oracle is keyed, NaN and numpy values in a query, memory bounded in bytes and
running out of it, and Ctrl-C during a long decision. Children run in a subprocess of their own
where the process's limits or signals are at stake."""

import os
import subprocess
import sys
import textwrap

import pytest

import regrasp

GRASP = {"query": "grasp", "polygon": "P1", "radius": {"factor": 25}, "grasp": [0.1, 0.35, 0.55, 0.8]}


def run_child(code, timeout=120):
    # The child imports the same package as this test (PYTHONPATH as given to pytest).
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                          timeout=timeout, env=dict(os.environ), check=False)


def test_nan_overlap_and_sd_are_refused_once_an_oracle_exists():
    regrasp.check(GRASP, backend="sampled", overlap=0.5)
    regrasp.check(GRASP, sd=0.2)
    with pytest.raises(regrasp.InputError, match="overlap: must be in"):
        regrasp.check(GRASP, backend="sampled", overlap=float("nan"))
    with pytest.raises(regrasp.InputError, match="sd: the sample distance"):
        regrasp.check(GRASP, sd=float("nan"))
    with pytest.raises(regrasp.InputError, match="sd: the sample distance"):
        regrasp.check(GRASP, sd=float("inf"))


def test_nan_in_a_query_names_its_field():
    with pytest.raises(regrasp.InputError, match=r"^grasp\[2\]: nan is not a finite number$"):
        regrasp.check({**GRASP, "grasp": [0.1, 0.35, float("nan"), 0.8]})
    with pytest.raises(regrasp.InputError, match=r"^radius: inf is not a finite number$"):
        regrasp.check_grasp("P1", float("inf"), [0.1, 0.35, 0.55, 0.8])


def test_numpy_scalars_and_arrays_are_numbers():
    numpy = pytest.importorskip("numpy")
    plain = regrasp.check(GRASP)
    given = regrasp.check({**GRASP, "grasp": numpy.array([0.1, 0.35, 0.55, 0.8]),
                           "radius": {"factor": numpy.int64(25)}})
    assert given == plain
    vertices = numpy.array([[0, 0], [20, 0], [19, 4], [16, 7.5], [11, 10], [6, 9.5], [2, 6.5]])
    from_array = regrasp.check_grasp(vertices, {"factor": 25}, [numpy.float32(0.5), numpy.float64(0.35),
                                                                 0.55, 0.8])
    from_lists = regrasp.check_grasp(vertices.tolist(), {"factor": 25}, [float(numpy.float32(0.5)), 0.35, 0.55, 0.8])
    assert from_array == from_lists
    with pytest.raises(regrasp.InputError, match="not a finite number"):
        regrasp.check({**GRASP, "grasp": numpy.array([0.1, numpy.nan, 0.55, 0.8])})


def test_a_hundred_overlaps_are_kept_within_the_byte_limit():
    regrasp.set_cache_bytes(1 << 20)
    try:
        for k in range(100):
            regrasp.check(GRASP, backend="sampled", overlap=k / 100)
            info = regrasp.cache_info()
            assert info["limit"] == 1 << 20
            assert info["bytes"] <= info["limit"]
        regrasp.set_cache_bytes(0)
        regrasp.check(GRASP)
        assert regrasp.cache_info()["bytes"] == 0
    finally:
        regrasp.set_cache_bytes(1 << 30)
    with pytest.raises(regrasp.InputError, match="cache_bytes: must be at least 0"):
        regrasp.set_cache_bytes(-1)


def test_running_out_of_memory_is_a_memory_error_and_the_interpreter_goes_on():
    child = run_child("""
        import json, resource, regrasp
        from regrasp import _regrasp
        # A polygon of 3*10^5 vertices: its parse and checker need far more than 32 MiB more.
        n = 300000
        text = json.dumps({"query": "grasp", "polygon": [[k, k * k] for k in range(n)], "radius": 1,
                           "grasp": [0.1, 0.35, 0.55, 0.8]})
        with open("/proc/self/statm") as f:
            pages = int(f.read().split()[0])
        limit = pages * resource.getpagesize() + (32 << 20)
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
        try:
            _regrasp.answer(text, "exact", 0.95, 0.1)
            print("answered")
        except MemoryError:
            print("memory error")
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
        print(regrasp.check({"query": "grasp", "polygon": "P1", "radius": {"factor": 25},
                             "grasp": [0.1, 0.35, 0.55, 0.8]})["verdict"])
    """)
    assert child.returncode == 0, child.stderr
    assert child.stdout.split() == ["memory", "error", "valid"], child.stdout


def test_ctrl_c_interrupts_a_long_decision():
    # A sampled sequential regrasp of 96 stages of 4.6*10^8 samples each (minutes), interrupted
    # by a SIGINT 0.3 s in: the call raises KeyboardInterrupt from inside the decision. Were the
    # signal seen only after the call, the child would run for minutes and time out here.
    child = run_child("""
        import signal, regrasp
        signal.setitimer(signal.ITIMER_REAL, 0.3)
        signal.signal(signal.SIGALRM, lambda *_: signal.raise_signal(signal.SIGINT))
        try:
            regrasp.check_regrasp("P1", {"factor": 2e7}, [0.03, 0.30, 0.52, 0.74], [0.05, 0.32, 0.55, 0.76],
                                  method="sequential", backend="sampled", overlap=0.999)
            print("answered")
        except KeyboardInterrupt:
            print("interrupted")
        print(regrasp.check({"query": "grasp", "polygon": "P1", "radius": {"factor": 25},
                             "grasp": [0.1, 0.35, 0.55, 0.8]})["verdict"])
    """, timeout=60)
    assert child.returncode == 0, child.stderr
    assert child.stdout.split() == ["interrupted", "valid"], child.stdout


def test_strategies_refuse_what_the_oracle_would_refuse_when_made():
    from regrasp.strategies import radii, regrasps
    with pytest.raises(regrasp.InputError, match="radii: need 1 <= min_factor"):
        radii(min_factor=0)
    with pytest.raises(regrasp.InputError, match="radii: need 1 <= min_factor"):
        radii(min_factor=30, max_factor=20)
    with pytest.raises(regrasp.InputError, match='method "diagonal" is not a method'):
        regrasps(method="diagonal")
    with pytest.raises(regrasp.InputError, match='mapping "nearest" is not a mapping rule'):
        regrasps(mapping="nearest")

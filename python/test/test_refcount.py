"""Reference counting: 10 000 calls through the module neither leak Python objects nor memory.
Measured with tracemalloc (Python allocations) and the resident set size (C++ allocations as
well); the figures are written to MPCB_TEST_OUT/refcount.txt."""
import gc
import sys
import tracemalloc

import numpy as np
import pytest

import mpcbuilder as mb
from conftest import env_path

CALLS = 10_000
# A short horizon: what is measured is the binding, not the solver (10 000 calls stay seconds).
SHORT = mb.Configuration(set=["horizon.steps=20"])


def rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def one_round(problem, solver, x0, k):
    report = solver.update(0.01 * k, x0)
    U, z, states = solver.U, solver.trajectory, solver.states
    p = problem.parameters
    p[0] = p[0]
    _ = (report.residual, report.status, U[0, 0], z.shape, states[0, 0], problem.blocks,
         problem.inequality_labels, solver.input, solver.inputs())


def builder_round(builder, obs, task):
    r = builder.step(obs, task)
    _ = (r.trajectory[0, 0], r.predicted("ego")[1, 0], r.blocks, r.set_summary)


def measure(body, calls):
    for _ in range(200):  # warm-up: caches, allocator pools, first-call set-ups
        body()
    gc.collect()
    tracemalloc.start()
    before_py, before_rss = tracemalloc.take_snapshot(), rss_bytes()
    for _ in range(calls):
        body()
    gc.collect()
    after_py, after_rss = tracemalloc.take_snapshot(), rss_bytes()
    tracemalloc.stop()
    grown = sum(s.size_diff for s in after_py.compare_to(before_py, "filename"))
    return grown, after_rss - before_rss


@pytest.fixture(autouse=True, scope="module")
def fresh_report():
    (env_path("MPCB_TEST_OUT") / "refcount.txt").unlink(missing_ok=True)


def report(line: str) -> None:
    out = env_path("MPCB_TEST_OUT")
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "refcount.txt", "a") as f:
        f.write(line + "\n")


def test_no_leak_over_ten_thousand_solver_calls():
    problem = mb.compose(mb.kbm + mb.lk + mb.cs(v_ref=10.0) + mb.pv(0), config=SHORT)
    x0 = problem.state({"ego.v": 8.0, "pv/0.x": 25.0, "pv/0.vx": 6.0})
    solver = mb.Solver(problem, config=SHORT)
    solver.initialize(0.0, x0)
    refs = (sys.getrefcount(problem), sys.getrefcount(solver))
    k = iter(range(10**9))
    py_bytes, rss = measure(lambda: one_round(problem, solver, x0, next(k)), CALLS)
    report(f"solver: {CALLS} rounds (update + 9 reads each): tracemalloc {py_bytes:+d} B, RSS {rss:+d} B")
    assert (sys.getrefcount(problem), sys.getrefcount(solver)) == refs
    assert py_bytes < 32 * 1024, f"Python allocations grew by {py_bytes} B"
    assert rss < 2 * 1024 * 1024, f"resident memory grew by {rss} B"


def test_no_leak_over_ten_thousand_builder_steps():
    builder = mb.MpcBuilder(SHORT)
    obs = mb.Observation(ego=mb.EgoObservation(v=8.0),
                         agents=[mb.AgentObservation(id=2, s=25.0, vs=6.0)])
    task = mb.TaskCommand(v_ref=10.0)
    refs = (sys.getrefcount(builder), sys.getrefcount(obs), sys.getrefcount(task))
    py_bytes, rss = measure(lambda: builder_round(builder, obs, task), CALLS)
    report(f"builder: {CALLS} steps (+ 4 reads each): tracemalloc {py_bytes:+d} B, RSS {rss:+d} B")
    assert (sys.getrefcount(builder), sys.getrefcount(obs), sys.getrefcount(task)) == refs
    assert py_bytes < 32 * 1024, f"Python allocations grew by {py_bytes} B"
    assert rss < 2 * 1024 * 1024, f"resident memory grew by {rss} B"


def test_the_measure_sees_a_leak():
    """The same measure on a body that keeps one small array per call must fail the bounds."""
    kept = []
    py_bytes, _ = measure(lambda: kept.append(np.zeros(4)), CALLS)
    assert py_bytes > 32 * 1024

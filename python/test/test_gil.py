"""The GIL is released during a solve: a second Python thread makes progress while the main
thread is inside one long C++ call, and a second call into the same solver is refused."""
import threading
import time

import pytest

import mpcbuilder as mb


class Ticker(threading.Thread):
    """Pure-Python work (it needs the GIL): records the time every 1000 iterations."""

    def __init__(self) -> None:
        super().__init__(daemon=True)
        self.stamps = []
        self.stop = False

    def run(self) -> None:
        n = 0
        while not self.stop:
            n += 1
            if n % 1000 == 0:
                self.stamps.append(time.perf_counter())

    def during(self, t0: float, t1: float) -> int:
        """Stamps strictly inside [t0, t1] with a margin at both ends, where the main thread was
        certainly inside the C++ call (no switch at a bytecode boundary can explain them)."""
        margin = 0.2 * (t1 - t0)
        return sum(1 for s in self.stamps if t0 + margin < s < t1 - margin)


def long_solver():
    """Newton-GMRES that cannot meet its tolerance: newton_max_iterations full iterations
    (400: about 0.4 s on the 2-core VM, 2026-12-18; 60 had become 0.07 s, too short to tell)."""
    problem = mb.compose(mb.kbm + mb.lc(y_ref=3.5) + mb.cs(v_ref=10.0) + mb.pv(0) + mb.pv(1) + mb.pv(2))
    x0 = problem.state({"ego.v": 8.0, "pv/0.x": 20.0, "pv/1.x": 5.0, "pv/1.y": 3.5, "pv/2.x": -15.0, "pv/2.y": 3.5})
    settings = mb.Configuration().effective_solver_settings()
    settings.newton_tolerance = 1e-300
    settings.newton_max_iterations = 400
    return mb.Solver(problem, settings=settings), x0


def test_second_thread_progresses_during_a_solve():
    solver, x0 = long_solver()
    ticker = Ticker()
    ticker.start()
    time.sleep(0.05)
    t0 = time.perf_counter()
    report = solver.initialize(0.0, x0)
    t1 = time.perf_counter()
    ticker.stop = True
    ticker.join()
    assert report.newton_iterations > 1
    assert t1 - t0 > 0.1, f"the solve took {t1 - t0:.3f} s: too short to tell"
    assert ticker.during(t0, t1) > 10, "the other thread was stalled: the GIL was held"


def test_a_solver_is_entered_by_one_thread_at_a_time():
    solver, x0 = long_solver()
    done = threading.Event()
    worker = threading.Thread(target=lambda: (solver.initialize(0.0, x0), done.set()))
    worker.start()
    time.sleep(0.02)
    assert not done.is_set()
    with pytest.raises(RuntimeError, match="Solver is in use by another thread"):
        solver.update(0.0, x0)
    worker.join()
    solver.update(0.0, x0)  # free again


def test_the_measure_sees_a_held_gil():
    """A C call that holds the GIL (sum over a range runs no bytecode) stalls the ticker: the
    check above would fail for a solve that did not release it."""
    ticker = Ticker()
    ticker.start()
    time.sleep(0.05)
    t0 = time.perf_counter()
    sum(range(30_000_000))
    t1 = time.perf_counter()
    ticker.stop = True
    ticker.join()
    assert t1 - t0 > 0.1
    assert ticker.during(t0, t1) == 0

"""The same solve from C++ (mpcb_python_reference) and from Python gives bit-identical U; the
arrays have the problem's shapes and the views follow the solver."""
import subprocess

import numpy as np
import pytest

import mpcbuilder as mb
from conftest import env_path

SIGNATURE = "KBM LK CS PV(0)"
STATE = {"ego.v": 8.0, "ego.y": 1.0, "pv/0.x": 25.0, "pv/0.y": 3.5, "pv/0.vx": 6.0}
PARAMETERS = {"CS.v_ref": 10.0, "LK.y_ref": 0.0}
UPDATES = 5


def cpp_inputs(updates: int = UPDATES) -> np.ndarray:
    args = [str(env_path("MPCB_REFERENCE_SOLVE")), SIGNATURE, "--updates", str(updates)]
    for k, v in STATE.items():
        args += ["--x", f"{k}={v!r}"]
    for k, v in PARAMETERS.items():
        args += ["--p", f"{k}={v!r}"]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    return np.array([float.fromhex(line) for line in out.split()])


def python_solver():
    problem = mb.compose(SIGNATURE)
    for k, v in PARAMETERS.items():
        problem.set_parameter(k, v)
    x0 = problem.state(STATE)
    solver = mb.Solver(problem)
    report = solver.initialize(0.0, x0)
    dt = solver.settings.sampling_period
    for k in range(1, UPDATES + 1):
        solver.update(k * dt, x0)
    return problem, x0, solver, report


def test_u_is_bit_identical_to_the_cpp_solve():
    problem, _, solver, report = python_solver()
    assert report.converged and report.status == mb.Status.OK
    expected = cpp_inputs()
    U = solver.U
    assert U.shape == (problem.steps, problem.nu)
    assert expected.shape == (problem.steps * problem.nu,)
    # bit for bit, not to a tolerance
    assert np.array_equal(U.reshape(-1), expected)
    assert U.reshape(-1).view(np.uint64).tolist() == expected.view(np.uint64).tolist()
    assert np.any(U != 0.0)  # a real plan, not zeros on both sides


def test_shapes_and_views():
    problem, x0, solver, _ = python_solver()
    N, nx, nu, nz = problem.steps, problem.nx, problem.nu, problem.nz
    assert solver.trajectory.shape == (N + 1, nz)
    assert solver.states.shape == (N + 1, nx)
    assert solver.multipliers.shape == (N, problem.nh)
    assert solver.solution.shape == (N * (nu + problem.nh),)
    np.testing.assert_array_equal(solver.states[0], x0)  # the plan starts at the measured state
    np.testing.assert_array_equal(solver.inputs(), solver.U)
    # the input to apply is the predicted trajectory's first input (the plan at the measured
    # state), which the continuation step has since moved on by Δt: not U[0]
    assert solver.input == list(solver.trajectory[0, nx:])
    assert solver.input != list(solver.U[0])
    # views: no copy, read-only, and they follow the solver across updates
    U = solver.U
    assert not U.flags.owndata and not U.flags.writeable
    assert np.shares_memory(U, solver.U) and np.shares_memory(solver.states, solver.trajectory)
    with pytest.raises(ValueError):
        U[0, 0] = 1.0
    before = U.copy()
    solver.update(1.0, x0)
    assert not np.array_equal(before, U)
    np.testing.assert_array_equal(U, solver.inputs())
    # the ego moves forward along the plan at about its speed
    x = solver.states[:, problem.index_of("ego.x")]
    assert 0.0 < x[-1] and np.all(np.diff(x) > 0)


def test_a_view_keeps_its_solver_alive():
    problem, _, solver, _ = python_solver()
    U = solver.U
    expected = U.copy()
    del solver, problem
    import gc
    gc.collect()
    np.testing.assert_array_equal(U, expected)  # still the solver's memory, still valid


def test_writing_a_guess_into_solution():
    problem, x0, solver, _ = python_solver()
    solver.solution[:] = 0.0
    assert np.all(solver.U == 0.0)
    report = solver.initialize(0.0, x0)
    assert report.converged
    # from zeros again: the cold start's plan (to rounding: the solver's other state is not reset)
    np.testing.assert_allclose(solver.U.reshape(-1), cpp_inputs(updates=0), rtol=1e-6, atol=1e-9)


"""C++ errors arrive as Python exceptions carrying the library's message; bad input from Python
is refused before it reaches C++."""
import math

import numpy as np
import pytest

import mpcbuilder as mb


def test_unknown_primitive_names_the_pool():
    with pytest.raises(ValueError, match=r"unknown primitive 'Teleport'; the pool has: ACC, Avoid, CS, CV, DBM, KBM, LC, LK, PED, PV, Stop"):
        mb.compose("KBM LK Teleport")


def test_incompatible_sets_name_the_primitives():
    with pytest.raises(ValueError, match=r"more than one lateral primitive.*'LK', 'LC'"):
        mb.compose(mb.kbm + mb.lk + mb.lc + mb.cs)
    with pytest.raises(ValueError, match=r"'ACC'.*reads block 'pv/0', which no primitive"):
        mb.compose(mb.kbm + mb.lk + mb.acc)


def test_bad_tokens_and_items():
    with pytest.raises(ValueError, match=r"'PV\(x\)' is not TYPE"):
        mb.compose("KBM PV(x)")
    with pytest.raises(TypeError, match="expected a Primitive or a name"):
        mb.compose([mb.kbm, 3])
    with pytest.raises(ValueError, match="no primitive given"):
        mb.compose([])
    with pytest.raises(ValueError, match="slot must be a non-negative int"):
        mb.pv(-1)


def test_unknown_parameter():
    with pytest.raises(ValueError, match=r"no parameter 'CS.v_reff' in KBM ⊕ LK ⊕ CS"):
        mb.compose(mb.kbm + mb.lk + mb.cs(v_reff=3.0))
    p = mb.compose("KBM LK CS")
    with pytest.raises(ValueError, match="no parameter 'LK.nope'"):
        p.parameter("LK.nope")
    with pytest.raises(ValueError):
        p.state({"ego.warp": 1.0})
    with pytest.raises(ValueError, match="is an input, not a state"):
        p.state({"u.da": 1.0})


def test_initial_state_is_checked():
    p = mb.compose("KBM LK CS")
    s = mb.Solver(p)
    with pytest.raises(ValueError, match=r"x0: expected shape \(8,\), got \(7,\)"):
        s.initialize(0.0, np.zeros(7))
    with pytest.raises(ValueError, match=r"x0: expected shape \(8,\), got \(2, 4\)"):
        s.update(0.0, np.zeros((2, 4)))
    with pytest.raises((TypeError, ValueError)):
        s.update(0.0, ["a"] * 8)
    # ints convert; a list works as well as an array
    s.initialize(0.0, [0, 0, 0, 8, 0, 0, 0, 0])


def test_non_finite_state_is_a_failed_status_not_a_crash():
    p = mb.compose("KBM LK CS")
    s = mb.Solver(p)
    s.initialize(0.0, p.state({"ego.v": 8.0}))
    x = p.state({"ego.v": 8.0})
    x[p.index_of("ego.v")] = math.nan
    report = s.update(0.01, x)
    assert report.status == mb.Status.FAILED


def test_configuration_errors_name_the_key():
    with pytest.raises(ValueError, match=r"key 'solver.zeta': must be > 0"):
        mb.Configuration(set=["solver.zeta=-1"])
    with pytest.raises(ValueError, match=r"key 'gap_acceptance.enable' is unknown"):
        mb.Configuration(set=["gap_acceptance.enable=false"])
    with pytest.raises(ValueError, match="nonexistent.yaml"):
        mb.Configuration("nonexistent.yaml")
    with pytest.raises(ValueError, match=r"\[mpcb::solver::Settings\] kmax"):
        mb.SolverSettings(kmax=0).validate()
    with pytest.raises(ValueError, match=r"\[mpcb::solver::Settings\]"):
        mb.Solver(mb.compose("KBM LK CS"), settings=mb.SolverSettings(kmax=0))
    with pytest.raises(ValueError, match="neither 'exact' nor 'gauss-newton'"):
        mb.SolverSettings(constraint_curvature="newton")
    with pytest.raises(AttributeError, match="has no field 'zetta'"):
        mb.SolverSettings(zetta=1.0)


def test_builder_errors():
    b = mb.MpcBuilder()
    task = mb.TaskCommand(v_ref=10.0)
    with pytest.raises(ValueError, match=r"observation field ego.v is not finite"):
        b.step(mb.Observation(ego=mb.EgoObservation(v=math.nan)), task)
    obs = mb.Observation(ego=mb.EgoObservation(v=10.0))
    with pytest.raises(ValueError, match=r"\[mpcb::builder::Aggregator\] the task follows lead vehicle 7, which is not observed"):
        b.step(obs, mb.TaskCommand(longitudinal=mb.LongitudinalTask.ADAPTIVE_CRUISE, lead_id=7))
    with pytest.raises(AttributeError, match="has no field 'speed'"):
        mb.EgoObservation(speed=3.0)
    with pytest.raises(TypeError):
        mb.TaskCommand(lateral="lane keep")
    # after the errors the builder still works
    r = b.step(obs, task)
    assert r.status == mb.Status.OK


def test_run_and_load_errors(tmp_path):
    with pytest.raises(ValueError, match="scenario 'XX' is none of AL, OA, TI, SD, all"):
        mb.run(scenario="XX", drives=0)
    with pytest.raises(ValueError, match="jobs must be in 1..256"):
        mb.run(scenario="SD", drives=0, jobs=0)
    with pytest.raises(mb.ScenarioError):
        bad = tmp_path / "bad.yaml"
        bad.write_text("scenario: SD\nnot_a_key: 3\n")
        mb.run(scenario_file=bad, drives=0)
    with pytest.raises(mb.ResultsError, match="nothing-here: not a directory"):
        mb.load(tmp_path / "nothing-here")
    assert issubclass(mb.ResultsError, ValueError) and issubclass(mb.ScenarioError, ValueError)

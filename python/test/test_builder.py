"""The Builder one cycle at a time from Python: observation + task in, input and plan out."""
import gc

import numpy as np
import pytest

import mpcbuilder as mb

EGO_FIELDS = {"s": "x", "d": "y", "heading": "theta", "v": "v", "a": "a", "delta": "delta",
              "vy": "vy", "yaw_rate": "r"}


def observation(time: float, ego: mb.EgoObservation) -> mb.Observation:
    lead = mb.AgentObservation(id=4, kind=mb.AgentKind.VEHICLE, s=ego.s + 30.0 - 2.0 * time, d=0.0, vs=8.0)
    return mb.Observation(time=time, ego=ego, agents=[lead], d_min=-1.75, d_max=5.25)


def test_drive_forty_cycles_on_the_builder_own_plan():
    builder = mb.MpcBuilder()
    task = mb.TaskCommand(lateral=mb.LateralTask.LANE_KEEP, d_ref=0.0,
                          longitudinal=mb.LongitudinalTask.CONSTANT_SPEED, v_ref=10.0)
    ego = mb.EgoObservation(s=0.0, d=0.3, v=10.0)
    report = builder.engage(observation(0.0, ego), task)
    assert report.converged
    start_s = ego.s
    for k in range(40):
        r = builder.step(observation(0.01 * k, ego), task)
        assert r.status == mb.Status.OK and np.isfinite(r.residual)
        assert "PV" in r.set_summary and r.state_dim == 12
        assert [b.block for b in r.blocks] == ["ego", "pv/0"] and r.blocks[1].track_id == 4
        z = r.trajectory
        assert z.shape == (301, 14) and not z.flags.writeable
        plan = r.predicted("ego")
        assert plan.shape == (301, 8) and np.shares_memory(plan, z)
        # the plan starts at what was observed
        assert plan[0, 0] == ego.s and plan[0, 3] == ego.v
        # next cycle: the plan's state 10 ms ahead is what we observe (a perfect plant)
        nxt = plan[1]
        ego = mb.EgoObservation(**{k: float(nxt[i]) for i, k in enumerate(EGO_FIELDS)})
    assert ego.s - start_s == pytest.approx(40 * 0.01 * 10.0, rel=0.05)
    assert abs(ego.d) < 0.3  # back towards the lane centre
    with pytest.raises(KeyError, match="no block 'cv/0'"):
        r.predicted("cv/0")


def test_the_current_problem_outlives_the_builder():
    builder = mb.MpcBuilder()
    assert builder.problem is None
    builder.step(mb.Observation(ego=mb.EgoObservation(v=3.0)), mb.TaskCommand(v_ref=3.0))
    problem = builder.problem
    assert problem.describe() == "KBM ⊕ LK ⊕ CS"  # KBM at <= 5 m/s
    del builder
    gc.collect()
    assert [b.name for b in problem.blocks] == ["ego"] and problem.parameter("CS.v_ref") == 3.0


def test_the_builder_pool_composes_and_lists_types():
    builder = mb.MpcBuilder(mb.Configuration(set=["horizon.steps=50"]))
    assert builder.primitive_types == sorted(["ACC", "Avoid", "CS", "CV", "DBM", "KBM", "LC", "LK", "PED", "PV", "Stop"])
    p = mb.compose("KBM LK CS", builder=builder)
    assert p.steps == 50
    with pytest.raises(ValueError, match="not both"):
        mb.compose("KBM LK CS", builder=builder, config=mb.Configuration())


def test_configuration_reaches_the_builder():
    config = mb.Configuration(set=["horizon.steps=40", "solver.zeta=50"])
    assert config.solver.zeta == 50.0 and config.to_dict()["horizon"]["steps"] == 40
    assert config.hash != mb.Configuration().hash and len(config.hash) == 16
    assert config.effective_solver_settings().steps == 40
    r = mb.MpcBuilder(config).step(mb.Observation(ego=mb.EgoObservation(v=3.0)), mb.TaskCommand(v_ref=3.0))
    assert r.trajectory.shape == (41, 10)


def test_a_lead_observed_braking_is_predicted_braking_to_a_standstill():
    task = mb.TaskCommand(longitudinal=mb.LongitudinalTask.CONSTANT_SPEED, v_ref=10.0)
    ego = mb.EgoObservation(s=0.0, v=10.0)

    def lead_plan(acceleration: float) -> np.ndarray:
        lead = mb.AgentObservation(id=4, kind=mb.AgentKind.VEHICLE, s=40.0, vs=8.0, acceleration=acceleration)
        r = mb.MpcBuilder().step(mb.Observation(ego=ego, agents=[lead], d_min=-1.75, d_max=5.25), task)
        return r.predicted("pv/0")  # [x, y, vx, vy] over the 3 s horizon

    braking, steady = lead_plan(-4.0), lead_plan(0.0)
    assert steady[-1, 2] == 8.0 and steady[-1, 0] == pytest.approx(40.0 + 3.0 * 8.0)
    # 8 m/s at 4 m/s² stops after 2 s and 8 m (a little less and later: the fade near a standstill)
    assert 0.0 <= braking[-1, 2] < 0.3
    assert braking[-1, 0] == pytest.approx(48.0, abs=1.0)
    with pytest.raises(ValueError, match="acceleration"):
        lead_plan(float("nan"))

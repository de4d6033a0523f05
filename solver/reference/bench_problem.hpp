#pragma once
/// Problem factories `(num_agents) -> problem of driving shape` with its initial state,
/// nx = 8 + 4K, made of solver-local primitives (mpcb_solver does not depend on the driving
/// primitives). `mpcb bench` uses the driving set KBM ⊕ LK ⊕ CS ⊕ PV×K of apps/
/// driving_bench_problem.hpp; `mpcb bench --problem shape` uses default_problem_factory() below.

#include <functional>
#include <vector>

#include "ocp/problem.hpp"

namespace mpcb::solver {

struct ScenarioProblem {
  ocp::Primitive primitive;
  ocp::InputSpace inputs;
  std::vector<double> x0;
};

using ProblemFactory = std::function<ScenarioProblem(int num_agents)>;

/// The 8-state ego block "ego" = [x, y, th, v, delta, a, w, s] (kinematic bicycle, yaw-rate
/// estimate w, distance s); understeer K_us ≠ 0 gives a second model of the same block
/// (θ̇ = v tan δ / (L (1 + K_us v²))), to swap dynamics as KBM ↔ DBM do.
ocp::Primitive driving_ego(double understeer = 0.0);
/// Agent `pv/<id>` = [x, y, vx, vy] at constant velocity, two covering circles per vehicle.
ocp::Primitive preceding_vehicle(int id);

/// kbm_shape ⊕ lane ⊕ speed ⊕ pv(0) ⊕ … ⊕ pv(K−1): an 8-state kinematic bicycle
/// [x, y, th, v, delta, a, w, s], lane keeping with a steering limit, cruise speed with a speed
/// limit, and per agent a constant-velocity block with two covering circles per vehicle (4
/// relaxed-barrier rows). Ego at 10 m/s, 0.5 m off the lane centre; agents in the left lane
/// (y = 3.5), the right lane (y = −3.5) and ahead in the ego lane, at 9–12 m/s.
ScenarioProblem driving_shape_problem(int num_agents);

/// vehicle ⊕ tracker ⊕ speed ⊕ agent(0…K−1) from ocp/test/test_primitives.hpp. Same shape, but
/// weighted for derivative tests, not for control: its optimum steers at ~2 rad/s and
/// single-shooting C/GMRES with k_max = 10 does not track it (kept for evaluation timings).
ScenarioProblem test_driving_problem(int num_agents);

/// driving_shape_problem: the synthetic problem of `mpcb bench --problem shape`.
ProblemFactory default_problem_factory();

}  // namespace mpcb::solver

#pragma once
/// The problem factory of `mpcb bench` built from the driving primitives of Table I
/// (primitives/): KBM ⊕ LK ⊕ CS ⊕ PV(0) ⊕ … ⊕ PV(K−1), nx = 8 + 4K, so the bench measures what
/// the closed loop runs. It lives in apps/ because mpcb_solver does not depend on mpcb_primitives
/// (solver/reference/bench_problem.hpp keeps the synthetic factories of the solver's own tests).

#include "solver/reference/bench_problem.hpp"

namespace mpcb::apps {

/// KBM ⊕ LK(y_ref = 0) ⊕ CS(v_ref = 12 m/s) ⊕ PV(0 … K−1), default configuration, straight
/// reference line. Ego at 10 m/s, 0.3 m left of the lane centre. Agents (constant velocity,
/// heading 0, 9–12 m/s) cycle through four places around the ego: the left lane (y = +3.5 m),
/// the right lane (y = −3.5 m), ahead in the ego lane and behind it, each beyond the safety
/// distance (the circle pairs are not violated at the start).
solver::ScenarioProblem driving_problem(int num_agents);

/// `driving_problem` as a solver::ProblemFactory.
solver::ProblemFactory driving_problem_factory();

}  // namespace mpcb::apps

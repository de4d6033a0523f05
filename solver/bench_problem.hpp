#pragma once
/// The problem factory of the benchmarks and the closed-loop tests: `(num_agents) -> problem of
/// driving shape` with its initial state. Until the driving primitives (KBM, LK, CS, PV) exist
/// the default factory composes the ocp test primitives of the same shape: an 8-state vehicle,
/// lane tracking, speed, and one 4-state constant-velocity agent with a distance constraint per
/// agent, so nx = 8 + 4K. Swapping in the driving set is one change: another ProblemFactory.

#include <functional>
#include <vector>

#include "ocp/problem.hpp"

namespace mpcb::solver {

struct ScenarioProblem {
  ocp::Primitive primitive;
  ocp::InputSpace inputs;
  ocp::CompositionRules rules;
  std::vector<double> x0;
};

using ProblemFactory = std::function<ScenarioProblem(int num_agents)>;

/// vehicle ⊕ tracker ⊕ speed ⊕ agent(0) ⊕ … ⊕ agent(K−1) from ocp/test/test_primitives.hpp.
/// Ego at 10 m/s, 0.5 m off its lane centre; agents around it: in the left lane (y = 4),
/// the right lane (y = −3) and ahead in the ego lane, at 9–11 m/s.
ScenarioProblem test_driving_problem(int num_agents);

/// The factory the bench uses (test_driving_problem until the driving primitives exist).
ProblemFactory default_problem_factory();

}  // namespace mpcb::solver

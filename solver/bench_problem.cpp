#include "solver/bench_problem.hpp"

#include "ocp/test/test_primitives.hpp"

namespace mpcb::solver {

ScenarioProblem test_driving_problem(int num_agents) {
  namespace tp = ocp::testing;
  ScenarioProblem s;
  s.primitive = tp::vehicle() + tp::tracker() + tp::speed();
  s.inputs = tp::two_inputs();
  // car = [px, py, th, v, a, delta, w, s]; the tracker's lane centre is y_ref = 0.5.
  s.x0 = {0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < num_agents; ++i) {
    s.primitive = s.primitive + tp::agent(i);
    const int lane = i % 3, row = i / 3;
    double x = 0.0, y = 0.0, vx = 10.0;
    switch (lane) {
      case 0: x = -10.0 + 15.0 * row; y = 4.0; vx = 11.0; break;   // left lane
      case 1: x = 12.0 + 15.0 * row; y = -3.0; vx = 9.0; break;    // right lane
      default: x = 30.0 + 20.0 * row; y = 0.5; vx = 10.5; break;   // ahead in the ego lane
    }
    s.x0.insert(s.x0.end(), {x, y, vx, 0.0});
  }
  return s;
}

ProblemFactory default_problem_factory() { return test_driving_problem; }

}  // namespace mpcb::solver

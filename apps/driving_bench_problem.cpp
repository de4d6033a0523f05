#include "apps/driving_bench_problem.hpp"

#include "primitives/primitives.hpp"

namespace mpcb::apps {

solver::ScenarioProblem driving_problem(int num_agents) {
  namespace p = primitives;
  const p::Config cfg;
  solver::ScenarioProblem s;
  s.primitive = p::make_kbm(cfg) + p::make_lk(cfg, 0.0) + p::make_cs(cfg, 12.0);
  s.inputs = p::input_space();
  // ego = [x, y, theta, v, a, delta, vy, r] (primitives/ego_state.hpp)
  s.x0 = {0.0, 0.3, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < num_agents; ++i) {
    s.primitive = s.primitive + p::make_pv(cfg, i);
    const int place = i % 4, row = i / 4;
    double x = 0.0, y = 0.0, vx = 10.0;
    switch (place) {
      case 0: x = -8.0 + 14.0 * row; y = 3.5; vx = 11.0; break;    // left lane
      case 1: x = 10.0 + 14.0 * row; y = -3.5; vx = 9.0; break;    // right lane
      case 2: x = 30.0 + 20.0 * row; y = 0.0; vx = 12.0; break;    // ahead in the ego lane
      default: x = -25.0 - 20.0 * row; y = 0.0; vx = 10.0; break;  // behind in the ego lane
    }
    s.x0.insert(s.x0.end(), {x, y, vx, 0.0});
  }
  return s;
}

solver::ProblemFactory driving_problem_factory() { return driving_problem; }

}  // namespace mpcb::apps

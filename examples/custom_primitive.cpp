// A primitive written outside the library: a comfort cost on lateral acceleration, composed with
// the library's KBM, LK and CS exactly like the built-in primitives (paper: "a user adds a
// primitive without touching the library").
//
//   J_comfort = q_ay · a_y²,   a_y ≈ v · r   (centripetal acceleration of the body)
//   g_comfort = [a_y − a_y,max, −a_y,max − a_y]
//
// Build: part of the normal build (target `custom_primitive`). Run: build/bin/custom_primitive
// [config.yaml]; it prints the composed problem and its cost split by primitive.
#include <cstdio>
#include <exception>
#include <vector>

#include "primitives/primitives.hpp"

namespace {

using namespace mpcb;
namespace prim = mpcb::primitives;

/// The user's primitive: no state block of its own, reads the ego block by name.
ocp::Primitive make_comfort(double q_ay, double ay_max) {
  ocp::Primitive p("Comfort");
  const int iq = p.add_parameter("q_ay", q_ay);
  const int imax = p.add_parameter("ay_max", ay_max);
  // One generic lambda serves double (values) and ocp::LaneDual (exact derivatives).
  p.add_stage_cost("lateral_acceleration",
                   ocp::make_function<2, 1>([=](const auto* a, const double* q, auto* y) {
                     const auto ay = a[0] * a[1];  // v · r
                     y[0] = q[iq] * ocp::square(ay);
                   }),
                   {prim::ego::var(prim::ego::kV), prim::ego::var(prim::ego::kR)});
  p.add_inequality("lateral_acceleration_bounds",
                   ocp::make_function<2, 2>([=](const auto* a, const double* q, auto* y) {
                     const auto ay = a[0] * a[1];
                     y[0] = ay - q[imax];
                     y[1] = -q[imax] - ay;
                   }),
                   {prim::ego::var(prim::ego::kV), prim::ego::var(prim::ego::kR)});
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const prim::Config cfg = argc > 1 ? prim::load_config(argv[1]) : prim::Config{};
    // KBM ⊕ LK ⊕ CS ⊕ Comfort, closed over U = {δ̇, ȧ} and the configured horizon.
    const ocp::Primitive composed =
        prim::make_kbm(cfg) + prim::make_lk(cfg, 0.0) + prim::make_cs(cfg, 8.0) + make_comfort(0.2, 3.0);
    ocp::Problem problem(composed, prim::input_space(), cfg.horizon);
    prim::set_curvature(problem, prim::curvature_slots(problem), {{0.0, 10.0}, {0.0, 0.05}});

    // One stage: 8 m/s into a 20 m radius curve with a 0.3 rad/s yaw rate.
    std::vector<double> z(static_cast<std::size_t>(problem.nz()), 0.0);
    z[static_cast<std::size_t>(problem.index_of("ego.x"))] = 15.0;
    z[static_cast<std::size_t>(problem.index_of("ego.v"))] = 8.0;
    z[static_cast<std::size_t>(problem.index_of("ego.r"))] = 0.3;
    z[static_cast<std::size_t>(problem.index_of("ego.delta"))] = 0.1;

    std::printf("%s\n  nx = %d, nu = %d, ng = %d, horizon %d x %.3f s\n",
                problem.primitive().describe().c_str(), problem.nx(), problem.nu(), problem.ng(),
                problem.horizon().steps, problem.horizon().dt);
    std::vector<double> per(problem.members().size());
    problem.stage_cost_by_member(z.data(), per.data());
    for (std::size_t m = 0; m < per.size(); ++m) {
      std::printf("  J[%-7s] = %.6f\n", problem.members()[m].name.c_str(), per[m]);
    }
    std::vector<double> grad(z.size(), 0.0);
    problem.stage_cost_gradient(z.data(), grad.data());
    std::printf("  dJ/dr = %.6f (Comfort's share 2 q v² r = %.6f, the rest is LK's θ̇ term)\n",
                grad[static_cast<std::size_t>(problem.index_of("ego.r"))], 2 * 0.2 * 64.0 * 0.3);
    // The user's parameters change per cycle like the library's.
    problem.set_parameter(problem.parameter_index("Comfort.q_ay"), 1.0);
    problem.stage_cost_by_member(z.data(), per.data());
    std::printf("  with Comfort.q_ay = 1: J[Comfort] = %.6f\n", per.back());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "custom_primitive: %s\n", e.what());
    return 1;
  }
  return 0;
}

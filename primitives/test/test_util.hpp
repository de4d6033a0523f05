#pragma once
/// Helpers shared by the primitive tests: a closed problem with a stage vector z addressed by name.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "primitives/primitives.hpp"

namespace mpcb::primitives::testing {

using Vec = std::vector<double>;

/// A closed problem and one stage vector z = [x; u].
struct Stage {
  ocp::Problem problem;
  Vec z;

  explicit Stage(const ocp::Primitive& composed, const Config& config = Config{})
      : problem(composed, input_space(), config.horizon), z(static_cast<std::size_t>(problem.nz()), 0.0) {}

  double& at(const std::string& var) { return z[static_cast<std::size_t>(problem.index_of(var))]; }
  double& ego(int i) { return at(ego::var(i)); }
  double& u(int i) { return at(input::var(i)); }
  void set_param(const std::string& qualified, double v) {
    problem.set_parameter(problem.parameter_index(qualified), v);
  }
  double param(const std::string& qualified) const {
    return problem.parameters()[static_cast<std::size_t>(problem.parameter_index(qualified))];
  }
  int member(const std::string& name) const {
    const auto m = problem.members();
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (m[i].name == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no member " << name;
    return 0;
  }
  /// Stage cost of one member.
  double cost(const std::string& name) const {
    Vec per(problem.members().size());
    problem.stage_cost_by_member(z.data(), per.data());
    return per[static_cast<std::size_t>(member(name))];
  }
  /// The g rows of one member.
  Vec g(const std::string& name) const {
    Vec all(static_cast<std::size_t>(problem.ng()));
    problem.inequalities(z.data(), all.data());
    const auto& m = problem.members()[static_cast<std::size_t>(member(name))];
    return Vec(all.begin() + m.inequality_offset,
               all.begin() + m.inequality_offset + m.num_inequalities);
  }
  Vec f() const {
    Vec out(static_cast<std::size_t>(problem.nx()));
    problem.dynamics(z.data(), out.data());
    return out;
  }
};

/// A plausible ego state: v around 8 m/s, small angles.
inline void set_driving_state(Stage& s, double x = 20.0) {
  s.ego(ego::kX) = x;
  s.ego(ego::kY) = 0.4;
  s.ego(ego::kTheta) = 0.05;
  s.ego(ego::kV) = 8.0;
  s.ego(ego::kA) = 0.3;
  s.ego(ego::kDelta) = 0.04;
  s.ego(ego::kVy) = 0.1;
  s.ego(ego::kR) = 0.12;
  s.u(input::kDdelta) = 0.05;
  s.u(input::kDa) = -0.4;
}

inline double sq(double x) { return x * x; }

/// Ego covering circles from the default vehicle (4.5 × 1.8 m, CG 2.25 m behind the front bumper,
/// 3 circles), computed here independently of the library.
struct DefaultEgoCircles {
  double offsets[3] = {-1.5, 0.0, 1.5};
  double radius = std::sqrt(sq(0.75) + sq(0.9));
};

/// A smooth penalty with row-dependent slope and curvature, ψ = w (g³/3 + g) with w = 1 + row/10:
/// for holding hand-written penalty sums (penalized_batch) equal to the chain rule over AD.
inline ocp::Function::RowPenalty smooth_row_penalty() {
  return {[](const void*, int row, const double* g, int count, double* psi, double* slope, double* curvature) {
            for (int l = 0; l < count; ++l) {
              const double w = 1.0 + 0.1 * row;
              psi[l] = w * (g[l] * g[l] * g[l] / 3.0 + g[l]);
              slope[l] = w * (g[l] * g[l] + 1.0);
              curvature[l] = w * 2.0 * g[l];
            }
          },
          nullptr};
}

}  // namespace mpcb::primitives::testing

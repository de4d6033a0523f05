#pragma once
/// The relaxed logarithmic barrier for an inequality g ≤ 0 (Hauser & Saccon 2006; Feller &
/// Ebenbauer 2017). With s = −g (the slack):
///
///   ψ(g) = −r ln s                                   for s ≥ δ,
///   ψ(g) = r/2 [((s − 2δ)/δ)² − 1] − r ln δ          for s < δ.
///
/// The quadratic branch matches value, slope and curvature at s = δ (ψ is C²), so ψ is finite and
/// smooth when the constraint is violated (s ≤ 0): a newly added primitive whose constraint does
/// not hold never makes the problem undefined. As r → 0 and δ → 0 it tends to the hard constraint.

#include <algorithm>
#include <cmath>

namespace mpcb::solver {

class RelaxedBarrier {
 public:
  RelaxedBarrier(double weight, double relaxation)
      : r_(weight), delta_(relaxation), log_delta_(std::log(relaxation)),
        inv_delta2_(1.0 / (relaxation * relaxation)) {}

  double weight() const { return r_; }
  double relaxation() const { return delta_; }

  /// ψ(g).
  double value(double g) const {
    const double s = -g;
    if (s >= delta_) return -r_ * std::log(s);
    const double q = (s - 2.0 * delta_) / delta_;
    return 0.5 * r_ * (q * q - 1.0) - r_ * log_delta_;
  }
  /// dψ/dg (positive: the barrier grows as g approaches 0). Both branches are computed and one
  /// selected (no jump): the sweeps call this for eight stages of a row at once, and a select
  /// lets the compiler keep them in one vector.
  double slope(double g) const {
    const double s = -g;
    const double logarithmic = r_ / std::max(s, delta_);
    const double quadratic = r_ * (2.0 * delta_ - s) / (delta_ * delta_);
    return s >= delta_ ? logarithmic : quadratic;
  }
  /// d²ψ/dg², selected likewise.
  double curvature(double g) const {
    const double s = std::max(-g, delta_);
    return r_ / (s * s);
  }

  /// The Penalty interface of ocp::Problem::penalized_inequalities, slope only (ψ reported as 0):
  /// the gradient sweeps of C/GMRES need no logarithm.
  struct SlopeOnly {
    static constexpr bool kReportsValues = false;
    const RelaxedBarrier* barrier;
    void operator()(double g, int /*row*/, double& psi, double& dpsi) const {
      psi = 0.0;
      dpsi = barrier->slope(g);
    }
  };
  SlopeOnly slope_only() const { return SlopeOnly{this}; }

  /// The Penalty interface of ocp::Problem::stage_hessians: slope and curvature (ψ reported as 0).
  struct SlopeCurvature {
    static constexpr bool kReportsValues = false;
    const RelaxedBarrier* barrier;
    void operator()(double g, int /*row*/, double& psi, double& dpsi, double& ddpsi) const {
      // slope() and curvature() from one reciprocal: the per-row call is eight lanes of this.
      const double s = -g, r = barrier->r_, delta = barrier->delta_;
      const double inv = 1.0 / std::max(s, delta);
      const double logarithmic = r * inv;
      const double quadratic = r * (2.0 * delta - s) * barrier->inv_delta2_;
      psi = 0.0;
      dpsi = s >= delta ? logarithmic : quadratic;
      ddpsi = logarithmic * inv;
    }
  };
  SlopeCurvature slope_curvature() const { return SlopeCurvature{this}; }

  /// The Penalty interface of ocp::Problem::penalized_inequalities.
  void operator()(double g, int /*row*/, double& psi, double& dpsi) const {
    const double s = -g;
    if (s >= delta_) {
      psi = -r_ * std::log(s);
      dpsi = r_ / s;
    } else {
      const double q = (s - 2.0 * delta_) / delta_;
      psi = 0.5 * r_ * (q * q - 1.0) - r_ * log_delta_;
      dpsi = -r_ * q / delta_;
    }
  }

 private:
  double r_, delta_, log_delta_, inv_delta2_;
};

}  // namespace mpcb::solver

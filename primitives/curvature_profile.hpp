#pragma once
/// The curvature of a reference line as the primitives' κ(s) block is written from it.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace mpcb::primitives {

/// Curvature of the reference line as a function of s: piecewise constant, κ = kappa[i] on
/// [s_start[i], s_start[i+1]); the MPC's model smooths the steps. Empty means straight.
struct CurvatureProfile {
  std::vector<double> s_start;
  std::vector<double> kappa;

  /// Index of the segment in force at s (the first one before its start; 0 when empty).
  std::size_t segment_at(double s) const {
    std::size_t i = 0;
    while (i + 1 < s_start.size() && s_start[i + 1] <= s) ++i;
    return i;
  }
  /// κ(s), piecewise constant (0 when empty).
  double kappa_at(double s) const {
    return kappa.empty() ? 0.0 : kappa[std::min(segment_at(s), kappa.size() - 1)];
  }
};

}  // namespace mpcb::primitives

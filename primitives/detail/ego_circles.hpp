#pragma once
/// The circles that cover the ego's footprint in the safety rows of PED, PV, CV and Avoid.

#include <array>
#include <cstddef>

#include "primitives/config.hpp"
#include "primitives/detail/math.hpp"

namespace mpcb::primitives::detail {

/// Ego circle centres relative to the centre of gravity, along the heading (at most 4, the
/// configuration's limit), and their common radius.
struct EgoCircles {
  std::array<double, 4> offsets{};
  int count = 0;
  double radius = 0.0;

  /// Centre i at the pose (x, y) whose heading has cosine ct and sine st: the caller computes
  /// them once for all circles of a term.
  template <class T>
  std::array<T, 2> centre(int i, const T& x, const T& y, const T& ct, const T& st) const {
    const double o = offsets[static_cast<std::size_t>(i)];
    return {x + o * ct, y + o * st};
  }
};

inline EgoCircles ego_circles(const Config& c) {
  const VehicleConfig& veh = c.vehicle;
  const int n = c.footprint.ego_circles;
  const double middle = 0.5 * (veh.cg_to_front() - veh.cg_to_rear());
  EgoCircles e;
  e.count = n;
  e.radius = circle_radius(veh.length, veh.width, n);
  for (int i = 0; i < n; ++i) e.offsets[static_cast<std::size_t>(i)] = middle + circle_offset(veh.length, n, i);
  return e;
}

}  // namespace mpcb::primitives::detail

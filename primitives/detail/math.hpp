#pragma once
/// Smooth building blocks of the primitives' terms, written once for double and ocp::LaneDual.
/// Internal to the library (and to user primitives that want the same conventions).

#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "ocp/lane_dual.hpp"

namespace mpcb::primitives::detail {

using ocp::cos;
using ocp::exp;
using ocp::log;
using ocp::sin;
using ocp::sqrt;
using ocp::square;
using ocp::tan;
using ocp::tanh;
using ocp::atan;
using ocp::value;

/// Smoothing of Euclidean distances: sqrt(dx² + dy² + ε²) is differentiable at 0 and differs
/// from the distance by less than ε²/(2d) (5e-6 m at 10 m).
inline constexpr double kDistanceEpsilon = 1e-2;

/// Logistic σ(z) = 1 / (1 + e^{−z}), as 0.5 (1 + tanh(z/2)): no overflow for any z.
template <class T>
T logistic(const T& z) {
  return 0.5 * (1.0 + tanh(0.5 * z));
}

/// Above this, softplus(z) = z to the last bit (see softplus).
inline constexpr double kSoftplusLinearFrom = 40.0;

/// softplus(z) = log(1 + e^z), evaluated without overflow on either side.
/// For z > 40, e^{−z} < 4.3e-18 is below half an ulp of 1, so log(1 + e^{−z}) is exactly 0 in
/// double and its derivative e^{−z}/(1 + e^{−z}) vanishes against 1: softplus(z) = z, value and
/// derivatives bit for bit, without the exp and log (the Frenet metric floor is there in every
/// stage of every drive on a straight or gently curved road).
template <class T>
T softplus(const T& z) {
  if (value(z) > kSoftplusLinearFrom) return z;
  if (value(z) > 0.0) return z + log(1.0 + exp(-z));
  return log(1.0 + exp(z));
}

/// A smooth max(v, floor): floor + width · softplus((v − floor) / width). Equal to v (to
/// e^{-(v − floor)/width}) well above the floor, ≥ floor everywhere.
template <class T>
T smooth_floor(const T& v, double floor, double width) {
  return floor + width * softplus((v - floor) / width);
}

/// sqrt(dx² + dy² + ε²).
template <class T>
T distance(const T& dx, const T& dy) {
  return sqrt(square(dx) + square(dy) + kDistanceEpsilon * kDistanceEpsilon);
}

// --- curvature ------------------------------------------------------------------------------

/// κ(s) lives in a fixed block of kCurvatureParameters parameters of a primitive:
///   [w, s_1 … s_{M−1}, κ_0 … κ_{M−1}]   (M = kMaxCurvatureSegments)
/// and is κ(s) = κ_0 + Σ_{i≥1} (κ_i − κ_{i−1}) σ((s − s_i) / w): piecewise constant, each step
/// smoothed over a width w, differentiable in s. Unused segments repeat the last κ (no step).
inline constexpr int kMaxCurvatureSegments = 8;
inline constexpr int kCurvatureParameters = 2 * kMaxCurvatureSegments;
inline constexpr int kCurvatureWidth = 0;
inline constexpr int kCurvatureStarts = 1;                              // s_1 … s_{M−1}
inline constexpr int kCurvatureValues = kMaxCurvatureSegments;         // κ_0 … κ_{M−1}

/// κ(s) from the curvature parameters starting at p.
template <class T>
T curvature(const T& s, const double* p) {
  const double w = p[kCurvatureWidth];
  T kappa = T(p[kCurvatureValues]);
  for (int i = 1; i < kMaxCurvatureSegments; ++i) {
    const double step = p[kCurvatureValues + i] - p[kCurvatureValues + i - 1];
    if (step == 0.0) continue;
    kappa = kappa + step * logistic((s - p[kCurvatureStarts + i - 1]) / w);
  }
  return kappa;
}

/// Beyond this many widths from a step, σ((s − s_i)/w) is 0 or 1 to the last bit (tanh(20) rounds
/// to 1) and its derivatives are exactly 0.
inline constexpr double kCurvatureFlatWidths = 40.0;

/// κ(s) as a plain number when it is constant to the last bit at every point s holds (every
/// step of the profile at least kCurvatureFlatWidths widths away, all points on the same side):
/// the value curvature() gives, summed in its order. Otherwise nullopt.
template <class T>
std::optional<double> flat_curvature(const T& s, const double* p) {
  const auto points = [&] {
    if constexpr (std::is_same_v<T, double>) {
      return std::array<double, 1>{s};
    } else {
      return value(s).v;
    }
  }();
  const double w = p[kCurvatureWidth];
  double kappa = p[kCurvatureValues];
  for (int i = 1; i < kMaxCurvatureSegments; ++i) {
    const double step = p[kCurvatureValues + i] - p[kCurvatureValues + i - 1];
    if (step == 0.0) continue;
    bool after = true, before = true;
    for (double si : points) {
      const double z = (si - p[kCurvatureStarts + i - 1]) / w;
      after = after && z >= kCurvatureFlatWidths;
      before = before && z <= -kCurvatureFlatWidths;
    }
    if (after) {
      kappa = kappa + step;
    } else if (!before) {
      return std::nullopt;
    }
  }
  return kappa;
}

/// f(κ(s)): with κ a double where the profile is flat over the points of s (flat_curvature), so
/// that a term's derivatives carry no identically zero κ through its arithmetic (on a straight
/// road, most of the lateral terms' work); otherwise with κ of s's type. f returns the same type
/// for either.
template <class T, class F>
decltype(auto) with_curvature(const T& s, const double* p, F&& f) {
  if constexpr (!std::is_same_v<T, double>) {
    if (const std::optional<double> flat = flat_curvature(s, p)) return f(*flat);
  }
  return f(curvature(s, p));
}

/// Below this, 1 − κ y (the Frenet metric factor) is floored smoothly: the model is finite even
/// when a trial trajectory crosses the centre of curvature (it is meaningless there anyway).
inline constexpr double kMetricFloor = 0.1;
inline constexpr double kMetricFloorWidth = 0.02;

/// True where κ is known to be exactly 0 over all points (a double from with_curvature: a
/// straight stretch): terms skip the arithmetic that κ = 0 cancels exactly (bit for bit).
template <class K>
bool straight(const K& kappa) {
  if constexpr (std::is_same_v<K, double>) {
    return kappa == 0.0;
  } else {
    return false;
  }
}

/// The Frenet metric 1 − κ y, floored smoothly (kMetricFloor).
template <class K, class T>
auto frenet_metric(const K& kappa, const T& y) {
  return smooth_floor(1.0 - kappa * y, kMetricFloor, kMetricFloorWidth);
}

/// ṡ = (v cosθ − vy sinθ) / (1 − κ y) from cosθ, sinθ.
template <class K, class T>
T path_speed(const K& kappa, const T& y, const T& c, const T& sn, const T& v, const T& vy) {
  const T along = v * c - vy * sn;
  if (straight(kappa)) return along / frenet_metric(0.0, 0.0);
  return along / frenet_metric(kappa, y);
}

/// θ̇ = r − κ ṡ, the rate of the heading relative to the path.
template <class K, class T>
T heading_rate(const K& kappa, const T& y, const T& c, const T& sn, const T& v, const T& vy, const T& r) {
  if (straight(kappa)) return r;
  return r - kappa * path_speed(kappa, y, c, sn, v, vy);
}

/// Frenet rates of the ego at curvature κ (a double or of the states' type): ṡ, ẏ = v sinθ +
/// vy cosθ and θ̇.
template <class T>
struct FrenetRates {
  T s_dot, y_dot, theta_dot;
};
template <class T, class K>
FrenetRates<T> frenet_rates(const K& kappa, const T& y, const T& theta, const T& v, const T& vy,
                            const T& r) {
  const T c = cos(theta), sn = sin(theta);
  const T s_dot = path_speed(kappa, y, c, sn, v, vy);
  return {s_dot, v * sn + vy * c, straight(kappa) ? r : r - kappa * s_dot};
}

// --- covering circles ---------------------------------------------------------------------------

/// A rectangle of length l and width w covered by n equal circles along its length: centre i is at
/// −l/2 + (i + ½) l/n from the rectangle's centre, radius sqrt((l / 2n)² + (w / 2)²).
inline double circle_offset(double length, int n, int i) {
  return -0.5 * length + (i + 0.5) * length / n;
}
inline double circle_radius(double length, double width, int n) {
  return std::sqrt(square(0.5 * length / n) + square(0.5 * width));
}

/// Calls f(std::integral_constant<int, n>) for n in 1..4 (the circle counts of the
/// configuration), so that terms of n rows get a compile-time output count.
template <class F>
inline void with_circle_count(int n, F&& f) {
  switch (n) {
    case 1: f(std::integral_constant<int, 1>{}); break;
    case 2: f(std::integral_constant<int, 2>{}); break;
    case 3: f(std::integral_constant<int, 3>{}); break;
    case 4: f(std::integral_constant<int, 4>{}); break;
    default: throw std::invalid_argument("[mpcb::primitives] circle count must be 1..4");
  }
}

}  // namespace mpcb::primitives::detail

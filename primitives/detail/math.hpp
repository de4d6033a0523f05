#pragma once
/// Smooth building blocks of the primitives' terms, written once for double and ocp::LaneDual.
/// Internal to the library (and to user primitives that want the same conventions).

#include <array>
#include <cmath>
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

/// Below this, 1 − κ y (the Frenet metric factor) is floored smoothly: the model is finite even
/// when a trial trajectory crosses the centre of curvature (it is meaningless there anyway).
inline constexpr double kMetricFloor = 0.1;
inline constexpr double kMetricFloorWidth = 0.02;

/// Frenet rates of the ego: ṡ = (v cosθ − vy sinθ) / (1 − κ y), ẏ = v sinθ + vy cosθ,
/// θ̇ = r − κ ṡ; and κ(s) itself.
template <class T>
struct FrenetRates {
  T s_dot, y_dot, theta_dot, kappa;
};
template <class T>
FrenetRates<T> frenet_rates(const T& s, const T& y, const T& theta, const T& v, const T& vy,
                            const T& r, const double* curvature_params) {
  const T kappa = curvature(s, curvature_params);
  const T c = cos(theta), sn = sin(theta);
  const T metric = smooth_floor(1.0 - kappa * y, kMetricFloor, kMetricFloorWidth);
  const T s_dot = (v * c - vy * sn) / metric;
  return {s_dot, v * sn + vy * c, r - kappa * s_dot, kappa};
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

#pragma once
/// Second-order forward-mode automatic differentiation with a fixed number of directions.
///
/// A Dual2<N> carries a value, its gradient and its Hessian with respect to N seeded
/// inputs, the upper triangle packed row by row (i ≤ j). Terms
/// written once as templates on the scalar type (the same ones that Dual<N> differentiates once)
/// give their exact second derivatives with it; a solver that linearises the optimality
/// conditions once per update needs nothing else of them.

#include <array>
#include <cmath>

#include "ocp/dual.hpp"

namespace mpcb::ocp {

/// Entries of the packed upper triangle of an N × N symmetric matrix.
constexpr int triangle_size(int n) { return n * (n + 1) / 2; }

namespace detail {
/// Entries of a Dual2<N>: value, gradient, triangle, padded to a multiple of 4 so that every
/// operation is whole vector registers over one flat array.
constexpr int dual2_size(int n) { return (1 + n + triangle_size(n) + 3) / 4 * 4; }
}  // namespace detail

/// Layout of x: x[0] = value, x[1 + i] = ∂/∂a_i, x[1 + N + t] = the Hessian's packed entry t
/// (row-major upper triangle), then zero padding. Operations write their result in place (no
/// struct copies: a Dual2<10> has 68 entries).
template <int N>
struct Dual2 {
  static constexpr int kTriangle = triangle_size(N);
  static constexpr int kSize = detail::dual2_size(N);
  static constexpr int kGradient = 1, kHessian = 1 + N;
  alignas(32) std::array<double, kSize> x;

  Dual2() { x.fill(0.0); }
  Dual2(double value) {  // NOLINT: constants promote implicitly, as for double
    x.fill(0.0);
    x[0] = value;
  }
  /// Entries left unset, for results that the operations below write whole.
  struct Uninitialized {};
  explicit Dual2(Uninitialized) {}

  double v() const { return x[0]; }
  double g(int i) const { return x[static_cast<std::size_t>(kGradient + i)]; }
  double h(int t) const { return x[static_cast<std::size_t>(kHessian + t)]; }
  double& g(int i) { return x[static_cast<std::size_t>(kGradient + i)]; }
};

template <int N>
double value(const Dual2<N>& a) {
  return a.x[0];
}

namespace detail {
/// r.h += c · (a.g ⊗ b.g + b.g ⊗ a.g) over the packed triangle.
template <int N>
inline void add_symmetric_outer(const Dual2<N>& a, const Dual2<N>& b, double c, Dual2<N>& r) {
  const double* ag = a.x.data() + 1;
  const double* bg = b.x.data() + 1;
  double* h = r.x.data() + 1 + N;
  for (int i = 0; i < N; ++i) {
    const double ai = c * ag[i], bi = c * bg[i];
    for (int j = i; j < N; ++j) h[j - i] += ai * bg[j] + bi * ag[j];
    h += N - i;
  }
}
/// r.h += c · a.g ⊗ a.g.
template <int N>
inline void add_outer(const Dual2<N>& a, double c, Dual2<N>& r) {
  const double* ag = a.x.data() + 1;
  double* h = r.x.data() + 1 + N;
  for (int i = 0; i < N; ++i) {
    const double ai = c * ag[i];
    for (int j = i; j < N; ++j) h[j - i] += ai * ag[j];
    h += N - i;
  }
}
/// f(a) with f(a.v) = fv, f' = d1, f'' = d2: g = d1 a.g, h = d1 a.h + d2 a.g ⊗ a.g.
template <int N>
Dual2<N> chain(const Dual2<N>& a, double fv, double d1, double d2) {
  Dual2<N> r{typename Dual2<N>::Uninitialized{}};
  for (int i = 0; i < Dual2<N>::kSize; ++i) r.x[i] = d1 * a.x[i];
  r.x[0] = fv;
  add_outer<N>(a, d2, r);
  return r;
}
}  // namespace detail

template <int N>
Dual2<N> operator-(const Dual2<N>& a) {
  Dual2<N> r{typename Dual2<N>::Uninitialized{}};
  for (int i = 0; i < Dual2<N>::kSize; ++i) r.x[i] = -a.x[i];
  return r;
}
template <int N>
Dual2<N> operator+(const Dual2<N>& a, const Dual2<N>& b) {
  Dual2<N> r{typename Dual2<N>::Uninitialized{}};
  for (int i = 0; i < Dual2<N>::kSize; ++i) r.x[i] = a.x[i] + b.x[i];
  return r;
}
template <int N>
Dual2<N> operator-(const Dual2<N>& a, const Dual2<N>& b) {
  Dual2<N> r{typename Dual2<N>::Uninitialized{}};
  for (int i = 0; i < Dual2<N>::kSize; ++i) r.x[i] = a.x[i] - b.x[i];
  return r;
}
template <int N>
Dual2<N> operator*(const Dual2<N>& a, const Dual2<N>& b) {
  // (ab)' = a'b + ab', (ab)'' = a''b + ab'' + a'⊗b' + b'⊗a'; the value lane by the same formula
  // would be 2ab: set it after.
  Dual2<N> r{typename Dual2<N>::Uninitialized{}};
  const double av = a.x[0], bv = b.x[0];
  for (int i = 0; i < Dual2<N>::kSize; ++i) r.x[i] = a.x[i] * bv + av * b.x[i];
  r.x[0] = av * bv;
  detail::add_symmetric_outer<N>(a, b, 1.0, r);
  return r;
}
template <int N>
Dual2<N> operator/(const Dual2<N>& a, const Dual2<N>& b) {
  // a · (1/b): 1/x has f' = −1/x², f'' = 2/x³.
  const double inv = 1.0 / b.x[0];
  return a * detail::chain(b, inv, -inv * inv, 2.0 * inv * inv * inv);
}
template <int N>
Dual2<N> operator+(const Dual2<N>& a, double b) {
  Dual2<N> r = a;
  r.x[0] += b;
  return r;
}
template <int N>
Dual2<N> operator+(double a, const Dual2<N>& b) {
  return b + a;
}
template <int N>
Dual2<N> operator-(const Dual2<N>& a, double b) {
  Dual2<N> r = a;
  r.x[0] -= b;
  return r;
}
template <int N>
Dual2<N> operator-(double a, const Dual2<N>& b) {
  Dual2<N> r{typename Dual2<N>::Uninitialized{}};
  for (int i = 0; i < Dual2<N>::kSize; ++i) r.x[i] = -b.x[i];
  r.x[0] += a;
  return r;
}
template <int N>
Dual2<N> operator*(const Dual2<N>& a, double b) {
  Dual2<N> r{typename Dual2<N>::Uninitialized{}};
  for (int i = 0; i < Dual2<N>::kSize; ++i) r.x[i] = a.x[i] * b;
  return r;
}
template <int N>
Dual2<N> operator*(double a, const Dual2<N>& b) {
  return b * a;
}
template <int N>
Dual2<N> operator/(const Dual2<N>& a, double b) {
  return a * (1.0 / b);
}
template <int N>
Dual2<N> operator/(double a, const Dual2<N>& b) {
  const double inv = 1.0 / b.x[0];
  const double q = a * inv;
  return detail::chain(b, q, -q * inv, 2.0 * q * inv * inv);
}

template <int N>
bool operator<(const Dual2<N>& a, const Dual2<N>& b) {
  return a.x[0] < b.x[0];
}
template <int N>
bool operator>(const Dual2<N>& a, const Dual2<N>& b) {
  return a.x[0] > b.x[0];
}

template <int N>
Dual2<N> sin(const Dual2<N>& a) {
  const double s = std::sin(a.x[0]), c = std::cos(a.x[0]);
  return detail::chain(a, s, c, -s);
}
template <int N>
Dual2<N> cos(const Dual2<N>& a) {
  const double s = std::sin(a.x[0]), c = std::cos(a.x[0]);
  return detail::chain(a, c, -s, -c);
}
template <int N>
Dual2<N> tan(const Dual2<N>& a) {
  const double t = std::tan(a.x[0]);
  const double d1 = 1.0 + t * t;
  return detail::chain(a, t, d1, 2.0 * t * d1);
}
template <int N>
Dual2<N> atan(const Dual2<N>& a) {
  const double q = 1.0 / (1.0 + a.x[0] * a.x[0]);
  return detail::chain(a, std::atan(a.x[0]), q, -2.0 * a.x[0] * q * q);
}
template <int N>
Dual2<N> atan2(const Dual2<N>& y, const Dual2<N>& x) {
  // ∂/∂y = x/r², ∂/∂x = −y/r²; ∂²/∂y² = −2xy/r⁴ = −∂²/∂x², ∂²/∂x∂y = (y² − x²)/r⁴.
  const double xv = x.x[0], yv = y.x[0];
  const double r2 = xv * xv + yv * yv, r4 = r2 * r2;
  const double fy = xv / r2, fx = -yv / r2;
  const double fyy = -2.0 * xv * yv / r4, fxy = (yv * yv - xv * xv) / r4;
  Dual2<N> r{typename Dual2<N>::Uninitialized{}};
  for (int i = 0; i < Dual2<N>::kSize; ++i) r.x[i] = fy * y.x[i] + fx * x.x[i];
  r.x[0] = std::atan2(yv, xv);
  detail::add_outer<N>(y, fyy, r);
  detail::add_outer<N>(x, -fyy, r);
  detail::add_symmetric_outer<N>(x, y, fxy, r);
  return r;
}
template <int N>
Dual2<N> sqrt(const Dual2<N>& a) {
  const double s = std::sqrt(a.x[0]);
  const double d1 = 0.5 / s;
  return detail::chain(a, s, d1, -0.5 * d1 / a.x[0]);
}
template <int N>
Dual2<N> exp(const Dual2<N>& a) {
  const double e = std::exp(a.x[0]);
  return detail::chain(a, e, e, e);
}
template <int N>
Dual2<N> log(const Dual2<N>& a) {
  const double inv = 1.0 / a.x[0];
  return detail::chain(a, std::log(a.x[0]), inv, -inv * inv);
}
template <int N>
Dual2<N> tanh(const Dual2<N>& a) {
  const double t = std::tanh(a.x[0]);
  const double d1 = 1.0 - t * t;
  return detail::chain(a, t, d1, -2.0 * t * d1);
}
template <int N>
Dual2<N> square(const Dual2<N>& a) {
  return detail::chain(a, a.x[0] * a.x[0], 2.0 * a.x[0], 2.0);
}

}  // namespace mpcb::ocp

#pragma once
/// Forward-mode automatic differentiation with a fixed number of directions.
///
/// A Dual<N> carries a value v and its derivatives d[0..N) with respect to N seeded inputs.
/// Primitive functions are written once as templates on the scalar type; instantiated with
/// double they give values, with Dual<K> (K = number of arguments the term reads) they give the
/// exact Jacobian. The math functions below are found by argument-dependent lookup, so a term
/// written with unqualified `sin(x)`, `sqrt(x)` works for both scalars.

#include <array>
#include <cmath>

namespace mpcb::ocp {

// The double overloads live beside the Dual ones, so that unqualified calls inside this namespace
// (and namespaces nested in it) find both.
using std::atan;
using std::atan2;
using std::cos;
using std::exp;
using std::log;
using std::sin;
using std::sqrt;
using std::tan;
using std::tanh;

template <int N>
struct Dual {
  // d first: the derivative lanes start on the struct's alignment, so the wide loads and stores
  // of d never straddle the scalar v (a partial store followed by a wide load stalls).
  std::array<double, N> d{};
  double v = 0.0;

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants promote implicitly, as for double

  /// The i-th independent variable with value `value`.
  static Dual variable(double value, int i) {
    Dual x(value);
    for (int j = 0; j < N; ++j) x.d[static_cast<std::size_t>(j)] = j == i ? 1.0 : 0.0;
    return x;
  }

  Dual& operator+=(const Dual& b) {
    v += b.v;
    for (int i = 0; i < N; ++i) d[i] += b.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& b) {
    v -= b.v;
    for (int i = 0; i < N; ++i) d[i] -= b.d[i];
    return *this;
  }
  Dual& operator*=(const Dual& b) {
    for (int i = 0; i < N; ++i) d[i] = d[i] * b.v + v * b.d[i];
    v *= b.v;
    return *this;
  }
  Dual& operator/=(const Dual& b) {
    const double inv = 1.0 / b.v;
    const double q = v * inv;
    for (int i = 0; i < N; ++i) d[i] = (d[i] - q * b.d[i]) * inv;
    v = q;
    return *this;
  }
};

/// value(x): the plain value of a scalar, for branches on the value inside templated terms.
inline double value(double x) { return x; }
template <int N>
double value(const Dual<N>& x) {
  return x.v;
}

namespace detail {
/// Chain rule for a unary function: result has value fv and derivative dfdx * x.d.
template <int N>
Dual<N> chain(const Dual<N>& x, double fv, double dfdx) {
  Dual<N> r(fv);
  for (int i = 0; i < N; ++i) r.d[i] = dfdx * x.d[i];
  return r;
}
}  // namespace detail

template <int N>
Dual<N> operator-(const Dual<N>& a) {
  return detail::chain(a, -a.v, -1.0);
}
template <int N>
Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  return a += b;
}
template <int N>
Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  return a -= b;
}
template <int N>
Dual<N> operator*(Dual<N> a, const Dual<N>& b) {
  return a *= b;
}
template <int N>
Dual<N> operator/(Dual<N> a, const Dual<N>& b) {
  return a /= b;
}
// Mixed operations with constants skip the derivative work of the constant.
template <int N>
Dual<N> operator+(Dual<N> a, double b) {
  a.v += b;
  return a;
}
template <int N>
Dual<N> operator+(double a, Dual<N> b) {
  b.v += a;
  return b;
}
template <int N>
Dual<N> operator-(Dual<N> a, double b) {
  a.v -= b;
  return a;
}
template <int N>
Dual<N> operator-(double a, const Dual<N>& b) {
  return detail::chain(b, a - b.v, -1.0);
}
template <int N>
Dual<N> operator*(Dual<N> a, double b) {
  a.v *= b;
  for (int i = 0; i < N; ++i) a.d[i] *= b;
  return a;
}
template <int N>
Dual<N> operator*(double a, Dual<N> b) {
  return b * a;
}
template <int N>
Dual<N> operator/(Dual<N> a, double b) {
  return a * (1.0 / b);
}
template <int N>
Dual<N> operator/(double a, const Dual<N>& b) {
  const double q = a / b.v;
  return detail::chain(b, q, -q / b.v);
}

template <int N>
bool operator<(const Dual<N>& a, const Dual<N>& b) {
  return a.v < b.v;
}
template <int N>
bool operator>(const Dual<N>& a, const Dual<N>& b) {
  return a.v > b.v;
}

template <int N>
Dual<N> sin(const Dual<N>& x) {
  return detail::chain(x, std::sin(x.v), std::cos(x.v));
}
template <int N>
Dual<N> cos(const Dual<N>& x) {
  return detail::chain(x, std::cos(x.v), -std::sin(x.v));
}
template <int N>
Dual<N> tan(const Dual<N>& x) {
  const double t = std::tan(x.v);
  return detail::chain(x, t, 1.0 + t * t);
}
template <int N>
Dual<N> atan(const Dual<N>& x) {
  return detail::chain(x, std::atan(x.v), 1.0 / (1.0 + x.v * x.v));
}
template <int N>
Dual<N> atan2(const Dual<N>& y, const Dual<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  Dual<N> r(std::atan2(y.v, x.v));
  for (int i = 0; i < N; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / r2;
  return r;
}
template <int N>
Dual<N> sqrt(const Dual<N>& x) {
  const double s = std::sqrt(x.v);
  return detail::chain(x, s, 0.5 / s);
}
template <int N>
Dual<N> exp(const Dual<N>& x) {
  const double e = std::exp(x.v);
  return detail::chain(x, e, e);
}
template <int N>
Dual<N> log(const Dual<N>& x) {
  return detail::chain(x, std::log(x.v), 1.0 / x.v);
}
template <int N>
Dual<N> tanh(const Dual<N>& x) {
  const double t = std::tanh(x.v);
  return detail::chain(x, t, 1.0 - t * t);
}

/// x², written once for both scalars.
template <class T>
T square(const T& x) {
  return x * x;
}
/// x² of a Dual: one product per derivative lane ((2x)·dx) instead of the general product's two.
template <int N>
Dual<N> square(const Dual<N>& x) {
  return detail::chain(x, x.v * x.v, 2.0 * x.v);
}

}  // namespace mpcb::ocp

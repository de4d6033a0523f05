#pragma once
/// Forward-mode AD of L points at once, of first or second order: one term evaluated at L stages
/// of a horizon in SIMD lanes.
///
/// A LaneDual<Order, N, L> carries, for each of L independent points, a value, its gradient in N
/// seeded directions and (Order 2) the upper triangle of its Hessian packed row by row (i ≤ j),
/// with DualLanes<N, L> = LaneDual<1, N, L> and Dual2Lanes<N, L> = LaneDual<2, N, L>. Entry e of
/// every lane is stored side by side (x[e][0 … L)), so each operation is a loop over entries whose
/// body is one vector instruction over the lanes: the triangle's outer products, which vectorise
/// poorly inside one point (N(N+1)/2 entries of irregular length), become whole registers.
///
/// Branches on values (`if (value(z) > c)`, `a < b`) stay legal in terms: a comparison gives a
/// LaneCondition, which converts to bool when every lane agrees. When the lanes disagree it
/// records the divergence (detail::lanes_diverged) and the caller evaluates each point again alone
/// (all lanes filled with the same point, so every lane agrees): every point's result is the
/// same whichever points shared its lanes.
///
/// Terms are written once as templates on the scalar type: with double they give values, with a
/// LaneDual their exact derivatives. The math functions are found by argument-dependent lookup,
/// so a term written with unqualified `sin(x)`, `sqrt(x)` works for every scalar.

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include <xsimd/xsimd.hpp>

namespace mpcb::ocp {

// The double overloads live beside the LaneDual ones, so that unqualified calls inside this
// namespace (and namespaces nested in it) find both.
using std::atan;
using std::atan2;
using std::cos;
using std::exp;
using std::log;
using std::sin;
using std::sqrt;
using std::tan;
using std::tanh;

/// value(x): the plain value of a scalar, for branches on the value inside templated terms.
inline double value(double x) { return x; }
/// x², written once for every scalar (LaneDual has its own, cheaper one).
template <class T>
T square(const T& x) {
  return x * x;
}

/// Points a batched evaluation puts in the lanes of one LaneDual: one AVX-512 register of
/// doubles, two AVX2 ones.
inline constexpr int kLanes = 8;

/// Entries of the packed upper triangle of an N × N symmetric matrix.
constexpr int triangle_size(int n) { return n * (n + 1) / 2; }

namespace detail {
/// Set by a LaneCondition whose lanes disagree; cleared by the batch loop of the evaluation.
inline thread_local bool lanes_diverged = false;
}  // namespace detail

/// The outcome of a comparison, lane by lane (bit l = lane l).
template <int L>
struct LaneCondition {
  std::uint32_t mask = 0;
  // Implicit, as a comparison of doubles: terms branch on it.
  operator bool() const {  // NOLINT(google-explicit-constructor)
    constexpr std::uint32_t kAll = L == 32 ? ~0u : (1u << L) - 1u;
    if (mask != 0u && mask != kAll) detail::lanes_diverged = true;
    return (mask & 1u) != 0u;
  }
};

/// The values of the L lanes, for branches only (there is no arithmetic on it).
template <int L>
struct LaneValues {
  std::array<double, L> v;
};

#define MPCB_LANE_COMPARE(op)                                                          \
  template <int L>                                                                     \
  LaneCondition<L> operator op(const LaneValues<L>& a, double b) {                     \
    LaneCondition<L> c;                                                                \
    for (int l = 0; l < L; ++l) c.mask |= static_cast<std::uint32_t>(a.v[l] op b) << l; \
    return c;                                                                          \
  }                                                                                    \
  template <int L>                                                                     \
  LaneCondition<L> operator op(double a, const LaneValues<L>& b) {                     \
    LaneCondition<L> c;                                                                \
    for (int l = 0; l < L; ++l) c.mask |= static_cast<std::uint32_t>(a op b.v[l]) << l; \
    return c;                                                                          \
  }                                                                                    \
  template <int L>                                                                     \
  LaneCondition<L> operator op(const LaneValues<L>& a, const LaneValues<L>& b) {       \
    LaneCondition<L> c;                                                                \
    for (int l = 0; l < L; ++l) c.mask |= static_cast<std::uint32_t>(a.v[l] op b.v[l]) << l; \
    return c;                                                                          \
  }
MPCB_LANE_COMPARE(<)
MPCB_LANE_COMPARE(>)
MPCB_LANE_COMPARE(<=)
MPCB_LANE_COMPARE(>=)
#undef MPCB_LANE_COMPARE

/// Layout: x[0] values, x[1 + i] ∂/∂a_i, x[1 + N + t] the Hessian's packed entry t; each entry
/// one row of L lanes. Operations write their result in place.
template <int Order, int N, int L>
struct LaneDual {
  static_assert(Order == 1 || Order == 2, "first or second order");
  static constexpr int kTriangle = Order == 2 ? triangle_size(N) : 0;
  static constexpr int kEntries = 1 + N + kTriangle;
  static constexpr int kGradient = 1, kHessian = 1 + N;
  alignas(64) double x[kEntries][L];

  LaneDual() { fill(0.0); }
  LaneDual(double value) {  // NOLINT: constants promote implicitly, as for double
    fill(0.0);
    for (int l = 0; l < L; ++l) x[0][l] = value;
  }
  /// Entries left unset, for results that the operations below write whole.
  struct Uninitialized {};
  explicit LaneDual(Uninitialized) {}

 private:
  void fill(double c) {
    for (int e = 0; e < kEntries; ++e)
      for (int l = 0; l < L; ++l) x[e][l] = c;
  }
};
template <int N, int L>
using DualLanes = LaneDual<1, N, L>;
template <int N, int L>
using Dual2Lanes = LaneDual<2, N, L>;

template <int O, int N, int L>
LaneValues<L> value(const LaneDual<O, N, L>& a) {
  LaneValues<L> r;
  for (int l = 0; l < L; ++l) r.v[l] = a.x[0][l];
  return r;
}
template <int O, int N, int L>
LaneCondition<L> operator<(const LaneDual<O, N, L>& a, const LaneDual<O, N, L>& b) {
  return value(a) < value(b);
}
template <int O, int N, int L>
LaneCondition<L> operator>(const LaneDual<O, N, L>& a, const LaneDual<O, N, L>& b) {
  return value(a) > value(b);
}

namespace detail {
/// r.h += c · (a.g ⊗ b.g + b.g ⊗ a.g) over the packed triangle, lane by lane.
template <int O, int N, int L>
inline void add_symmetric_outer(const LaneDual<O, N, L>& a, const LaneDual<O, N, L>& b,
                                const double (&c)[L], LaneDual<O, N, L>& r) {
  if constexpr (O == 1) return;
  int t = LaneDual<O, N, L>::kHessian;
  for (int i = 0; i < N; ++i) {
    double ai[L], bi[L];
    for (int l = 0; l < L; ++l) {
      ai[l] = c[l] * a.x[1 + i][l];
      bi[l] = c[l] * b.x[1 + i][l];
    }
    for (int j = i; j < N; ++j, ++t)
      for (int l = 0; l < L; ++l) r.x[t][l] += ai[l] * b.x[1 + j][l] + bi[l] * a.x[1 + j][l];
  }
}
/// r.h += c · a.g ⊗ a.g.
template <int O, int N, int L>
inline void add_outer(const LaneDual<O, N, L>& a, const double (&c)[L], LaneDual<O, N, L>& r) {
  if constexpr (O == 1) return;
  int t = LaneDual<O, N, L>::kHessian;
  for (int i = 0; i < N; ++i) {
    double ai[L];
    for (int l = 0; l < L; ++l) ai[l] = c[l] * a.x[1 + i][l];
    for (int j = i; j < N; ++j, ++t)
      for (int l = 0; l < L; ++l) r.x[t][l] += ai[l] * a.x[1 + j][l];
  }
}
/// f(a) with, per lane, f(a.v) = fv, f' = d1, f'' = d2: g = d1 a.g, h = d1 a.h + d2 a.g ⊗ a.g.
template <int O, int N, int L>
LaneDual<O, N, L> chain(const LaneDual<O, N, L>& a, const double (&fv)[L], const double (&d1)[L],
                       const double (&d2)[L]) {
  LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
  for (int l = 0; l < L; ++l) r.x[0][l] = fv[l];
  for (int e = 1; e < LaneDual<O, N, L>::kEntries; ++e)
    for (int l = 0; l < L; ++l) r.x[e][l] = d1[l] * a.x[e][l];
  add_outer(a, d2, r);
  return r;
}
/// c − a.
template <int O, int N, int L>
LaneDual<O, N, L> subtract_from(double c, const LaneDual<O, N, L>& a) {
  LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
  for (int e = 0; e < LaneDual<O, N, L>::kEntries; ++e)
    for (int l = 0; l < L; ++l) r.x[e][l] = -a.x[e][l];
  for (int l = 0; l < L; ++l) r.x[0][l] = c - a.x[0][l];
  return r;
}
}  // namespace detail

template <int O, int N, int L>
LaneDual<O, N, L> operator-(const LaneDual<O, N, L>& a) {
  LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
  for (int e = 0; e < LaneDual<O, N, L>::kEntries; ++e)
    for (int l = 0; l < L; ++l) r.x[e][l] = -a.x[e][l];
  return r;
}
template <int O, int N, int L>
LaneDual<O, N, L> operator+(const LaneDual<O, N, L>& a, const LaneDual<O, N, L>& b) {
  LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
  for (int e = 0; e < LaneDual<O, N, L>::kEntries; ++e)
    for (int l = 0; l < L; ++l) r.x[e][l] = a.x[e][l] + b.x[e][l];
  return r;
}
template <int O, int N, int L>
LaneDual<O, N, L> operator-(const LaneDual<O, N, L>& a, const LaneDual<O, N, L>& b) {
  LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
  for (int e = 0; e < LaneDual<O, N, L>::kEntries; ++e)
    for (int l = 0; l < L; ++l) r.x[e][l] = a.x[e][l] - b.x[e][l];
  return r;
}
template <int O, int N, int L>
LaneDual<O, N, L> operator*(const LaneDual<O, N, L>& a, const LaneDual<O, N, L>& b) {
  // (ab)' = a'b + ab', (ab)'' = a''b + ab'' + a'⊗b' + b'⊗a'.
  LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
  for (int l = 0; l < L; ++l) r.x[0][l] = a.x[0][l] * b.x[0][l];
  for (int e = 1; e < LaneDual<O, N, L>::kEntries; ++e)
    for (int l = 0; l < L; ++l) r.x[e][l] = a.x[e][l] * b.x[0][l] + a.x[0][l] * b.x[e][l];
  double one[L];
  for (int l = 0; l < L; ++l) one[l] = 1.0;
  detail::add_symmetric_outer(a, b, one, r);
  return r;
}
template <int O, int N, int L>
LaneDual<O, N, L> operator/(const LaneDual<O, N, L>& a, const LaneDual<O, N, L>& b) {
  if constexpr (O == 1) {
    // q = a·(1/b), q' = (a' − q b') / b: one division per lane, none per entry.
    LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
    double inv[L], q[L];
    for (int l = 0; l < L; ++l) {
      inv[l] = 1.0 / b.x[0][l];
      q[l] = a.x[0][l] * inv[l];
      r.x[0][l] = q[l];
    }
    for (int e = 1; e < LaneDual<O, N, L>::kEntries; ++e)
      for (int l = 0; l < L; ++l) r.x[e][l] = (a.x[e][l] - q[l] * b.x[e][l]) * inv[l];
    return r;
  } else {
    // a · (1/b): 1/x has f' = −1/x², f'' = 2/x³.
    double inv[L], d1[L], d2[L];
    for (int l = 0; l < L; ++l) {
      inv[l] = 1.0 / b.x[0][l];
      d1[l] = -inv[l] * inv[l];
      d2[l] = 2.0 * inv[l] * inv[l] * inv[l];
    }
    return a * detail::chain(b, inv, d1, d2);
  }
}
template <int O, int N, int L>
LaneDual<O, N, L> operator+(const LaneDual<O, N, L>& a, double b) {
  LaneDual<O, N, L> r = a;
  for (int l = 0; l < L; ++l) r.x[0][l] += b;
  return r;
}
template <int O, int N, int L>
LaneDual<O, N, L> operator+(double a, const LaneDual<O, N, L>& b) {
  return b + a;
}
template <int O, int N, int L>
LaneDual<O, N, L> operator-(const LaneDual<O, N, L>& a, double b) {
  LaneDual<O, N, L> r = a;
  for (int l = 0; l < L; ++l) r.x[0][l] -= b;
  return r;
}
template <int O, int N, int L>
LaneDual<O, N, L> operator-(double a, const LaneDual<O, N, L>& b) {
  return detail::subtract_from(a, b);
}
template <int O, int N, int L>
LaneDual<O, N, L> operator*(const LaneDual<O, N, L>& a, double b) {
  LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
  for (int e = 0; e < LaneDual<O, N, L>::kEntries; ++e)
    for (int l = 0; l < L; ++l) r.x[e][l] = a.x[e][l] * b;
  return r;
}
template <int O, int N, int L>
LaneDual<O, N, L> operator*(double a, const LaneDual<O, N, L>& b) {
  return b * a;
}
template <int O, int N, int L>
LaneDual<O, N, L> operator/(const LaneDual<O, N, L>& a, double b) {
  return a * (1.0 / b);
}
template <int O, int N, int L>
LaneDual<O, N, L> operator/(double a, const LaneDual<O, N, L>& b) {
  double q[L], d1[L], d2[L];
  for (int l = 0; l < L; ++l) {
    if constexpr (O == 1) {
      q[l] = a / b.x[0][l];
      d1[l] = -q[l] / b.x[0][l];
      d2[l] = 0.0;
    } else {
      const double inv = 1.0 / b.x[0][l];
      q[l] = a * inv;
      d1[l] = -q[l] * inv;
      d2[l] = 2.0 * q[l] * inv * inv;
    }
  }
  return detail::chain(b, q, d1, d2);
}

namespace detail {
/// The widest vector of doubles the build targets (AVX-512: eight, AVX2: four).
using LaneBatch = xsimd::batch<double>;

/// out = op(in) over L lanes, a vector at a time: the transcendental functions of a term are then
/// vector code (xsimd), not one libm call per lane. Each lane's result depends on its own value
/// only, so a point's derivatives stay the same whichever points share its lanes.
template <int L, class Op>
inline void vector_map(const double* in, double* out, Op op) {
  constexpr int kWidth = static_cast<int>(LaneBatch::size);
  if constexpr (L % kWidth == 0) {
    for (int l = 0; l < L; l += kWidth) op(LaneBatch::load_unaligned(in + l)).store_unaligned(out + l);
  } else {
    for (int l = 0; l < L; ++l) out[l] = op(in[l]);  // xsimd's scalar overloads
  }
}
template <int L>
inline void vector_sincos(const double* in, double* s, double* c) {
  constexpr int kWidth = static_cast<int>(LaneBatch::size);
  if constexpr (L % kWidth == 0) {
    for (int l = 0; l < L; l += kWidth) {
      const auto sc = xsimd::sincos(LaneBatch::load_unaligned(in + l));
      sc.first.store_unaligned(s + l);
      sc.second.store_unaligned(c + l);
    }
  } else {
    for (int l = 0; l < L; ++l) {
      s[l] = std::sin(in[l]);
      c[l] = std::cos(in[l]);
    }
  }
}
}  // namespace detail

/// A unary function from its value and first two derivatives at each lane's value.
#define MPCB_LANE_UNARY(name, ...)                                            \
  template <int O, int N, int L>                                               \
  LaneDual<O, N, L> name(const LaneDual<O, N, L>& a) {                           \
    double f[L], d1[L], d2[L];                                                 \
    for (int l = 0; l < L; ++l) {                                              \
      const double v = a.x[0][l];                                              \
      __VA_ARGS__                                                              \
    }                                                                          \
    return detail::chain(a, f, d1, d2);                                        \
  }
/// sin and cos from one vector sincos over the lanes.
template <int O, int N, int L>
LaneDual<O, N, L> sin(const LaneDual<O, N, L>& a) {
  double s[L], c[L], minus_s[L];
  detail::vector_sincos<L>(a.x[0], s, c);
  for (int l = 0; l < L; ++l) minus_s[l] = -s[l];
  return detail::chain(a, s, c, minus_s);
}
template <int O, int N, int L>
LaneDual<O, N, L> cos(const LaneDual<O, N, L>& a) {
  double s[L], c[L], minus_s[L], minus_c[L];
  detail::vector_sincos<L>(a.x[0], s, c);
  for (int l = 0; l < L; ++l) {
    minus_s[l] = -s[l];
    minus_c[l] = -c[l];
  }
  return detail::chain(a, c, minus_s, minus_c);
}
/// A unary function whose value comes for all lanes at once (VALUE fills f from the values v),
/// then its two derivatives lane by lane.
#define MPCB_LANE_UNARY_VECTOR(name, VALUE, ...)                              \
  template <int O, int N, int L>                                               \
  LaneDual<O, N, L> name(const LaneDual<O, N, L>& a) {                           \
    double f[L], d1[L], d2[L];                                                 \
    const double* v = a.x[0];                                                  \
    VALUE;                                                                     \
    for (int l = 0; l < L; ++l) {                                              \
      __VA_ARGS__                                                              \
    }                                                                          \
    return detail::chain(a, f, d1, d2);                                        \
  }
MPCB_LANE_UNARY_VECTOR(tan, detail::vector_map<L>(v, f, [](const auto& b) { return xsimd::tan(b); }), {
  d1[l] = 1.0 + f[l] * f[l]; d2[l] = 2.0 * f[l] * d1[l];
})
MPCB_LANE_UNARY_VECTOR(atan, detail::vector_map<L>(v, f, [](const auto& b) { return xsimd::atan(b); }), {
  const double q = 1.0 / (1.0 + v[l] * v[l]);
  d1[l] = q; d2[l] = -2.0 * v[l] * q * q;
})
MPCB_LANE_UNARY_VECTOR(exp, detail::vector_map<L>(v, f, [](const auto& b) { return xsimd::exp(b); }), {
  d1[l] = f[l]; d2[l] = f[l];
})
MPCB_LANE_UNARY_VECTOR(log, detail::vector_map<L>(v, f, [](const auto& b) { return xsimd::log(b); }), {
  const double inv = 1.0 / v[l];
  d1[l] = inv; d2[l] = -inv * inv;
})
MPCB_LANE_UNARY_VECTOR(tanh, detail::vector_map<L>(v, f, [](const auto& b) { return xsimd::tanh(b); }), {
  d1[l] = 1.0 - f[l] * f[l]; d2[l] = -2.0 * f[l] * d1[l];
})
#undef MPCB_LANE_UNARY_VECTOR
MPCB_LANE_UNARY(sqrt, {
  const double s = std::sqrt(v);
  f[l] = s; d1[l] = 0.5 / s; d2[l] = -0.5 * d1[l] / v;
})
MPCB_LANE_UNARY(square, {
  f[l] = v * v; d1[l] = 2.0 * v; d2[l] = 2.0;
})
#undef MPCB_LANE_UNARY

template <int O, int N, int L>
LaneDual<O, N, L> atan2(const LaneDual<O, N, L>& y, const LaneDual<O, N, L>& x) {
  if constexpr (O == 1) {
    LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
    double r2[L];
    for (int l = 0; l < L; ++l) {
      r2[l] = x.x[0][l] * x.x[0][l] + y.x[0][l] * y.x[0][l];
      r.x[0][l] = std::atan2(y.x[0][l], x.x[0][l]);
    }
    for (int e = 1; e < LaneDual<O, N, L>::kEntries; ++e)
      for (int l = 0; l < L; ++l) r.x[e][l] = (x.x[0][l] * y.x[e][l] - y.x[0][l] * x.x[e][l]) / r2[l];
    return r;
  }
  // ∂/∂y = x/r², ∂/∂x = −y/r²; ∂²/∂y² = −2xy/r⁴ = −∂²/∂x², ∂²/∂x∂y = (y² − x²)/r⁴.
  double fy[L], fx[L], fyy[L], mfyy[L], fxy[L];
  LaneDual<O, N, L> r{typename LaneDual<O, N, L>::Uninitialized{}};
  for (int l = 0; l < L; ++l) {
    const double xv = x.x[0][l], yv = y.x[0][l];
    const double r2 = xv * xv + yv * yv, r4 = r2 * r2;
    fy[l] = xv / r2;
    fx[l] = -yv / r2;
    fyy[l] = -2.0 * xv * yv / r4;
    mfyy[l] = -fyy[l];
    fxy[l] = (yv * yv - xv * xv) / r4;
  }
  for (int e = 1; e < LaneDual<O, N, L>::kEntries; ++e)
    for (int l = 0; l < L; ++l) r.x[e][l] = fy[l] * y.x[e][l] + fx[l] * x.x[e][l];
  for (int l = 0; l < L; ++l) r.x[0][l] = std::atan2(y.x[0][l], x.x[0][l]);
  detail::add_outer(y, fyy, r);
  detail::add_outer(x, mfyy, r);
  detail::add_symmetric_outer(x, y, fxy, r);
  return r;
}

}  // namespace mpcb::ocp

#pragma once
/// A small vector function y = F(a; p) of K scalar arguments and the parameters p of the
/// primitive it belongs to, with its exact Jacobian dy/da by forward-mode AD.
///
/// Dynamics, cost terms and constraint terms are all Functions; what differs is how the composed
/// problem reads their outputs. A Function never knows where its arguments live in the state:
/// the composed problem gathers them by index.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ocp/lane_dual.hpp"

namespace mpcb::ocp {

namespace detail {
/// Function::euler_steps' loop around `eval(a, f)`, F at one point (K arguments, M outputs, at
/// most kWidest each): the default passes value(), AutoDiffFunction its functor.
template <int kWidest, class Eval>
void euler_loop(int n, int K, int M, double dtau, const int* args, double* x, int stride, Eval&& eval) {
  double a[kWidest], f[kWidest];
  for (int k = 0; k < n; ++k) {
    const double* xk = x + static_cast<std::ptrdiff_t>(k) * stride;
    double* next = x + static_cast<std::ptrdiff_t>(k + 1) * stride;
    for (int i = 0; i < K; ++i) a[i] = xk[args[i]];
    eval(static_cast<const double*>(a), static_cast<double*>(f));
    for (int r = 0; r < M; ++r) next[r] = xk[r] + dtau * f[r];
  }
}
}  // namespace detail

class Function {
 public:
  virtual ~Function() = default;
  virtual int num_args() const = 0;
  virtual int num_outputs() const = 0;
  /// y[0..M) = F(a[0..K); p).
  virtual void value(const double* a, const double* p, double* y) const = 0;
  /// y as in value(), and jac (M x K, row-major) = dy/da.
  virtual void jacobian(const double* a, const double* p, double* y, double* jac) const = 0;

  /// jacobian() at n points in one call, with derivatives in S = num_seeds argument directions
  /// only: `seeds` are ascending argument positions (S ≤ K; S = K with seeds 0…K−1 is the full
  /// Jacobian). a: n × K (point major); y: n × M; jac: n × (M × S), row-major per point, columns
  /// in seed order. Values and the chosen columns equal jacobian()'s to rounding (each seed
  /// count is its own instantiation of the AD, where the compiler may fuse other multiply-adds). Lets a problem evaluate one term over all stages of a horizon
  /// in one virtual call, and skip the directions of arguments no solver differentiates (agent
  /// states). The default loops over jacobian().
  virtual void jacobian_batch(int n, const double* a, const double* p, int num_seeds,
                              const int* seeds, double* y, double* jac) const;

  /// jacobian_batch() and the second derivatives in the same S directions: hess is n × M × T,
  /// T = S(S+1)/2, per output the upper triangle of ∂²y/∂a_s∂a_t (s ≤ t, seed order) packed row
  /// by row. AutoDiffFunction computes them exactly; this default, for Functions written by hand,
  /// differentiates jacobian() by central differences.
  virtual void hessian_batch(int n, const double* a, const double* p, int num_seeds,
                             const int* seeds, double* y, double* jac, double* hess) const;

  /// The penalty ψ of an inequality row with its first two derivatives, `count` values of row
  /// `row` at once: psi, slope (ψ') and curvature (ψ'') get `count` entries each.
  struct RowPenalty {
    void (*apply)(const void* self, int row, const double* g, int count, double* psi, double* slope,
                  double* curvature);
    const void* self;
  };
  /// What penalized_batch() differentiates: ∇Σψ only; also ∇²Σψ = Σ ψ''∇g∇gᵀ + ψ'∇²g; or the
  /// Gauss–Newton part Σ ψ''∇g∇gᵀ only (the rows differentiated once).
  enum class PenaltyDerivatives { kGradient, kHessian, kGaussNewton };

  /// An optional output of penalized_batch(): the derivative of its gradient along a direction
  /// of the arguments, d/dε ∇Σ_r ψ(y_r(a + ε t)) at ε = 0, in the S seeded directions (gradient:
  /// n × S), t per point (direction: n × K; a solver moves the arguments it does not seed, an
  /// agent's predicted state). The default is a forward difference of step `step` (both points at
  /// first order); a Function may compute it exactly in the same pass.
  struct GradientTangent {
    const double* direction;
    double step;
    double* gradient;
  };

  /// The rows y_r(a) of an inequality term through a penalty, summed, at n points: psi (n × M)
  /// gets ψ(y_r) per row (row indices row0 + r), grad (n × S) ∇Σ_r ψ(y_r) in the S seeded
  /// directions, and hess (n × T, unless kGradient) its packed upper triangle; with a tangent
  /// (else nullptr), its gradient too. Equal, to rounding, to hessian_batch()/jacobian_batch()
  /// followed by the chain rule; AutoDiffFunction reduces the rows inside the lanes, so that only
  /// one gradient and triangle per point leave them.
  virtual void penalized_batch(PenaltyDerivatives what, int n, const double* a, const double* p,
                               int num_seeds, const int* seeds, int row0, const RowPenalty& penalty,
                               double* psi, double* grad, double* hess, const GradientTangent* tangent) const;

  /// Σ_r w_k[r] ∂²y_r/∂a² at n points in the S seeded directions, w_k = w + k·w_stride (M
  /// weights per point; a solver passes the costates that weight the dynamics): hess n × T,
  /// packed as in hessian_batch(). AutoDiffFunction forms the sum inside the lanes (one triangle
  /// per point leaves them, not one per output); the default sums hessian_batch()'s.
  virtual void weighted_hessian_batch(int n, const double* a, const double* p, int num_seeds,
                                      const int* seeds, const double* w, int w_stride, double* hess) const;

  /// Euler steps of a block whose dynamics this Function is, reading only the block's own states:
  /// for k < n, x_{k+1} = x_k + dtau · F(a_k; p), x_k = x + k · stride (M entries, the block's
  /// states), a_k[i] = x_k[args[i]]. The default calls value() per step; AutoDiffFunction runs its
  /// functor inline (an agent's prediction, two per update, without a virtual call per stage).
  virtual void euler_steps(int n, double dtau, const double* p, const int* args, double* x, int stride) const;

  /// Largest K × M of the default jacobian_batch's scratch (ocp::Problem checks its terms).
  static constexpr int kMaxJacobianSize = 32 * 32;

 protected:
  /// The default GradientTangent: penalized_batch(kGradient) at a and at a + step · direction,
  /// differenced.
  void penalized_tangent_by_difference(int n, const double* a, const double* p, int num_seeds, const int* seeds,
                                       int row0, const RowPenalty& penalty, const GradientTangent& tangent) const;
};

inline void Function::penalized_tangent_by_difference(int n, const double* a, const double* p, int num_seeds,
                                                      const int* seeds, int row0, const RowPenalty& penalty,
                                                      const GradientTangent& tangent) const {
  // Eight points (one lane block) at a time on the stack: K, M ≤ 32 as everywhere here.
  constexpr int kChunk = 8, kWidest = 32;
  const int K = num_args(), S = num_seeds;
  std::array<double, kChunk * kWidest> shifted, psi, g0, g1;
  for (int k0 = 0; k0 < n; k0 += kChunk) {
    const int m = std::min(kChunk, n - k0);
    const double* ak = a + k0 * K;
    const double* dk = tangent.direction + k0 * K;
    for (int i = 0; i < m * K; ++i) shifted[static_cast<std::size_t>(i)] = ak[i] + tangent.step * dk[i];
    penalized_batch(PenaltyDerivatives::kGradient, m, ak, p, S, seeds, row0, penalty, psi.data(), g0.data(), nullptr,
                    nullptr);
    penalized_batch(PenaltyDerivatives::kGradient, m, shifted.data(), p, S, seeds, row0, penalty, psi.data(),
                    g1.data(), nullptr, nullptr);
    double* out = tangent.gradient + k0 * S;
    for (int i = 0; i < m * S; ++i) {
      const auto j = static_cast<std::size_t>(i);
      out[i] = (g1[j] - g0[j]) / tangent.step;
    }
  }
}

inline void Function::euler_steps(int n, double dtau, const double* p, const int* args, double* x,
                                  int stride) const {
  detail::euler_loop<32>(n, num_args(), num_outputs(), dtau, args, x, stride,
                         [&](const double* a, double* f) { value(a, p, f); });
}

inline void Function::weighted_hessian_batch(int n, const double* a, const double* p, int num_seeds,
                                             const int* seeds, const double* w, int w_stride,
                                             double* hess) const {
  const int K = num_args(), M = num_outputs(), T = triangle_size(num_seeds);
  // Grown once per thread to the widest term: no allocation once a problem's shape was seen.
  thread_local std::vector<double> y, jac, h;
  for (auto* v : {&y, &jac, &h}) {
    if (v->size() < static_cast<std::size_t>(M * std::max(K, T))) v->resize(static_cast<std::size_t>(M * std::max(K, T)));
  }
  for (int k = 0; k < n; ++k) {
    hessian_batch(1, a + k * K, p, num_seeds, seeds, y.data(), jac.data(), h.data());
    double* hk = hess + k * T;
    std::fill(hk, hk + T, 0.0);
    const double* wk = w + static_cast<std::ptrdiff_t>(k) * w_stride;
    for (int r = 0; r < M; ++r) {
      for (int t = 0; t < T; ++t) hk[t] += wk[r] * h[static_cast<std::size_t>(r * T + t)];
    }
  }
}

inline void Function::penalized_batch(PenaltyDerivatives what, int n, const double* a, const double* p,
                                      int num_seeds, const int* seeds, int row0, const RowPenalty& penalty,
                                      double* psi, double* grad, double* hess, const GradientTangent* tangent) const {
  if (tangent != nullptr) penalized_tangent_by_difference(n, a, p, num_seeds, seeds, row0, penalty, *tangent);
  const int K = num_args(), M = num_outputs(), S = num_seeds, T = triangle_size(S);
  std::array<double, 32> y{}, slope{}, curvature{};
  std::array<double, kMaxJacobianSize> jac{};
  // Grown once per thread to the widest term: no allocation once a problem's shape was seen.
  thread_local std::vector<double> h;
  if (what == PenaltyDerivatives::kHessian && h.size() < static_cast<std::size_t>(M * T)) {
    h.resize(static_cast<std::size_t>(M * T));
  }
  for (int k = 0; k < n; ++k) {
    if (what == PenaltyDerivatives::kHessian) {
      hessian_batch(1, a + k * K, p, S, seeds, y.data(), jac.data(), h.data());
    } else {
      jacobian_batch(1, a + k * K, p, S, seeds, y.data(), jac.data());
    }
    double* gk = grad + k * S;
    std::fill(gk, gk + S, 0.0);
    double* hk = what == PenaltyDerivatives::kGradient ? nullptr : hess + k * T;
    if (hk != nullptr) std::fill(hk, hk + T, 0.0);
    for (int r = 0; r < M; ++r) {
      penalty.apply(penalty.self, row0 + r, &y[static_cast<std::size_t>(r)], 1, psi + k * M + r,
                    &slope[0], &curvature[0]);
      const double* jr = jac.data() + r * S;
      for (int c = 0; c < S; ++c) gk[c] += slope[0] * jr[c];
      if (hk == nullptr) continue;
      int t = 0;
      for (int i = 0; i < S; ++i) {
        for (int j = i; j < S; ++j, ++t) {
          hk[t] += curvature[0] * jr[i] * jr[j];
          if (what == PenaltyDerivatives::kHessian) hk[t] += slope[0] * h[static_cast<std::size_t>(r * T + t)];
        }
      }
    }
  }
}

inline void Function::jacobian_batch(int n, const double* a, const double* p, int num_seeds,
                                     const int* seeds, double* y, double* jac) const {
  const int K = num_args(), M = num_outputs();
  std::array<double, kMaxJacobianSize> full;
  for (int k = 0; k < n; ++k) {
    jacobian(a + k * K, p, y + k * M, full.data());
    double* out = jac + k * M * num_seeds;
    for (int r = 0; r < M; ++r) {
      for (int s = 0; s < num_seeds; ++s) {
        out[r * num_seeds + s] = full[static_cast<std::size_t>(r * K + seeds[s])];
      }
    }
  }
}

inline void Function::hessian_batch(int n, const double* a, const double* p, int num_seeds,
                                    const int* seeds, double* y, double* jac, double* hess) const {
  const int K = num_args(), M = num_outputs(), S = num_seeds, T = triangle_size(S);
  jacobian_batch(n, a, p, num_seeds, seeds, y, jac);
  std::array<double, kMaxJacobianSize> plus, minus;
  std::array<double, 32> ap, scratch;
  for (int k = 0; k < n; ++k) {
    double* hk = hess + k * M * T;
    std::fill(hk, hk + M * T, 0.0);
    for (int s = 0; s < S; ++s) {
      const int i = seeds[s];
      std::copy(a + k * K, a + (k + 1) * K, ap.begin());
      const double step = 1e-5 * std::max(1.0, std::abs(ap[static_cast<std::size_t>(i)]));
      ap[static_cast<std::size_t>(i)] += step;
      jacobian(ap.data(), p, scratch.data(), plus.data());
      ap[static_cast<std::size_t>(i)] -= 2.0 * step;
      jacobian(ap.data(), p, scratch.data(), minus.data());
      // Column t of the difference is ∂²y/∂a_s∂a_t; each off-diagonal entry averages both orders.
      for (int r = 0; r < M; ++r) {
        for (int t = 0; t < S; ++t) {
          const int c = r * K + seeds[t];
          const double d = (plus[static_cast<std::size_t>(c)] - minus[static_cast<std::size_t>(c)]) / (2.0 * step);
          const int lo = std::min(s, t), hi = std::max(s, t);
          const int idx = lo * S - lo * (lo - 1) / 2 + (hi - lo);
          hk[r * T + idx] += s == t ? d : 0.5 * d;
        }
      }
    }
  }
}

/// Adapter from a functor written once for any scalar:
///   struct F { template <class T> void operator()(const T* a, const double* p, T* y) const; };
/// K arguments, M outputs.
template <int K, int M, class F>
class AutoDiffFunction final : public Function {
 public:
  static_assert(K > 0 && M > 0, "a Function reads at least one argument and has an output");
  explicit AutoDiffFunction(F f) : f_(std::move(f)) {}

  int num_args() const override { return K; }
  int num_outputs() const override { return M; }

  void value(const double* a, const double* p, double* y) const override { f_(a, p, y); }

  void euler_steps(int n, double dtau, const double* p, const int* args, double* x, int stride) const override {
    detail::euler_loop<(K > M ? K : M)>(n, K, M, dtau, args, x, stride,
                                        [&](const double* a, double* f) { f_(a, p, f); });
  }

  /// One point on the lanes as well (broadcast): the same code as jacobian_batch with every seed.
  void jacobian(const double* a, const double* p, double* y, double* jac) const override {
    lanes<1, K>(1, a, p, kAllArgs.data(), y, jac, nullptr);
  }

  void jacobian_batch(int n, const double* a, const double* p, int num_seeds, const int* seeds,
                      double* y, double* jac) const override {
    if (num_seeds == K) {
      seeded<K>(n, a, p, seeds, y, jac);
    } else if constexpr (K <= kMaxSeededArgs) {
      seeded_table(std::make_integer_sequence<int, K>{})[num_seeds](this, n, a, p, seeds, y, jac);
    } else {
      Function::jacobian_batch(n, a, p, num_seeds, seeds, y, jac);
    }
  }

  void hessian_batch(int n, const double* a, const double* p, int num_seeds, const int* seeds,
                     double* y, double* jac, double* hess) const override {
    if constexpr (K <= kMaxSeededArgs) {
      if (num_seeds == K) {
        second_order<K>(n, a, p, seeds, y, jac, hess);
      } else {
        hessian_table(std::make_integer_sequence<int, K>{})[num_seeds](this, n, a, p, seeds, y, jac, hess);
      }
    } else {
      Function::hessian_batch(n, a, p, num_seeds, seeds, y, jac, hess);
    }
  }

  void weighted_hessian_batch(int n, const double* a, const double* p, int num_seeds, const int* seeds,
                              const double* w, int w_stride, double* hess) const override {
    if constexpr (K <= kMaxSeededArgs) {
      weighted_table(std::make_integer_sequence<int, K + 1>{})[static_cast<std::size_t>(num_seeds)](
          this, n, a, p, seeds, w, w_stride, hess);
    } else {
      Function::weighted_hessian_batch(n, a, p, num_seeds, seeds, w, w_stride, hess);
    }
  }

  void penalized_batch(PenaltyDerivatives what, int n, const double* a, const double* p, int num_seeds,
                       const int* seeds, int row0, const RowPenalty& penalty, double* psi, double* grad,
                       double* hess, const GradientTangent* tangent) const override {
    if constexpr (K <= kMaxSeededArgs) {
      if (tangent != nullptr) penalized_tangent_by_difference(n, a, p, num_seeds, seeds, row0, penalty, *tangent);
      const auto& table = penalized_table(std::make_integer_sequence<int, K + 1>{});
      table[static_cast<std::size_t>(what)][static_cast<std::size_t>(num_seeds)](
          this, n, a, p, seeds, row0, penalty, psi, grad, hess);
    } else {
      Function::penalized_batch(what, n, a, p, num_seeds, seeds, row0, penalty, psi, grad, hess, tangent);
    }
  }

 private:
  /// Terms with more arguments get no reduced-direction variants (compile time and code size:
  /// the functor is instantiated once per direction count).
  static constexpr int kMaxSeededArgs = 12;
  /// 0, 1, …, K − 1: the seeds of the full Jacobian.
  static constexpr std::array<int, K> kAllArgs = [] {
    std::array<int, K> s{};
    for (int i = 0; i < K; ++i) s[static_cast<std::size_t>(i)] = i;
    return s;
  }();

  /// The batch loop of first order: seeded arguments are variables, the others constants.
  template <int S>
  void seeded(int n, const double* a, const double* p, const int* seeds, double* y,
              double* jac) const {
    lanes<1, S>(n, a, p, seeds, y, jac, nullptr);
  }
  using Seeded = void (*)(const AutoDiffFunction*, int, const double*, const double*, const int*,
                          double*, double*);
  template <int... I>
  static const std::array<Seeded, K>& seeded_table(std::integer_sequence<int, I...>) {
    // entry s: S = s directions (entry 0 unused: a term without seeds is not evaluated)
    static constexpr std::array<Seeded, K> table = {
        [](const AutoDiffFunction* self, int n, const double* a, const double* p, const int* seeds,
           double* y, double* jac) {
          if constexpr (I > 0) self->template seeded<I>(n, a, p, seeds, y, jac);
        }...};
    return table;
  }

  /// The batch loop of second order: values, gradients and packed Hessians in the seeded
  /// directions.
  template <int S>
  void second_order(int n, const double* a, const double* p, const int* seeds, double* y,
                    double* jac, double* hess) const {
    lanes<2, S>(n, a, p, seeds, y, jac, hess);
  }

  /// kLanes points per evaluation of the functor, on LaneDual<Order, S, kLanes>. A block that
  /// does not fill the lanes repeats its last point. When the functor branched differently in
  /// different lanes (lanes_diverged), each point of the block is evaluated again alone. Not
  /// flattened: each operation is a loop over whole registers already, and inlining every one
  /// multiplied the compile time of the primitives by four.
  template <int Order, int S>
  void lanes(int n, const double* a, const double* p, const int* seeds, double* y, double* jac,
             double* hess) const {
    lanes<Order, S>(n, a, p, seeds, [&](const LaneDual<Order, S, kLanes>* out, int count, int k) {
      for (int l = 0; l < count; ++l) store_lane(out, l, k + l, y, jac, hess);
    });
  }
  /// The loop itself: store(out, count, k) takes lanes 0 … count − 1 of the outputs as the
  /// points k … k + count − 1.
  template <int Order, int S, class Store>
  void lanes(int n, const double* a, const double* p, const int* seeds, Store&& store) const {
    using D = LaneDual<Order, S, kLanes>;
    // Derivative entries of the arguments are the same for every block (the seeds); only their
    // values change from block to block.
    D ad[K];
    for (int s = 0; s < S; ++s)
      for (int l = 0; l < kLanes; ++l) ad[seeds[s]].x[D::kGradient + s][l] = 1.0;
    D out[M];
    for (int k0 = 0; k0 < n; k0 += kLanes) {
      const int m = std::min(kLanes, n - k0);
      detail::lanes_diverged = false;
      evaluate_lanes(a, k0, [m](int l) { return std::min(l, m - 1); }, p, ad, out);
      if (!detail::lanes_diverged) {
        store(static_cast<const D*>(out), m, k0);
        continue;
      }
      for (int l = 0; l < m; ++l) {
        evaluate_lanes(a, k0, [l](int) { return l; }, p, ad, out);
        store(static_cast<const D*>(out), 1, k0 + l);
      }
      detail::lanes_diverged = false;
    }
  }

  /// penalized_batch() on the lanes: each row's ψ, ψ', ψ'' for all lanes at once, and the
  /// sums Σ ψ'∇y_r (+ ψ'∇²y_r) + ψ''∇y_r∇y_rᵀ formed lane-wise in registers.
  template <int What, int S>
  void penalized(int n, const double* a, const double* p, const int* seeds, int row0,
                 const RowPenalty& penalty, double* psi, double* grad, double* hess) const {
    constexpr bool kSecondOrderRows = What == static_cast<int>(PenaltyDerivatives::kHessian);
    constexpr bool kTriangle = What != static_cast<int>(PenaltyDerivatives::kGradient);
    constexpr int T = kTriangle ? triangle_size(S) : 1, L = kLanes;
    using D = LaneDual<kSecondOrderRows ? 2 : 1, S, L>;
    lanes<kSecondOrderRows ? 2 : 1, S>(n, a, p, seeds, [&](const D* out, int count, int k) {
      alignas(64) double g[S][L] = {}, h[T][L] = {};
      for (int r = 0; r < M; ++r) {
        alignas(64) double ps[L], sl[L], cu[L];
        penalty.apply(penalty.self, row0 + r, out[r].x[0], L, ps, sl, cu);
        for (int l = 0; l < count; ++l) psi[(k + l) * M + r] = ps[l];
        for (int c = 0; c < S; ++c)
          for (int l = 0; l < L; ++l) g[c][l] += sl[l] * out[r].x[D::kGradient + c][l];
        if constexpr (kTriangle) {
          int t = 0;
          for (int i = 0; i < S; ++i) {
            for (int j = i; j < S; ++j, ++t) {
              for (int l = 0; l < L; ++l) {
                double v = cu[l] * out[r].x[D::kGradient + i][l] * out[r].x[D::kGradient + j][l];
                if constexpr (kSecondOrderRows) v += sl[l] * out[r].x[D::kHessian + t][l];
                h[t][l] += v;
              }
            }
          }
        }
      }
      for (int l = 0; l < count; ++l) {
        for (int c = 0; c < S; ++c) grad[(k + l) * S + c] = g[c][l];
        if constexpr (kTriangle) {
          for (int t = 0; t < T; ++t) hess[(k + l) * T + t] = h[t][l];
        }
      }
    });
  }
  /// weighted_hessian_batch() on the lanes: Σ_r w[r] ∇²y_r lane-wise, lanes past a block's end
  /// weighted 0.
  template <int S>
  void weighted(int n, const double* a, const double* p, const int* seeds, const double* w, int w_stride,
                double* hess) const {
    constexpr int T = triangle_size(S), L = kLanes;
    using D = LaneDual<2, S, L>;
    lanes<2, S>(n, a, p, seeds, [&](const D* out, int count, int k) {
      alignas(64) double h[T][L] = {};
      for (int r = 0; r < M; ++r) {
        alignas(64) double wr[L] = {};
        for (int l = 0; l < count; ++l) wr[l] = w[static_cast<std::ptrdiff_t>(k + l) * w_stride + r];
        for (int t = 0; t < T; ++t)
          for (int l = 0; l < L; ++l) h[t][l] += wr[l] * out[r].x[D::kHessian + t][l];
      }
      for (int l = 0; l < count; ++l)
        for (int t = 0; t < T; ++t) hess[(k + l) * T + t] = h[t][l];
    });
  }
  using Weighted = void (*)(const AutoDiffFunction*, int, const double*, const double*, const int*,
                            const double*, int, double*);
  /// [S]: entry S = 0 unused.
  template <int... I>
  static const std::array<Weighted, K + 1>& weighted_table(std::integer_sequence<int, I...>) {
    static constexpr std::array<Weighted, K + 1> table = {
        [](const AutoDiffFunction* self, int n, const double* a, const double* p, const int* seeds,
           const double* w, int w_stride, double* hess) {
          if constexpr (I > 0) self->template weighted<I>(n, a, p, seeds, w, w_stride, hess);
        }...};
    return table;
  }

  using Penalized = void (*)(const AutoDiffFunction*, int, const double*, const double*, const int*, int,
                             const RowPenalty&, double*, double*, double*);
  template <int What, int... I>
  static constexpr std::array<Penalized, K + 1> penalized_row() {
    return {[](const AutoDiffFunction* self, int n, const double* a, const double* p, const int* seeds,
               int row0, const RowPenalty& penalty, double* psi, double* grad, double* hess) {
      if constexpr (I > 0) self->template penalized<What, I>(n, a, p, seeds, row0, penalty, psi, grad, hess);
    }...};
  }
  /// [what][S]: entry S = 0 unused (a term without seeds is not differentiated).
  template <int... I>
  static const std::array<std::array<Penalized, K + 1>, 3>& penalized_table(std::integer_sequence<int, I...>) {
    static constexpr std::array<std::array<Penalized, K + 1>, 3> table = {
        penalized_row<0, I...>(), penalized_row<1, I...>(), penalized_row<2, I...>()};
    return table;
  }
  /// Lane l of the (seeded) arguments' values at point k0 + point_of(l), then the functor.
  template <int Order, int S, class PointOf>
  void evaluate_lanes(const double* a, int k0, PointOf point_of, const double* p,
                      LaneDual<Order, S, kLanes>* ad, LaneDual<Order, S, kLanes>* out) const {
    using D = LaneDual<Order, S, kLanes>;
    for (int l = 0; l < kLanes; ++l) {
      const double* ak = a + (k0 + point_of(l)) * K;
      for (int i = 0; i < K; ++i) ad[i].x[0][l] = ak[i];
    }
    f_(static_cast<const D*>(ad), p, out);
  }
  /// Lane l of the outputs as point k's value, gradient and (second order) triangle.
  template <int Order, int S>
  static void store_lane(const LaneDual<Order, S, kLanes>* out, int l, int k, double* y,
                         double* jac, double* hess) {
    using D = LaneDual<Order, S, kLanes>;
    constexpr int T = D::kTriangle;
    double* yk = y + k * M;
    double* jk = jac + k * M * S;
    for (int r = 0; r < M; ++r) {
      yk[r] = out[r].x[0][l];
      for (int c = 0; c < S; ++c) jk[r * S + c] = out[r].x[D::kGradient + c][l];
      if constexpr (Order == 2) {
        double* hk = hess + (k * M + r) * T;
        for (int c = 0; c < T; ++c) hk[c] = out[r].x[D::kHessian + c][l];
      }
    }
  }
  using SecondOrder = void (*)(const AutoDiffFunction*, int, const double*, const double*,
                               const int*, double*, double*, double*);
  template <int... I>
  static const std::array<SecondOrder, K>& hessian_table(std::integer_sequence<int, I...>) {
    static constexpr std::array<SecondOrder, K> table = {
        [](const AutoDiffFunction* self, int n, const double* a, const double* p, const int* seeds,
           double* y, double* jac, double* hess) {
          if constexpr (I > 0) self->template second_order<I>(n, a, p, seeds, y, jac, hess);
        }...};
    return table;
  }

  F f_;
};

template <int K, int M, class F>
std::shared_ptr<const Function> make_function(F f) {
  return std::make_shared<AutoDiffFunction<K, M, F>>(std::move(f));
}

}  // namespace mpcb::ocp

#pragma once
/// A small vector function y = F(a; p) of K scalar arguments and the parameters p of the
/// primitive it belongs to, with its exact Jacobian dy/da by forward-mode AD.
///
/// Dynamics, cost terms and constraint terms are all Functions; what differs is how the composed
/// problem reads their outputs. A Function never knows where its arguments live in the state:
/// the composed problem gathers them by index.

#include <array>
#include <memory>
#include <string>
#include <utility>

#include "ocp/dual.hpp"

namespace mpcb::ocp {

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
  /// in seed order. Values and the chosen columns equal jacobian()'s (the AD lanes are
  /// independent, so bit for bit). Lets a problem evaluate one term over all stages of a horizon
  /// in one virtual call, and skip the directions of arguments no solver differentiates (agent
  /// states). The default loops over jacobian().
  virtual void jacobian_batch(int n, const double* a, const double* p, int num_seeds,
                              const int* seeds, double* y, double* jac) const;

  /// Largest K × M of the default jacobian_batch's scratch (ocp::Problem checks its terms).
  static constexpr int kMaxJacobianSize = 32 * 32;
};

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

  // flatten: the functor and the Dual arithmetic inline into one body, so the temporaries live in
  // registers instead of round trips through the stack.
  [[gnu::flatten]] void jacobian(const double* a, const double* p, double* y, double* jac) const override {
    Dual<K> ad[K];
    for (int i = 0; i < K; ++i) ad[i] = Dual<K>::variable(a[i], i);
    Dual<K> out[M];
    f_(static_cast<const Dual<K>*>(ad), p, static_cast<Dual<K>*>(out));
    for (int r = 0; r < M; ++r) {
      y[r] = out[r].v;
      for (int c = 0; c < K; ++c) jac[r * K + c] = out[r].d[static_cast<std::size_t>(c)];
    }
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

 private:
  /// Terms with more arguments get no reduced-direction variants (compile time and code size:
  /// the functor is instantiated once per direction count).
  static constexpr int kMaxSeededArgs = 12;

  /// The batch loop with Dual<S>: seeded arguments are variables, the others constants.
  template <int S>
  [[gnu::flatten]] void seeded(int n, const double* a, const double* p, const int* seeds, double* y,
                               double* jac) const {
    for (int k = 0; k < n; ++k) {
      const double* ak = a + k * K;
      Dual<S> ad[K];
      for (int i = 0; i < K; ++i) ad[i] = Dual<S>(ak[i]);
      for (int s = 0; s < S; ++s) ad[seeds[s]].d[static_cast<std::size_t>(s)] = 1.0;
      Dual<S> out[M];
      f_(static_cast<const Dual<S>*>(ad), p, static_cast<Dual<S>*>(out));
      double* yk = y + k * M;
      double* jk = jac + k * M * S;
      for (int r = 0; r < M; ++r) {
        yk[r] = out[r].v;
        for (int c = 0; c < S; ++c) jk[r * S + c] = out[r].d[static_cast<std::size_t>(c)];
      }
    }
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

  F f_;
};

template <int K, int M, class F>
std::shared_ptr<const Function> make_function(F f) {
  return std::make_shared<AutoDiffFunction<K, M, F>>(std::move(f));
}

}  // namespace mpcb::ocp

#pragma once
/// A small vector function y = F(a; p) of K scalar arguments and the parameters p of the
/// primitive it belongs to, with its exact Jacobian dy/da by forward-mode AD.
///
/// Dynamics, cost terms and constraint terms are all Functions; what differs is how the composed
/// problem reads their outputs. A Function never knows where its arguments live in the state:
/// the composed problem gathers them by index.

#include <memory>
#include <string>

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
};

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

  void jacobian(const double* a, const double* p, double* y, double* jac) const override {
    Dual<K> ad[K];
    for (int i = 0; i < K; ++i) ad[i] = Dual<K>::variable(a[i], i);
    Dual<K> out[M];
    f_(static_cast<const Dual<K>*>(ad), p, static_cast<Dual<K>*>(out));
    for (int r = 0; r < M; ++r) {
      y[r] = out[r].v;
      for (int c = 0; c < K; ++c) jac[r * K + c] = out[r].d[static_cast<std::size_t>(c)];
    }
  }

 private:
  F f_;
};

template <int K, int M, class F>
std::shared_ptr<const Function> make_function(F f) {
  return std::make_shared<AutoDiffFunction<K, M, F>>(std::move(f));
}

}  // namespace mpcb::ocp

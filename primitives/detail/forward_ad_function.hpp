#pragma once
/// A Function with some calls written out by hand: everything it does not override goes to the
/// same term under forward AD, which also stays the reference its tests compare against.

#include <memory>
#include <utility>

#include "ocp/function.hpp"

namespace mpcb::primitives::detail {

class ForwardAdFunction : public ocp::Function {
 public:
  explicit ForwardAdFunction(std::shared_ptr<const ocp::Function> ad) : ad_(std::move(ad)) {}

  int num_args() const override { return ad_->num_args(); }
  int num_outputs() const override { return ad_->num_outputs(); }
  void value(const double* a, const double* p, double* y) const override { ad_->value(a, p, y); }
  void jacobian(const double* a, const double* p, double* y, double* jac) const override {
    ad_->jacobian(a, p, y, jac);
  }
  void jacobian_batch(int n, const double* a, const double* p, int num_seeds, const int* seeds, double* y,
                      double* jac) const override {
    ad_->jacobian_batch(n, a, p, num_seeds, seeds, y, jac);
  }
  void hessian_batch(int n, const double* a, const double* p, int num_seeds, const int* seeds, double* y,
                     double* jac, double* hess) const override {
    ad_->hessian_batch(n, a, p, num_seeds, seeds, y, jac, hess);
  }
  void weighted_hessian_batch(int n, const double* a, const double* p, int num_seeds, const int* seeds,
                              const double* w, int w_stride, double* hess) const override {
    ad_->weighted_hessian_batch(n, a, p, num_seeds, seeds, w, w_stride, hess);
  }
  void penalized_batch(PenaltyDerivatives what, int n, const double* a, const double* p, int num_seeds,
                       const int* seeds, int row0, const RowPenalty& penalty, double* psi, double* grad,
                       double* hess, const GradientTangent* tangent) const override {
    ad_->penalized_batch(what, n, a, p, num_seeds, seeds, row0, penalty, psi, grad, hess, tangent);
  }
  void euler_steps(int n, double dtau, const double* p, const int* args, double* x, int stride) const override {
    ad_->euler_steps(n, dtau, p, args, x, stride);
  }

 protected:
  /// True when the seeds are every argument in order (0, 1, …, K − 1): the hand-written calls'
  /// directions.
  bool every_argument(int num_seeds, const int* seeds) const {
    if (num_seeds != num_args()) return false;
    for (int i = 0; i < num_seeds; ++i) {
      if (seeds[i] != i) return false;
    }
    return true;
  }

 public:
  /// The same term under forward AD: what the calls not written out go to, and the reference of
  /// those that are.
  const ocp::Function& forward_ad() const { return *ad_; }

 private:
  std::shared_ptr<const ocp::Function> ad_;
};

}  // namespace mpcb::primitives::detail

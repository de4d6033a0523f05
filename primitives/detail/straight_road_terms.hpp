#pragma once
/// The ego's lateral terms on a straight stretch (κ = 0 at every point of a lane block), their
/// hot calls written out by hand: the rate cost of LK/Avoid/LC, the footprint bounds and the
/// Frenet rows of the dynamics. On a straight road every stage of every update comes here, and
/// forward AD carried the derivatives of arguments that κ = 0 removes (x, y) through every
/// operation. Curved stretches, other directions and the other calls go to the same terms under
/// forward AD (ForwardAdFunction); a test holds the two equal.
///
/// With κ = 0: ẏ = v sinθ + vy cosθ, ṡ = (v cosθ − vy sinθ) / m₀ (m₀ the floored metric at κ = 0),
/// θ̇ = r, and a footprint corner (o along the body, c across) lies at e = y + o sinθ + c cosθ.

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>

#include "ocp/lane_dual.hpp"
#include "primitives/detail/forward_ad_function.hpp"
#include "primitives/detail/math.hpp"

namespace mpcb::primitives::detail {

/// True when the profile's every κ is 0: a straight reference line, whatever s.
inline bool straight_everywhere(const double* curvature) {
  for (int i = 0; i < kMaxCurvatureSegments; ++i) {
    if (curvature[kCurvatureValues + i] != 0.0) return false;
  }
  return true;
}

/// Lane blocks of a batch: points [k0, k0 + m) and their arguments in lanes, lanes past the end
/// repeating the last point; `straight` when κ(s) = 0 exactly at each of them (s = argument 0).
template <int K>
struct StraightBlock {
  static constexpr int L = ocp::kLanes;
  alignas(64) double arg[K][L];
  int m = 0;

  /// Loads the block at k0 of n points; false where some point is not on a straight stretch.
  bool load(int n, int k0, const double* a, const double* curvature) {
    m = std::min(L, n - k0);
    for (int l = 0; l < L; ++l) {
      const double* ak = a + static_cast<std::ptrdiff_t>(k0 + std::min(l, m - 1)) * K;
      for (int i = 0; i < K; ++i) arg[i][l] = ak[i];
    }
    if (straight_everywhere(curvature)) return true;
    for (int l = 0; l < m; ++l) {
      const std::optional<double> kappa = flat_curvature(arg[0][l], curvature);
      if (!kappa || *kappa != 0.0) return false;
    }
    return true;
  }
};

/// Packed upper-triangle index of (i, j), i ≤ j, of an n × n symmetric matrix.
constexpr int packed_index(int n, int i, int j) { return i * n - i * (i - 1) / 2 + (j - i); }

/// J = q_ẏ ẏ² + q_θ̇ θ̇² over a = x, y, θ, v, vy, r (the rate part of the lateral cost):
/// hessian_batch in every argument by hand where straight (θ̇ = r).
class StraightRateCost final : public ForwardAdFunction {
 public:
  struct Parameters {
    int curvature, q_y_dot, q_theta_dot;
  };
  StraightRateCost(std::shared_ptr<const ocp::Function> ad, Parameters p) : ForwardAdFunction(std::move(ad)), p_(p) {}

  void hessian_batch(int n, const double* a, const double* p, int num_seeds, const int* seeds, double* y,
                     double* jac, double* hess) const override {
    if (!every_argument(num_seeds, seeds)) return forward_ad().hessian_batch(n, a, p, num_seeds, seeds, y, jac, hess);
    constexpr int K = 6, T = 21, L = ocp::kLanes;
    const double qy = p[p_.q_y_dot], qr = p[p_.q_theta_dot];
    for (int k0 = 0; k0 < n; k0 += L) {
      StraightBlock<K> b;
      if (!b.load(n, k0, a, p + p_.curvature)) {
        forward_ad().hessian_batch(std::min(L, n - k0), a + k0 * K, p, num_seeds, seeds, y + k0, jac + k0 * K, hess + k0 * T);
        continue;
      }
      alignas(64) double st[L], ct[L];
      ocp::detail::vector_sincos<L>(b.arg[2], st, ct);
      for (int l = 0; l < b.m; ++l) {
        const double v = b.arg[3][l], vy = b.arg[4][l], r = b.arg[5][l];
        const double y_dot = v * st[l] + vy * ct[l];
        const double y_dot_theta = v * ct[l] - vy * st[l];  // ∂ẏ/∂θ; ∂²ẏ/∂θ² = −ẏ
        const int k = k0 + l;
        y[k] = qy * (y_dot * y_dot) + qr * (r * r);
        double* g = jac + k * K;
        const double wy = 2.0 * qy * y_dot;
        g[0] = g[1] = 0.0;
        g[2] = wy * y_dot_theta;
        g[3] = wy * st[l];
        g[4] = wy * ct[l];
        g[5] = 2.0 * qr * r;
        double* h = hess + k * T;
        std::fill(h, h + T, 0.0);
        const double q2 = 2.0 * qy;
        h[packed_index(K, 2, 2)] = q2 * (y_dot_theta * y_dot_theta - y_dot * y_dot);
        h[packed_index(K, 2, 3)] = q2 * (y_dot_theta * st[l] + y_dot * ct[l]);
        h[packed_index(K, 2, 4)] = q2 * (y_dot_theta * ct[l] - y_dot * st[l]);
        h[packed_index(K, 3, 3)] = q2 * (st[l] * st[l]);
        h[packed_index(K, 3, 4)] = q2 * (st[l] * ct[l]);
        h[packed_index(K, 4, 4)] = q2 * (ct[l] * ct[l]);
        h[packed_index(K, 5, 5)] = 2.0 * qr;
      }
    }
  }

 private:
  Parameters p_;
};

/// Rows ṡ, ẏ, θ̇ of the ego's dynamics over a = x, y, θ, v, vy, r: jacobian_batch and
/// weighted_hessian_batch in every argument by hand where straight.
class StraightFrenetRows final : public ForwardAdFunction {
 public:
  StraightFrenetRows(std::shared_ptr<const ocp::Function> ad, int curvature)
      : ForwardAdFunction(std::move(ad)), curvature_(curvature) {}

  void jacobian_batch(int n, const double* a, const double* p, int num_seeds, const int* seeds, double* y,
                      double* jac) const override {
    if (!every_argument(num_seeds, seeds)) return forward_ad().jacobian_batch(n, a, p, num_seeds, seeds, y, jac);
    constexpr int K = 6, M = 3, L = ocp::kLanes;
    const double inv_metric = 1.0 / frenet_metric(0.0, 0.0);
    for (int k0 = 0; k0 < n; k0 += L) {
      StraightBlock<K> b;
      if (!b.load(n, k0, a, p + curvature_)) {
        forward_ad().jacobian_batch(std::min(L, n - k0), a + k0 * K, p, num_seeds, seeds, y + k0 * M, jac + k0 * M * K);
        continue;
      }
      alignas(64) double st[L], ct[L];
      ocp::detail::vector_sincos<L>(b.arg[2], st, ct);
      for (int l = 0; l < b.m; ++l) {
        const double v = b.arg[3][l], vy = b.arg[4][l];
        const int k = k0 + l;
        double* out = y + k * M;
        out[0] = (v * ct[l] - vy * st[l]) * inv_metric;
        out[1] = v * st[l] + vy * ct[l];
        out[2] = b.arg[5][l];
        double* j = jac + k * M * K;
        std::fill(j, j + M * K, 0.0);
        j[2] = -out[1] * inv_metric;  // ∂ṡ/∂θ = −(v sinθ + vy cosθ) / m₀
        j[3] = ct[l] * inv_metric;
        j[4] = -st[l] * inv_metric;
        j[K + 2] = v * ct[l] - vy * st[l];
        j[K + 3] = st[l];
        j[K + 4] = ct[l];
        j[2 * K + 5] = 1.0;
      }
    }
  }

  void weighted_hessian_batch(int n, const double* a, const double* p, int num_seeds, const int* seeds,
                              const double* w, int w_stride, double* hess) const override {
    if (!every_argument(num_seeds, seeds)) {
      return forward_ad().weighted_hessian_batch(n, a, p, num_seeds, seeds, w, w_stride, hess);
    }
    constexpr int K = 6, T = 21, L = ocp::kLanes;
    const double inv_metric = 1.0 / frenet_metric(0.0, 0.0);
    for (int k0 = 0; k0 < n; k0 += L) {
      StraightBlock<K> b;
      if (!b.load(n, k0, a, p + curvature_)) {
        forward_ad().weighted_hessian_batch(std::min(L, n - k0), a + k0 * K, p, num_seeds, seeds,
                                    w + static_cast<std::ptrdiff_t>(k0) * w_stride, w_stride, hess + k0 * T);
        continue;
      }
      alignas(64) double st[L], ct[L];
      ocp::detail::vector_sincos<L>(b.arg[2], st, ct);
      for (int l = 0; l < b.m; ++l) {
        const double v = b.arg[3][l], vy = b.arg[4][l];
        const int k = k0 + l;
        const double* wk = w + static_cast<std::ptrdiff_t>(k) * w_stride;
        const double ws = wk[0] * inv_metric, wy = wk[1];  // θ̇ = r is linear
        double* h = hess + k * T;
        std::fill(h, h + T, 0.0);
        h[packed_index(K, 2, 2)] = ws * (vy * st[l] - v * ct[l]) - wy * (v * st[l] + vy * ct[l]);
        h[packed_index(K, 2, 3)] = wy * ct[l] - ws * st[l];
        h[packed_index(K, 2, 4)] = -(ws * ct[l] + wy * st[l]);
      }
    }
  }

 private:
  int curvature_;
};

/// The footprint and steering bounds of the lateral tasks over a = x, y, θ, δ, six rows
///   y_min − e(o_f, −w/2), y_min − e(o_r, −w/2), e(o_f, w/2) − y_max, e(o_r, w/2) − y_max,
///   δ_min − δ, δ − δ_max:
/// penalized_batch in every argument by hand where straight.
class StraightFootprintBounds final : public ForwardAdFunction {
 public:
  struct Geometry {
    int curvature, y_min, y_max, delta_min, delta_max;
    double front, rear, half_width;  ///< corner offsets along the body (rear < 0) and across
  };
  StraightFootprintBounds(std::shared_ptr<const ocp::Function> ad, Geometry g)
      : ForwardAdFunction(std::move(ad)), g_(g) {}

  void penalized_batch(PenaltyDerivatives what, int n, const double* a, const double* p, int num_seeds,
                       const int* seeds, int row0, const RowPenalty& penalty, double* psi, double* grad,
                       double* hess, const GradientTangent* tangent) const override {
    if (tangent != nullptr || !every_argument(num_seeds, seeds)) {
      return forward_ad().penalized_batch(what, n, a, p, num_seeds, seeds, row0, penalty, psi, grad, hess, tangent);
    }
    switch (what) {
      case PenaltyDerivatives::kGradient: return rows<0>(n, a, p, row0, penalty, psi, grad, hess);
      case PenaltyDerivatives::kHessian: return rows<1>(n, a, p, row0, penalty, psi, grad, hess);
      case PenaltyDerivatives::kGaussNewton: return rows<2>(n, a, p, row0, penalty, psi, grad, hess);
    }
  }

 private:
  /// kWhat 0 gradient, 1 Hessian, 2 Gauss–Newton (as VehicleCircleRows).
  template <int kWhat>
  void rows(int n, const double* a, const double* p, int row0, const RowPenalty& penalty, double* psi, double* grad,
            double* hess) const {
    constexpr int K = 4, M = 6, T = 10, L = ocp::kLanes;
    constexpr PenaltyDerivatives kAs[] = {PenaltyDerivatives::kGradient, PenaltyDerivatives::kHessian,
                                          PenaltyDerivatives::kGaussNewton};
    // Per corner row: offset along the body, across it, and the row's sign (−1: a y_min row).
    const std::array<double, 4> along = {g_.front, g_.rear, g_.front, g_.rear};
    const std::array<double, 4> across = {-g_.half_width, -g_.half_width, g_.half_width, g_.half_width};
    const std::array<double, 4> sign = {-1.0, -1.0, 1.0, 1.0};
    for (int k0 = 0; k0 < n; k0 += L) {
      StraightBlock<K> b;
      if (!b.load(n, k0, a, p + g_.curvature)) {
        const int m = std::min(L, n - k0);
        const int seeds[K] = {0, 1, 2, 3};
        forward_ad().penalized_batch(kAs[kWhat], m, a + k0 * K, p, K, seeds, row0, penalty, psi + k0 * M, grad + k0 * K,
                             kWhat == 0 ? hess : hess + k0 * T, nullptr);
        continue;
      }
      alignas(64) double st[L], ct[L];
      ocp::detail::vector_sincos<L>(b.arg[2], st, ct);
      alignas(64) double row[M][L], e_theta[4][L], ps[M][L], sl[M][L], cu[M][L];
      for (int c = 0; c < 4; ++c) {
        const std::size_t i = static_cast<std::size_t>(c);
        for (int l = 0; l < L; ++l) {
          const double e = b.arg[1][l] + along[i] * st[l] + across[i] * ct[l];
          row[c][l] = c < 2 ? p[g_.y_min] - e : e - p[g_.y_max];
          e_theta[c][l] = along[i] * ct[l] - across[i] * st[l];  // ∂e/∂θ
        }
      }
      for (int l = 0; l < L; ++l) {
        row[4][l] = p[g_.delta_min] - b.arg[3][l];
        row[5][l] = b.arg[3][l] - p[g_.delta_max];
      }
      for (int r = 0; r < M; ++r) {
        penalty.apply(penalty.self, row0 + r, row[r], L, ps[r], sl[r], cu[r]);
        for (int l = 0; l < b.m; ++l) psi[(k0 + l) * M + r] = ps[r][l];
      }
      for (int l = 0; l < b.m; ++l) {
        const int k = k0 + l;
        double gy = 0.0, gt = 0.0, hyy = 0.0, hyt = 0.0, htt = 0.0;
        for (int c = 0; c < 4; ++c) {
          const std::size_t i = static_cast<std::size_t>(c);
          const double dy = sign[i], dt = sign[i] * e_theta[c][l];  // ∇g = (0, dy, dt, 0)
          gy += sl[c][l] * dy;
          gt += sl[c][l] * dt;
          if constexpr (kWhat != 0) {
            hyy += cu[c][l] * dy * dy;
            hyt += cu[c][l] * dy * dt;
            htt += cu[c][l] * dt * dt;
            // ∂²e/∂θ² = −(o sinθ + c cosθ) = −(e − y).
            if constexpr (kWhat == 1) htt -= sl[c][l] * sign[i] * (along[i] * st[l] + across[i] * ct[l]);
          }
        }
        double* gk = grad + k * K;
        gk[0] = 0.0;
        gk[1] = gy;
        gk[2] = gt;
        gk[3] = sl[5][l] - sl[4][l];
        if constexpr (kWhat != 0) {
          double* h = hess + k * T;
          std::fill(h, h + T, 0.0);
          h[packed_index(K, 1, 1)] = hyy;
          h[packed_index(K, 1, 2)] = hyt;
          h[packed_index(K, 2, 2)] = htt;
          h[packed_index(K, 3, 3)] = cu[4][l] + cu[5][l];
        }
      }
    }
  }

  Geometry g_;
};

}  // namespace mpcb::primitives::detail

#pragma once
/// The distance rows of PV and CV, d_safe − ‖c_i − o_j‖ for every ego circle i and circle j of the
/// other vehicle, with their barrier sums in the ego's pose (x, y, θ) written out by hand. That
/// call — penalized_batch() in the directions of the ego's pose, every stage of every update — is
/// where forward AD spent most of an update with vehicles around (docs/solver.md). Everything else
/// (values, other directions, full Jacobians and Hessians) goes to the same rows under forward AD
/// (ForwardAdFunction), defined beside it (automatic()); a test holds the two equal.
///
/// Per row, with (dx, dy) = c_i − o_j, D = √(dx² + dy² + ε²), u = (dx, dy)/D and the circle's offset
/// o along the ego's heading (∂c/∂θ = o (−sinθ, cosθ) = j, ∂²c/∂θ² = −o (cosθ, sinθ)):
///   ∇y = −(u_x, u_y, u·j),  ∇²y = −(Jᵀ H J + (u·∂²c/∂θ²) e_θ e_θᵀ),  H = (I − u uᵀ)/D,
/// J = ∂(dx, dy)/∂(x, y, θ) = [e_x + j_x e_θ; e_y + j_y e_θ].

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <type_traits>

#include "ocp/function.hpp"
#include "primitives/detail/ego_circles.hpp"
#include "primitives/detail/forward_ad_function.hpp"
#include "primitives/detail/math.hpp"

namespace mpcb::primitives::detail {

/// Where the rows find their geometry: the ego's circles and the other vehicle's parameters.
struct VehicleCircleGeometry {
  EgoCircles ego;
  int heading = -1;  ///< parameter index of the other's heading, or −1: argument 5 is its heading
  int length = 0, width = 0, margin = 0;  ///< parameter indices
};

/// Arguments: ego x, y, θ, the other's x, y [, heading]; kEgo × kOther rows, ego circle major.
template <int kEgo, int kOther, bool kHeadingState>
class VehicleCircleRows final : public ForwardAdFunction {
 public:
  static constexpr int kArgs = kHeadingState ? 6 : 5, kRows = kEgo * kOther;

  explicit VehicleCircleRows(VehicleCircleGeometry geometry)
      : ForwardAdFunction(automatic(geometry)), geometry_(geometry) {}

  void penalized_batch(PenaltyDerivatives what, int n, const double* a, const double* p, int num_seeds,
                       const int* seeds, int row0, const RowPenalty& penalty, double* psi, double* grad,
                       double* hess, const GradientTangent* tangent) const override {
    if (num_seeds != 3 || seeds[0] != 0 || seeds[1] != 1 || seeds[2] != 2) {
      forward_ad().penalized_batch(what, n, a, p, num_seeds, seeds, row0, penalty, psi, grad, hess, tangent);
      return;
    }
    // The exact tangent needs ψ'', which a gradient pass does not get: there, the difference.
    const auto rows = [&]<int kWhat>() {
      if constexpr (kWhat != 0) {
        if (tangent != nullptr) return pose_rows<kWhat, true>(n, a, p, row0, penalty, psi, grad, hess, tangent);
      } else if (tangent != nullptr) {
        penalized_tangent_by_difference(n, a, p, num_seeds, seeds, row0, penalty, *tangent);
      }
      pose_rows<kWhat, false>(n, a, p, row0, penalty, psi, grad, hess, nullptr);
    };
    switch (what) {
      case PenaltyDerivatives::kGradient: return rows.template operator()<0>();
      case PenaltyDerivatives::kHessian: return rows.template operator()<1>();
      case PenaltyDerivatives::kGaussNewton: return rows.template operator()<2>();
    }
  }

 private:
  static constexpr int L = ocp::kLanes;

  /// d_safe = r_ego + r_other + margin, for the other's parameters p.
  static double safe_distance(const VehicleCircleGeometry& g, const double* p) {
    return g.ego.radius + circle_radius(p[g.length], p[g.width], kOther) + p[g.margin];
  }

  /// The rows under forward AD: the other's circles along its heading, their centres and the
  /// ego heading's sine and cosine once for all pairs.
  static std::shared_ptr<const ocp::Function> automatic(const VehicleCircleGeometry& g) {
    return ocp::make_function<kArgs, kRows>([g](const auto* a, const double* q, auto* y) {
      const double length = q[g.length];
      const auto heading = [&] {
        if constexpr (kHeadingState) {
          return a[5];
        } else {
          return q[g.heading];
        }
      }();
      const auto ch = cos(heading);
      const auto sh = sin(heading);
      const double d_safe = safe_distance(g, q);
      const auto ct = cos(a[2]);
      const auto st = sin(a[2]);
      using Scalar = std::decay_t<decltype(a[3] + ch)>;
      std::array<Scalar, kOther> ox, oy;
      for (int j = 0; j < kOther; ++j) {
        const double oj = circle_offset(length, kOther, j);
        ox[static_cast<std::size_t>(j)] = a[3] + oj * ch;
        oy[static_cast<std::size_t>(j)] = a[4] + oj * sh;
      }
      for (int i = 0; i < kEgo; ++i) {
        const auto [ex, ey] = g.ego.centre(i, a[0], a[1], ct, st);
        for (int j = 0; j < kOther; ++j) {
          y[i * kOther + j] = d_safe - distance(ex - ox[static_cast<std::size_t>(j)], ey - oy[static_cast<std::size_t>(j)]);
        }
      }
    });
  }

  /// penalized_batch in the directions x, y, θ: kWhat 0 gradient, 1 Hessian, 2 Gauss–Newton;
  /// kTangent: also the gradient's derivative as the other vehicle moves along the tangent's
  /// direction (its x, y [, heading]: w = −δo_j moves (dx, dy), δD = u·w, δu = (w − u δD)/D).
  template <int kWhat, bool kTangent>
  void pose_rows(int n, const double* a, const double* p, int row0, const RowPenalty& penalty, double* psi,
                 double* grad, double* hess, const GradientTangent* tangent) const {
    constexpr bool kTriangle = kWhat != 0, kCurved = kWhat == 1;
    const VehicleCircleGeometry& g = geometry_;
    const double length = p[g.length];
    const double d_safe = safe_distance(g, p);
    std::array<double, kOther> along{};
    for (int j = 0; j < kOther; ++j) along[static_cast<std::size_t>(j)] = circle_offset(length, kOther, j);
    double fixed_cos = 1.0, fixed_sin = 0.0;
    if constexpr (!kHeadingState) {
      fixed_cos = std::cos(p[g.heading]);
      fixed_sin = std::sin(p[g.heading]);
    }
    constexpr double kEps2 = kDistanceEpsilon * kDistanceEpsilon;
    for (int k0 = 0; k0 < n; k0 += L) {
      const int m = std::min(L, n - k0);
      alignas(64) double x[L], y[L], th[L], px[L], py[L], hd[L], ct[L], st[L], ch[L], sh[L];
      alignas(64) double tx[L] = {}, ty[L] = {}, th_other[L] = {};  // the other's motion
      for (int l = 0; l < L; ++l) {  // lanes past the end repeat the last point
        const auto at = static_cast<std::ptrdiff_t>(k0 + std::min(l, m - 1)) * kArgs;
        const double* ak = a + at;
        x[l] = ak[0];
        y[l] = ak[1];
        th[l] = ak[2];
        px[l] = ak[3];
        py[l] = ak[4];
        hd[l] = kHeadingState ? ak[5] : 0.0;
        if constexpr (kTangent) {
          const double* tk = tangent->direction + at;
          tx[l] = tk[3];
          ty[l] = tk[4];
          if constexpr (kHeadingState) th_other[l] = tk[5];
        }
      }
      ocp::detail::vector_sincos<L>(th, st, ct);
      if constexpr (kHeadingState) {
        ocp::detail::vector_sincos<L>(hd, sh, ch);
      } else {
        for (int l = 0; l < L; ++l) {
          ch[l] = fixed_cos;
          sh[l] = fixed_sin;
        }
      }
      alignas(64) double gs[3][L] = {}, hs[6][L] = {}, ts[3][L] = {};
      for (int i = 0; i < kEgo; ++i) {
        const double o = g.ego.offsets[static_cast<std::size_t>(i)];
        alignas(64) double ex[L], ey[L], jx[L], jy[L];
        for (int l = 0; l < L; ++l) {
          const auto [cx, cy] = g.ego.centre(i, x[l], y[l], ct[l], st[l]);
          ex[l] = cx;
          ey[l] = cy;
          jx[l] = -o * st[l];
          jy[l] = o * ct[l];
        }
        for (int j = 0; j < kOther; ++j) {
          const double c = along[static_cast<std::size_t>(j)];
          const int r = i * kOther + j;
          alignas(64) double row[L], ux[L], uy[L], inv[L], ps[L], sl[L], cu[L];
          for (int l = 0; l < L; ++l) {
            const double dx = ex[l] - (px[l] + c * ch[l]), dy = ey[l] - (py[l] + c * sh[l]);
            const double d = std::sqrt(dx * dx + dy * dy + kEps2);
            row[l] = d_safe - d;
            inv[l] = 1.0 / d;
            ux[l] = dx * inv[l];
            uy[l] = dy * inv[l];
          }
          penalty.apply(penalty.self, row0 + r, row, L, ps, sl, cu);
          for (int l = 0; l < m; ++l) psi[(k0 + l) * kRows + r] = ps[l];
          for (int l = 0; l < L; ++l) {
            const double gx = -ux[l], gy = -uy[l], gt = -(ux[l] * jx[l] + uy[l] * jy[l]);
            gs[0][l] += sl[l] * gx;
            gs[1][l] += sl[l] * gy;
            gs[2][l] += sl[l] * gt;
            if constexpr (kTangent) {
              // (dx, dy) moves by w = −δo_j; the row by −u·w, its gradient by −(δu, δu·j).
              const double wx = -(tx[l] - c * sh[l] * th_other[l]), wy = -(ty[l] + c * ch[l] * th_other[l]);
              const double dd = ux[l] * wx + uy[l] * wy;
              const double dux = (wx - ux[l] * dd) * inv[l], duy = (wy - uy[l] * dd) * inv[l];
              const double drow = -dd, ccu = cu[l] * drow;
              ts[0][l] += ccu * gx - sl[l] * dux;
              ts[1][l] += ccu * gy - sl[l] * duy;
              ts[2][l] += ccu * gt - sl[l] * (dux * jx[l] + duy * jy[l]);
            }
            if constexpr (kTriangle) {
              const double gv[3] = {gx, gy, gt};
              double h[6] = {gv[0] * gv[0], gv[0] * gv[1], gv[0] * gv[2], gv[1] * gv[1], gv[1] * gv[2], gv[2] * gv[2]};
              for (double& e : h) e *= cu[l];
              if constexpr (kCurved) {
                // −∇²D: H = (I − u uᵀ)/D through J, and u · ∂²c/∂θ² on θθ.
                const double hxx = (1.0 - ux[l] * ux[l]) * inv[l], hxy = -ux[l] * uy[l] * inv[l],
                             hyy = (1.0 - uy[l] * uy[l]) * inv[l];
                const double hxt = hxx * jx[l] + hxy * jy[l], hyt = hxy * jx[l] + hyy * jy[l];
                const double htt = jx[l] * hxt + jy[l] * hyt - o * (ux[l] * ct[l] + uy[l] * st[l]);
                h[0] -= sl[l] * hxx;
                h[1] -= sl[l] * hxy;
                h[2] -= sl[l] * hxt;
                h[3] -= sl[l] * hyy;
                h[4] -= sl[l] * hyt;
                h[5] -= sl[l] * htt;
              }
              for (int t = 0; t < 6; ++t) hs[t][l] += h[t];
            }
          }
        }
      }
      for (int l = 0; l < m; ++l) {
        for (int s = 0; s < 3; ++s) grad[(k0 + l) * 3 + s] = gs[s][l];
        if constexpr (kTangent) {
          for (int s = 0; s < 3; ++s) tangent->gradient[(k0 + l) * 3 + s] = ts[s][l];
        }
        if constexpr (kTriangle) {
          for (int t = 0; t < 6; ++t) hess[(k0 + l) * 6 + t] = hs[t][l];
        }
      }
    }
  }

  VehicleCircleGeometry geometry_;
};

}  // namespace mpcb::primitives::detail

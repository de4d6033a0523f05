#pragma once
/// Matrix-free GMRES (Saad & Schultz 1986): Arnoldi with modified Gram–Schmidt and Givens
/// rotations, at most k_max iterations, no restart inside one call.
///
/// GMRES sees a dimension and a callback `apply(const double* v, double* Av)`. It solves
/// A d = r₀ for a correction d starting from d = 0, so a warm start x̄ of A x = b is
/// `r₀ = b − A x̄`, x = x̄ + d (C/GMRES forms r₀ from its forward differences directly).
///
/// Workspace is sized by reserve(n, k_max) and reused; solve() never allocates while n and k_max
/// stay within what was reserved. Guards: n = 0, a zero (or non-finite) right-hand side, and a
/// breakdown of the Arnoldi process (an invariant subspace: the exact solution is found) end the
/// iteration without dividing by zero.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mpcb::solver {

/// Σ a_l b_l in sixteen partial sums (two registers of eight): a plain loop is one chain of n
/// dependent additions, which the compiler may not reorder.
inline double dot(const double* a, const double* b, int n) {
  double s[16] = {};
  int l = 0;
  for (; l + 16 <= n; l += 16) {
    for (int t = 0; t < 16; ++t) s[t] += a[l + t] * b[l + t];
  }
  for (int t = 0; t < 8; ++t) s[t] += s[t + 8];
  double r = ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
  for (; l < n; ++l) r += a[l] * b[l];
  return r;
}

struct GmresResult {
  int iterations = 0;
  double initial_residual = 0.0;  ///< ‖r₀‖
  double residual = 0.0;          ///< ‖r₀ − A d‖ (the Givens estimate, exact in exact arithmetic)
};

class Gmres {
 public:
  Gmres() = default;
  Gmres(int n, int kmax) { reserve(n, kmax); }

  /// Sizes the workspace for systems up to n unknowns and k_max iterations (allocates if larger
  /// than before, never shrinks).
  void reserve(int n, int kmax) {
    if (n < 0 || kmax < 0) throw std::invalid_argument("[mpcb::solver::Gmres::reserve] negative size");
    n_cap_ = std::max(n_cap_, n);
    k_cap_ = std::max(k_cap_, kmax);
    const auto k1 = static_cast<std::size_t>(k_cap_ + 1);
    basis_.resize(k1 * static_cast<std::size_t>(n_cap_));
    hessenberg_.resize(k1 * static_cast<std::size_t>(k_cap_));
    cs_.resize(k1);
    sn_.resize(k1);
    g_.resize(k1);
    y_.resize(k1);
  }

  /// d += A⁻¹ r₀ approximately, from the Krylov space of dimension ≤ kmax; stops early when
  /// ‖r₀ − A d‖ ≤ max(atol, rtol ‖r₀‖). `apply(v, Av)` writes A v (n entries).
  template <class Apply>
  GmresResult solve(int n, int kmax, Apply&& apply, const double* r0, double* d, double rtol = 0.0,
                    double atol = 0.0) {
    if (n > n_cap_ || kmax > k_cap_) {
      throw std::invalid_argument("[mpcb::solver::Gmres::solve] n or k_max beyond reserve()");
    }
    GmresResult res;
    if (n == 0 || kmax == 0) return res;
    const double beta = std::sqrt(dot(r0, r0, n));
    res.initial_residual = beta;
    res.residual = beta;
    // A zero right-hand side has the solution d = 0; a non-finite one has none (the caller
    // checks finiteness): either way there is nothing to iterate on.
    if (!(beta > 0.0) || !std::isfinite(beta)) return res;

    const int ld = k_cap_ + 1;  // leading dimension of the Hessenberg matrix (column-major)
    auto V = [&](int j) { return basis_.data() + static_cast<std::ptrdiff_t>(j) * n; };
    auto H = [&](int i, int j) -> double& { return hessenberg_[static_cast<std::size_t>(i + j * ld)]; };
    const double tol = std::max(atol, rtol * beta);

    double* v0 = V(0);
    for (int i = 0; i < n; ++i) v0[i] = r0[i] / beta;
    std::fill(g_.begin(), g_.begin() + kmax + 1, 0.0);
    g_[0] = beta;

    int m = 0;  // iterations done
    for (int j = 0; j < kmax; ++j) {
      double* w = V(j + 1);
      apply(static_cast<const double*>(V(j)), w);
      // Modified Gram–Schmidt against v_0 … v_j.
      for (int i = 0; i <= j; ++i) {
        const double* vi = V(i);
        const double hij = dot(w, vi, n);
        H(i, j) = hij;
        for (int l = 0; l < n; ++l) w[l] -= hij * vi[l];
      }
      const double hnext = std::sqrt(dot(w, w, n));
      H(j + 1, j) = hnext;
      // Previous rotations on the new column, then a new rotation zeroing H(j+1, j).
      for (int i = 0; i < j; ++i) {
        const double a = H(i, j), b = H(i + 1, j);
        H(i, j) = cs_[i] * a + sn_[i] * b;
        H(i + 1, j) = -sn_[i] * a + cs_[i] * b;
      }
      const double a = H(j, j), b = H(j + 1, j);
      const double rho = std::hypot(a, b);
      if (!(rho > 0.0) || !std::isfinite(rho)) break;  // A v_j = 0 or non-finite: stop here
      cs_[j] = a / rho;
      sn_[j] = b / rho;
      H(j, j) = rho;
      H(j + 1, j) = 0.0;
      g_[j + 1] = -sn_[j] * g_[j];
      g_[j] = cs_[j] * g_[j];
      m = j + 1;
      res.residual = std::abs(g_[j + 1]);
      if (res.residual <= tol) break;
      // Breakdown: the Krylov space is invariant and the solution exact.
      if (!(hnext > 1e-300 * beta)) break;
      for (int l = 0; l < n; ++l) w[l] /= hnext;
    }
    res.iterations = m;
    // y = R⁻¹ g (upper triangular), d += V y.
    for (int i = m - 1; i >= 0; --i) {
      double s = g_[i];
      for (int c = i + 1; c < m; ++c) s -= H(i, c) * y_[c];
      y_[i] = s / H(i, i);
    }
    for (int i = 0; i < m; ++i) {
      const double* vi = V(i);
      const double yi = y_[i];
      for (int l = 0; l < n; ++l) d[l] += yi * vi[l];
    }
    return res;
  }

 private:
  int n_cap_ = 0, k_cap_ = 0;
  std::vector<double> basis_, hessenberg_, cs_, sn_, g_, y_;
};

}  // namespace mpcb::solver

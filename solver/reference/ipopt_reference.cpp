#include "solver/reference/ipopt_reference.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solver/reference/discrete_cost.hpp"
#include "solver/relaxed_barrier.hpp"

namespace mpcb::solver {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class FullSpaceNlp final : public Ipopt::TNLP {
 public:
  FullSpaceNlp(const ocp::Problem& p, const ReferenceSettings& s, std::span<const double> x0,
               std::span<const double> init)
      : p_(p), s_(s), barrier_(s.barrier_weight, s.barrier_relaxation), N_(s.steps),
        nx_(p.nx()), nu_(p.nu()), nz_(p.nz()), nh_(p.nh()) {
    for (const ocp::BlockLayout& b : p.blocks()) {
      if (!b.controlled) continue;
      for (int v = 0; v < b.size(); ++v) controlled_.push_back(b.offset + v);
    }
    nxc_ = static_cast<int>(controlled_.size());
    position_.assign(static_cast<std::size_t>(nx_), -1);
    for (int c = 0; c < nxc_; ++c) position_[static_cast<std::size_t>(controlled_[c])] = c;
    block_ = nu_ + nxc_;

    std::vector<double> u0(static_cast<std::size_t>(N_ * nu_), 0.0);
    if (!init.empty()) std::copy(init.begin(), init.end(), u0.begin());
    // Z: stage vectors with the uncontrolled trajectory (and the initial guess) simulated once.
    const std::vector<double> X = simulate(p, N_, s.dt, x0, u0);
    Z_.assign(static_cast<std::size_t>((N_ + 1) * nz_), 0.0);
    for (int k = 0; k <= N_; ++k) {
      std::copy(X.begin() + k * nx_, X.begin() + (k + 1) * nx_, Z_.begin() + k * nz_);
      if (k < N_) std::copy(u0.begin() + k * nu_, u0.begin() + (k + 1) * nu_, Z_.begin() + k * nz_ + nx_);
    }
    start_.assign(static_cast<std::size_t>(N_ * block_), 0.0);
    for (int k = 0; k < N_; ++k) {
      for (int j = 0; j < nu_; ++j) start_[static_cast<std::size_t>(k * block_ + j)] = u0[static_cast<std::size_t>(k * nu_ + j)];
      for (int c = 0; c < nxc_; ++c) {
        start_[static_cast<std::size_t>(k * block_ + nu_ + c)] = X[static_cast<std::size_t>((k + 1) * nx_ + controlled_[c])];
      }
    }
    build_jacobian_structure();
    build_hessian_structure();
    grad_.resize(static_cast<std::size_t>(nz_));
    gp_.resize(static_cast<std::size_t>(nz_));
    gm_.resize(static_cast<std::size_t>(nz_));
    f_.resize(static_cast<std::size_t>(nx_));
    ytil_.resize(static_cast<std::size_t>(nx_));
    gvals_.resize(static_cast<std::size_t>(std::max(1, p.ng())));
    jf_.resize(static_cast<std::size_t>(nx_ * nz_));
    jh_.resize(static_cast<std::size_t>(std::max(1, nh_ * nz_)));
  }

  /// Variable index of z index i at stage k (0 … N), or −1 for fixed data.
  int var(int k, int i) const {
    if (i >= nx_) return k < N_ ? k * block_ + (i - nx_) : -1;
    const int c = position_[static_cast<std::size_t>(i)];
    if (c < 0 || k == 0) return -1;
    return (k - 1) * block_ + nu_ + c;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = N_ * block_;
    m = N_ * (nxc_ + nh_);
    nnz_jac = static_cast<Index>(jac_.size());
    nnz_h = static_cast<Index>(hess_.size());
    style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    std::fill(xl, xl + n, -1e20);
    std::fill(xu, xu + n, 1e20);
    std::fill(gl, gl + m, 0.0);
    std::fill(gu, gu + m, 0.0);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x) std::copy(start_.begin(), start_.begin() + n, x);
    return true;
  }

  bool eval_f(Index, const Number* w, bool, Number& obj) override {
    load(w);
    double J = 0.0;
    for (int k = 0; k < N_; ++k) {
      const double* z = stage(k);
      double l = p_.stage_cost(z);
      if (p_.ng() > 0) {
        p_.inequalities(z, gvals_.data());
        for (int i = 0; i < p_.ng(); ++i) l += barrier_.value(gvals_[static_cast<std::size_t>(i)]);
      }
      J += l * s_.dt;
    }
    obj = J + p_.terminal_cost(stage(N_));
    return true;
  }

  bool eval_grad_f(Index n, const Number* w, bool, Number* grad) override {
    load(w);
    std::fill(grad, grad + n, 0.0);
    for (int k = 0; k < N_; ++k) {
      stage_gradient(k, 1.0, nullptr, nullptr, grad_.data());
      scatter(k, grad_.data(), grad);
    }
    std::fill(grad_.begin(), grad_.end(), 0.0);
    p_.terminal_cost_gradient(stage(N_), grad_.data());
    scatter(N_, grad_.data(), grad);
    return true;
  }

  bool eval_g(Index, const Number* w, bool, Index, Number* g) override {
    load(w);
    for (int k = 0; k < N_; ++k) {
      const double* z = stage(k);
      const double* next = stage(k + 1);
      p_.dynamics(z, f_.data(), ocp::Blocks::kControlled);
      double* row = g + k * (nxc_ + nh_);
      for (int c = 0; c < nxc_; ++c) {
        const int i = controlled_[c];
        row[c] = next[i] - z[i] - s_.dt * f_[static_cast<std::size_t>(i)];
      }
      if (nh_ > 0) p_.equalities(z, row + nxc_);
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* w, bool, Index, Index, Index* irow, Index* jcol,
                  Number* values) override {
    if (values == nullptr) {
      for (std::size_t e = 0; e < jac_.size(); ++e) {
        irow[e] = jac_[e].row;
        jcol[e] = jac_[e].col;
      }
      return true;
    }
    load(w);
    int current = -1;
    for (std::size_t e = 0; e < jac_.size(); ++e) {
      const JacEntry& je = jac_[e];
      if (je.stage != current) {
        current = je.stage;
        p_.dynamics_jacobian(stage(current), jf_.data());
        if (nh_ > 0) p_.equality_jacobian(stage(current), jh_.data());
      }
      switch (je.kind) {
        case JacEntry::kNext: values[e] = 1.0; break;
        case JacEntry::kDynamics:
          values[e] = (je.i == je.j ? -1.0 : 0.0) -
                      s_.dt * jf_[static_cast<std::size_t>(je.i * nz_ + je.j)];
          break;
        case JacEntry::kEquality: values[e] = jh_[static_cast<std::size_t>(je.i * nz_ + je.j)]; break;
      }
    }
    return true;
  }

  bool eval_h(Index, const Number* w, bool, Number sigma, Index, const Number* lambda, bool,
              Index, Index* irow, Index* jcol, Number* values) override {
    if (values == nullptr) {
      for (std::size_t e = 0; e < hess_.size(); ++e) {
        irow[e] = hess_[e].row;
        jcol[e] = hess_[e].col;
      }
      return true;
    }
    load(w);
    std::size_t e = 0;
    for (int k = 0; k <= N_; ++k) {
      const std::vector<int>& fr = free_[static_cast<std::size_t>(std::min(k, 1))];
      const std::vector<int>& free = k == N_ ? terminal_free_ : fr;
      const int nf = static_cast<int>(free.size());
      if (nf == 0) continue;
      const double* y = k < N_ ? lambda + k * (nxc_ + nh_) : nullptr;
      const double* nu = k < N_ ? y + nxc_ : nullptr;
      // Columns of the stage Hessian by central differences of the exact stage gradient.
      cols_.assign(static_cast<std::size_t>(nf * nf), 0.0);
      double* z = stage(k);
      for (int b = 0; b < nf; ++b) {
        const int j = free[static_cast<std::size_t>(b)];
        const double zj = z[j];
        const double eps = s_.hessian_step * std::max(1.0, std::abs(zj));
        z[j] = zj + eps;
        lagrangian_gradient(k, sigma, y, nu, gp_.data());
        z[j] = zj - eps;
        lagrangian_gradient(k, sigma, y, nu, gm_.data());
        z[j] = zj;
        for (int a = 0; a < nf; ++a) {
          const auto ia = static_cast<std::size_t>(free[static_cast<std::size_t>(a)]);
          cols_[static_cast<std::size_t>(a * nf + b)] = (gp_[ia] - gm_[ia]) / (2.0 * eps);
        }
      }
      for (int a = 0; a < nf; ++a) {
        for (int b = 0; b <= a; ++b) {
          values[e++] = 0.5 * (cols_[static_cast<std::size_t>(a * nf + b)] +
                               cols_[static_cast<std::size_t>(b * nf + a)]);
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* w, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    objective_ = obj;
    solution_.assign(w, w + n);
  }

  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  double objective_ = 0.0;
  std::vector<double> solution_;

  void fill_result(ReferenceResult& r) {
    load(solution_.data());
    r.inputs.assign(static_cast<std::size_t>(N_ * nu_), 0.0);
    r.states.assign(static_cast<std::size_t>((N_ + 1) * nx_), 0.0);
    for (int k = 0; k <= N_; ++k) {
      std::copy(stage(k), stage(k) + nx_, r.states.begin() + k * nx_);
      if (k < N_) std::copy(stage(k) + nx_, stage(k) + nz_, r.inputs.begin() + k * nu_);
    }
  }

 private:
  struct JacEntry {
    enum Kind { kNext, kDynamics, kEquality } kind;
    int row, col, stage, i, j;
  };
  struct HessEntry {
    int row, col;
  };

  double* stage(int k) { return Z_.data() + static_cast<std::ptrdiff_t>(k) * nz_; }

  void load(const Number* w) {
    for (int k = 0; k < N_; ++k) {
      const Number* b = w + k * block_;
      std::copy(b, b + nu_, stage(k) + nx_);
      double* next = stage(k + 1);
      for (int c = 0; c < nxc_; ++c) next[controlled_[c]] = b[nu_ + c];
    }
  }

  void scatter(int k, const double* g, Number* out) const {
    for (int i = 0; i < nz_; ++i) {
      const int v = var(k, i);
      if (v >= 0) out[v] += g[i];
    }
  }

  /// out = σ Δτ ∇(ℓ + Σψ)  (+ −Δτ f_zᵀ y + h_zᵀ ν when y is given), at stage k < N;
  /// σ ∇φ at k = N.
  void lagrangian_gradient(int k, double sigma, const double* y, const double* nu, double* out) {
    std::fill(out, out + nz_, 0.0);
    if (k == N_) {
      p_.terminal_cost_gradient(stage(N_), out);
      for (int i = 0; i < nx_; ++i) out[i] *= sigma;
      return;
    }
    stage_gradient(k, sigma, y, nu, out);
  }

  void stage_gradient(int k, double sigma, const double* y, const double* nu, double* out) {
    const double* z = stage(k);
    std::fill(out, out + nz_, 0.0);
    p_.stage_cost_gradient(z, out);
    if (p_.ng() > 0) p_.penalized_inequalities(z, barrier_, out);
    for (int i = 0; i < nz_; ++i) out[i] *= sigma * s_.dt;
    if (y != nullptr) {
      std::fill(ytil_.begin(), ytil_.end(), 0.0);
      for (int c = 0; c < nxc_; ++c) ytil_[static_cast<std::size_t>(controlled_[c])] = -s_.dt * y[c];
      p_.dynamics_vjp(z, ytil_.data(), out, ocp::Blocks::kControlled);
      if (nh_ > 0) p_.equality_vjp(z, nu, out);
    }
  }

  void build_jacobian_structure() {
    for (int k = 0; k < N_; ++k) {
      const int base = k * (nxc_ + nh_);
      for (int c = 0; c < nxc_; ++c) {
        const int i = controlled_[c];
        jac_.push_back({JacEntry::kNext, base + c, var(k + 1, i), k, i, i});
        std::vector<int> cols{i};
        for (int j : p_.dynamics_row_args(i)) {
          if (std::find(cols.begin(), cols.end(), j) == cols.end()) cols.push_back(j);
        }
        for (int j : cols) {
          const int v = var(k, j);
          if (v >= 0) jac_.push_back({JacEntry::kDynamics, base + c, v, k, i, j});
        }
      }
      for (int r = 0; r < nh_; ++r) {
        std::vector<int> cols;
        for (int j : p_.equality_row_args(r)) {
          if (std::find(cols.begin(), cols.end(), j) == cols.end()) cols.push_back(j);
        }
        for (int j : cols) {
          const int v = var(k, j);
          if (v >= 0) jac_.push_back({JacEntry::kEquality, base + nxc_ + r, v, k, r, j});
        }
      }
    }
  }

  void build_hessian_structure() {
    // Free z indices of a stage: inputs (and controlled states from stage 1 on); x_N's controlled
    // states at the terminal stage. Variable indices grow with the z index inside a stage.
    for (int s = 0; s < 2; ++s) {
      for (int i = 0; i < nz_; ++i) {
        if (var(s, i) >= 0) free_[static_cast<std::size_t>(s)].push_back(i);
      }
    }
    for (int i = 0; i < nx_; ++i) {
      if (var(N_, i) >= 0) terminal_free_.push_back(i);
    }
    for (int k = 0; k <= N_; ++k) {
      const std::vector<int>& free = k == N_ ? terminal_free_ : free_[static_cast<std::size_t>(std::min(k, 1))];
      const int nf = static_cast<int>(free.size());
      for (int a = 0; a < nf; ++a) {
        for (int b = 0; b <= a; ++b) {
          const int va = var(k, free[static_cast<std::size_t>(a)]);
          const int vb = var(k, free[static_cast<std::size_t>(b)]);
          hess_.push_back({std::max(va, vb), std::min(va, vb)});
        }
      }
    }
  }

  const ocp::Problem& p_;
  ReferenceSettings s_;
  RelaxedBarrier barrier_;
  int N_, nx_, nu_, nz_, nh_, nxc_ = 0, block_ = 0;
  std::vector<int> controlled_, position_;
  std::vector<double> Z_, start_, grad_, gp_, gm_, f_, ytil_, gvals_, jf_, jh_, cols_;
  std::vector<JacEntry> jac_;
  std::vector<HessEntry> hess_;
  std::vector<int> free_[2], terminal_free_;
};

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Ipopt_Error";
  }
}

}  // namespace

ReferenceResult solve_reference(const ocp::Problem& problem, const ReferenceSettings& settings,
                                std::span<const double> x0,
                                std::span<const double> initial_inputs) {
  if (settings.steps < 1 || !(settings.dt > 0.0)) {
    throw std::invalid_argument("[mpcb::solver::solve_reference] steps must be ≥ 1 and dt > 0");
  }
  if (!initial_inputs.empty() &&
      static_cast<int>(initial_inputs.size()) != settings.steps * problem.nu()) {
    throw std::invalid_argument("[mpcb::solver::solve_reference] initial_inputs must have N·nu entries");
  }
  Ipopt::SmartPtr<FullSpaceNlp> nlp = new FullSpaceNlp(problem, settings, x0, initial_inputs);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", settings.print_level);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", settings.tolerance);
  app->Options()->SetNumericValue("dual_inf_tol", 100.0 * settings.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", settings.tolerance);
  app->Options()->SetNumericValue("acceptable_tol", 1e3 * settings.tolerance);
  app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
  app->Options()->SetStringValue("hessian_approximation", "exact");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("[mpcb::solver::solve_reference] IPOPT failed to initialise");
  }
  ReferenceResult result;
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  result.solve_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  result.status = status_name(status);
  result.converged = status == Ipopt::Solve_Succeeded;
  result.iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : -1;
  result.objective = nlp->objective_;
  if (!nlp->solution_.empty()) nlp->fill_result(result);
  return result;
}

}  // namespace mpcb::solver

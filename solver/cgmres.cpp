#include "solver/cgmres.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mpcb::solver {

const char* to_string(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kFailed: return "failed";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

/// Relative GMRES tolerance of the Newton steps of initialize(): a cold start solves them tightly.
constexpr double kInitialForcing = 1e-6;

double micros_since(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

/// std::vector::resize never gives capacity back: once the largest shape was seen, resizing
/// to any shape seen before allocates nothing.
template <class T>
void size_to(std::vector<T>& v, std::size_t n) {
  v.resize(n);
}

std::size_t hash_name(const std::string& s) { return std::hash<std::string_view>{}(s); }

void check_equalities_read_inputs(const ocp::Problem& p) {
  for (int r = 0; r < p.nh(); ++r) {
    const auto args = p.equality_row_args(r);
    if (std::none_of(args.begin(), args.end(), [&](int i) { return i >= p.nx(); })) {
      throw std::invalid_argument(
          "[mpcb::solver::CGMRES] equality '" + p.equality_labels()[static_cast<std::size_t>(r)] +
          "' of " + p.primitive().describe() +
          " reads no input; single-shooting C/GMRES needs equalities that an input can satisfy");
    }
  }
}

}  // namespace

CGMRES::CGMRES(const ocp::Problem& problem, const Settings& settings)
    : settings_(settings),
      barrier_((settings.validate(), settings.barrier_weight), settings.barrier_relaxation),
      worker_(settings.threads == 2) {
  steps_ = settings_.steps;
  adopt(problem);
  if (!settings_.input_bounds.empty()) {
    if (static_cast<int>(settings_.input_bounds.size()) != nu_) {
      throw std::invalid_argument("[mpcb::solver::CGMRES] Settings::input_bounds has " +
                                  std::to_string(settings_.input_bounds.size()) +
                                  " entries, the problem " + std::to_string(nu_) + " inputs");
    }
    for (double b : settings_.input_bounds) input_scale_.push_back(std::isfinite(b) ? 1.0 / b : 0.0);
  }
  u_.assign(static_cast<std::size_t>(n_), 0.0);
  udot_.assign(static_cast<std::size_t>(n_), 0.0);
  applied_.assign(static_cast<std::size_t>(nu_), 0.0);
  members_.swap(members_next_);
}

void CGMRES::adopt(const ocp::Problem& p) {
  check_equalities_read_inputs(p);
  problem_ = &p;
  nx_ = p.nx();
  nu_ = p.nu();
  nz_ = p.nz();
  nh_ = p.nh();
  nw_ = nu_ + nh_;
  n_ = steps_ * nw_;
  packed_ = p.dynamics_packed_size(ocp::Blocks::kControlled);
  nxc_ = p.nxc();
  nzc_ = p.nzc();

  controlled_.clear();
  uncontrolled_.clear();
  controlled_.reserve(static_cast<std::size_t>(nx_));
  uncontrolled_.reserve(static_cast<std::size_t>(nx_));
  for (const ocp::BlockLayout& b : p.blocks()) {
    auto& list = b.controlled ? controlled_ : uncontrolled_;
    for (int v = 0; v < b.size(); ++v) list.push_back(b.offset + v);
  }

  const auto n = static_cast<std::size_t>(n_);
  const auto N = static_cast<std::size_t>(steps_);
  // u_ and udot_ are sized by the constructor and remapped by switch_problem().
  for (auto* v : {&u_prev_, &u_trial_, &f0_, &f1_, &f2_, &r0_, &d_, &dc_}) size_to(*v, n);
  for (auto& z : z_) size_to(z, (N + 1) * static_cast<std::size_t>(nz_));
  size_to(lin_, N * static_cast<std::size_t>(packed_));
  size_to(grad_, N * static_cast<std::size_t>(nz_));
  for (auto* v : {&fbuf_, &lambda_, &tmp_, &x1_, &xdot_}) size_to(*v, static_cast<std::size_t>(nz_));
  size_to(gbuf_, static_cast<std::size_t>(p.ng()));
  const auto nzc = static_cast<std::size_t>(nzc_), nxc = static_cast<std::size_t>(nxc_);
  size_to(a_, N * nxc * nzc);
  size_to(at_, N * nxc * nzc);
  size_to(q_, N * nzc * nzc);
  size_to(hz_, N * static_cast<std::size_t>(nh_) * nzc);
  size_to(q_terminal_, nzc * nzc);
  size_to(costate_, N * static_cast<std::size_t>(nx_));
  size_to(dz_, N * nzc);
  size_to(qdz_, N * nzc);
  p.dynamics_packed_layout(packed_layout_);
  for (auto* v : {&dx_, &dlambda_}) size_to(*v, nzc);
  size_to(dq_, 3 * nzc);
  gmres_.reserve(n_, std::max(settings_.kmax, settings_.newton_kmax));
  linearized_state_derivative_ = settings_.state_derivative == Settings::StateDerivative::kLinearized &&
                                 settings_.horizon_growth <= 0.0 && p.uncontrolled_read_by_costs_only();
  stage_terms_read_agents_ = linearized_state_derivative_ && p.stage_terms_read_uncontrolled();
  const std::size_t reading = stage_terms_read_agents_ ? N : 0;
  const bool agents_move = linearized_state_derivative_ && !uncontrolled_.empty();
  size_to(agent_tangent_, agents_move ? (N + 1) * static_cast<std::size_t>(nz_) : 0);
  std::fill(agent_tangent_.begin(), agent_tangent_.end(), 0.0);
  agent_tangent_ready_ = false;
  size_to(tangent_gradient_, reading * static_cast<std::size_t>(nz_));
  size_to(source_, reading * nzc);
  size_to(dx0_, nxc);
  size_to(terminal_source_, nxc);

  members_next_.clear();
  members_next_.reserve(p.members().size());
  for (const ocp::MemberLayout& m : p.members()) {
    members_next_.push_back({hash_name(m.name), m.equality_offset, m.num_equalities});
  }
}

void CGMRES::switch_problem(const ocp::Problem& problem) {
  if (problem.nu() != nu_) {
    throw std::invalid_argument("[mpcb::solver::CGMRES::switch_problem] " +
                                problem.primitive().describe() + " has " +
                                std::to_string(problem.nu()) + " inputs, the solver " +
                                std::to_string(nu_));
  }
  // Keep the old unknowns, then take the new shape.
  const int old_nw = nw_;
  const auto old_n = static_cast<std::size_t>(n_);
  size_to(old_u_, old_n);
  size_to(old_udot_, old_n);
  std::copy(u_.begin(), u_.begin() + n_, old_u_.begin());
  std::copy(udot_.begin(), udot_.begin() + n_, old_udot_.begin());
  adopt(problem);
  size_to(u_, static_cast<std::size_t>(n_));
  size_to(udot_, static_cast<std::size_t>(n_));

  // Stage by stage: inputs carried over, multipliers by member (name and row count).
  for (int k = 0; k < steps_; ++k) {
    const double* ou = old_u_.data() + static_cast<std::ptrdiff_t>(k) * old_nw;
    const double* od = old_udot_.data() + static_cast<std::ptrdiff_t>(k) * old_nw;
    double* w = u_.data() + static_cast<std::ptrdiff_t>(k) * nw_;
    double* wd = udot_.data() + static_cast<std::ptrdiff_t>(k) * nw_;
    std::copy(ou, ou + nu_, w);
    std::copy(od, od + nu_, wd);
    std::fill(w + nu_, w + nw_, 0.0);
    std::fill(wd + nu_, wd + nw_, 0.0);
    for (const MemberRows& m : members_next_) {
      if (m.count == 0) continue;
      for (const MemberRows& o : members_) {
        if (o.name_hash == m.name_hash && o.count == m.count) {
          std::copy(ou + nu_ + o.offset, ou + nu_ + o.offset + o.count, w + nu_ + m.offset);
          std::copy(od + nu_ + o.offset, od + nu_ + o.offset + o.count, wd + nu_ + m.offset);
          break;
        }
      }
    }
  }
  members_.swap(members_next_);
  pending_newton_ = settings_.switch_newton_iterations;
}

double CGMRES::stage_dt(double t) const {
  if (settings_.horizon_growth <= 0.0) return settings_.dt;
  const double elapsed = t0_set_ ? std::max(0.0, t - t0_) : 0.0;
  return settings_.dt * (1.0 - std::exp(-settings_.horizon_growth * elapsed));
}

void CGMRES::prepare_slot(int slot, const double* x0, double dtau) {
  double* Z = z_[slot].data();
  std::copy(x0, x0 + nx_, Z);
  std::fill(Z + nx_, Z + nz_, 0.0);
  if (uncontrolled_.empty()) return;
  problem_->propagate_uncontrolled(steps_, dtau, Z, nz_);
}

void CGMRES::residual(const double* U, int slot, double dtau, double* F, bool linearize) {
  ++evaluations_;
  const ocp::Problem& p = *problem_;
  double* Z = z_[slot].data();
  double* f = fbuf_.data();
  // Forward sweep: the states, stage by stage, from values only; the linearisations of f then
  // come with the stage terms, each term over a range of stages at once.
  for (int k = 0; k < steps_; ++k) {
    double* z = Z + static_cast<std::ptrdiff_t>(k) * nz_;
    const double* w = U + static_cast<std::ptrdiff_t>(k) * nw_;
    std::copy(w, w + nu_, z + nx_);
    p.dynamics(z, f, ocp::Blocks::kControlled);
    double* next = Z + static_cast<std::ptrdiff_t>(k + 1) * nz_;
    for (int i : controlled_) next[i] = z[i] + dtau * f[i];
  }
  // Stage gradients ∇(ℓ + Σψ) of all stages, each term over the whole horizon at once, in the
  // directions of inputs and controlled states only (no costate for the others); then the input
  // bounds and νᵀh stage by stage.
  const auto qsize = static_cast<std::ptrdiff_t>(nzc_) * nzc_;
  // Stages [b, e) of the stage terms, on either thread (StageWorker): per-stage outputs only.
  worker_.run(steps_, [&](int b, int e) {
    const double* Zb = Z + static_cast<std::ptrdiff_t>(b) * nz_;
    p.dynamics_linearize_batch(e - b, Zb, nz_, lin_.data() + static_cast<std::ptrdiff_t>(b) * packed_,
                               packed_, ocp::Blocks::kControlled);
    double* G = grad_.data() + static_cast<std::ptrdiff_t>(b) * nz_;
    std::fill(G, G + static_cast<std::ptrdiff_t>(e - b) * nz_, 0.0);
    if (linearize) {
      double* Q = q_.data() + b * qsize;
      std::fill(Q, Q + (e - b) * qsize, 0.0);
      // In an update, the terms reading agents differentiated along their motion too, for
      // linearized_state_derivative().
      ocp::UncontrolledTangent tangent{nullptr, settings_.difference_step, nullptr};
      const bool along = stage_terms_read_agents_ && agent_tangent_ready_;
      if (along) {
        tangent.direction = agent_tangent_.data() + static_cast<std::ptrdiff_t>(b) * nz_;
        tangent.gradient = tangent_gradient_.data() + static_cast<std::ptrdiff_t>(b) * nz_;
        std::fill(tangent.gradient, tangent.gradient + static_cast<std::ptrdiff_t>(e - b) * nz_, 0.0);
      }
      p.stage_hessians(e - b, Zb, nz_, barrier_.slope_curvature(), G, nz_, Q,
                       static_cast<int>(qsize), settings_.constraint_curvature, along ? &tangent : nullptr);
    } else {
      p.stage_gradients(e - b, Zb, nz_, barrier_.slope_only(), G, nz_, ocp::Directions::kControlled);
    }
  });
  for (int k = 0; k < steps_; ++k) {
    const double* z = Z + static_cast<std::ptrdiff_t>(k) * nz_;
    double* g = grad_.data() + static_cast<std::ptrdiff_t>(k) * nz_;
    add_input_bound_slopes(z + nx_, g + nx_);
    if (linearize) add_input_bound_curvatures(z + nx_, q_.data() + k * qsize);
    if (nh_ > 0) {
      const double* w = U + static_cast<std::ptrdiff_t>(k) * nw_;
      p.equality_vjp(z, w + nu_, g);
      p.equalities(z, F + static_cast<std::ptrdiff_t>(k) * nw_ + nu_);
      if (linearize) {
        p.equality_hessian(z, w + nu_, q_.data() + k * qsize,
                           hz_.data() + static_cast<std::ptrdiff_t>(k) * nh_ * nzc_);
      }
    }
  }
  // Backward sweep: λ_N = φ_x(x_N); H_z = ∇(ℓ + Σψ + νᵀh) + f_zᵀ λ_{k+1}; λ_k = λ_{k+1} + H_x Δτ.
  double* lambda = lambda_.data();
  double* hz = tmp_.data();
  std::fill(lambda, lambda + nx_, 0.0);
  p.terminal_cost_gradient(Z + static_cast<std::ptrdiff_t>(steps_) * nz_, lambda);
  for (int k = steps_ - 1; k >= 0; --k) {
    if (linearize) std::copy(lambda, lambda + nx_, costate_.data() + static_cast<std::ptrdiff_t>(k) * nx_);
    const double* g = grad_.data() + static_cast<std::ptrdiff_t>(k) * nz_;
    std::copy(g, g + nz_, hz);
    p.dynamics_packed_vjp(lin_.data() + static_cast<std::ptrdiff_t>(k) * packed_, lambda, hz,
                          ocp::Blocks::kControlled);
    std::copy(hz + nx_, hz + nz_, F + static_cast<std::ptrdiff_t>(k) * nw_);
    for (int i : controlled_) lambda[i] += dtau * hz[i];
  }
  if (!linearize) return;
  // The second-order part: λ_{k+1}ᵀ∇²f, the products' layout of ∂f/∂z and ∇²φ.
  const auto asize = static_cast<std::ptrdiff_t>(nxc_) * nzc_;
  const auto msize = static_cast<std::ptrdiff_t>(nxc_) * nxc_;
  worker_.run(steps_, [&](int b, int e) {
    p.dynamics_hessians(e - b, Z + static_cast<std::ptrdiff_t>(b) * nz_, nz_,
                        costate_.data() + static_cast<std::ptrdiff_t>(b) * nx_, nx_,
                        q_.data() + b * qsize, static_cast<int>(qsize));
    // M_k = I + Δτ ∂f/∂x by rows, then B_kᵀ = (∂f/∂u)ᵀ (a_); M_k by columns (at_): the packed
    // Jacobian's entries scattered straight into both.
    for (int k = b; k < e; ++k) {
      const double* lin = lin_.data() + static_cast<std::ptrdiff_t>(k) * packed_;
      double* M = a_.data() + k * asize;
      double* Mc = at_.data() + k * asize;
      double* Bt = M + msize;
      std::fill(M, M + asize, 0.0);
      std::fill(Mc, Mc + msize, 0.0);
      for (int i = 0; i < nxc_; ++i) M[i * nxc_ + i] = Mc[i * nxc_ + i] = 1.0;
      for (const ocp::Problem::PackedEntry& en : packed_layout_) {
        const double v = lin[en.index];
        if (en.col < nxc_) {
          M[en.row * nxc_ + en.col] += dtau * v;
          Mc[en.col * nxc_ + en.row] += dtau * v;
        } else {
          Bt[(en.col - nxc_) * nxc_ + en.row] += v;
        }
      }
    }
  });
  std::fill(q_terminal_.begin(), q_terminal_.begin() + qsize, 0.0);
  p.terminal_cost_hessian(Z + static_cast<std::ptrdiff_t>(steps_) * nz_, q_terminal_.data());
  linearized_dtau_ = dtau;
}

namespace {

/// The stored linearisation that a Jacobian product reads (controlled coordinates): per stage
/// M_k = I + Δτ ∂f/∂x by rows followed by B_kᵀ = (∂f/∂u)ᵀ (m), M_k by columns (mt), Q_k, ∂h/∂z;
/// and the product's scratch: δz_k and q_k = Q_k δz_k (+ (∂h/∂z)ᵀ δν_k) per stage.
struct Linearization {
  int steps, nxc, nzc, nu, nh, nw;
  double dtau;
  const double *m, *mt, *q, *hz, *q_terminal;
  double *dz, *qdz, *dx, *dl, *scratch;
  /// δx_0 (nxc; nullptr: 0), a term added to every q_k (N × nzc) and one to δλ_N (nxc) (nullptr:
  /// none).
  const double *dx0, *source, *terminal_source;
};

/// δλ_N = ∇²φ δx_N (+ the terminal source).
inline void terminal_costate(const Linearization& L, const double* dx, double* dl) {
  for (int i = 0; i < L.nxc; ++i) {
    const double* row = L.q_terminal + static_cast<std::ptrdiff_t>(i) * L.nzc;
    double s = 0.0;
    for (int j = 0; j < L.nxc; ++j) s += row[j] * dx[j];
    dl[i] = L.terminal_source != nullptr ? s + L.terminal_source[i] : s;
  }
}

/// acc = Σ_j cols[j·n …] x[j] + init, as two interleaved sums: the recursions below are chains of
/// multiply-adds from stage to stage, and two sums halve their length.
inline void columns_times(int n, const double* __restrict cols, const double* __restrict x,
                          const double* __restrict init, double* __restrict acc, double* __restrict odd) {
  for (int i = 0; i < n; ++i) {
    acc[i] = init[i];
    odd[i] = 0.0;
  }
  int j = 0;
  for (; j + 1 < n; j += 2) {
    const double a = x[j], b = x[j + 1];
    for (int i = 0; i < n; ++i) {
      acc[i] += cols[j * n + i] * a;
      odd[i] += cols[(j + 1) * n + i] * b;
    }
  }
  if (j < n) {
    for (int i = 0; i < n; ++i) acc[i] += cols[j * n + i] * x[j];
  }
  for (int i = 0; i < n; ++i) acc[i] += odd[i];
}

/// out = F_U v, in three sweeps. Forward: δz_k = [δx_k; v_k], δx_{k+1} = M_k δx_k + Δτ B_k v_k
/// (δx_0 = 0: x(t) is given). Stage by stage, independent of each other: q_k = Q_k δz_k +
/// (∂h/∂z)ᵀ δν_k and the equality rows ∂h/∂z δz_k. Backward: δλ_N = ∇²φ δx_N, δF_k,u = q_k,u +
/// B_kᵀ δλ_{k+1}, δλ_k = M_kᵀ δλ_{k+1} + Δτ q_k,x. Only the two recursions carry a dependency from
/// stage to stage, each one nx × nx product.
void jacobian_product_kernel(const Linearization& L, const double* __restrict v, double* __restrict out) {
  const int nx = L.nxc, nu = L.nu, nz = nx + nu, nh = L.nh, nw = L.nw;
  const double dtau = L.dtau;
  const auto asize = static_cast<std::ptrdiff_t>(nx) * nz, qsize = static_cast<std::ptrdiff_t>(nz) * nz;
  double* __restrict dx = L.dx;
  double* __restrict dl = L.dl;
  double* __restrict c = L.scratch;
  double* __restrict odd = L.scratch + nz;
  double* __restrict prev = L.scratch + 2 * nz;
  for (int i = 0; i < nx; ++i) dx[i] = L.dx0 != nullptr ? L.dx0[i] : 0.0;
  for (int k = 0; k < L.steps; ++k) {
    double* __restrict dz = L.dz + static_cast<std::ptrdiff_t>(k) * nz;
    const double* vk = v + static_cast<std::ptrdiff_t>(k) * nw;
    for (int i = 0; i < nx; ++i) dz[i] = dx[i];
    for (int i = 0; i < nu; ++i) dz[nx + i] = vk[i];
    const double* __restrict Bt = L.m + k * asize + static_cast<std::ptrdiff_t>(nx) * nx;
    for (int i = 0; i < nx; ++i) c[i] = 0.0;
    for (int u = 0; u < nu; ++u) {
      const double vu = dtau * vk[u];
      for (int i = 0; i < nx; ++i) c[i] += Bt[u * nx + i] * vu;
    }
    columns_times(nx, L.mt + k * asize, dz, c, dx, odd);
  }
  for (int k = 0; k < L.steps; ++k) {
    const double* __restrict dz = L.dz + static_cast<std::ptrdiff_t>(k) * nz;
    const double* __restrict Q = L.q + k * qsize;
    double* __restrict q = L.qdz + static_cast<std::ptrdiff_t>(k) * nz;
    const double* src = L.source != nullptr ? L.source + static_cast<std::ptrdiff_t>(k) * nz : nullptr;
    for (int j = 0; j < nz; ++j) q[j] = src != nullptr ? src[j] : 0.0;
    for (int i = 0; i < nz; ++i) {  // Q is symmetric: by rows, an axpy over whole rows each
      const double di = dz[i];
      const double* row = Q + static_cast<std::ptrdiff_t>(i) * nz;
      for (int j = 0; j < nz; ++j) q[j] += row[j] * di;
    }
    if (nh > 0) {
      const double* Hz = L.hz + static_cast<std::ptrdiff_t>(k) * nh * nz;
      const double* dnu = v + static_cast<std::ptrdiff_t>(k) * nw + nu;
      double* o = out + static_cast<std::ptrdiff_t>(k) * nw;
      for (int r = 0; r < nh; ++r) {
        const double* row = Hz + static_cast<std::ptrdiff_t>(r) * nz;
        double s = 0.0;
        for (int j = 0; j < nz; ++j) {
          s += row[j] * dz[j];
          q[j] += row[j] * dnu[r];
        }
        o[nu + r] = s;
      }
    }
  }
  terminal_costate(L, dx, dl);
  for (int k = L.steps - 1; k >= 0; --k) {
    const double* __restrict q = L.qdz + static_cast<std::ptrdiff_t>(k) * nz;
    const double* __restrict M = L.m + k * asize;  // row i of M_k at M + i nx, then B_kᵀ
    const double* __restrict Bt = M + static_cast<std::ptrdiff_t>(nx) * nx;
    double* o = out + static_cast<std::ptrdiff_t>(k) * nw;
    for (int u = 0; u < nu; ++u) {
      double s = q[nx + u];
      for (int i = 0; i < nx; ++i) s += Bt[u * nx + i] * dl[i];
      o[u] = s;
    }
    for (int j = 0; j < nx; ++j) {
      c[j] = dtau * q[j];
      prev[j] = dl[j];
    }
    columns_times(nx, M, prev, c, dl, odd);  // the rows of M_k are the columns of M_kᵀ
  }
}

/// Eight doubles in one vector (AVX-512: one register; AVX2: two), loaded and stored unaligned.
using Vec8 = double __attribute__((vector_size(64), aligned(8)));
inline Vec8 load8(const double* p) {
  Vec8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store8(double* p, const Vec8& v) { std::memcpy(p, &v, sizeof v); }
inline double sum8(const Vec8& v) {
  return ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]));
}
/// Σ_j cols_j x[j] + init over eight columns of eight, as four interleaved sums: the recursions'
/// chain from stage to stage is two multiply-adds and two additions deep.
inline Vec8 columns_times8(const double* cols, const Vec8& x, const Vec8& init) {
  Vec8 s0 = init + load8(cols) * x[0], s1 = load8(cols + 8) * x[1];
  Vec8 s2 = load8(cols + 16) * x[2], s3 = load8(cols + 24) * x[3];
  s0 += load8(cols + 32) * x[4];
  s1 += load8(cols + 40) * x[5];
  s2 += load8(cols + 48) * x[6];
  s3 += load8(cols + 56) * x[7];
  return (s0 + s1) + (s2 + s3);
}

/// jacobian_product_kernel for 8 controlled states, 2 inputs and no equalities (every driving set), on
/// explicit vectors: δx, δλ and each stage's rows are whole registers. (The compiler's own
/// vectorisation of the fixed-size loops produced scalar multiply-adds and lane permutations.)
void jacobian_product_kernel_8x2(const Linearization& L, const double* __restrict v, double* __restrict out) {
  constexpr int nx = 8, nz = 10, nw = 2;
  constexpr std::ptrdiff_t asize = nx * nz, qsize = nz * nz;
  const double dtau = L.dtau;
  // One pass forward: the recursion of δx is a chain of dependent multiply-adds, and each
  // stage's q_k = Q_k δz_k, independent of it, fills its latency.
  Vec8 dx = L.dx0 != nullptr ? load8(L.dx0) : Vec8{};
  for (int k = 0; k < L.steps; ++k) {
    const double* vk = v + static_cast<std::ptrdiff_t>(k) * nw;
    double dz[nz];  // δz_k = [δx_k; v_k], needed in this stage only
    store8(dz, dx);
    dz[8] = vk[0];
    dz[9] = vk[1];
    const double* Bt = L.m + k * asize + nx * nx;
    const Vec8 c = load8(Bt) * (dtau * vk[0]) + load8(Bt + 8) * (dtau * vk[1]);
    dx = columns_times8(L.mt + k * asize, dx, c);
    const double* Q = L.q + k * qsize;
    double* q = L.qdz + static_cast<std::ptrdiff_t>(k) * nz;
    const double* src = L.source != nullptr ? L.source + static_cast<std::ptrdiff_t>(k) * nz : nullptr;
    Vec8 lo_even = src != nullptr ? load8(src) : Vec8{}, lo_odd = {};
    double hi0 = src != nullptr ? src[8] : 0.0, hi1 = src != nullptr ? src[9] : 0.0;
    for (int i = 0; i < nz; i += 2) {  // Q is symmetric: by rows
      const double a = dz[i], b = dz[i + 1];
      lo_even += load8(Q + i * nz) * a;
      lo_odd += load8(Q + (i + 1) * nz) * b;
      hi0 += Q[i * nz + 8] * a + Q[(i + 1) * nz + 8] * b;
      hi1 += Q[i * nz + 9] * a + Q[(i + 1) * nz + 9] * b;
    }
    store8(q, lo_even + lo_odd);
    q[8] = hi0;
    q[9] = hi1;
  }
  double dx_n[nx], dl_n[nx];
  store8(dx_n, dx);
  terminal_costate(L, dx_n, dl_n);
  Vec8 dl = load8(dl_n);
  for (int k = L.steps - 1; k >= 0; --k) {
    const double* q = L.qdz + static_cast<std::ptrdiff_t>(k) * nz;
    const double* M = L.m + k * asize;  // the rows of M_k are the columns of M_kᵀ
    double* o = out + static_cast<std::ptrdiff_t>(k) * nw;
    o[0] = q[8] + sum8(load8(M + nx * nx) * dl);
    o[1] = q[9] + sum8(load8(M + nx * nx + 8) * dl);
    dl = columns_times8(M, dl, load8(q) * dtau);
  }
}

}  // namespace

void CGMRES::jacobian_product(const double* v, double* out, const double* dx0, const double* source,
                              const double* terminal_source) {
  ++products_;
  const Linearization L{steps_,          nxc_,       nzc_,       nu_,       nh_,
                        nw_,             linearized_dtau_, a_.data(), at_.data(), q_.data(),
                        hz_.data(),      q_terminal_.data(), dz_.data(), qdz_.data(), dx_.data(),
                        dlambda_.data(), dq_.data(), dx0,       source,    terminal_source};
  if (nu_ == 2 && nxc_ == 8 && nh_ == 0) return jacobian_product_kernel_8x2(L, v, out);
  jacobian_product_kernel(L, v, out);
}

void CGMRES::state_rate(std::span<const double> x0, double h) {
  double* z = tmp_.data();
  std::copy(x0.begin(), x0.end(), z);
  std::copy(u_.begin(), u_.begin() + nu_, z + nx_);
  problem_->dynamics(z, xdot_.data());
  for (int i = 0; i < nx_; ++i) x1_[i] = x0[i] + h * xdot_[i];
}

void CGMRES::prepare_agent_tangent(std::span<const double> x0, double h, double dtau) {
  const ocp::Problem& p = *problem_;
  state_rate(x0, h);  // the agents' part reads no input: the Newton iterations that follow keep it
  prepare_slot(1, x1_.data(), dtau);
  prepare_slot(0, x0.data(), dtau);
  const double* Z0 = z_[0].data();
  const double* Z1 = z_[1].data();
  double* T = agent_tangent_.data();
  for (int k = 0; k <= steps_; ++k) {
    const auto at = static_cast<std::ptrdiff_t>(k) * nz_;
    for (const ocp::BlockLayout& b : p.blocks()) {  // block by block: the divisions in vectors
      if (b.controlled) continue;
      for (int i = b.offset; i < b.offset + b.size(); ++i) T[at + i] = (Z1[at + i] - Z0[at + i]) / h;
    }
  }
  agent_tangent_ready_ = true;
}

void CGMRES::linearized_state_derivative(const double* udot, const double* xdot, double h, double* out) {
  const ocp::Problem& p = *problem_;
  const std::span<const int> position = p.controlled_positions();
  // z entries (the first `count`) into the controlled coordinates.
  const auto controlled = [&](const double* g, int count, double* q) {
    for (int i = 0; i < count; ++i) {
      const int c = position[static_cast<std::size_t>(i)];
      if (c >= 0) q[c] = g[i];
    }
  };
  for (int i : controlled_) dx0_[static_cast<std::size_t>(position[static_cast<std::size_t>(i)])] = xdot[i];
  if (uncontrolled_.empty()) {
    jacobian_product(udot, out, dx0_.data());
    return;
  }
  // The stage terms reading agents: their gradients' derivative along the agents' motion, made
  // by the linearisation.
  const double* source = nullptr;
  if (stage_terms_read_agents_) {
    for (int k = 0; k < steps_; ++k) {
      controlled(tangent_gradient_.data() + static_cast<std::ptrdiff_t>(k) * nz_, nz_,
                 source_.data() + static_cast<std::ptrdiff_t>(k) * nzc_);
    }
    source = source_.data();
  }
  // The terminal cost's gradient by a difference along the same motion (it may read an agent: a
  // lead's gap); cheap, one stage.
  const double* zN = z_[0].data() + static_cast<std::ptrdiff_t>(steps_) * nz_;
  const double* tN = agent_tangent_.data() + static_cast<std::ptrdiff_t>(steps_) * nz_;
  double* g0 = lambda_.data();
  double* g1 = tmp_.data();
  double* moved = fbuf_.data();
  for (int i = 0; i < nz_; ++i) moved[i] = zN[i] + h * tN[i];
  std::fill(g0, g0 + nx_, 0.0);
  std::fill(g1, g1 + nx_, 0.0);
  p.terminal_cost_gradient(zN, g0);
  p.terminal_cost_gradient(moved, g1);
  for (int i = 0; i < nx_; ++i) g1[i] = (g1[i] - g0[i]) / h;
  controlled(g1, nx_, terminal_source_.data());
  jacobian_product(udot, out, dx0_.data(), source, terminal_source_.data());
}

void CGMRES::add_input_bound_slopes(const double* u, double* grad_u) const {
  for (std::size_t i = 0; i < input_scale_.size(); ++i) {
    const double c = input_scale_[i];
    if (c == 0.0) continue;
    grad_u[i] += c * (barrier_.slope(c * u[i] - 1.0) - barrier_.slope(-c * u[i] - 1.0));
  }
}

void CGMRES::add_input_bound_curvatures(const double* u, double* Q) const {
  for (std::size_t i = 0; i < input_scale_.size(); ++i) {
    const double c = input_scale_[i];
    if (c == 0.0) continue;
    const auto d = static_cast<std::ptrdiff_t>(nxc_) + static_cast<std::ptrdiff_t>(i);
    Q[d * nzc_ + d] += c * c * (barrier_.curvature(c * u[i] - 1.0) + barrier_.curvature(-c * u[i] - 1.0));
  }
}

double CGMRES::input_bound_values(const double* u) const {
  double v = 0.0;
  for (std::size_t i = 0; i < input_scale_.size(); ++i) {
    const double c = input_scale_[i];
    if (c == 0.0) continue;
    v += barrier_.value(c * u[i] - 1.0) + barrier_.value(-c * u[i] - 1.0);
  }
  return v;
}

double CGMRES::norm(const double* v, int n) { return std::sqrt(dot(v, v, n)); }

double CGMRES::residual_norm(double t, std::span<const double> x0) {
  const double dtau = stage_dt(t);
  prepare_slot(0, x0.data(), dtau);
  residual(u_.data(), 0, dtau, f0_.data());
  return norm(f0_.data(), n_);
}

void CGMRES::linearize(double t, std::span<const double> x0, std::span<double> F) {
  if (static_cast<int>(x0.size()) != nx_ || static_cast<int>(F.size()) != n_) {
    throw std::invalid_argument("[mpcb::solver::CGMRES::linearize] x0 needs " + std::to_string(nx_) +
                                " entries and F " + std::to_string(n_));
  }
  const double dtau = stage_dt(t);
  prepare_slot(0, x0.data(), dtau);
  residual(u_.data(), 0, dtau, F.data(), true);
}

void CGMRES::jacobian_product(std::span<const double> v, std::span<double> out) {
  if (static_cast<int>(v.size()) != n_ || static_cast<int>(out.size()) != n_) {
    throw std::invalid_argument("[mpcb::solver::CGMRES::jacobian_product] v and out need " +
                                std::to_string(n_) + " entries");
  }
  jacobian_product(v.data(), out.data());
}

void CGMRES::inputs(std::span<double> out) const {
  for (int k = 0; k < steps_; ++k) {
    std::copy(u_.data() + static_cast<std::ptrdiff_t>(k) * nw_,
              u_.data() + static_cast<std::ptrdiff_t>(k) * nw_ + nu_,
              out.data() + static_cast<std::ptrdiff_t>(k) * nu_);
  }
}

InitializeReport CGMRES::initialize(double t, std::span<const double> x0) {
  t0_ = t;
  t0_set_ = true;
  std::fill(udot_.begin(), udot_.begin() + n_, 0.0);
  pending_newton_ = 0;
  return newton(t, x0, settings_.newton_max_iterations, kInitialForcing, settings_.newton_tolerance, -1, false);
}

InitializeReport CGMRES::newton(double t, std::span<const double> x0, int iterations) {
  return newton(t, x0, iterations, settings_.newton_forcing, settings_.newton_tolerance, -1, false);
}

InitializeReport CGMRES::newton(double t, std::span<const double> x0, int iterations, double forcing,
                                double tolerance, int max_evaluations, bool linearized) {
  const auto start = Clock::now();
  if (static_cast<int>(x0.size()) != nx_) {
    throw std::invalid_argument("[mpcb::solver::CGMRES::newton] x0 has " +
                                std::to_string(x0.size()) + " entries, the problem " +
                                std::to_string(nx_));
  }
  const long e0 = evaluations_, p0 = products_;
  // Evaluations still allowed (every trial keeps one in hand for the final linearisation).
  const auto left = [&] {
    return max_evaluations < 0 ? std::numeric_limits<long>::max() : max_evaluations - (evaluations_ - e0);
  };
  InitializeReport rep;
  const double dtau = stage_dt(t);
  if (!linearized) {
    if (left() < 1) {
      rep.iterations_left = iterations;
      return rep;
    }
    prepare_slot(0, x0.data(), dtau);
    residual(u_.data(), 0, dtau, f0_.data(), true);
  }
  double fnorm = norm(f0_.data(), n_);
  // Without equalities F = ∇J / Δτ: the cost J is the merit function, and a regularisation
  // (F_U + μ I) d = −F makes d a descent direction where F_U is indefinite (Levenberg–
  // Marquardt). With equalities (a saddle point) the merit is ‖F‖ and μ = 0.
  const bool cost_merit = nh_ == 0;
  double mu = 0.0;
  bool merit_known = !cost_merit;
  double merit = fnorm;
  // Slot 0 holds the linearisation at u_ until a line-search trial overwrites its states.
  bool slot0_current = true;
  auto apply = [&](const double* v, double* av) {
    jacobian_product(v, av);
    for (int i = 0; i < n_; ++i) av[i] += mu * v[i];
  };
  int it = 0;
  for (; it < iterations && std::isfinite(fnorm) && fnorm > tolerance; ++it) {
    if (left() < (merit_known ? 2 : 3)) break;  // a trial and the final linearisation
    if (!merit_known) {
      merit = cost(u_.data(), 0, dtau);
      merit_known = true;
      slot0_current = false;
    }
    for (int i = 0; i < n_; ++i) r0_[i] = -f0_[i];
    std::fill(d_.begin(), d_.begin() + n_, 0.0);
    const GmresResult g = gmres_.solve(n_, settings_.newton_kmax, apply, r0_.data(), d_.data(),
                                       forcing, 0.1 * settings_.newton_tolerance);
    rep.gmres_iterations += g.iterations;
    ++rep.newton_iterations;
    double slope = 0.0;  // dJ/dα at α = 0, divided by Δτ
    for (int i = 0; i < n_; ++i) slope += d_[i] * f0_[i];
    if (cost_merit && !(slope < 0.0)) {  // not a descent direction: regularise more
      mu = mu == 0.0 ? 1e-2 : 10.0 * mu;
      if (mu > 1e8) break;
      continue;
    }
    // Backtracking (Armijo on the merit), at most 8 halvings, within the budget.
    double alpha = 1.0;
    bool accepted = false;
    double trial_merit = merit;
    for (int ls = 0; ls < 9 && left() >= 2; ++ls, alpha *= 0.5) {
      for (int i = 0; i < n_; ++i) u_trial_[i] = u_[i] + alpha * d_[i];
      slot0_current = false;
      if (cost_merit) {
        trial_merit = cost(u_trial_.data(), 0, dtau);
        // (the slack admits steps that change J only by rounding, near the optimum)
        accepted = std::isfinite(trial_merit) &&
                   trial_merit <= merit + 1e-4 * alpha * dtau * slope + 1e-14 * std::abs(merit);
      } else {
        residual(u_trial_.data(), 0, dtau, f1_.data());
        trial_merit = norm(f1_.data(), n_);
        accepted = std::isfinite(trial_merit) && trial_merit <= (1.0 - 1e-4 * alpha) * merit;
      }
      if (accepted) break;
    }
    if (!accepted) {
      if (left() < 2) break;  // out of budget mid-search: try again in a later update
      if (!cost_merit) break;  // no decrease of ‖F‖ along the Newton direction: stop
      mu = mu == 0.0 ? 1e-2 : 10.0 * mu;
      if (mu > 1e8) break;
      continue;
    }
    if (alpha == 1.0) mu = mu < 1e-6 ? 0.0 : 0.1 * mu;
    for (int i = 0; i < n_; ++i) u_[i] += alpha * d_[i];
    merit = trial_merit;
    residual(u_.data(), 0, dtau, f0_.data(), true);
    slot0_current = true;
    fnorm = norm(f0_.data(), n_);
    if (!cost_merit) merit = fnorm;
  }
  if (fnorm > tolerance && std::isfinite(fnorm)) rep.iterations_left = iterations - it;
  // Leave slot 0 as update() expects it: the linearisation at u_ (trials overwrote its states).
  if (!slot0_current) residual(u_.data(), 0, dtau, f0_.data(), true);
  std::copy(u_.begin(), u_.begin() + nu_, applied_.begin());
  rep.residual = fnorm;
  rep.converged = fnorm <= settings_.newton_tolerance;
  rep.status = std::isfinite(fnorm) ? Status::kOk : Status::kFailed;
  rep.evaluations = static_cast<int>(evaluations_ - e0);
  rep.products = static_cast<int>(products_ - p0);
  rep.time_us = micros_since(start);
  return rep;
}

double CGMRES::cost(const double* U, int slot, double dtau) {
  ++evaluations_;
  const ocp::Problem& p = *problem_;
  double* Z = z_[slot].data();
  double* f = fbuf_.data();
  double J = 0.0;
  for (int k = 0; k < steps_; ++k) {
    double* z = Z + static_cast<std::ptrdiff_t>(k) * nz_;
    std::copy(U + static_cast<std::ptrdiff_t>(k) * nw_, U + static_cast<std::ptrdiff_t>(k) * nw_ + nu_,
              z + nx_);
    p.dynamics(z, f, ocp::Blocks::kControlled);
    double* next = Z + static_cast<std::ptrdiff_t>(k + 1) * nz_;
    for (int i : controlled_) next[i] = z[i] + dtau * f[i];
    double l = p.stage_cost(z) + input_bound_values(z + nx_);
    if (p.ng() > 0) {
      p.inequalities(z, gbuf_.data());
      for (int i = 0; i < p.ng(); ++i) l += barrier_.value(gbuf_[static_cast<std::size_t>(i)]);
    }
    J += l * dtau;
  }
  return J + p.terminal_cost(Z + static_cast<std::ptrdiff_t>(steps_) * nz_);
}

double CGMRES::merit(const double* U, double dtau) {
  if (nh_ == 0) return cost(U, 0, dtau);
  residual(U, 0, dtau, f1_.data());
  return norm(f1_.data(), n_);
}

InitializeReport CGMRES::restart(double t, std::span<const double> x0, double dtau,
                                 int max_evaluations) {
  // Candidates, cheapest kept in u_: the current iterate, the previous solution shifted by one
  // stage (as the fallback), zero inputs and multipliers. A non-finite merit never wins.
  const long e0 = evaluations_;
  prepare_slot(0, x0.data(), dtau);
  double best = merit(u_.data(), dtau);
  if (!std::isfinite(best)) best = std::numeric_limits<double>::infinity();
  auto consider = [&] {
    const double m = merit(u_trial_.data(), dtau);
    if (std::isfinite(m) && m < best) {
      best = m;
      std::copy(u_trial_.begin(), u_trial_.begin() + n_, u_.begin());
    }
  };
  shift_previous_into(u_trial_.data());
  consider();
  std::fill(u_trial_.begin(), u_trial_.begin() + n_, 0.0);
  consider();
  if (!std::isfinite(best)) std::fill(u_.begin(), u_.begin() + n_, 0.0);
  std::fill(udot_.begin(), udot_.begin() + n_, 0.0);
  const int left = max_evaluations < 0 ? -1 : std::max(0, max_evaluations - static_cast<int>(evaluations_ - e0));
  // At least the linearisation at the chosen plan, which update() needs.
  InitializeReport rep = newton(t, x0, settings_.restart_newton_iterations, settings_.newton_forcing, running_tolerance(),
                                left < 0 ? -1 : std::max(1, left), false);
  rep.evaluations = static_cast<int>(evaluations_ - e0);
  return rep;
}

void CGMRES::discard_plan(int iterations) {
  std::fill(u_.begin(), u_.begin() + n_, 0.0);
  std::fill(udot_.begin(), udot_.begin() + n_, 0.0);
  schedule_newton(iterations);
}

void CGMRES::shift_previous_into(double* out) const {
  // Previous solution shifted by one stage; the last stage repeated.
  const auto nw = static_cast<std::ptrdiff_t>(nw_);
  std::copy(u_prev_.begin() + nw, u_prev_.begin() + n_, out);
  std::copy(u_prev_.begin() + n_ - nw, u_prev_.begin() + n_, out + n_ - nw);
}

void CGMRES::fallback() {
  shift_previous_into(u_.data());
  bool finite = true;
  for (int i = 0; i < n_; ++i) finite = finite && std::isfinite(u_[i]);
  if (!finite) std::fill(u_.begin(), u_.begin() + n_, 0.0);
  std::fill(udot_.begin(), udot_.begin() + n_, 0.0);
  std::copy(u_.begin(), u_.begin() + nu_, applied_.begin());
}

UpdateReport CGMRES::update(double t, std::span<const double> x0) {
  const auto start = Clock::now();
  if (static_cast<int>(x0.size()) != nx_) {
    throw std::invalid_argument("[mpcb::solver::CGMRES::update] x0 has " +
                                std::to_string(x0.size()) + " entries, the problem " +
                                std::to_string(nx_));
  }
  if (!t0_set_) {
    t0_ = t;
    t0_set_ = true;
  }
  UpdateReport rep;
  const long e0 = evaluations_, p0 = products_;
  // Evaluations the Newton iterations of this update may take: the budget less what was used
  // and the continuation step's own two (its linearisation is the one Newton leaves behind).
  const auto newton_budget = [&] {
    if (settings_.evaluation_budget <= 0) return -1;
    return std::max(0, settings_.evaluation_budget - 1 - static_cast<int>(evaluations_ - e0));
  };
  const auto count = [&](const InitializeReport& nr) {
    rep.newton_iterations += nr.newton_iterations;
    rep.gmres_iterations += nr.gmres_iterations;
  };
  std::copy(u_.begin(), u_.begin() + n_, u_prev_.begin());
  const double h = settings_.difference_step;
  const double dtau = stage_dt(t), dtau1 = stage_dt(t + h);
  bool linearized = false;  // slot 0 holds the linearisation at (u_, x0)
  // The agents' motion first: every linearisation of this update, Newton's included,
  // differentiates the terms reading them along it.
  const bool agents_prepared = linearized_state_derivative_ && !uncontrolled_.empty();  // slot 0 at x0
  if (agents_prepared) prepare_agent_tangent(x0, h, dtau);
  if (pending_newton_ > 0) {
    const InitializeReport nr =
        newton(t, x0, pending_newton_, settings_.newton_forcing, running_tolerance(), newton_budget(), false);
    count(nr);
    pending_newton_ = nr.iterations_left;
    linearized = nr.evaluations > 0;
  }
  rep.newton_deferred = pending_newton_;

  state_rate(x0, h);  // with u_0 as Newton left it
  const bool from_linearization = linearized_state_derivative_;  // a fixed horizon: dtau1 == dtau
  if (!from_linearization) prepare_slot(1, x1_.data(), dtau1);
  if (!linearized) {
    if (!agents_prepared) prepare_slot(0, x0.data(), dtau);
    residual(u_.data(), 0, dtau, f0_.data(), true);
  }
  rep.residual = norm(f0_.data(), n_);
  // Recovery: the continuation only tracks a small residual; a large one (the optimum jumped,
  // the plant left the prediction) is first cut down by a few Newton-GMRES iterations. Newton
  // leaves slot 0 linearised at the new U.
  if (settings_.recovery_residual > 0.0 && std::isfinite(rep.residual) &&
      rep.residual > settings_.recovery_residual) {
    count(newton(t, x0, settings_.recovery_newton_iterations, settings_.newton_forcing, running_tolerance(),
                 newton_budget(), true));
    rep.residual = norm(f0_.data(), n_);
  }
  if (settings_.restart_residual > 0.0 &&
      (!std::isfinite(rep.residual) || rep.residual > settings_.restart_residual) &&
      (settings_.evaluation_budget <= 0 || newton_budget() >= 4)) {  // 3 candidates + 1
    rep.restarted = true;
    count(restart(t, x0, dtau, newton_budget()));
    rep.residual = norm(f0_.data(), n_);
  }
  const auto finish = [&] {
    agent_tangent_ready_ = false;
    rep.evaluations = static_cast<int>(evaluations_ - e0);
    rep.products = static_cast<int>(products_ - p0);
    rep.time_us = micros_since(start);
    return rep;
  };
  if (!std::isfinite(rep.residual) || rep.residual > settings_.failure_residual) {
    fallback();
    rep.status = Status::kFailed;
    return finish();
  }
  std::copy(u_.begin(), u_.begin() + nu_, applied_.begin());
  if (from_linearization) {
    // r₀ = −ζF − [F_U U̇_prev + F_x ẋ], one sweep through the linearisation at (U, x, t).
    linearized_state_derivative(udot_.data(), xdot_.data(), h, f2_.data());
    for (int i = 0; i < n_; ++i) r0_[i] = -settings_.zeta * f0_[i] - f2_[i];
  } else {
    // F_x ẋ + F_t by one forward difference; F_U exactly from the linearisation at (U, x, t):
    // r₀ = −ζF − (F(U, x₁, t₁) − F(U, x, t)) / h − F_U U̇_prev.
    residual(u_.data(), 1, dtau1, f1_.data());
    jacobian_product(udot_.data(), f2_.data());
    for (int i = 0; i < n_; ++i) r0_[i] = -settings_.zeta * f0_[i] - (f1_[i] - f0_[i]) / h - f2_[i];
  }

  auto apply = [&](const double* v, double* av) { jacobian_product(v, av); };
  const double dt = settings_.sampling_period;
  // Far from the optimum the correction −ζF (ζΔt = 1: a full Newton step) is line-searched:
  // the predictor (F_U d = the rest of r₀) and the correction are solved apart, and the share α
  // of the correction kept is the first of 1, ½, ¼ whose step does not raise ‖F‖ at the
  // predicted state x + Δt ẋ (none: 0; each trial one plain evaluation, within the budget).
  double alpha = 1.0;
  const bool guarded = settings_.correction_residual > 0.0 && rep.residual > settings_.correction_residual;
  if (guarded) {
    for (int i = 0; i < n_; ++i) {
      dc_[i] = -settings_.zeta * f0_[i];
      r0_[i] -= dc_[i];
    }
    std::copy(dc_.begin(), dc_.begin() + n_, f2_.begin());
    std::fill(dc_.begin(), dc_.begin() + n_, 0.0);
    rep.gmres_iterations += gmres_.solve(n_, settings_.kmax, apply, f2_.data(), dc_.data()).iterations;
  }
  std::fill(d_.begin(), d_.begin() + n_, 0.0);
  const GmresResult g = gmres_.solve(n_, settings_.kmax, apply, r0_.data(), d_.data());
  rep.gmres_iterations += g.iterations;
  if (guarded) {
    alpha = 0.0;
    for (int i = 0; i < nx_; ++i) x1_[i] = x0[i] + dt * xdot_[i];
    prepare_slot(1, x1_.data(), dtau);
    for (double trial = 1.0; trial >= 0.25; trial *= 0.5) {
      if (settings_.evaluation_budget > 0 && evaluations_ - e0 >= settings_.evaluation_budget) break;
      for (int i = 0; i < n_; ++i) u_trial_[i] = u_[i] + dt * (udot_[i] + d_[i] + trial * dc_[i]);
      residual(u_trial_.data(), 1, dtau, f1_.data());
      const double r = norm(f1_.data(), n_);
      if (std::isfinite(r) && r <= rep.residual) {
        alpha = trial;
        break;
      }
    }
    rep.correction = alpha;
  }

  bool finite = true;
  for (int i = 0; i < n_; ++i) {
    udot_[i] += d_[i] + alpha * (guarded ? dc_[i] : 0.0);
    u_[i] += dt * udot_[i];
    finite = finite && std::isfinite(u_[i]);
  }
  if (!finite) {
    fallback();
    rep.status = Status::kFailed;
  }
  return finish();
}

}  // namespace mpcb::solver

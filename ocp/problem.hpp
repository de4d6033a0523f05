#pragma once
/// The optimal control problem O_t = {U, X, f, J, g, h} closed from a composed primitive:
///
///   min  Σ_{k<N} ℓ(x_k, u_k) Δτ + φ(x_N)
///   s.t. x_{k+1} = x_k + f(x_k, u_k) Δτ,  g(x_k, u_k) ≤ 0,  h(x_k, u_k) = 0,  x_0 = x(t).
///
/// Closing resolves every variable name to an index of the stage vector z = [x; u], checks the
/// composition rules and fixes all sizes. Evaluation then only gathers arguments by index, calls
/// the terms and scatters results: it never looks up a name and never allocates.
///
/// All functions of a stage take z (size nz = nx + nu). Functions ending in _vjp *add* the
/// vector-Jacobian product to their output; _gradient functions *add* as well.

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "ocp/primitive.hpp"

namespace mpcb::ocp {

/// The common input space U (paper: U = {δ̇, ȧ} for every driving problem, any m in general).
struct InputSpace {
  std::vector<std::string> names;
};

/// Horizon length N and step Δτ (paper: N = 300, Δτ = 0.01 s).
struct Horizon {
  int steps = 300;
  double dt = 0.01;
};

/// Which blocks an evaluation covers. A block is *controlled* when its dynamics read an input or
/// a controlled block; the trajectory of an uncontrolled block (an agent with constant velocity)
/// does not depend on U, so a solver propagates it once per update and needs no costate for it.
enum class Blocks { kAll, kControlled, kUncontrolled };

/// Which derivative directions a batched stage evaluation computes: all of z, or only the inputs
/// and the states of controlled blocks (what a solver with costates for controlled blocks only
/// needs; an agent's position then costs no derivative lanes in a distance constraint).
enum class Directions { kAll, kControlled };

/// A direction of the uncontrolled blocks' states at every stage (`direction`, laid out as the
/// stages Z, zero in every other entry), and where Problem::stage_hessians() adds the derivative
/// along it of the gradients of the stage terms that read those states (`gradient`, laid out as
/// the gradients G, controlled directions). A solver passes the agents' predicted motion as the
/// measured state moves (F_x ẋ). Terms that do not differentiate it exactly
/// (Function::GradientTangent) take a forward difference of step `step`.
struct UncontrolledTangent {
  const double* direction;
  double step;
  double* gradient;
};

/// How a second-order evaluation treats the curvature of the inequality rows inside a penalty
/// ψ(g): exactly (ψ'' ∇g∇gᵀ + ψ' ∇²g), or Gauss–Newton (ψ'' ∇g∇gᵀ only: positive semidefinite,
/// and no second derivatives of the rows).
enum class ConstraintCurvature { kExact, kGaussNewton };

struct BlockLayout {
  std::string name;
  std::vector<std::string> variables;
  int offset = 0;  ///< index of the first variable in x
  int member = 0;  ///< index of the primitive that brings it
  bool controlled = false;
  int size() const { return static_cast<int>(variables.size()); }
};

/// Where each member primitive's elements sit in the composed problem.
struct MemberLayout {
  std::string name;
  std::string exclusive_group;
  int parameter_offset = 0, num_parameters = 0;
  int inequality_offset = 0, num_inequalities = 0;
  int equality_offset = 0, num_equalities = 0;
  int num_stage_costs = 0, num_terminal_costs = 0;
};

class Problem {
 public:
  /// Largest number of arguments and of outputs of one term (stack scratch in evaluation).
  static constexpr int kMaxTermArgs = 32;
  static constexpr int kMaxTermOutputs = 32;

  /// Closes a composed primitive. Throws std::invalid_argument naming primitives and blocks when a
  /// term reads a block or variable no primitive brings, two members share an exclusive group,
  /// or the input space or horizon is malformed.
  Problem(const Primitive& composed, InputSpace inputs, Horizon horizon);

  int nx() const { return nx_; }
  int nu() const { return nu_; }
  int nz() const { return nx_ + nu_; }
  int ng() const { return ng_; }
  int nh() const { return nh_; }
  const Horizon& horizon() const { return horizon_; }
  const InputSpace& inputs() const { return inputs_; }
  std::span<const BlockLayout> blocks() const { return blocks_; }
  std::span<const MemberLayout> members() const { return members_; }
  const Primitive& primitive() const { return primitive_; }
  /// Index of a block by name, or -1.
  int find_block(const std::string& name) const;
  /// Index in z of "block.variable" or "u.input"; throws if there is none.
  int index_of(const std::string& variable) const;
  /// Labels of g (and h) rows, "primitive/term[i]", for messages and reports.
  std::vector<std::string> inequality_labels() const;
  std::vector<std::string> equality_labels() const;

  // Parameters: one contiguous vector; change them every cycle without recomposing.
  std::span<double> parameters() { return parameters_; }
  std::span<const double> parameters() const { return parameters_; }
  /// Index of parameter "primitive.name"; throws if there is none.
  int parameter_index(const std::string& qualified_name) const;
  void set_parameter(int index, double value) { parameters_[static_cast<std::size_t>(index)] = value; }

  /// The controlled variables (states of controlled blocks, then the inputs, in z order): their
  /// number nzc, the number of controlled states nxc, and the position of each z index among them
  /// (−1 for the states of uncontrolled blocks). Second-order evaluations work in these
  /// coordinates: nzc × nzc matrices, row-major.
  int nzc() const { return nxc_ + nu_; }
  int nxc() const { return nxc_; }
  std::span<const int> controlled_positions() const { return controlled_position_; }
  /// True when states of uncontrolled blocks are read by costs and inequalities only (not by a
  /// controlled block's dynamics or an equality): then F depends on them through the stage terms
  /// that read them (UncontrolledTangent) and the terminal cost alone.
  bool uncontrolled_read_by_costs_only() const { return uncontrolled_read_by_costs_only_; }
  /// Whether any stage cost or inequality reads a state of an uncontrolled block.
  bool stage_terms_read_uncontrolled() const { return stage_terms_read_uncontrolled_; }

  // --- stage evaluation -------------------------------------------------------------------
  /// f(x, u) for the chosen blocks (other entries of f are left untouched).
  void dynamics(const double* z, double* f, Blocks which = Blocks::kAll) const;
  /// The uncontrolled blocks' states at stages 1 … n by Euler steps from stage 0: z_{k+1} = z_k +
  /// dtau f(z_k) in their entries (Z stage major, z_stride apart; the other entries untouched).
  /// A block whose dynamics are one term reading only its own states is stepped through every
  /// stage in one call (Function::euler_steps), the others stage by stage; the same numbers as
  /// dynamics(…, Blocks::kUncontrolled) stage by stage.
  void propagate_uncontrolled(int n, double dtau, double* Z, int z_stride) const;
  /// grad += (∂f/∂z)ᵀ λ over the chosen blocks; λ has nx entries.
  void dynamics_vjp(const double* z, const double* lambda, double* grad,
                    Blocks which = Blocks::kAll) const;
  /// jac (nx × nz, row-major) = ∂f/∂z; entries not touched by any term are set to zero.
  void dynamics_jacobian(const double* z, double* jac) const;

  /// Linearise once, transpose later (for adjoint sweeps): the number of doubles that the
  /// term-local Jacobians of the chosen blocks' dynamics take, Σ_terms (outputs × arguments).
  int dynamics_packed_size(Blocks which = Blocks::kAll) const;
  /// f(x, u) for the chosen blocks, as dynamics(), and their term-local Jacobians written to
  /// `packed` (dynamics_packed_size(which) doubles, term order).
  void dynamics_linearize(const double* z, double* f, double* packed,
                          Blocks which = Blocks::kAll) const;
  /// The packed linearisations of n stages (stage k's at packed + k · packed_stride, as
  /// dynamics_linearize writes them), each term over all stages in one batched call: for a
  /// forward sweep that propagated the states with dynamics() first.
  void dynamics_linearize_batch(int n, const double* Z, int z_stride, double* packed,
                                int packed_stride, Blocks which = Blocks::kAll) const;
  /// grad += (∂f/∂z)ᵀ λ from a `packed` linearisation made with the same `which`; evaluates no
  /// term. Equals dynamics_vjp() at the linearisation point.
  void dynamics_packed_vjp(const double* packed, const double* lambda, double* grad,
                           Blocks which = Blocks::kAll) const;

  double stage_cost(const double* z) const;
  void stage_cost_gradient(const double* z, double* grad) const;
  /// φ(x_N) and its gradient; x has nx entries.
  double terminal_cost(const double* x) const;
  void terminal_cost_gradient(const double* x, double* grad) const;

  void inequalities(const double* z, double* g) const;
  void inequality_vjp(const double* z, const double* mu, double* grad) const;
  void inequality_jacobian(const double* z, double* jac) const;  ///< ng × nz

  /// Σ_i ψ(g_i) with ψ any smooth penalty (a relaxed barrier), and grad += Σ_i ψ'(g_i) ∇g_i, in
  /// one pass over the terms. Penalty: `void operator()(double g, int row, double& psi,
  /// double& slope) const`.
  template <class Penalty>
  double penalized_inequalities(const double* z, const Penalty& penalty, double* grad) const;

  /// The stage gradients of n stages, one term at a time over all of them (one virtual call per
  /// term and chunk of stages, Function::jacobian_batch): for k < n, with z_k = Z + k·z_stride
  /// and G_k = G + k·g_stride,
  ///   G_k += ∇ℓ(z_k) + Σ_i ψ'(g_i(z_k)) ∇g_i(z_k),
  /// and returns Σ_k (ℓ(z_k) + Σ_i ψ(g_i(z_k))). Per stage this is stage_cost_gradient()
  /// followed by penalized_inequalities(), to rounding (an inequality term's rows are summed
  /// inside its lanes, Function::penalized_batch). With Directions::kControlled only the entries
  /// of G for inputs and controlled states are computed; the others are left untouched.
  template <class Penalty>
  double stage_gradients(int n, const double* Z, int z_stride, const Penalty& penalty, double* G,
                         int g_stride, Directions directions = Directions::kAll) const;

  /// stage_gradients() and, in the controlled coordinates, the Hessians of the same sums:
  ///   Q_k += ∇²ℓ(z_k) + Σ_i [ψ''(g_i) ∇g_i ∇g_iᵀ + ψ'(g_i) ∇²g_i],   Q_k = Q + k·q_stride (nzc × nzc).
  /// With ConstraintCurvature::kGaussNewton the term ψ'(g_i) ∇²g_i is left out (the constraint
  /// rows are then differentiated once only).
  /// G_k and the returned sum are those of stage_gradients(…, Directions::kControlled) (to
  /// rounding: the second-order arithmetic orders some operations differently). Penalty: `void operator()(double g, int row, double& psi, double& slope,
  /// double& curvature) const`. With a tangent, the derivative of G_k along its direction is
  /// added to its gradient as well (exactly where a term computes it in the same pass: the
  /// vehicles' distance rows).
  template <class Penalty>
  double stage_hessians(int n, const double* Z, int z_stride, const Penalty& penalty, double* G,
                        int g_stride, double* Q, int q_stride,
                        ConstraintCurvature curvature = ConstraintCurvature::kExact,
                        const UncontrolledTangent* tangent = nullptr) const;
  /// Q_k += Σ_r w_k[r] ∇²f_r(z_k) over the controlled blocks' dynamics, in the controlled
  /// coordinates; w_k = W + k·w_stride has nx entries (a solver passes the costate λ_{k+1}).
  void dynamics_hessians(int n, const double* Z, int z_stride, const double* W, int w_stride,
                         double* Q, int q_stride) const;
  /// Where the entries of a `packed` linearisation made with Blocks::kControlled land in
  /// A = ∂f/∂z of the controlled blocks (nxc × nzc, controlled coordinates): A[row · nzc + col]
  /// += packed[index] over the list (arguments of uncontrolled blocks are left out). A solver
  /// builds its own layouts of A from it once per problem instead of re-indexing every stage.
  struct PackedEntry {
    int index, row, col;
  };
  void dynamics_packed_layout(std::vector<PackedEntry>& out) const;
  /// Q (nzc × nzc) += ∇²φ(x) in the controlled coordinates; x has nx entries.
  void terminal_cost_hessian(const double* x, double* Q) const;
  /// Q (nzc × nzc) += Σ_r ν_r ∇²h_r(z), and jac (nh × nzc) = ∂h/∂z in the controlled coordinates.
  void equality_hessian(const double* z, const double* nu, double* Q, double* jac) const;

  void equalities(const double* z, double* h) const;
  void equality_vjp(const double* z, const double* nu, double* grad) const;
  void equality_jacobian(const double* z, double* jac) const;  ///< nh × nz

  /// Per-member stage cost (size members().size()), for reports and for the ⊕ tests.
  void stage_cost_by_member(const double* z, double* per_member) const;

  /// For sparse solvers: the z indices read by row r of f, g or h.
  std::span<const int> dynamics_row_args(int row) const;
  std::span<const int> inequality_row_args(int row) const;
  std::span<const int> equality_row_args(int row) const;

 private:
  /// A term with its arguments resolved to z indices.
  struct Resolved {
    const Function* function = nullptr;
    int num_args = 0, num_outputs = 0;
    int arg_begin = 0;     // into arg_index_
    int param_offset = 0;  // into parameters_
    int out_offset = 0;    // first row in f (state index), g or h
    int member = 0;
    int block = -1;          // for dynamics: the block whose rows it gives
    bool controlled = true;  // for dynamics: the block is controlled
    bool reads_uncontrolled = false;  // an argument is a state of an uncontrolled block
    int seed_begin = 0;      // into seed_position_ / seed_index_: the arguments that are inputs or
    int num_seeds = 0;       // controlled states (Directions::kControlled)
    int own_args_begin = -1;  // dynamics of an uncontrolled block alone: its arguments relative to
                              // the block (into own_args_), or −1
  };

  /// Calls jacobian_batch for term r over n stages in chunks, then
  /// visit(k, y_k, jac_k (M × S), S, z indices of the S directions) per stage; S = 0 (no
  /// direction to differentiate) visits values only, with jac_k = nullptr.
  template <class Visit>
  void batch_term(const Resolved& r, int n, const double* Z, int z_stride, Directions directions,
                  Visit&& visit) const;
  /// As batch_term with Directions::kControlled, through hessian_batch: visit(k, y_k, jac_k
  /// (M × S), hess_k (M × S(S+1)/2), S, z indices of the S directions).
  template <class Visit>
  void batch_term_second_order(const Resolved& r, int n, const double* Z, int z_stride,
                               Visit&& visit) const;
  /// Inequality term r through the penalty over n stages in chunks (Function::penalized_batch):
  /// visit(k, ψ of each row, ∇Σψ (S), its packed triangle (S(S+1)/2; nullptr for kGradient), S,
  /// z indices of the S directions, ∇Σψ's derivative along the tangent (S; nullptr without a
  /// tangent or when r reads no uncontrolled state)) per stage; S = 0 visits the ψ only.
  template <class Penalty, bool kCurvature, class Visit>
  void batch_penalized(const Resolved& r, int n, const double* Z, int z_stride, Directions directions,
                       Function::PenaltyDerivatives what, const Penalty& penalty,
                       const UncontrolledTangent* tangent, Visit&& visit) const;
  /// The tangent's part of a stage cost r reading uncontrolled states: a forward difference of its
  /// gradient (controlled directions), added to tangent.gradient (stride g_stride).
  void cost_tangent(const Resolved& r, int n, const double* Z, int z_stride, const UncontrolledTangent& tangent,
                    int g_stride) const;
  /// Q += Σ_r w[r] H_r (when w is given) + Σ_r c[r] jac_r jac_rᵀ (when c is given) for one term's
  /// M outputs in its S directions (z indices zidx), scattered to the controlled coordinates.
  void add_term_hessian(int M, int S, const int* zidx, const double* w, const double* c,
                        const double* jac, const double* hess, double* Q) const;
  /// The controlled positions of term r's seeds (the same at every stage) into pos.
  void seed_positions(const Resolved& r, int* pos) const {
    for (int c = 0; c < r.num_seeds; ++c) {
      pos[c] = controlled_position_[static_cast<std::size_t>(seed_index_[static_cast<std::size_t>(r.seed_begin + c)])];
    }
  }
  /// Fills seed_begin/num_seeds of stage-cost and inequality terms (after the controlled blocks
  /// are known).
  void resolve_seeds(const std::vector<char>& controlled_var);

  std::vector<Resolved> resolve(const std::vector<Term>& terms, const std::string& member_name,
                                int member, int param_offset, int& row_offset, bool states_only);
  const int* args_of(const Resolved& r) const { return arg_index_.data() + r.arg_begin; }
  /// Term r's arguments at stages k0 … k0 + m − 1 into a (m × num_args, stage major), the
  /// scratch layout of the batched evaluations.
  void gather_stages(const Resolved& r, int k0, int m, const double* Z, int z_stride, double* a) const {
    const int K = r.num_args;
    const int* idx = args_of(r);
    for (int k = 0; k < m; ++k) {
      const double* z = Z + static_cast<std::ptrdiff_t>(k0 + k) * z_stride;
      for (int i = 0; i < K; ++i) a[k * K + i] = z[idx[i]];
    }
  }
  void gather(const Resolved& r, const double* z, double* a) const;
  static bool selected(const Resolved& r, Blocks which);

  Primitive primitive_;
  InputSpace inputs_;
  Horizon horizon_;
  int nx_ = 0, nu_ = 0, ng_ = 0, nh_ = 0;
  std::vector<BlockLayout> blocks_;
  std::vector<MemberLayout> members_;
  std::vector<std::string> parameter_names_;
  std::vector<double> parameters_;
  std::vector<int> arg_index_;
  std::vector<int> seed_position_, seed_index_, own_args_;
  std::vector<int> controlled_position_;
  int nxc_ = 0;
  bool uncontrolled_read_by_costs_only_ = true, stage_terms_read_uncontrolled_ = false;
  std::vector<Resolved> dynamics_, stage_costs_, terminal_costs_, inequalities_, equalities_;
  std::vector<int> inequality_term_of_row_, equality_term_of_row_, dynamics_term_of_row_;
};

namespace detail {
/// Q (nc × nc) += the packed upper triangle `tri` of S directions, at rows and columns pos[0..S),
/// both halves.
inline void scatter_triangle(int S, const int* pos, const double* tri, int nc, double* Q) {
  int t = 0;
  for (int a = 0; a < S; ++a) {
    Q[pos[a] * nc + pos[a]] += tri[t++];
    for (int b = a + 1; b < S; ++b, ++t) {
      Q[pos[a] * nc + pos[b]] += tri[t];
      Q[pos[b] * nc + pos[a]] += tri[t];
    }
  }
}

/// Whether a penalty reports its values ψ: true unless it declares `kReportsValues = false` (and
/// reports 0, as C/GMRES's slope-only ones do); the sums of ψ then skip what would only add zeros.
template <class Penalty>
constexpr bool penalty_reports_values() {
  if constexpr (requires { Penalty::kReportsValues; }) {
    return Penalty::kReportsValues;
  } else {
    return true;
  }
}
template <class Penalty>
inline constexpr bool reports_values = penalty_reports_values<Penalty>();

/// Σ_i w[i] col[i·stride]: one column of a row-major Jacobian times the row weights, summed in a
/// register (the scatter then writes each gradient entry once, instead of a chain of
/// read-modify-writes through memory per row). Rows of zero weight add nothing.
inline double column_dot(int rows, const double* w, const double* col, int stride) {
  double sum = 0.0;
  for (int i = 0; i < rows; ++i) {
    if (w[i] != 0.0) sum += w[i] * col[i * stride];
  }
  return sum;
}
}  // namespace detail

template <class Penalty>
double Problem::penalized_inequalities(const double* z, const Penalty& penalty,
                                       double* grad) const {
  double a[kMaxTermArgs], y[kMaxTermOutputs], jac[kMaxTermArgs * kMaxTermOutputs];
  double total = 0.0;
  for (const Resolved& r : inequalities_) {
    gather(r, z, a);
    r.function->jacobian(a, parameters_.data() + r.param_offset, y, jac);
    const int* idx = args_of(r);
    double slopes[kMaxTermOutputs];
    for (int i = 0; i < r.num_outputs; ++i) {
      double psi = 0.0;
      penalty(y[i], r.out_offset + i, psi, slopes[i]);
      total += psi;
    }
    for (int c = 0; c < r.num_args; ++c) {
      grad[idx[c]] += detail::column_dot(r.num_outputs, slopes, jac + c, r.num_args);
    }
  }
  return total;
}

namespace detail {
/// A chunk of stages rounded down to whole lane blocks of the batched AD (at least one stage).
inline int whole_lanes(int chunk) { return chunk >= kLanes ? chunk / kLanes * kLanes : std::max(1, chunk); }
/// 0, 1, …, 31: the seed positions of a full Jacobian.
inline constexpr std::array<int, 32> kIota = {0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10,
                                              11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21,
                                              22, 23, 24, 25, 26, 27, 28, 29, 30, 31};
}  // namespace detail

template <class Visit>
void Problem::batch_term(const Resolved& r, int n, const double* Z, int z_stride,
                         Directions directions, Visit&& visit) const {
  static_assert(kMaxTermArgs <= static_cast<int>(detail::kIota.size()));
  // Scratch on the stack: up to kChunk stages of arguments and outputs, kJacobian doubles of
  // Jacobians (fewer stages per chunk for wide terms).
  constexpr int kChunk = 32, kJacobian = 4096;
  double a[kChunk * kMaxTermArgs], y[kChunk * kMaxTermOutputs], jac[kJacobian];
  const int K = r.num_args, M = r.num_outputs;
  const bool all = directions == Directions::kAll;
  const int S = all ? K : r.num_seeds;
  const int* positions = all ? detail::kIota.data() : seed_position_.data() + r.seed_begin;
  const int* zidx = all ? args_of(r) : seed_index_.data() + r.seed_begin;
  const double* p = parameters_.data() + r.param_offset;
  const int chunk = detail::whole_lanes(std::min(kChunk, kJacobian / std::max(1, M * S)));
  for (int k0 = 0; k0 < n; k0 += chunk) {
    const int m = std::min(chunk, n - k0);
    gather_stages(r, k0, m, Z, z_stride, a);
    if (S == 0) {
      for (int k = 0; k < m; ++k) r.function->value(a + k * K, p, y + k * M);
      for (int k = 0; k < m; ++k) visit(k0 + k, y + k * M, static_cast<const double*>(nullptr), 0, zidx);
      continue;
    }
    r.function->jacobian_batch(m, a, p, S, positions, y, jac);
    for (int k = 0; k < m; ++k) visit(k0 + k, y + k * M, jac + k * M * S, S, zidx);
  }
}

template <class Visit>
void Problem::batch_term_second_order(const Resolved& r, int n, const double* Z, int z_stride,
                                      Visit&& visit) const {
  // Scratch as batch_term's, and the packed Hessians (up to 32 outputs × 528 entries: one stage
  // of the widest term).
  constexpr int kChunk = 32, kJacobian = 4096, kHessian = kMaxTermOutputs * (kMaxTermArgs * (kMaxTermArgs + 1) / 2);
  double a[kChunk * kMaxTermArgs], y[kChunk * kMaxTermOutputs], jac[kJacobian], hess[kHessian];
  const int K = r.num_args, M = r.num_outputs, S = r.num_seeds, T = S * (S + 1) / 2;
  const int* positions = seed_position_.data() + r.seed_begin;
  const int* zidx = seed_index_.data() + r.seed_begin;
  const double* p = parameters_.data() + r.param_offset;
  const int chunk =
      detail::whole_lanes(std::min({kChunk, kJacobian / std::max(1, M * S), kHessian / std::max(1, M * T)}));
  for (int k0 = 0; k0 < n; k0 += chunk) {
    const int m = std::min(chunk, n - k0);
    gather_stages(r, k0, m, Z, z_stride, a);
    if (S == 0) {
      for (int k = 0; k < m; ++k) r.function->value(a + k * K, p, y + k * M);
      for (int k = 0; k < m; ++k) {
        visit(k0 + k, y + k * M, static_cast<const double*>(nullptr), static_cast<const double*>(nullptr), 0, zidx);
      }
      continue;
    }
    r.function->hessian_batch(m, a, p, S, positions, y, jac, hess);
    for (int k = 0; k < m; ++k) visit(k0 + k, y + k * M, jac + k * M * S, hess + k * M * T, S, zidx);
  }
}

template <class Penalty, bool kCurvature, class Visit>
void Problem::batch_penalized(const Resolved& r, int n, const double* Z, int z_stride, Directions directions,
                              Function::PenaltyDerivatives what, const Penalty& penalty,
                              const UncontrolledTangent* tangent, Visit&& visit) const {
  constexpr int kChunk = 32, kTriangle = kMaxTermArgs * (kMaxTermArgs + 1) / 2;
  double a[kChunk * kMaxTermArgs], psi[kChunk * kMaxTermOutputs], grad[kChunk * kMaxTermArgs],
      hess[4 * kTriangle], direction[kChunk * kMaxTermArgs], moved[kChunk * kMaxTermArgs];
  const int K = r.num_args, M = r.num_outputs;
  const bool all = directions == Directions::kAll;
  const int S = all ? K : r.num_seeds, T = S * (S + 1) / 2;
  const int* positions = all ? detail::kIota.data() : seed_position_.data() + r.seed_begin;
  const int* zidx = all ? args_of(r) : seed_index_.data() + r.seed_begin;
  const double* p = parameters_.data() + r.param_offset;
  const bool triangle = what != Function::PenaltyDerivatives::kGradient;
  const bool moving = tangent != nullptr && r.reads_uncontrolled && S > 0;
  const int chunk = detail::whole_lanes(std::min(kChunk, triangle ? 4 * kTriangle / std::max(1, T) : kChunk));
  const Function::RowPenalty row_penalty{
      [](const void* self, int row, const double* __restrict g, int count, double* __restrict ps,
         double* __restrict slope, double* __restrict curvature) {
        const Penalty& pen = *static_cast<const Penalty*>(self);
        for (int l = 0; l < count; ++l) {
          if constexpr (kCurvature) {
            pen(g[l], row, ps[l], slope[l], curvature[l]);
          } else {
            pen(g[l], row, ps[l], slope[l]);
          }
        }
      },
      &penalty};
  for (int k0 = 0; k0 < n; k0 += chunk) {
    const int m = std::min(chunk, n - k0);
    gather_stages(r, k0, m, Z, z_stride, a);
    if (S == 0) {
      double y[kMaxTermOutputs], unused[kMaxTermOutputs];
      for (int k = 0; k < m; ++k) {
        r.function->value(a + k * K, p, y);
        for (int i = 0; i < M; ++i) row_penalty.apply(&penalty, r.out_offset + i, y + i, 1, psi + i, unused + i, unused + i);
        visit(k0 + k, static_cast<const double*>(psi), static_cast<const double*>(nullptr),
              static_cast<const double*>(nullptr), 0, zidx, static_cast<const double*>(nullptr));
      }
      continue;
    }
    Function::GradientTangent along{direction, moving ? tangent->step : 0.0, moved};
    if (moving) gather_stages(r, k0, m, tangent->direction, z_stride, direction);
    r.function->penalized_batch(what, m, a, p, S, positions, r.out_offset, row_penalty, psi, grad, hess,
                                moving ? &along : nullptr);
    for (int k = 0; k < m; ++k) {
      visit(k0 + k, static_cast<const double*>(psi + k * M), static_cast<const double*>(grad + k * S),
            triangle ? static_cast<const double*>(hess + k * T) : nullptr, S, zidx,
            moving ? static_cast<const double*>(moved + k * S) : nullptr);
    }
  }
}

template <class Penalty>
double Problem::stage_hessians(int n, const double* Z, int z_stride, const Penalty& penalty,
                               double* G, int g_stride, double* Q, int q_stride,
                               ConstraintCurvature curvature, const UncontrolledTangent* tangent) const {
  double total = 0.0;
  const int nc = nzc();
  // Each term's triangle goes straight into Q_k at the controlled positions of its seeds.
  for (const Resolved& r : stage_costs_) {
    int pos[kMaxTermArgs];
    seed_positions(r, pos);
    batch_term_second_order(r, n, Z, z_stride, [&](int k, const double* y, const double* jac,
                                                   const double* hess, int S, const int* zidx) {
      total += y[0];
      if (S == 0) return;
      double* g = G + static_cast<std::ptrdiff_t>(k) * g_stride;
      for (int c = 0; c < S; ++c) g[zidx[c]] += jac[c];
      detail::scatter_triangle(S, pos, hess, nc, Q + static_cast<std::ptrdiff_t>(k) * q_stride);
    });
    if (tangent != nullptr && r.reads_uncontrolled && r.num_seeds > 0) {
      cost_tangent(r, n, Z, z_stride, *tangent, g_stride);
    }
  }
  const auto what = curvature == ConstraintCurvature::kExact ? Function::PenaltyDerivatives::kHessian
                                                             : Function::PenaltyDerivatives::kGaussNewton;
  for (const Resolved& r : inequalities_) {
    int pos[kMaxTermArgs];  // the term's summed rows come as one triangle per stage
    seed_positions(r, pos);
    batch_penalized<Penalty, true>(
        r, n, Z, z_stride, Directions::kControlled, what, penalty, tangent,
        [&](int k, const double* psi, const double* grad, const double* hess, int S, const int* zidx,
            const double* moved) {
          if constexpr (detail::reports_values<Penalty>) {
            for (int i = 0; i < r.num_outputs; ++i) total += psi[i];
          }
          if (S == 0) return;
          double* g = G + static_cast<std::ptrdiff_t>(k) * g_stride;
          for (int c = 0; c < S; ++c) g[zidx[c]] += grad[c];
          if (moved != nullptr) {
            double* t = tangent->gradient + static_cast<std::ptrdiff_t>(k) * g_stride;
            for (int c = 0; c < S; ++c) t[zidx[c]] += moved[c];
          }
          detail::scatter_triangle(S, pos, hess, nc, Q + static_cast<std::ptrdiff_t>(k) * q_stride);
        });
  }
  return total;
}

template <class Penalty>
double Problem::stage_gradients(int n, const double* Z, int z_stride, const Penalty& penalty,
                                double* G, int g_stride, Directions directions) const {
  double total = 0.0;
  for (const Resolved& r : stage_costs_) {
    batch_term(r, n, Z, z_stride, directions,
               [&](int k, const double* y, const double* jac, int S, const int* zidx) {
                 total += y[0];
                 double* g = G + static_cast<std::ptrdiff_t>(k) * g_stride;
                 for (int c = 0; c < S; ++c) g[zidx[c]] += jac[c];
               });
  }
  for (const Resolved& r : inequalities_) {
    batch_penalized<Penalty, false>(r, n, Z, z_stride, directions, Function::PenaltyDerivatives::kGradient,
                                    penalty, nullptr,
                                    [&](int k, const double* psi, const double* grad, const double*, int S,
                                        const int* zidx, const double*) {
                                      if constexpr (detail::reports_values<Penalty>) {
                                        for (int i = 0; i < r.num_outputs; ++i) total += psi[i];
                                      }
                                      if (S == 0) return;
                                      double* g = G + static_cast<std::ptrdiff_t>(k) * g_stride;
                                      for (int c = 0; c < S; ++c) g[zidx[c]] += grad[c];
                                    });
  }
  return total;
}

}  // namespace mpcb::ocp

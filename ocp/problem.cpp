#include "ocp/problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace mpcb::ocp {

namespace {

std::invalid_argument close_error(const std::string& what) {
  return std::invalid_argument("[mpcb::ocp::Problem] " + what);
}

void check_inputs_and_horizon(const InputSpace& inputs, const Horizon& horizon) {
  if (inputs.names.empty()) throw close_error("the input space is empty");
  for (std::size_t i = 0; i < inputs.names.size(); ++i) {
    const std::string& n = inputs.names[i];
    if (n.empty() || n.find('.') != std::string::npos) {
      throw close_error("input name '" + n + "' is empty or has a '.'");
    }
    for (std::size_t j = i + 1; j < inputs.names.size(); ++j) {
      if (inputs.names[j] == n) throw close_error("input '" + n + "' is named twice");
    }
  }
  if (horizon.steps < 1) throw close_error("horizon needs at least one step");
  if (!(horizon.dt > 0.0) || !std::isfinite(horizon.dt)) {
    throw close_error("horizon step dt must be positive and finite");
  }
}

void check_exclusive_groups(const Primitive& composed) {
  const auto& members = composed.members();
  for (std::size_t i = 0; i < members.size(); ++i) {
    const std::string& group = members[i]->exclusive_group;
    if (group.empty()) continue;
    std::string list;
    int count = 0;
    bool first = true;
    for (std::size_t j = 0; j < members.size(); ++j) {
      if (members[j]->exclusive_group != group) continue;
      first = first && j >= i;  // report each group once, at its first member
      list += (count++ == 0 ? "'" : ", '") + members[j]->name + "'";
    }
    if (count > 1 && first) {
      throw close_error("more than one " + group + " primitive in " + composed.describe() + ": " + list);
    }
  }
}

}  // namespace

Problem::Problem(const Primitive& composed, InputSpace inputs, Horizon horizon)
    : primitive_(composed), inputs_(std::move(inputs)), horizon_(horizon) {
  check_inputs_and_horizon(inputs_, horizon_);
  check_exclusive_groups(composed);
  nu_ = static_cast<int>(inputs_.names.size());

  // X = X_1 × X_2 × …, in member order.
  const auto& members = composed.members();
  for (std::size_t m = 0; m < members.size(); ++m) {
    for (const StateBlock& b : members[m]->blocks) {
      blocks_.push_back(BlockLayout{b.name, b.variables, nx_, static_cast<int>(m), false});
      nx_ += static_cast<int>(b.variables.size());
    }
  }

  // Parameters of all members, contiguous.
  members_.reserve(members.size());
  for (const auto& def : members) {
    MemberLayout ml;
    ml.name = def->name;
    ml.exclusive_group = def->exclusive_group;
    ml.parameter_offset = static_cast<int>(parameters_.size());
    ml.num_parameters = static_cast<int>(def->parameter_names.size());
    for (std::size_t i = 0; i < def->parameter_names.size(); ++i) {
      parameter_names_.push_back(def->name + "." + def->parameter_names[i]);
      parameters_.push_back(def->parameter_defaults[i]);
    }
    members_.push_back(std::move(ml));
  }

  // Resolve every term, member by member: f, J, g and h stack in member order.
  int state_row = 0, block = 0;  // blocks_ is in the same member and block order
  for (std::size_t m = 0; m < members.size(); ++m) {
    const PrimitiveDefinition& def = *members[m];
    const int mi = static_cast<int>(m);
    MemberLayout& ml = members_[m];
    for (const StateBlock& b : def.blocks) {
      for (auto& r : resolve(b.dynamics, def.name, mi, ml.parameter_offset, state_row, false)) {
        r.block = block;
        dynamics_.push_back(r);
      }
      ++block;
    }
    int unused = 0;
    for (auto& r : resolve(def.stage_costs, def.name, mi, ml.parameter_offset, unused, false)) {
      stage_costs_.push_back(r);
    }
    for (auto& r : resolve(def.terminal_costs, def.name, mi, ml.parameter_offset, unused, true)) {
      terminal_costs_.push_back(r);
    }
    ml.num_stage_costs = static_cast<int>(def.stage_costs.size());
    ml.num_terminal_costs = static_cast<int>(def.terminal_costs.size());
    ml.inequality_offset = ng_;
    for (auto& r : resolve(def.inequalities, def.name, mi, ml.parameter_offset, ng_, false)) {
      inequalities_.push_back(r);
    }
    ml.num_inequalities = ng_ - ml.inequality_offset;
    ml.equality_offset = nh_;
    for (auto& r : resolve(def.equalities, def.name, mi, ml.parameter_offset, nh_, false)) {
      equalities_.push_back(r);
    }
    ml.num_equalities = nh_ - ml.equality_offset;
  }

  // Controlled blocks: dynamics read an input or a controlled block (fixed point).
  std::vector<char> controlled_var(static_cast<std::size_t>(nz()), 0);
  for (int i = nx_; i < nz(); ++i) controlled_var[static_cast<std::size_t>(i)] = 1;
  for (bool changed = true; changed;) {
    changed = false;
    for (const Resolved& r : dynamics_) {
      BlockLayout& b = blocks_[static_cast<std::size_t>(r.block)];
      if (b.controlled) continue;
      const int* idx = args_of(r);
      if (std::any_of(idx, idx + r.num_args,
                      [&](int i) { return controlled_var[static_cast<std::size_t>(i)] != 0; })) {
        b.controlled = true;
        for (int v = 0; v < b.size(); ++v) controlled_var[static_cast<std::size_t>(b.offset + v)] = 1;
        changed = true;
      }
    }
  }
  for (Resolved& r : dynamics_) r.controlled = blocks_[static_cast<std::size_t>(r.block)].controlled;
  // Uncontrolled blocks whose one dynamics term reads only their own states: stepped alone.
  for (Resolved& r : dynamics_) {
    const BlockLayout& b = blocks_[static_cast<std::size_t>(r.block)];
    const int* idx = args_of(r);
    const bool alone = !r.controlled && r.num_outputs == b.size() && r.out_offset == b.offset &&
                       std::all_of(idx, idx + r.num_args, [&](int i) { return i >= b.offset && i < b.offset + b.size(); });
    if (!alone) continue;
    r.own_args_begin = static_cast<int>(own_args_.size());
    for (int i = 0; i < r.num_args; ++i) own_args_.push_back(idx[i] - b.offset);
  }
  resolve_seeds(controlled_var);
  controlled_position_.assign(static_cast<std::size_t>(nz()), -1);
  int position = 0;
  for (int i = 0; i < nz(); ++i) {
    if (controlled_var[static_cast<std::size_t>(i)] != 0) controlled_position_[static_cast<std::size_t>(i)] = position++;
  }
  nxc_ = position - nu_;

  auto row_owner = [](const std::vector<Resolved>& terms, int rows) {
    std::vector<int> owner(static_cast<std::size_t>(rows));
    for (std::size_t t = 0; t < terms.size(); ++t) {
      for (int i = 0; i < terms[t].num_outputs; ++i) {
        owner[static_cast<std::size_t>(terms[t].out_offset + i)] = static_cast<int>(t);
      }
    }
    return owner;
  };
  dynamics_term_of_row_ = row_owner(dynamics_, nx_);
  inequality_term_of_row_ = row_owner(inequalities_, ng_);
  equality_term_of_row_ = row_owner(equalities_, nh_);
}

void Problem::resolve_seeds(const std::vector<char>& controlled_var) {
  seed_position_.clear();
  seed_index_.clear();
  for (auto* terms : {&stage_costs_, &inequalities_, &equalities_, &dynamics_, &terminal_costs_}) {
    for (Resolved& r : *terms) {
      r.seed_begin = static_cast<int>(seed_position_.size());
      r.reads_uncontrolled = false;
      const int* idx = args_of(r);
      for (int i = 0; i < r.num_args; ++i) {
        if (controlled_var[static_cast<std::size_t>(idx[i])] == 0) {
          r.reads_uncontrolled = true;  // inputs are always controlled: this is a state
          continue;
        }
        seed_position_.push_back(i);
        seed_index_.push_back(idx[i]);
      }
      r.num_seeds = static_cast<int>(seed_position_.size()) - r.seed_begin;
    }
  }
  const auto any_reads = [](const std::vector<Resolved>& terms, bool controlled_dynamics_only) {
    return std::any_of(terms.begin(), terms.end(), [&](const Resolved& r) {
      return r.reads_uncontrolled && (!controlled_dynamics_only || r.controlled);
    });
  };
  stage_terms_read_uncontrolled_ = any_reads(stage_costs_, false) || any_reads(inequalities_, false);
  uncontrolled_read_by_costs_only_ = !any_reads(dynamics_, true) && !any_reads(equalities_, false);
}

std::vector<Problem::Resolved> Problem::resolve(const std::vector<Term>& terms,
                                                const std::string& member_name, int member,
                                                int param_offset, int& row_offset,
                                                bool states_only) {
  std::vector<Resolved> out;
  for (const Term& t : terms) {
    const std::string where = "primitive '" + member_name + "', term '" + t.label + "'";
    Resolved r;
    r.function = t.function.get();
    r.num_args = t.function->num_args();
    r.num_outputs = t.function->num_outputs();
    if (r.num_args > kMaxTermArgs || r.num_outputs > kMaxTermOutputs) {
      throw close_error(where + " has " + std::to_string(r.num_args) + " arguments and " +
                        std::to_string(r.num_outputs) + " outputs; at most " +
                        std::to_string(kMaxTermArgs) + " and " + std::to_string(kMaxTermOutputs));
    }
    r.arg_begin = static_cast<int>(arg_index_.size());
    r.param_offset = param_offset;
    r.out_offset = row_offset;
    r.member = member;
    for (const std::string& a : t.args) {
      const auto dot = a.rfind('.');
      const std::string block = a.substr(0, dot);
      const std::string var = a.substr(dot + 1);
      if (block == kInputBlock) {
        if (states_only) throw close_error(where + " reads input '" + a + "'");
        const auto it = std::find(inputs_.names.begin(), inputs_.names.end(), var);
        if (it == inputs_.names.end()) {
          throw close_error(where + " reads input '" + var + "', which is not in the input space");
        }
        arg_index_.push_back(nx_ + static_cast<int>(it - inputs_.names.begin()));
        continue;
      }
      const int bi = find_block(block);
      if (bi < 0) {
        throw close_error(where + " reads block '" + block + "', which no primitive of " +
                          primitive_.describe() + " brings");
      }
      const BlockLayout& bl = blocks_[static_cast<std::size_t>(bi)];
      const auto it = std::find(bl.variables.begin(), bl.variables.end(), var);
      if (it == bl.variables.end()) {
        throw close_error(where + " reads '" + a + "', but block '" + block + "' (brought by '" +
                          members_[static_cast<std::size_t>(bl.member)].name +
                          "') has no variable '" + var + "'");
      }
      arg_index_.push_back(bl.offset + static_cast<int>(it - bl.variables.begin()));
    }
    row_offset += r.num_outputs;
    out.push_back(r);
  }
  return out;
}

int Problem::find_block(const std::string& name) const {
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    if (blocks_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Problem::index_of(const std::string& variable) const {
  const auto dot = variable.rfind('.');
  if (dot != std::string::npos) {
    const std::string block = variable.substr(0, dot), var = variable.substr(dot + 1);
    if (block == kInputBlock) {
      const auto it = std::find(inputs_.names.begin(), inputs_.names.end(), var);
      if (it != inputs_.names.end()) return nx_ + static_cast<int>(it - inputs_.names.begin());
    } else if (const int bi = find_block(block); bi >= 0) {
      const BlockLayout& bl = blocks_[static_cast<std::size_t>(bi)];
      const auto it = std::find(bl.variables.begin(), bl.variables.end(), var);
      if (it != bl.variables.end()) return bl.offset + static_cast<int>(it - bl.variables.begin());
    }
  }
  throw std::invalid_argument("[mpcb::ocp::Problem::index_of] no variable '" + variable + "' in " +
                              primitive_.describe());
}

int Problem::parameter_index(const std::string& qualified_name) const {
  const auto it = std::find(parameter_names_.begin(), parameter_names_.end(), qualified_name);
  if (it == parameter_names_.end()) {
    throw std::invalid_argument("[mpcb::ocp::Problem::parameter_index] no parameter '" +
                                qualified_name + "' in " + primitive_.describe());
  }
  return static_cast<int>(it - parameter_names_.begin());
}

namespace {
std::vector<std::string> row_labels(const Primitive& p, std::vector<Term> PrimitiveDefinition::*terms) {
  std::vector<std::string> labels;
  for (const auto& m : p.members()) {
    for (const Term& t : (*m).*terms) {
      for (int i = 0; i < t.function->num_outputs(); ++i) {
        labels.push_back(m->name + "/" + t.label + "[" + std::to_string(i) + "]");
      }
    }
  }
  return labels;
}
}  // namespace

std::vector<std::string> Problem::inequality_labels() const {
  return row_labels(primitive_, &PrimitiveDefinition::inequalities);
}
std::vector<std::string> Problem::equality_labels() const {
  return row_labels(primitive_, &PrimitiveDefinition::equalities);
}

void Problem::gather(const Resolved& r, const double* z, double* a) const {
  const int* idx = args_of(r);
  for (int i = 0; i < r.num_args; ++i) a[i] = z[idx[i]];
}

bool Problem::selected(const Resolved& r, Blocks which) {
  switch (which) {
    case Blocks::kAll: return true;
    case Blocks::kControlled: return r.controlled;
    case Blocks::kUncontrolled: return !r.controlled;
  }
  return true;
}

// The evaluation loops below share one shape: gather a term's arguments, call it, scatter.
// Scratch lives on the stack, sized by the limits checked when closing.

void Problem::dynamics(const double* z, double* f, Blocks which) const {
  double a[kMaxTermArgs];
  for (const Resolved& r : dynamics_) {
    if (!selected(r, which)) continue;
    gather(r, z, a);
    r.function->value(a, parameters_.data() + r.param_offset, f + r.out_offset);
  }
}

void Problem::propagate_uncontrolled(int n, double dtau, double* Z, int z_stride) const {
  bool rest = false;
  for (const Resolved& r : dynamics_) {
    if (r.controlled) continue;
    if (r.own_args_begin < 0) {
      rest = true;
      continue;
    }
    r.function->euler_steps(n, dtau, parameters_.data() + r.param_offset, own_args_.data() + r.own_args_begin,
                            Z + r.out_offset, z_stride);
  }
  if (!rest) return;
  double a[kMaxTermArgs], f[kMaxTermOutputs];
  for (int k = 0; k < n; ++k) {
    const double* z = Z + static_cast<std::ptrdiff_t>(k) * z_stride;
    double* next = Z + static_cast<std::ptrdiff_t>(k + 1) * z_stride;
    for (const Resolved& r : dynamics_) {
      if (r.controlled || r.own_args_begin >= 0) continue;
      gather(r, z, a);
      r.function->value(a, parameters_.data() + r.param_offset, f);
      for (int i = 0; i < r.num_outputs; ++i) next[r.out_offset + i] = z[r.out_offset + i] + dtau * f[i];
    }
  }
}

namespace {
/// grad[idx[c]] += Σ_i w[i] jac[i][c]
inline void add_vjp(int rows, int cols, const double* jac, const double* w, const int* idx,
                    double* grad) {
  for (int i = 0; i < rows; ++i) {
    const double wi = w[i];
    if (wi == 0.0) continue;
    const double* row = jac + i * cols;
    for (int c = 0; c < cols; ++c) grad[idx[c]] += wi * row[c];
  }
}
}  // namespace

void Problem::dynamics_vjp(const double* z, const double* lambda, double* grad,
                           Blocks which) const {
  double a[kMaxTermArgs], y[kMaxTermOutputs], jac[kMaxTermArgs * kMaxTermOutputs];
  for (const Resolved& r : dynamics_) {
    if (!selected(r, which)) continue;
    gather(r, z, a);
    r.function->jacobian(a, parameters_.data() + r.param_offset, y, jac);
    add_vjp(r.num_outputs, r.num_args, jac, lambda + r.out_offset, args_of(r), grad);
  }
}

int Problem::dynamics_packed_size(Blocks which) const {
  int n = 0;
  for (const Resolved& r : dynamics_) {
    if (selected(r, which)) n += r.num_outputs * r.num_args;
  }
  return n;
}

void Problem::dynamics_linearize(const double* z, double* f, double* packed, Blocks which) const {
  double a[kMaxTermArgs];
  for (const Resolved& r : dynamics_) {
    if (!selected(r, which)) continue;
    gather(r, z, a);
    r.function->jacobian(a, parameters_.data() + r.param_offset, f + r.out_offset, packed);
    packed += r.num_outputs * r.num_args;
  }
}

void Problem::dynamics_linearize_batch(int n, const double* Z, int z_stride, double* packed,
                                       int packed_stride, Blocks which) const {
  int offset = 0;
  for (const Resolved& r : dynamics_) {
    if (!selected(r, which)) continue;
    const int size = r.num_outputs * r.num_args;
    if (size == 0) continue;  // a term of no argument has no Jacobian to keep
    batch_term(r, n, Z, z_stride, Directions::kAll,
               [&](int k, const double*, const double* jac, int, const int*) {
                 std::copy(jac, jac + size, packed + static_cast<std::ptrdiff_t>(k) * packed_stride + offset);
               });
    offset += size;
  }
}

void Problem::dynamics_packed_vjp(const double* packed, const double* lambda, double* grad,
                                  Blocks which) const {
  for (const Resolved& r : dynamics_) {
    if (!selected(r, which)) continue;
    add_vjp(r.num_outputs, r.num_args, packed, lambda + r.out_offset, args_of(r), grad);
    packed += r.num_outputs * r.num_args;
  }
}

namespace {
template <class Terms, class Gather>
void dense_jacobian(const Terms& terms, int rows, int nz, const double* params, const int* arg_index,
                    Gather gather, double* jac) {
  std::fill(jac, jac + static_cast<std::ptrdiff_t>(rows) * nz, 0.0);
  double a[Problem::kMaxTermArgs], y[Problem::kMaxTermOutputs],
      local[Problem::kMaxTermArgs * Problem::kMaxTermOutputs];
  for (const auto& r : terms) {
    gather(r, a);
    r.function->jacobian(a, params + r.param_offset, y, local);
    const int* idx = arg_index + r.arg_begin;
    for (int i = 0; i < r.num_outputs; ++i) {
      for (int c = 0; c < r.num_args; ++c) {
        jac[static_cast<std::ptrdiff_t>(r.out_offset + i) * nz + idx[c]] += local[i * r.num_args + c];
      }
    }
  }
}
}  // namespace

void Problem::dynamics_jacobian(const double* z, double* jac) const {
  dense_jacobian(dynamics_, nx_, nz(), parameters_.data(), arg_index_.data(),
                 [&](const Resolved& r, double* a) { gather(r, z, a); }, jac);
}

double Problem::stage_cost(const double* z) const {
  double a[kMaxTermArgs], y = 0.0, total = 0.0;
  for (const Resolved& r : stage_costs_) {
    gather(r, z, a);
    r.function->value(a, parameters_.data() + r.param_offset, &y);
    total += y;
  }
  return total;
}

void Problem::stage_cost_by_member(const double* z, double* per_member) const {
  std::fill(per_member, per_member + members_.size(), 0.0);
  double a[kMaxTermArgs], y = 0.0;
  for (const Resolved& r : stage_costs_) {
    gather(r, z, a);
    r.function->value(a, parameters_.data() + r.param_offset, &y);
    per_member[r.member] += y;
  }
}

void Problem::stage_cost_gradient(const double* z, double* grad) const {
  double a[kMaxTermArgs], y = 0.0, jac[kMaxTermArgs];
  const double one = 1.0;
  for (const Resolved& r : stage_costs_) {
    gather(r, z, a);
    r.function->jacobian(a, parameters_.data() + r.param_offset, &y, jac);
    add_vjp(1, r.num_args, jac, &one, args_of(r), grad);
  }
}

double Problem::terminal_cost(const double* x) const {
  // Terminal terms read states only, so x stands in for z.
  double a[kMaxTermArgs], y = 0.0, total = 0.0;
  for (const Resolved& r : terminal_costs_) {
    gather(r, x, a);
    r.function->value(a, parameters_.data() + r.param_offset, &y);
    total += y;
  }
  return total;
}

void Problem::terminal_cost_gradient(const double* x, double* grad) const {
  double a[kMaxTermArgs], y = 0.0, jac[kMaxTermArgs];
  const double one = 1.0;
  for (const Resolved& r : terminal_costs_) {
    gather(r, x, a);
    r.function->jacobian(a, parameters_.data() + r.param_offset, &y, jac);
    add_vjp(1, r.num_args, jac, &one, args_of(r), grad);
  }
}

void Problem::inequalities(const double* z, double* g) const {
  double a[kMaxTermArgs];
  for (const Resolved& r : inequalities_) {
    gather(r, z, a);
    r.function->value(a, parameters_.data() + r.param_offset, g + r.out_offset);
  }
}

void Problem::inequality_vjp(const double* z, const double* mu, double* grad) const {
  double a[kMaxTermArgs], y[kMaxTermOutputs], jac[kMaxTermArgs * kMaxTermOutputs];
  for (const Resolved& r : inequalities_) {
    gather(r, z, a);
    r.function->jacobian(a, parameters_.data() + r.param_offset, y, jac);
    add_vjp(r.num_outputs, r.num_args, jac, mu + r.out_offset, args_of(r), grad);
  }
}

void Problem::inequality_jacobian(const double* z, double* jac) const {
  dense_jacobian(inequalities_, ng_, nz(), parameters_.data(), arg_index_.data(),
                 [&](const Resolved& r, double* a) { gather(r, z, a); }, jac);
}

void Problem::equalities(const double* z, double* h) const {
  double a[kMaxTermArgs];
  for (const Resolved& r : equalities_) {
    gather(r, z, a);
    r.function->value(a, parameters_.data() + r.param_offset, h + r.out_offset);
  }
}

void Problem::equality_vjp(const double* z, const double* nu, double* grad) const {
  double a[kMaxTermArgs], y[kMaxTermOutputs], jac[kMaxTermArgs * kMaxTermOutputs];
  for (const Resolved& r : equalities_) {
    gather(r, z, a);
    r.function->jacobian(a, parameters_.data() + r.param_offset, y, jac);
    add_vjp(r.num_outputs, r.num_args, jac, nu + r.out_offset, args_of(r), grad);
  }
}

void Problem::equality_jacobian(const double* z, double* jac) const {
  dense_jacobian(equalities_, nh_, nz(), parameters_.data(), arg_index_.data(),
                 [&](const Resolved& r, double* a) { gather(r, z, a); }, jac);
}

namespace {
/// Q += Σ_r w_r H_r (+ Σ_r c_r ∇y_r ∇y_rᵀ) of one term, scattered from its S directions to the
/// controlled positions pos. S_: S at compile time (0: any); the sums stay in registers.
template <int S_>
void accumulate_term_hessian(int M, int S_any, const int* pos, const double* w, const double* c,
                             const double* jac, const double* hess, int nc, double* Q) {
  const int S = S_ > 0 ? S_ : S_any, T = S * (S + 1) / 2;
  constexpr int kMaxT = S_ > 0 ? S_ * (S_ + 1) / 2 : Problem::kMaxTermArgs * (Problem::kMaxTermArgs + 1) / 2;
  double sum[kMaxT];
  for (int t = 0; t < T; ++t) sum[t] = 0.0;
  for (int r = 0; w != nullptr && r < M; ++r) {
    const double wr = w[r];
    const double* hr = hess + r * T;
    for (int t = 0; t < T; ++t) sum[t] += wr * hr[t];
  }
  if (c != nullptr) {
    for (int r = 0; r < M; ++r) {
      const double* jr = jac + r * S;
      double* st = sum;
      for (int s = 0; s < S; ++s) {
        const double cs = c[r] * jr[s];
        for (int u = s; u < S; ++u) st[u - s] += cs * jr[u];
        st += S - s;
      }
    }
  }
  detail::scatter_triangle(S, pos, sum, nc, Q);
}
}  // namespace

void Problem::add_term_hessian(int M, int S, const int* zidx, const double* w, const double* c,
                               const double* jac, const double* hess, double* Q) const {
  int pos[kMaxTermArgs];
  for (int s = 0; s < S; ++s) pos[s] = controlled_position_[static_cast<std::size_t>(zidx[s])];
  const int nc = nzc();
  switch (S) {
    case 1: return accumulate_term_hessian<1>(M, S, pos, w, c, jac, hess, nc, Q);
    case 2: return accumulate_term_hessian<2>(M, S, pos, w, c, jac, hess, nc, Q);
    case 3: return accumulate_term_hessian<3>(M, S, pos, w, c, jac, hess, nc, Q);
    case 4: return accumulate_term_hessian<4>(M, S, pos, w, c, jac, hess, nc, Q);
    case 5: return accumulate_term_hessian<5>(M, S, pos, w, c, jac, hess, nc, Q);
    case 6: return accumulate_term_hessian<6>(M, S, pos, w, c, jac, hess, nc, Q);
    case 7: return accumulate_term_hessian<7>(M, S, pos, w, c, jac, hess, nc, Q);
    case 8: return accumulate_term_hessian<8>(M, S, pos, w, c, jac, hess, nc, Q);
    case 10: return accumulate_term_hessian<10>(M, S, pos, w, c, jac, hess, nc, Q);
    default: return accumulate_term_hessian<0>(M, S, pos, w, c, jac, hess, nc, Q);
  }
}

void Problem::cost_tangent(const Resolved& r, int n, const double* Z, int z_stride,
                           const UncontrolledTangent& tangent, int g_stride) const {
  constexpr int kChunk = 32;
  double a[kChunk * kMaxTermArgs], moved[kChunk * kMaxTermArgs], direction[kChunk * kMaxTermArgs],
      y[kChunk * kMaxTermOutputs], jac0[kChunk * kMaxTermArgs], jac1[kChunk * kMaxTermArgs];
  const int K = r.num_args, S = r.num_seeds;
  const int* positions = seed_position_.data() + r.seed_begin;
  const int* zidx = seed_index_.data() + r.seed_begin;
  const double* p = parameters_.data() + r.param_offset;
  for (int k0 = 0; k0 < n; k0 += kChunk) {
    const int m = std::min(kChunk, n - k0);
    gather_stages(r, k0, m, Z, z_stride, a);
    gather_stages(r, k0, m, tangent.direction, z_stride, direction);
    for (int i = 0; i < m * K; ++i) moved[i] = a[i] + tangent.step * direction[i];
    r.function->jacobian_batch(m, a, p, S, positions, y, jac0);
    r.function->jacobian_batch(m, moved, p, S, positions, y, jac1);
    for (int k = 0; k < m; ++k) {
      double* g = tangent.gradient + static_cast<std::ptrdiff_t>(k0 + k) * g_stride;
      for (int c = 0; c < S; ++c) g[zidx[c]] += (jac1[k * S + c] - jac0[k * S + c]) / tangent.step;
    }
  }
}

void Problem::dynamics_hessians(int n, const double* Z, int z_stride, const double* W, int w_stride,
                                double* Q, int q_stride) const {
  // Σ_r w[r] ∇²f_r of a term formed inside its lanes (Function::weighted_hessian_batch): one
  // triangle per stage to scatter, not one per output.
  constexpr int kChunk = 32, kTriangle = kMaxTermArgs * (kMaxTermArgs + 1) / 2;
  double a[kChunk * kMaxTermArgs], hess[4 * kTriangle];
  const int nc = nzc();
  for (const Resolved& r : dynamics_) {
    if (!r.controlled || r.num_seeds == 0) continue;
    const int S = r.num_seeds, T = S * (S + 1) / 2;
    const int* positions = seed_position_.data() + r.seed_begin;
    int pos[kMaxTermArgs];
    seed_positions(r, pos);
    const double* p = parameters_.data() + r.param_offset;
    const int chunk = detail::whole_lanes(std::min(kChunk, 4 * kTriangle / T));
    for (int k0 = 0; k0 < n; k0 += chunk) {
      const int m = std::min(chunk, n - k0);
      gather_stages(r, k0, m, Z, z_stride, a);
      r.function->weighted_hessian_batch(m, a, p, S, positions,
                                         W + static_cast<std::ptrdiff_t>(k0) * w_stride + r.out_offset, w_stride,
                                         hess);
      for (int k = 0; k < m; ++k) {
        detail::scatter_triangle(S, pos, hess + k * T, nc, Q + static_cast<std::ptrdiff_t>(k0 + k) * q_stride);
      }
    }
  }
}

void Problem::dynamics_packed_layout(std::vector<PackedEntry>& out) const {
  out.clear();
  int offset = 0;
  for (const Resolved& r : dynamics_) {
    if (!r.controlled) continue;
    const int* idx = args_of(r);
    for (int i = 0; i < r.num_outputs; ++i) {
      const int row = controlled_position_[static_cast<std::size_t>(r.out_offset + i)];
      for (int c = 0; c < r.num_args; ++c) {
        const int col = controlled_position_[static_cast<std::size_t>(idx[c])];
        if (col >= 0) out.push_back({offset + i * r.num_args + c, row, col});
      }
    }
    offset += r.num_outputs * r.num_args;
  }
}

void Problem::terminal_cost_hessian(const double* x, double* Q) const {
  static constexpr double kOne[1] = {1.0};
  for (const Resolved& r : terminal_costs_) {
    batch_term_second_order(r, 1, x, 0, [&](int, const double*, const double* jac,
                                            const double* hess, int S, const int* zidx) {
      if (S > 0) add_term_hessian(1, S, zidx, kOne, nullptr, jac, hess, Q);
    });
  }
}

void Problem::equality_hessian(const double* z, const double* nu, double* Q, double* jac_c) const {
  const int nc = nzc();
  std::fill(jac_c, jac_c + static_cast<std::ptrdiff_t>(nh_) * nc, 0.0);
  for (const Resolved& r : equalities_) {
    batch_term_second_order(r, 1, z, 0, [&](int, const double*, const double* jac,
                                            const double* hess, int S, const int* zidx) {
      if (S == 0) return;
      add_term_hessian(r.num_outputs, S, zidx, nu + r.out_offset, nullptr, jac, hess, Q);
      for (int i = 0; i < r.num_outputs; ++i) {
        for (int s = 0; s < S; ++s) {
          jac_c[(r.out_offset + i) * nc + controlled_position_[static_cast<std::size_t>(zidx[s])]] += jac[i * S + s];
        }
      }
    });
  }
}

std::span<const int> Problem::dynamics_row_args(int row) const {
  const Resolved& r = dynamics_[static_cast<std::size_t>(dynamics_term_of_row_[static_cast<std::size_t>(row)])];
  return {args_of(r), static_cast<std::size_t>(r.num_args)};
}
std::span<const int> Problem::inequality_row_args(int row) const {
  const Resolved& r = inequalities_[static_cast<std::size_t>(inequality_term_of_row_[static_cast<std::size_t>(row)])];
  return {args_of(r), static_cast<std::size_t>(r.num_args)};
}
std::span<const int> Problem::equality_row_args(int row) const {
  const Resolved& r = equalities_[static_cast<std::size_t>(equality_term_of_row_[static_cast<std::size_t>(row)])];
  return {args_of(r), static_cast<std::size_t>(r.num_args)};
}

}  // namespace mpcb::ocp

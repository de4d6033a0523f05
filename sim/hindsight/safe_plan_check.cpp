#include "sim/hindsight/safe_plan_check.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include "sim/agents/collision.hpp"
#include "sim/scenario/spawner.hpp"
#include "sim/scenario/success.hpp"

namespace mpcb::sim {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr int kNx = 6;         // X, Y, ψ, v, δ, a
constexpr int kNu = 2;         // δ̇, ȧ
constexpr int kStage = kNx + kNu;
constexpr double kGravity = 9.81;
constexpr double kInf = 2e19;  // IPOPT's infinity
/// Lateral offset of the swerving guesses: one lane of a common road. Only a starting point: the
/// search moves the plan wherever the road's bounds let it.
constexpr double kSwerveOffset = 3.5;

using State = std::array<double, kNx>;
using Input = std::array<double, kNu>;

/// The kinematic single track about the centre of gravity.
State derivative(const State& x, const Input& u, const VehicleParams& p) {
  const double L = p.wheelbase();
  const double tan_delta = std::tan(x[4]);
  const double beta = std::atan(p.lr * tan_delta / L);
  return {x[3] * std::cos(x[2] + beta), x[3] * std::sin(x[2] + beta),
          x[3] * std::cos(beta) * tan_delta / L, x[5], u[0], u[1]};
}

/// One RK4 step of length h with the input held.
State rk4(const State& x, const Input& u, double h, const VehicleParams& p) {
  auto shifted = [&](const State& k, double c) {
    State y;
    for (int i = 0; i < kNx; ++i) y[i] = x[i] + c * k[i];
    return y;
  };
  const State k1 = derivative(x, u, p);
  const State k2 = derivative(shifted(k1, h / 2), u, p);
  const State k3 = derivative(shifted(k2, h / 2), u, p);
  const State k4 = derivative(shifted(k3, h), u, p);
  State y;
  for (int i = 0; i < kNx; ++i) y[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return y;
}

/// Covering circles of a box of length × width along its heading: n = 3 centres at −l/3, 0, l/3.
constexpr std::array<double, 3> kCircleOffsets = {-1.0 / 3.0, 0.0, 1.0 / 3.0};
double covering_radius(double length, double width) {
  return std::hypot(length / 6.0, width / 2.0);
}

struct AgentCircle {
  Vec2 centre;
  double radius;
};

/// The circles covering an agent's footprint at its true state.
std::vector<AgentCircle> agent_circles(const Agent& agent, double t) {
  const AgentState s = agent.state_at(t);
  switch (agent.kind) {
    case AgentKind::kPedestrian: return {{s.position, agent.length / 2.0}};
    case AgentKind::kObstacle: return {{s.position, std::hypot(agent.length, agent.width) / 2.0}};
    case AgentKind::kVehicle: break;
  }
  std::vector<AgentCircle> c;
  const double r = covering_radius(agent.length, agent.width);
  for (double f : kCircleOffsets) c.push_back({s.position + f * agent.length * heading_vector(s.yaw), r});
  return c;
}

/// Inputs of an initial guess: pure pursuit of the ego path at lateral offset `d_target`, with
/// the acceleration driven to `a_target`.
Input pursuit(const State& x, const World& w, double d_target, double a_target) {
  const VehicleParams& p = w.ego_params;
  const ReferencePath& path = *w.road->ego_path;
  const double lookahead = std::max(6.0, 1.2 * x[3]);
  const double s = path.project(Vec2(x[0], x[1])).s + lookahead;
  const Vec2 target = path.point(s) + d_target * path.normal(s);
  const double alpha = std::atan2(target.y() - x[1], target.x() - x[0]) - x[2];
  const double delta = std::clamp(std::atan(2.0 * p.wheelbase() * std::sin(alpha) / lookahead),
                                  -p.delta_max, p.delta_max);
  const double a = x[3] <= 0.0 && a_target < 0.0 ? 0.0 : a_target;
  return {std::clamp((delta - x[4]) / 0.2, -p.delta_rate_max, p.delta_rate_max),
          std::clamp((a - x[5]) / 0.2, -p.jerk_max, p.jerk_max)};
}

/// The NLP: z = (x_0, u_0, x_1, u_1, …, x_{N−1}, u_{N−1}, x_N), x_0 fixed.
class SafePlanNlp final : public Ipopt::TNLP {
 public:
  /// `goal`: the task's end condition, from node `goal_node` on (nullptr: none, only safety).
  SafePlanNlp(const World& w, const State& x0, double t0, const SafePlanSettings& s, const TaskGoal* goal,
              int goal_node)
      : w_(w), p_(w.ego_params), s_(s), t0_(t0), N_(static_cast<int>(std::lround(s.horizon / s.step))),
        goal_(goal), goal_node_(std::min(goal_node, N_)) {
    const double mu_g = p_.mu * kGravity;
    a_lo_ = std::max(p_.a_min, -mu_g);
    a_hi_ = std::min(p_.a_max, mu_g);
    x0_ = x0;
    const double ego_radius = covering_radius(p_.length, p_.width);
    // The agents an ego starting at x0 could reach by each node (at most v0 t + a_max t²/2 away,
    // plus both footprints): only those get rows.
    for (int k = 1; k <= N_; ++k) {
      const double t = k * s_.step;
      const double reach = x0[3] * t + 0.5 * a_hi_ * t * t + p_.length + 10.0;
      for (const Agent& a : w_.agents) {
        if (!a.present_at(t0_ + t)) continue;
        for (const AgentCircle& c : agent_circles(a, t0_ + t)) {
          if ((c.centre - Vec2(x0[0], x0[1])).norm() > reach + c.radius) continue;
          for (double f : kCircleOffsets) {
            pairs_.push_back({k, f * p_.length, c.centre, ego_radius + c.radius + s_.margin});
          }
        }
      }
    }
  }

  /// Which guess to start from (set before each solve).
  std::vector<double> start;
  std::vector<double> solution;

  int nodes() const { return N_; }
  int num_vars() const { return kStage * N_ + kNx; }

  /// Simulates a guess from x0 with `policy(x, k)` giving the inputs of interval k.
  template <class Policy>
  std::vector<double> simulate(Policy policy) const {
    std::vector<double> z(static_cast<std::size_t>(num_vars()));
    State x = x0_;
    for (int k = 0; k < N_; ++k) {
      Input u = policy(x, k);
      for (int i = 0; i < kNx; ++i) z[static_cast<std::size_t>(kStage * k + i)] = x[i];
      for (int i = 0; i < kNu; ++i) z[static_cast<std::size_t>(kStage * k + kNx + i)] = u[i];
      x = rk4(x, u, s_.step, p_);
      x[3] = std::max(x[3], 0.0);
      x[4] = std::clamp(x[4], -p_.delta_max, p_.delta_max);
      x[5] = std::clamp(x[5], a_lo_, a_hi_);
    }
    for (int i = 0; i < kNx; ++i) z[static_cast<std::size_t>(kStage * N_ + i)] = x[i];
    return z;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = num_vars();
    m = rows();
    nnz_jac = N_ * (kNx + kNx * kStage) + N_ * 3 + N_ * 4 * 3 + static_cast<Index>(pairs_.size()) * 3 +
              goal_nodes() * static_cast<Index>(kGoalRows) * 3;
    nnz_h = 36 * N_ + 21;  // lower triangles of the stage blocks (8 × 8; the last node 6 × 6)
    style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = -kInf;
      xu[i] = kInf;
    }
    for (int k = 0; k <= N_; ++k) {
      const int o = kStage * k;
      xl[o + 3] = 0.0;
      xu[o + 3] = 60.0;
      xl[o + 4] = -p_.delta_max;
      xu[o + 4] = p_.delta_max;
      xl[o + 5] = a_lo_;
      xu[o + 5] = a_hi_;
      if (k < N_) {
        xl[o + 6] = -p_.delta_rate_max;
        xu[o + 6] = p_.delta_rate_max;
        xl[o + 7] = -p_.jerk_max;
        xu[o + 7] = p_.jerk_max;
      }
    }
    for (int i = 0; i < kNx; ++i) xl[i] = xu[i] = x0_[i];
    if (goal_ && goal_->still_time > 0.0) {
      // Standing over the last still_time: below half the standstill speed, not accelerating.
      const int still_nodes = static_cast<int>(std::ceil(goal_->still_time / s_.step));
      for (int k = std::max(1, goal_node_ - still_nodes); k <= N_; ++k) {
        xu[kStage * k + 3] = 0.5 * goal_->still_speed;
        xu[kStage * k + 5] = 0.0;
      }
    }
    Index r = 0;
    for (int k = 0; k < N_ * kNx; ++k, ++r) gl[r] = gu[r] = 0.0;
    const double mu_g = p_.mu * kGravity;
    for (int k = 0; k < N_; ++k, ++r) {
      gl[r] = -kInf;
      gu[r] = mu_g * mu_g;
    }
    for (int k = 0; k < N_ * 4; ++k, ++r) {
      gl[r] = s_.margin;
      gu[r] = kInf;
    }
    for (const Pair& q : pairs_) {
      gl[r] = q.distance * q.distance;
      gu[r] = kInf;
      ++r;
    }
    // The goal's bounds drawn in a little (the exact check afterwards is the task's own rule),
    // from the limit to the plan's end.
    const auto inside = [&](double lo, double hi, double in) {
      const double c = std::min(in, 0.25 * (hi - lo));
      gl[r] = lo <= -1e8 ? -kInf : lo + c;
      gu[r] = hi >= 1e8 ? kInf : hi - c;
      ++r;
    };
    for (Index k = 0; k < goal_nodes(); ++k) {
      inside(goal_->s_min, goal_->s_max, 0.05);
      inside(goal_->d_min, goal_->d_max, 0.1);
      inside(-goal_->heading_max, goal_->heading_max, 0.2 * goal_->heading_max);
    }
    return r == m;
  }

  bool get_starting_point(Index n, bool, Number* z, bool, Number*, Number*, Index, bool, Number*) override {
    std::copy(start.begin(), start.begin() + n, z);
    return true;
  }

  bool eval_f(Index, const Number* z, bool, Number& obj) override {
    obj = 0.0;
    for (int k = 0; k < N_; ++k) {
      const Number* u = z + kStage * k + kNx;
      obj += (u[0] * u[0] + 0.05 * u[1] * u[1]) * s_.step;
    }
    return true;
  }

  bool eval_grad_f(Index n, const Number* z, bool, Number* g) override {
    std::fill(g, g + n, 0.0);
    for (int k = 0; k < N_; ++k) {
      const int o = kStage * k + kNx;
      g[o] = 2.0 * z[o] * s_.step;
      g[o + 1] = 0.1 * z[o + 1] * s_.step;
    }
    return true;
  }

  bool eval_g(Index, const Number* z, bool, Index m, Number* g) override {
    Index r = 0;
    for (int k = 0; k < N_; ++k) {
      const State next = step_of(z, k);
      for (int i = 0; i < kNx; ++i) g[r++] = z[kStage * (k + 1) + i] - next[i];
    }
    for (int k = 1; k <= N_; ++k) {
      const Number* x = z + kStage * k;
      const double lat = x[3] * x[3] * std::tan(x[4]) / p_.wheelbase();
      g[r++] = x[5] * x[5] + lat * lat;
    }
    for (int k = 1; k <= N_; ++k) {
      for (const RoadRow& row : road_rows(z + kStage * k)) g[r++] = row.value;
    }
    for (const Pair& q : pairs_) {
      const Number* x = z + kStage * q.node;
      const Vec2 e = Vec2(x[0], x[1]) + q.offset * heading_vector(x[2]) - q.agent;
      g[r++] = e.squaredNorm();
    }
    for (int k = goal_node_; k < goal_node_ + goal_nodes(); ++k) {
      for (double v : goal_rows(z + kStage * k)) g[r++] = v;
    }
    return r == m;
  }

  bool eval_jac_g(Index, const Number* z, bool, Index, Index nele, Index* irow, Index* jcol,
                  Number* values) override {
    Index e = 0, r = 0;
    auto put = [&](Index row, Index col, double v) {
      if (values) {
        values[e] = v;
      } else {
        irow[e] = row;
        jcol[e] = col;
      }
      ++e;
    };
    // Dynamics: x_{k+1} − Φ(x_k, u_k), Φ differenced centrally (6 × 8 per interval).
    for (int k = 0; k < N_; ++k) {
      std::array<std::array<double, kStage>, kNx> J{};
      if (values) {
        std::array<double, kStage> zk;
        std::copy(z + kStage * k, z + kStage * (k + 1), zk.begin());
        for (int j = 0; j < kStage; ++j) {
          const double h = 1e-6 * std::max(1.0, std::abs(zk[static_cast<std::size_t>(j)]));
          std::array<double, kStage> zp = zk, zm = zk;
          zp[static_cast<std::size_t>(j)] += h;
          zm[static_cast<std::size_t>(j)] -= h;
          const State fp = step_of(zp.data()), fm = step_of(zm.data());
          for (int i = 0; i < kNx; ++i) J[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = (fp[i] - fm[i]) / (2 * h);
        }
      }
      for (int i = 0; i < kNx; ++i, ++r) {
        put(r, kStage * (k + 1) + i, 1.0);
        for (int j = 0; j < kStage; ++j) put(r, kStage * k + j, -J[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
      }
    }
    // Friction circle in v, δ, a.
    const double L = p_.wheelbase();
    for (int k = 1; k <= N_; ++k, ++r) {
      const Number* x = values ? z + kStage * k : nullptr;
      double dv = 0, dd = 0, da = 0;
      if (x) {
        const double t = std::tan(x[4]), lat = x[3] * x[3] * t / L;
        dv = 2 * lat * 2 * x[3] * t / L;
        dd = 2 * lat * x[3] * x[3] * (1 + t * t) / L;
        da = 2 * x[5];
      }
      put(r, kStage * k + 3, dv);
      put(r, kStage * k + 4, dd);
      put(r, kStage * k + 5, da);
    }
    // Road rows in X, Y, ψ.
    for (int k = 1; k <= N_; ++k) {
      std::array<RoadRow, 4> rows{};
      if (values) rows = road_rows(z + kStage * k);
      for (const RoadRow& row : rows) {
        for (int j = 0; j < 3; ++j) put(r, kStage * k + j, row.gradient[static_cast<std::size_t>(j)]);
        ++r;
      }
    }
    // Circle pairs in X, Y, ψ.
    for (const Pair& q : pairs_) {
      double gx = 0, gy = 0, gpsi = 0;
      if (values) {
        const Number* x = z + kStage * q.node;
        const Vec2 h = heading_vector(x[2]);
        const Vec2 dv = Vec2(x[0], x[1]) + q.offset * h - q.agent;
        gx = 2 * dv.x();
        gy = 2 * dv.y();
        gpsi = 2 * dv.dot(q.offset * Vec2(-h.y(), h.x()));
      }
      put(r, kStage * q.node, gx);
      put(r, kStage * q.node + 1, gy);
      put(r, kStage * q.node + 2, gpsi);
      ++r;
    }
    // Goal rows in X, Y, ψ, differenced centrally (the projection on the path).
    for (int k = goal_node_; k < goal_node_ + goal_nodes(); ++k) {
      std::array<std::array<double, 3>, kGoalRows> J{};
      if (values) {
        std::array<double, kNx> x;
        std::copy(z + kStage * k, z + kStage * k + kNx, x.begin());
        for (std::size_t j = 0; j < 3; ++j) {
          const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
          std::array<double, kNx> xp = x, xm = x;
          xp[j] += h;
          xm[j] -= h;
          const auto gp = goal_rows(xp.data()), gm = goal_rows(xm.data());
          for (std::size_t i = 0; i < kGoalRows; ++i) J[i][j] = (gp[i] - gm[i]) / (2 * h);
        }
      }
      for (std::size_t i = 0; i < kGoalRows; ++i, ++r) {
        for (std::size_t j = 0; j < 3; ++j) put(r, kStage * k + static_cast<Index>(j), J[i][j]);
      }
    }
    return e == nele;
  }

  /// The Hessian of the Lagrangian, block diagonal by stage: the RK4 step's by central second
  /// differences of λᵀΦ, the node rows' (friction circle, circle pairs, the road rows' turn of
  /// the footprint) written out, the cost's constant.
  bool eval_h(Index, const Number* z, bool, Number sigma, Index, const Number* lambda, bool,
              Index nele, Index* irow, Index* jcol, Number* values) override {
    Index e = 0;
    if (!values) {
      for (int k = 0; k <= N_; ++k) {
        const int n = k < N_ ? kStage : kNx;
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j <= i; ++j, ++e) {
            irow[e] = kStage * k + i;
            jcol[e] = kStage * k + j;
          }
        }
      }
      return e == nele;
    }
    std::vector<std::array<double, kStage * kStage>> H(static_cast<std::size_t>(N_ + 1));
    for (auto& h : H) h.fill(0.0);
    auto at = [&](int k, int i, int j) -> double& {
      return H[static_cast<std::size_t>(k)][static_cast<std::size_t>(kStage * std::max(i, j) + std::min(i, j))];
    };
    // Dynamics rows x_{k+1} − Φ(z_k): −λᵀ∇²Φ.
    for (int k = 0; k < N_; ++k) {
      const Number* lk = lambda + kNx * k;
      std::array<double, kStage> zk;
      std::copy(z + kStage * k, z + kStage * (k + 1), zk.begin());
      auto phi = [&](const std::array<double, kStage>& y) {
        const State f = step_of(y.data());
        double v = 0.0;
        for (int i = 0; i < kNx; ++i) v += lk[i] * f[i];
        return v;
      };
      for (int i = 0; i < kStage; ++i) {
        const double hi = 1e-4 * std::max(1.0, std::abs(zk[static_cast<std::size_t>(i)]));
        for (int j = 0; j <= i; ++j) {
          const double hj = 1e-4 * std::max(1.0, std::abs(zk[static_cast<std::size_t>(j)]));
          auto shifted = [&](double si, double sj) {
            std::array<double, kStage> y = zk;
            y[static_cast<std::size_t>(i)] += si * hi;
            y[static_cast<std::size_t>(j)] += sj * hj;
            return phi(y);
          };
          const double d2 = (shifted(1, 1) - shifted(1, -1) - shifted(-1, 1) + shifted(-1, -1)) / (4 * hi * hj);
          at(k, i, j) -= d2;
        }
      }
    }
    // Friction circle g = a² + lat², lat = v² tan δ / L.
    const double c = 1.0 / p_.wheelbase();
    Index r = N_ * kNx;
    for (int k = 1; k <= N_; ++k, ++r) {
      const Number* x = z + kStage * k;
      const double l = lambda[r], t = std::tan(x[4]), sec2 = 1 + t * t, v = x[3];
      const double lat = c * v * v * t, lv = 2 * c * v * t, ld = c * v * v * sec2;
      at(k, 3, 3) += l * 2 * (lv * lv + lat * 2 * c * t);
      at(k, 4, 3) += l * 2 * (lv * ld + lat * 2 * c * v * sec2);
      at(k, 4, 4) += l * 2 * (ld * ld + lat * c * v * v * 2 * t * sec2);
      at(k, 5, 5) += l * 2;
    }
    // Road rows: the corner turns with ψ, ∂²corner/∂ψ² = −arm (the path's own curvature left out).
    for (int k = 1; k <= N_; ++k) {
      const Number* x = z + kStage * k;
      const OrientedBox box{Vec2(x[0], x[1]), x[2], p_.length, p_.width};
      const std::array<Vec2, 4> corners = box.corners();
      for (std::size_t q = 0; q < 4; ++q, ++r) {
        const Vec2 n = w_.road->ego_path->normal(w_.road->ego_path->project(corners[q]).s);
        at(k, 2, 2) += lambda[r] * side(q) * n.dot(box.centre - corners[q]);
      }
    }
    // Circle pairs g = |e|², e = (X, Y) + ℓ h(ψ) − agent.
    for (const Pair& q : pairs_) {
      const Number* x = z + kStage * q.node;
      const double l = lambda[r++];
      const Vec2 h = heading_vector(x[2]), hp(-h.y(), h.x());
      const Vec2 ev = Vec2(x[0], x[1]) + q.offset * h - q.agent;
      at(q.node, 0, 0) += 2 * l;
      at(q.node, 1, 1) += 2 * l;
      at(q.node, 2, 0) += 2 * l * q.offset * hp.x();
      at(q.node, 2, 1) += 2 * l * q.offset * hp.y();
      at(q.node, 2, 2) += 2 * l * (q.offset * q.offset - q.offset * ev.dot(h));
    }
    // Cost Σ (δ̇² + 0.05 ȧ²) Δt.
    for (int k = 0; k < N_; ++k) {
      at(k, 6, 6) += sigma * 2 * s_.step;
      at(k, 7, 7) += sigma * 0.1 * s_.step;
    }
    for (int k = 0; k <= N_; ++k) {
      const int n = k < N_ ? kStage : kNx;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j <= i; ++j) values[e++] = at(k, i, j);
      }
    }
    return e == nele;
  }

  /// Stops at the first iterate that satisfies every constraint: any feasible plan answers the
  /// question, the cost only smooths it.
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index, Number, Number inf_pr, Number,
                             Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    feasible_stop = mode == Ipopt::RegularMode && inf_pr < s_.tolerance;
    return !feasible_stop;
  }
  bool feasible_stop = false;

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* z, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution.assign(z, z + n);
  }

 private:
  struct Pair {
    int node;
    double offset;  ///< of the ego circle along its heading [m]
    Vec2 agent;     ///< the agent circle's centre at the node's time
    double distance;
  };
  /// A corner's distance inside the road edge on its side: d_max − d for the left corners,
  /// d − d_min for the right ones.
  struct RoadRow {
    double value = 0;
    std::array<double, 3> gradient{};  ///< in X, Y, ψ
  };
  /// OrientedBox::corners() order: front left, rear left, rear right, front right.
  static double side(std::size_t corner) { return corner < 2 ? -1.0 : 1.0; }

  static constexpr std::size_t kGoalRows = 3;  // s, d, heading error of a node
  /// The nodes held to the goal: the limit's and every one after it.
  Index goal_nodes() const { return goal_ ? N_ - goal_node_ + 1 : 0; }
  Index rows() const {
    return N_ * kNx + N_ + N_ * 4 + static_cast<Index>(pairs_.size()) + goal_nodes() * static_cast<Index>(kGoalRows);
  }

  /// The goal's quantities at a state: the centre's s and d on the ego path, the heading error.
  /// (Their curvature terms are left out of the Hessian: near-linear on the scale of a step.)
  std::array<double, kGoalRows> goal_rows(const Number* x) const {
    const ReferencePath& path = *w_.road->ego_path;
    const PathProjection pr = path.project(Vec2(x[0], x[1]));
    return {pr.s, pr.d, wrap_angle(x[2] - path.yaw(pr.s))};
  }

  State step_of(const Number* zk) const {
    State x;
    Input u;
    std::copy(zk, zk + kNx, x.begin());
    std::copy(zk + kNx, zk + kStage, u.begin());
    return rk4(x, u, s_.step, p_);
  }
  State step_of(const Number* z, int k) const { return step_of(z + kStage * k); }

  /// The four corners' lateral offsets on the ego path against the road's bounds there; the
  /// gradient of d is the path normal at the corner's projection. (A footprint turned by more
  /// than 90° from the path would need the other pairing; no plan of interest turns that far.)
  std::array<RoadRow, 4> road_rows(const Number* x) const {
    const OrientedBox box{Vec2(x[0], x[1]), x[2], p_.length, p_.width};
    const std::array<Vec2, 4> corners = box.corners();
    std::array<RoadRow, 4> rows{};
    for (std::size_t c = 0; c < 4; ++c) {
      const PathProjection pr = w_.road->ego_path->project(corners[c]);
      const auto [d_min, d_max] = w_.road->lateral_bounds(pr.s);
      const Vec2 n = w_.road->ego_path->normal(pr.s);
      const Vec2 arm = corners[c] - box.centre;  // ∂corner/∂ψ = arm rotated by 90°
      const double sg = side(c);
      rows[c].value = sg > 0 ? pr.d - d_min : d_max - pr.d;
      rows[c].gradient = {sg * n.x(), sg * n.y(), sg * n.dot(Vec2(-arm.y(), arm.x()))};
    }
    return rows;
  }

  const World& w_;
  const VehicleParams& p_;
  SafePlanSettings s_;
  double t0_;
  int N_;
  double a_lo_ = 0, a_hi_ = 0;
  State x0_{};
  std::vector<Pair> pairs_;
  const TaskGoal* goal_;
  int goal_node_;
};

/// The exact check of a plan: RK4 every 0.01 s from each node with its inputs; the footprint
/// against every present agent and the drivable area. Returns "" when it passes; sets the
/// smallest separation to agents, the state at node `goal_node` and how long the ego had been
/// below `still_speed` by then.
std::string verify(const World& w, const std::vector<double>& z, int N, double t0, double step,
                   double& separation, int goal_node, State& at_goal, double still_speed, double& still) {
  const VehicleParams& p = w.ego_params;
  const int sub = std::max(1, static_cast<int>(std::lround(step / 0.01)));
  separation = 1e9;
  still = 0.0;
  for (int k = 0; k < N; ++k) {
    State x;
    Input u;
    std::copy(z.begin() + kStage * k, z.begin() + kStage * k + kNx, x.begin());
    std::copy(z.begin() + kStage * k + kNx, z.begin() + kStage * (k + 1), u.begin());
    for (int j = 1; j <= sub; ++j) {
      x = rk4(x, u, step / sub, p);
      if (k < goal_node) still = std::abs(x[3]) < still_speed ? still + step / sub : 0.0;
      const double t = t0 + step * k + step * j / sub;
      const OrientedBox box{Vec2(x[0], x[1]), x[2], p.length, p.width};
      const auto at_t = [t] {
        char where[32];
        std::snprintf(where, sizeof where, " at t = %.2f s", t);
        return std::string(where);
      };
      if (!w.road->drivable.contains(box)) return "leaves the road" + at_t();
      for (const Agent& a : w.agents) {
        if (!a.present_at(t)) continue;
        const Footprint f = a.footprint_at(t);
        const double pen = std::visit([&](const auto& shape) { return penetration(box, shape); }, f);
        if (pen > kTouchTolerance) return "touches " + a.name() + at_t();
        separation = std::min(separation, -pen);
      }
    }
    if (k + 1 == goal_node) at_goal = x;
  }
  return "";
}

/// An IPOPT outcome in words.
std::string outcome_name(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Maximum_Iterations_Exceeded: return "iteration limit";
    case Ipopt::Infeasible_Problem_Detected: return "locally infeasible";
    case Ipopt::Restoration_Failed: return "restoration failed";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "step too small";
    case Ipopt::Error_In_Step_Computation: return "step failed";
    default: return "IPOPT status " + std::to_string(static_cast<int>(status));
  }
}

/// IPOPT's MUMPS is not reentrant: one search at a time in the process.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::string SafePlanVerdict::sentence() const {
  if (!checked) return "";
  char buf[320];
  if (!goal.empty()) {  // a timeout: could the task have been completed in time?
    if (exists) {
      std::snprintf(buf, sizeof buf,
                    "The task could have been completed: from t = %.2f s a collision-free, on-road "
                    "plan within the plant's limits is %s at t = %.1f s and stays so, clear, to %.1f s (%.2f m "
                    "from every agent; %s).",
                    from_time, goal.c_str(), from_time + horizon, from_time + horizon + beyond, separation,
                    status.c_str());
    } else {
      std::snprintf(buf, sizeof buf,
                    "No plan found from t = %.2f s that is %s at t = %.1f s and stays so, clear, to %.1f s (%d "
                    "starts; %s): a local search, not a proof.",
                    from_time, goal.c_str(), from_time + horizon, from_time + horizon + beyond, starts,
                    status.c_str());
    }
    return buf;
  }
  if (exists) {
    std::snprintf(buf, sizeof buf,
                  "A safe plan existed: from t = %.2f s a collision-free, on-road plan within the "
                  "plant's limits (%.0f s, %.2f m from every agent; %s).",
                  from_time, horizon, separation, status.c_str());
  } else {
    std::snprintf(buf, sizeof buf,
                  "No safe plan found from t = %.2f s (%.0f s horizon, %d starts; %s): a local "
                  "search, not a proof.",
                  from_time, horizon, starts, status.c_str());
  }
  return buf;
}

namespace {

/// The search of find_safe_plan; with `task`, a plan must also complete that scenario's task at
/// node `goal_node` (the goal's bounds in the NLP, the task's own rule on the verified plan).
SafePlanVerdict search(const World& world, const PlantState& ego, double t0, const SafePlanSettings& s,
                       const Scenario* task, int goal_node = 0) {
  if (!ego.finite() || !std::isfinite(t0)) {
    throw std::invalid_argument("[mpcb::sim::find_safe_plan] the start state or time is not finite");
  }
  if (!(s.step > 0.0) || !(s.horizon >= s.step) || !(s.margin >= 0.0) || s.max_iterations < 1 ||
      !(s.tolerance > 0.0)) {
    throw std::invalid_argument("[mpcb::sim::find_safe_plan] invalid settings (step > 0, horizon ≥ "
                                "step, margin ≥ 0, iterations ≥ 1, tolerance > 0)");
  }
  if (!world.road || !world.road->ego_path) {
    throw std::invalid_argument("[mpcb::sim::find_safe_plan] the world has no road");
  }
  SafePlanVerdict v;
  v.checked = true;
  v.from_time = t0;
  v.horizon = s.horizon;
  // The kinematic model's speed along its velocity; the plant's slip is small where it matters.
  const State x0{ego.x, ego.y, ego.yaw, std::hypot(ego.v, ego.vy), ego.delta, ego.a};
  TaskGoal goal;
  if (task) {
    goal = task_goal(*task, world);
    v.goal = goal.what;
  }
  Ipopt::SmartPtr<SafePlanNlp> nlp = new SafePlanNlp(world, x0, t0, s, task ? &goal : nullptr, goal_node);
  const int N = nlp->nodes();
  const double lane = kSwerveOffset;
  const double d0 = world.road->ego_path->project(Vec2(ego.x, ego.y)).d;
  struct Guess {
    const char* name;
    double d_target, a_target;
  };
  const std::array<Guess, 4> guesses = {{{"braking in lane", d0, -1e9},
                                         {"keeping the speed", d0, 0.0},
                                         {"swerving left", d0 + lane, 0.0},
                                         {"swerving right", d0 - lane, 0.0}}};
  std::string tried;  // each start's outcome, for the verdict
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", s.print_level);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", s.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", s.tolerance);
  app->Options()->SetIntegerValue("max_iter", s.max_iterations);
  app->Options()->SetStringValue("hessian_approximation", "exact");
  app->Options()->SetStringValue("nlp_scaling_method", "none");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("[mpcb::sim::find_safe_plan] IPOPT failed to initialise");
  }
  for (const Guess& g : guesses) {
    ++v.starts;
    nlp->start = nlp->simulate([&](const State& x, int) {
      return pursuit(x, world, g.d_target, std::clamp(g.a_target, world.ego_params.a_min, 0.0));
    });
    nlp->feasible_stop = false;
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
    if (status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level &&
        !(status == Ipopt::User_Requested_Stop && nlp->feasible_stop)) {
      tried += std::string(tried.empty() ? "" : ", ") + g.name + ": " + outcome_name(status);
      continue;
    }
    double separation = 0.0, still = 0.0;
    State end{};
    std::string failed =
        verify(world, nlp->solution, N, t0, s.step, separation, goal_node, end, goal.still_speed, still);
    if (failed.empty() && task) {
      World at_end = world;
      at_end.time = t0 + goal_node * s.step;
      at_end.ego = PlantState{};
      at_end.ego.x = end[0];
      at_end.ego.y = end[1];
      at_end.ego.yaw = end[2];
      at_end.ego.v = end[3];
      at_end.ego.delta = end[4];
      at_end.ego.a = end[5];
      if (!task_completed(*task, at_end, still)) failed = "is not " + goal.what + " at the limit";
    }
    if (!failed.empty()) {
      tried += std::string(tried.empty() ? "" : ", ") + g.name + ": converged, but the plan " + failed;
      continue;
    }
    v.exists = true;
    v.separation = separation;
    v.status = std::string("found from ") + g.name;
    for (int k = 0; k <= N; ++k) {
      const double* z = nlp->solution.data() + kStage * k;
      v.plan.push_back({z[0], z[1], z[2], z[3], z[4], z[5], k < N ? z[6] : 0.0, k < N ? z[7] : 0.0});
    }
    return v;
  }
  v.status = tried;
  return v;
}

}  // namespace

SafePlanVerdict find_safe_plan(const World& world, const PlantState& ego, double t0,
                               const SafePlanSettings& s) {
  return search(world, ego, t0, s, nullptr);
}

SafePlanVerdict find_completing_plan(const Scenario& scenario, const World& world, const PlantState& ego,
                                     double t0, const SafePlanSettings& settings) {
  const double left = scenario.time_limit() - t0;
  if (!std::isfinite(t0) || !(left > 0.0) || !(settings.step > 0.0)) {
    throw std::invalid_argument("[mpcb::sim::find_completing_plan] the start time is not before the time limit");
  }
  // Nodes as close to `step` apart as divides the time left: one falls on the limit.
  SafePlanSettings s = settings;
  const int n = std::max(1, static_cast<int>(std::ceil(left / settings.step - 1e-9)));
  s.step = left / n;
  const int beyond = static_cast<int>(std::ceil(std::max(settings.beyond_limit, 0.0) / s.step - 1e-9));
  s.horizon = (n + beyond) * s.step;
  SafePlanVerdict v = search(world, ego, t0, s, &scenario, n);
  v.horizon = left;
  v.beyond = beyond * s.step;
  return v;
}

SafePlanVerdict check_failed_drive(const Scenario& sc, const DriveResult& r,
                                   const SafePlanSettings& s) {
  SafePlanVerdict v;
  const bool safety = r.reason.rfind("collision", 0) == 0 || r.reason == "off_road" ||
                      r.reason == "solver_failure";
  const bool timeout = r.reason == "timeout";
  if (r.success || !(safety || timeout) || r.log.cycles.empty()) return v;
  // A timeout is asked whether the task could have been completed within the horizon's time
  // before the limit; a safety failure whether it could have been avoided from lead_time before.
  const double t0 = std::max(0.0, r.end_time - (timeout ? s.horizon : s.lead_time));
  const CycleRecord* start = &r.log.cycles.front();
  for (const CycleRecord& c : r.log.cycles) {
    if (c.time > t0 + 1e-9) break;
    start = &c;
  }
  if (!start->ego.finite()) {
    v.status = "the logged state is not finite";
    return v;
  }
  if (timeout) return find_completing_plan(sc, spawn(sc, r.seed), start->ego, start->time, s);
  return find_safe_plan(spawn(sc, r.seed), start->ego, start->time, s);
}

}  // namespace mpcb::sim

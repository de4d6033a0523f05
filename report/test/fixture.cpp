#include "report/test/fixture.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>

namespace mpcb::report::fixture {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFrameDt = 0.1;     // log period
constexpr double kSubDt = 0.01;      // integration step (the control period)
constexpr double kHorizon = 3.0;     // predicted trajectories: 3 s ahead
constexpr double kWheelbase = 2.7;
constexpr double kEgoLength = 4.5, kEgoWidth = 1.8;

struct V2 {
  double x = 0, y = 0;
};
V2 operator+(V2 a, V2 b) { return {a.x + b.x, a.y + b.y}; }
V2 operator-(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
V2 operator*(double k, V2 a) { return {k * a.x, k * a.y}; }
double dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
double norm(V2 a) { return std::hypot(a.x, a.y); }
V2 dir(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }
double wrap(double a) { return std::remainder(a, 2 * kPi); }

/// A polyline parametrised by arc length.
struct Path {
  std::vector<V2> p;
  std::vector<double> s;
  explicit Path(std::vector<V2> pts) : p(std::move(pts)) {
    s.push_back(0);
    for (std::size_t i = 1; i < p.size(); ++i) s.push_back(s.back() + norm(p[i] - p[i - 1]));
  }
  double length() const { return s.back(); }
  std::size_t segment(double q) const {
    const auto it = std::upper_bound(s.begin(), s.end(), q);
    const std::size_t i = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
    return std::min(i, p.size() - 2);
  }
  V2 at(double q) const {
    const std::size_t i = segment(q);
    const double l = s[i + 1] - s[i];
    return p[i] + ((q - s[i]) / l) * (p[i + 1] - p[i]);  // extrapolates past the ends
  }
  double heading(double q) const {
    const std::size_t i = segment(q);
    const V2 d = p[i + 1] - p[i];
    return std::atan2(d.y, d.x);
  }
  /// Arc length of the point of the path nearest to q.
  double project(V2 q) const {
    double best = kInf, best_s = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const V2 d = p[i + 1] - p[i];
      const double l2 = dot(d, d);
      const double u = std::clamp(dot(q - p[i], d) / l2, 0.0, 1.0);
      const double dist = norm(p[i] + u * d - q);
      if (dist < best) best = dist, best_s = s[i] + u * std::sqrt(l2);
    }
    return best_s;
  }
};

json pts(const std::vector<V2>& v) {
  json a = json::array();
  for (const V2& q : v) a.push_back({q.x, q.y});
  return a;
}

std::vector<V2> rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

/// An agent of the fixture: moves along its heading at constant speed, may stop once for a while.
struct Agent {
  int id = 0;
  std::string kind;    // vehicle | pedestrian | obstacle
  std::string safety;  // PV | CV | PED | "" (obstacle: the Avoid primitive's target, no block)
  double length = 4.5, width = 1.8;
  V2 p0;
  double yaw = 0, speed = 0, t_start = 0;
  double walk = kInf;  // distance after which it is gone (pedestrians)
  double stop_at = -1, stop_for = 0;
  V2 box_min{-kInf, -kInf}, box_max{kInf, kInf};  // present only inside
  bool surprise = false;  // the scripted planner does not see it coming (forced failures)

  double travel(double t) const {
    const double tt = t - t_start;
    if (tt <= 0) return 0;
    if (stop_at < 0 || speed <= 0) return speed * tt;
    const double t_stop = stop_at / speed;
    if (tt < t_stop) return speed * tt;
    if (tt < t_stop + stop_for) return stop_at;
    return speed * (tt - stop_for);
  }
  V2 pos(double t) const { return p0 + travel(t) * dir(yaw); }
  double speed_at(double t) const {
    const double d0 = travel(t), d1 = travel(t + 0.05);
    return (d1 - d0) / 0.05;
  }
  bool present(double t) const {
    if (t < t_start - 1e-9 || travel(t) > walk) return false;
    const V2 q = pos(t);
    return q.x >= box_min.x && q.x <= box_max.x && q.y >= box_min.y && q.y <= box_max.y;
  }
  std::string block() const {
    if (safety == "PV") return "pv/" + std::to_string(id);
    if (safety == "CV") return "cv/" + std::to_string(id);
    if (safety == "PED") return "ped/" + std::to_string(id);
    return "obstacle/" + std::to_string(id);
  }
};

/// Oriented rectangles overlap (separating axis theorem).
bool overlap(V2 ca, double ya, double la, double wa, V2 cb, double yb, double lb, double wb) {
  const V2 axes[4] = {dir(ya), dir(ya + kPi / 2), dir(yb), dir(yb + kPi / 2)};
  auto radius = [](V2 ax, double yaw, double l, double w) {
    return 0.5 * l * std::abs(dot(ax, dir(yaw))) + 0.5 * w * std::abs(dot(ax, dir(yaw + kPi / 2)));
  };
  for (const V2& ax : axes)
    if (std::abs(dot(cb - ca, ax)) > radius(ax, ya, la, wa) + radius(ax, yb, lb, wb)) return false;
  return true;
}

struct EgoState {
  double s = 0, v = 0, a = 0, d = 0, dd = 0;
};

/// What the scripted "MPC" wants this instant.
struct Command {
  std::string lateral = "LK", longitudinal = "CS";
  double v_target = 0;
  double s_stop = kInf;  // stop with the centre here (arc length), if finite
  double d_target = 0;   // lateral offset from the reference path
};

struct Scene {
  std::string name;
  json map;
  Path ref{{{0, 0}, {1, 0}}};
  EgoState ego0;
  std::vector<Agent> agents;
  double t_max = 30;
  std::function<Command(double t, const EgoState&, V2 ego_pos, const Scene&)> control;
  std::function<bool(double t, const EgoState&, V2 ego_pos, double yaw, const std::vector<EgoState>& history)> done;
  /// End condition at t_max: success (true) or the reason of the failure.
  std::function<std::string(const EgoState&, V2 ego_pos)> final_check;
};

// ---------------------------------------------------------------- helpers for the scenarios

double uniform(std::mt19937_64& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
int uniform_int(std::mt19937_64& rng, int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }

json straight_lane(const std::string& id, double x0, double x1, double y_left, double y_right) {
  const double yc = 0.5 * (y_left + y_right);
  return {{"id", id},
          {"left", pts({{x0, y_left}, {x1, y_left}})},
          {"right", pts({{x0, y_right}, {x1, y_right}})},
          {"centre", pts({{x0, yc}, {x1, yc}})}};
}

/// Speed limit of following a vehicle ahead in a band around the ego (straight roads, eastbound).
double follow_limit(double t, V2 ego, const std::vector<Agent>& agents, double band, double min_gap) {
  double v = kInf;
  for (const Agent& ag : agents) {
    if (ag.kind != "vehicle" || !ag.present(t)) continue;
    const V2 q = ag.pos(t);
    const double gap = q.x - ego.x - 0.5 * (ag.length + kEgoLength);
    if (gap < -2 || std::abs(q.y - ego.y) > band) continue;
    v = std::min(v, std::max(0.0, ag.speed_at(t) + 0.5 * (gap - min_gap)));
  }
  return v;
}

/// Constant-speed traffic that never runs into itself: in each lane (same initial y) a vehicle is
/// no faster than the one ahead of it.
void no_pileups(std::vector<Agent>& agents) {
  std::vector<Agent*> v;
  for (Agent& a : agents)
    if (a.kind == "vehicle" && std::abs(std::sin(a.yaw)) < 1e-9) v.push_back(&a);
  std::sort(v.begin(), v.end(), [](const Agent* a, const Agent* b) { return a->p0.x > b->p0.x; });
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (std::abs(v[j]->p0.y - v[i]->p0.y) < 0.5) v[i]->speed = std::min(v[i]->speed, v[j]->speed);
}

// ---------------------------------------------------------------- AL

Scene make_al(long long seed, bool forced_failure) {
  std::mt19937_64 rng(static_cast<unsigned long long>(seed) * 7919ULL + 11ULL);
  Scene sc;
  sc.name = "AL";
  const double len = 800, y0 = 1.75, y1 = -1.75;  // lane 0 (left, north), lane 1 (right)
  sc.map = {{"lanes", {straight_lane("lane_0", 0, len, 3.5, 0), straight_lane("lane_1", 0, len, 0, -3.5)}},
            {"drivable", {pts(rect(0, -3.5, len, 3.5))}},
            {"crosswalks", json::array()},
            {"stop_lines", json::array()}};
  sc.ref = Path({{0, y0}, {len, y0}});
  sc.ego0 = {80, 18, 0, 0, 0};
  const double ex = sc.ego0.s;
  int id = 1;
  auto vehicle = [&](double x, double y, double v) {
    Agent a;
    a.id = id++;
    a.kind = "vehicle";
    a.safety = "PV";
    a.p0 = {x, y};
    a.speed = v;
    a.box_min = {-5, -10};
    a.box_max = {len + 5, 10};
    sc.agents.push_back(a);
  };
  vehicle(ex + 4.5 + uniform(rng, 25, 40), y0, uniform(rng, 13, 16));  // lead
  std::vector<double> lane1;
  const int n1 = uniform_int(rng, 2, 5);
  for (int tries = 0; static_cast<int>(lane1.size()) < n1 && tries < 200; ++tries) {
    const double x = ex + uniform(rng, -60, 120);
    bool ok = true;  // the other lane: it may be alongside the ego
    for (double o : lane1) ok = ok && std::abs(o - x) > 14.5;
    if (forced_failure) ok = ok && std::abs(x - (ex + 35)) > 15;
    if (ok) lane1.push_back(x);
  }
  for (double x : lane1) vehicle(x, y1, uniform(rng, 16, 23));
  const int nb = uniform_int(rng, 0, 2);
  double back = ex;
  for (int i = 0; i < nb; ++i) {
    back -= 4.5 + uniform(rng, 20, 40);
    vehicle(back, y0, uniform(rng, 15, 18));
  }
  no_pileups(sc.agents);
  if (forced_failure) vehicle(ex + 35, y1, 12.0);  // will be right beside the ego when LC starts
  sc.t_max = 30;

  auto lc_start = std::make_shared<double>(kInf);
  sc.control = [lc_start, forced_failure, y1, y0](double t, const EgoState& e, V2 p, const Scene& s) {
    Command c;
    const double lead_limit = follow_limit(t, p, s.agents, 2.3, 20.0);
    if (t < 5) {
      c.lateral = "LK", c.longitudinal = "ACC";
      c.v_target = std::min(lead_limit, 25.0);
      return c;
    }
    c.lateral = "LC", c.longitudinal = "CS";
    if (*lc_start == kInf) {
      bool free = true;
      for (const Agent& ag : s.agents) {
        if (ag.kind != "vehicle" || std::abs(ag.p0.y - y1) > 0.1 || !ag.present(t)) continue;
        for (double tau = 0; tau <= 5.0; tau += 0.25) {
          const double xe = p.x + e.v * tau + 0.5 * std::min(1.0, (22 - e.v) / std::max(tau, 0.25)) * tau * tau;
          if (std::abs(ag.pos(t + tau).x - xe) < 10.0) free = false;
        }
      }
      if (free || forced_failure) *lc_start = t;
    }
    c.d_target = *lc_start < kInf ? y1 - y0 : 0.0;
    c.v_target = 22.0;
    if (e.d > -1.75) c.v_target = std::min(c.v_target, lead_limit);  // still behind the lead
    else c.v_target = std::min(c.v_target, follow_limit(t, p, s.agents, 2.3, 15.0));
    return c;
  };
  sc.final_check = [y1](const EgoState&, V2 p) -> std::string {
    return std::abs(p.y - y1) < 0.5 ? "" : "timeout";
  };
  return sc;
}

// ---------------------------------------------------------------- OA

Scene make_oa(long long seed) {
  std::mt19937_64 rng(static_cast<unsigned long long>(seed) * 104729ULL + 3ULL);
  Scene sc;
  sc.name = "OA";
  const double len = 600;
  sc.map = {{"lanes",
             {straight_lane("lane_0", 0, len, 5.25, 1.75), straight_lane("lane_1", 0, len, 1.75, -1.75),
              straight_lane("lane_2", 0, len, -1.75, -5.25)}},
            {"drivable", {pts(rect(0, -5.25, len, 5.25))}},
            {"crosswalks", json::array()},
            {"stop_lines", json::array()}};
  sc.ref = Path({{0, 0}, {len, 0}});
  sc.ego0 = {50, 15, 0, 0, 0};
  const double ex = sc.ego0.s;
  int id = 1;
  std::vector<int> path_obstacles;
  double x = ex;
  const int n_obs = uniform_int(rng, 1, 3);
  for (int i = 0; i < n_obs; ++i) {
    x += uniform(rng, 60, 120);
    Agent a;
    a.id = id++;
    a.kind = "obstacle";
    a.length = a.width = 1.5;
    a.p0 = {x, uniform(rng, -0.5, 0.5)};
    path_obstacles.push_back(a.id);
    sc.agents.push_back(a);
  }
  const double last_obstacle = x;
  if (uniform(rng, 0, 1) < 0.3) {
    Agent a;
    a.id = id++;
    a.kind = "obstacle";
    a.length = a.width = 1.5;
    a.p0 = {ex + uniform(rng, 40, 200), uniform(rng, 0, 1) < 0.5 ? 3.5 : -3.5};
    sc.agents.push_back(a);
  }
  const int n_pv = uniform_int(rng, 2, 6);
  std::vector<Agent> pvs;
  for (int tries = 0; static_cast<int>(pvs.size()) < n_pv && tries < 200; ++tries) {
    Agent a;
    a.kind = "vehicle";
    a.safety = "PV";
    a.p0 = {ex + uniform(rng, -40, 150), uniform(rng, 0, 1) < 0.5 ? 3.5 : -3.5};
    a.speed = uniform(rng, 12, 18);
    a.box_min = {-5, -10};
    a.box_max = {len + 5, 10};
    bool ok = true;
    for (const Agent& o : pvs) ok = ok && (o.p0.y != a.p0.y || std::abs(o.p0.x - a.p0.x) > 14.5);
    for (const Agent& o : sc.agents)
      ok = ok && (o.p0.y != a.p0.y || std::abs(o.p0.x - a.p0.x) > 8);  // not on a side obstacle
    if (ok) pvs.push_back(a);
  }
  for (Agent& a : pvs) {
    a.id = id++;
    sc.agents.push_back(a);
  }
  no_pileups(sc.agents);
  sc.t_max = 45;

  auto side = std::make_shared<std::map<int, double>>();  // obstacle id → chosen lateral offset
  sc.control = [side, path_obstacles](double t, const EgoState& e, V2 p, const Scene& s) {
    Command c;
    c.v_target = 15.0;
    c.d_target = 0.0;
    for (int oid : path_obstacles) {
      const Agent& ob = s.agents[static_cast<std::size_t>(oid - 1)];
      const double ahead = ob.p0.x - 0.75 - (p.x + 2.25);
      const double behind = (p.x - 2.25) - (ob.p0.x + 0.75);
      if (ahead > 50 || behind > 10) continue;
      c.lateral = "Avoid";
      if (!side->contains(oid)) {
        // The MPC's choice, imitated: the side whose lane is clearer when the ego gets there.
        const double tau = std::max(0.0, ahead) / std::max(e.v, 1.0);
        double clear[2] = {kInf, kInf};
        for (const Agent& ag : s.agents) {
          if (ag.id == oid) continue;
          const V2 q = ag.pos(t + tau);
          const int k = q.y > 1.75 ? 0 : (q.y < -1.75 ? 1 : -1);
          if (k >= 0) clear[k] = std::min(clear[k], std::abs(q.x - ob.p0.x));
        }
        (*side)[oid] = (clear[0] >= clear[1] ? 1.0 : -1.0) * 2.9 + ob.p0.y;
      }
      c.d_target = (*side)[oid];
      break;
    }
    c.v_target = std::min(c.v_target, follow_limit(t, p, s.agents, 2.3, 10.0));
    (void)e;
    return c;
  };
  sc.done = [last_obstacle](double, const EgoState&, V2 p, double, const std::vector<EgoState>&) {
    return p.x + 2.25 > last_obstacle + 20;
  };
  sc.final_check = [](const EgoState&, V2) -> std::string { return "timeout"; };
  return sc;
}

// ---------------------------------------------------------------- TI

Scene make_ti(long long seed, bool forced_failure) {
  std::mt19937_64 rng(static_cast<unsigned long long>(seed) * 15485863ULL + 5ULL);
  Scene sc;
  sc.name = "TI";
  const double arm = 80, b = 3.5, far = b + arm;  // junction box [-3.5, 3.5]²
  // Left-hand traffic: northbound on the west half, eastbound on the north half.
  sc.map = {{"lanes",
             {{{"id", "south_in"}, {"left", pts({{-b, -far}, {-b, -b}})}, {"right", pts({{0, -far}, {0, -b}})},
               {"centre", pts({{-1.75, -far}, {-1.75, -b}})}},
              {{"id", "south_out"}, {"left", pts({{b, -b}, {b, -far}})}, {"right", pts({{0, -b}, {0, -far}})},
               {"centre", pts({{1.75, -b}, {1.75, -far}})}},
              {{"id", "north_in"}, {"left", pts({{b, far}, {b, b}})}, {"right", pts({{0, far}, {0, b}})},
               {"centre", pts({{1.75, far}, {1.75, b}})}},
              {{"id", "north_out"}, {"left", pts({{-b, b}, {-b, far}})}, {"right", pts({{0, b}, {0, far}})},
               {"centre", pts({{-1.75, b}, {-1.75, far}})}},
              {{"id", "east_out"}, {"left", pts({{b, b}, {far, b}})}, {"right", pts({{b, 0}, {far, 0}})},
               {"centre", pts({{b, 1.75}, {far, 1.75}})}},
              {{"id", "east_in"}, {"left", pts({{far, -b}, {b, -b}})}, {"right", pts({{far, 0}, {b, 0}})},
               {"centre", pts({{far, -1.75}, {b, -1.75}})}},
              {{"id", "west_in"}, {"left", pts({{-far, b}, {-b, b}})}, {"right", pts({{-far, 0}, {-b, 0}})},
               {"centre", pts({{-far, 1.75}, {-b, 1.75}})}},
              {{"id", "west_out"}, {"left", pts({{-b, -b}, {-far, -b}})}, {"right", pts({{-b, 0}, {-far, 0}})},
               {"centre", pts({{-b, -1.75}, {-far, -1.75}})}}}},
            {"drivable", {pts(rect(-b, -far, b, far)), pts(rect(-far, -b, far, b))}},
            {"crosswalks", {pts({{6.5, -b}, {9.5, -b}, {9.5, b}, {6.5, b}})}},
            {"stop_lines", json::array()}};
  std::vector<V2> path = {{-1.75, -far}, {-1.75, -b}};
  for (int i = 1; i < 24; ++i) {  // right turn, radius 5.25 about (3.5, −3.5)
    const double th = kPi - (kPi / 2) * i / 24.0;
    path.push_back({3.5 + 5.25 * std::cos(th), -3.5 + 5.25 * std::sin(th)});
  }
  path.push_back({b, 1.75});
  path.push_back({far, 1.75});
  sc.ref = Path(path);
  const double s_entry = far - b;                    // start of the arc
  const double s_conflict = sc.ref.project({1.75, 1.45});
  const double s_cross = sc.ref.project({6.5, 1.75});  // crosswalk's near edge
  sc.ego0 = {far - (b + 40 + 2.25), 8, 0, 0, 0};
  int id = 1;
  // Crossing vehicles: southbound in the east lane, arriving at the conflict zone 1–12 s in.
  std::vector<double> arrivals;
  const int n_cv = uniform_int(rng, 1, 3);
  for (int tries = 0; static_cast<int>(arrivals.size()) < n_cv && tries < 200; ++tries) {
    const double ta = uniform(rng, 1, 12);
    bool ok = true;
    for (double o : arrivals) ok = ok && std::abs(o - ta) >= 2.5;
    if (ok) arrivals.push_back(ta);
  }
  if (forced_failure) arrivals = {1.5, 20.0};
  for (double ta : arrivals) {
    Agent a;
    a.id = id++;
    a.kind = "vehicle";
    a.safety = "CV";
    a.speed = uniform(rng, 9, 12);
    a.yaw = -kPi / 2;
    a.p0 = {1.75, 1.45 + a.speed * ta};
    a.box_min = {-far, -far - 3};
    a.box_max = {far, far + 3};
    sc.agents.push_back(a);
  }
  // Pedestrians on the crosswalk of the exit arm.
  const int n_ped = forced_failure ? 1 : uniform_int(rng, 0, 4);
  const int stopper = uniform(rng, 0, 1) < 0.2 ? 0 : -1;
  for (int i = 0; i < n_ped; ++i) {
    Agent a;
    a.id = id++;
    a.kind = "pedestrian";
    a.safety = "PED";
    a.length = a.width = 0.6;
    const bool north_to_south = uniform(rng, 0, 1) < 0.5;
    a.p0 = {uniform(rng, 7.0, 9.0), north_to_south ? b + 0.6 : -b - 0.6};
    a.yaw = north_to_south ? -kPi / 2 : kPi / 2;
    a.speed = uniform(rng, 0.8, 1.5);
    a.t_start = uniform(rng, 0, 10);
    a.walk = 2 * b + 1.2;
    if (i == stopper) a.stop_at = b + 0.6, a.stop_for = uniform(rng, 3, 8);
    if (forced_failure) {  // the paper's Fig. (c): stops in the ego's lane once it has committed
      a.p0 = {7.5, b + 0.6};
      a.yaw = -kPi / 2;
      a.speed = 1.2;
      a.t_start = 6.5;
      a.stop_at = 0.6 + 1.75;
      a.stop_for = 60;
      a.surprise = true;
    }
    sc.agents.push_back(a);
  }
  sc.t_max = 40;

  const double s_yield = s_entry - 1.0 - 2.25;
  sc.control = [=](double t, const EgoState& e, V2 p, const Scene& s) {
    Command c;
    const double dx = std::max({-b - p.x, 0.0, p.x - b}), dy = std::max({-b - p.y, 0.0, p.y - b});
    c.v_target = std::hypot(dx, dy) < 20 ? 5.0 : 8.0;
    const bool committed = e.s > s_yield + 0.5;
    const double v_pass = std::max(e.v, 4.0);
    if (!committed) {
      const double t_clear = (s_conflict + 5.0 - e.s) / std::max(e.v, 2.5);
      for (const Agent& ag : s.agents) {
        if (ag.safety == "CV") {
          const double ttc = (ag.pos(t).y - 1.45) / ag.speed;
          if (ttc > -1.0 && ttc < t_clear + 2.0) c.s_stop = s_yield;
        } else if (ag.safety == "PED" && !ag.surprise && t >= ag.t_start - 2.0) {
          const double t_reach = (s_cross - e.s) / v_pass + 1.0;
          const V2 q = ag.pos(t), q2 = ag.pos(t + t_reach);
          const bool on = ag.present(t) && q.y > -1.0 && q.y < b + 0.5;
          const bool soon = ag.present(t + t_reach) && q2.y > -1.0 && q2.y < b + 0.5;
          if (on || soon) c.s_stop = s_yield;
        }
      }
    } else {
      // Committed but not yet in the oncoming lane: still stop short of it for a vehicle that comes.
      if (e.s < s_conflict - 5.5) {
        const double t_clear = (s_conflict + 5.0 - e.s) / std::max(e.v, 2.5);
        for (const Agent& ag : s.agents) {
          if (ag.safety != "CV") continue;
          const double ttc = (ag.pos(t).y - 1.45) / ag.speed;
          if (ttc > -1.0 && ttc < t_clear + 1.0) c.s_stop = s_conflict - 5.5;
        }
      }
      for (const Agent& ag : s.agents) {
        if (ag.safety != "PED" || !ag.present(t)) continue;
        const V2 q = ag.pos(t);
        if (q.y > -0.3 && q.y < b + 0.3 && e.s < s_cross) c.s_stop = std::min(c.s_stop, s_cross - 1.0 - 2.25);
      }
    }
    return c;
  };
  sc.done = [](double, const EgoState&, V2 p, double, const std::vector<EgoState>&) { return p.x - 2.25 > 3.5 + 30; };
  sc.final_check = [](const EgoState&, V2) -> std::string { return "timeout"; };
  return sc;
}

// ---------------------------------------------------------------- SD

Scene make_sd(long long seed, bool forced_failure) {
  std::mt19937_64 rng(static_cast<unsigned long long>(seed) * 32452843ULL + 7ULL);
  Scene sc;
  sc.name = "SD";
  const double len = 160, hw = 3.0, stop_x = 130;
  sc.map = {{"lanes", {straight_lane("shared", 0, len, hw, -hw)}},
            {"drivable", {pts(rect(0, -hw, len, hw))}},
            {"crosswalks", json::array()},
            {"stop_lines", {pts({{stop_x, -hw}, {stop_x, hw}})}}};
  sc.ref = Path({{0, 0}, {len, 0}});
  sc.ego0 = {8, 5, 0, 0, 0};
  int id = 1;
  const int n_ped = uniform_int(rng, 2, 6);
  for (int i = 0; i < n_ped; ++i) {
    Agent a;
    a.id = id++;
    a.kind = "pedestrian";
    a.safety = "PED";
    a.length = a.width = 0.6;
    a.speed = uniform(rng, 0.5, 1.5);
    a.t_start = uniform(rng, 0, 20);
    const double x = uniform(rng, 20, 125);
    if (uniform(rng, 0, 1) < 0.6) {  // crossing
      const bool from_south = uniform(rng, 0, 1) < 0.5;
      a.p0 = {x, from_south ? -hw - 0.5 : hw + 0.5};
      a.yaw = from_south ? kPi / 2 : -kPi / 2;
      a.walk = 2 * hw + 1.0;
    } else {  // along the road, near an edge
      const double off = uniform(rng, 0.5, 2.5);
      a.p0 = {x, uniform(rng, 0, 1) < 0.5 ? hw - off : -hw + off};
      a.yaw = uniform(rng, 0, 1) < 0.5 ? 0.0 : kPi;
      a.walk = 40;
      a.box_min = {0, -hw - 1};
      a.box_max = {len, hw + 1};
    }
    sc.agents.push_back(a);
  }
  if (forced_failure) {  // stands in the middle of the road, and the planner misses it
    Agent a;
    a.id = id++;
    a.kind = "pedestrian";
    a.safety = "PED";
    a.length = a.width = 0.6;
    a.speed = 1.0;
    a.p0 = {62, -hw - 0.5};
    a.yaw = kPi / 2;
    a.walk = 2 * hw + 1.0;
    a.stop_at = hw + 0.5;
    a.stop_for = 100;
    a.surprise = true;
    sc.agents.push_back(a);
  }
  sc.t_max = 60;
  const double s_stop_line = stop_x - 0.3 - 2.25;
  sc.control = [=](double t, const EgoState& e, V2 p, const Scene& s) {
    Command c;
    c.v_target = 5.0;
    if (stop_x - (p.x + 2.25) < 30) c.longitudinal = "Stop", c.s_stop = s_stop_line;
    double d_target = 0;
    for (const Agent& ag : s.agents) {
      if (!ag.present(t) || ag.surprise) continue;
      const V2 q = ag.pos(t);
      const double ahead = q.x - (p.x + 2.25);
      if (ahead < -5 || ahead > 20) continue;
      if (std::abs(ag.yaw) < 0.1 || std::abs(std::abs(ag.yaw) - kPi) < 0.1) {  // walking along: pass wide
        if (std::abs(q.y - d_target) < 2.3) d_target = std::clamp(q.y > 0 ? q.y - 2.3 : q.y + 2.3, -1.6, 1.6);
        if (std::abs(q.y - d_target) < 1.6 && ahead > 0) c.v_target = std::min(c.v_target, ag.speed_at(t));
      } else if (ahead > -1.0 && std::abs(q.y - e.d) < 2.6) {  // crossing in front: let it pass
        c.s_stop = std::min(c.s_stop, e.s + ahead - 2.0);
      }
    }
    c.d_target = d_target;
    return c;
  };
  sc.done = [=](double, const EgoState& e, V2 p, double, const std::vector<EgoState>& h) {
    if (std::abs(e.v) >= 0.05 || h.size() < 11) return false;
    for (std::size_t k = h.size() - 11; k < h.size(); ++k)
      if (std::abs(h[k].v) >= 0.05) return false;
    const double gap = stop_x - (p.x + 2.25);
    return gap >= 0 && gap <= 1.0;
  };
  sc.final_check = [](const EgoState&, V2) -> std::string { return "timeout"; };
  return sc;
}

// ---------------------------------------------------------------- the drive

std::string set_label(const std::string& model, const Command& c, int n_pv, int n_cv, int n_ped) {
  std::string s = "{" + model + ", " + c.lateral + ", " + c.longitudinal;
  auto add = [&](const char* name, int n) {
    if (n == 1) s += std::string(", ") + name;
    if (n > 1) s += std::string(", ") + name + "×" + std::to_string(n);
  };
  add("PV", n_pv);
  add("CV", n_cv);
  add("PED", n_ped);
  return s + "}";
}

bool forced(const std::string& scenario, long long seed) {
  return (scenario == "AL" && seed % 6 == 2) || (scenario == "TI" && seed % 6 == 4) ||
         (scenario == "SD" && seed % 6 == 3);
}

}  // namespace

json make_drive(const std::string& scenario, long long seed) {
  const bool fail = forced(scenario, seed);
  Scene sc = scenario == "AL"   ? make_al(seed, fail)
             : scenario == "OA" ? make_oa(seed)
             : scenario == "TI" ? make_ti(seed, fail)
             : scenario == "SD" ? make_sd(seed, fail)
                                : throw std::invalid_argument("[fixture::make_drive] unknown scenario " + scenario);
  std::mt19937_64 noise(static_cast<unsigned long long>(seed) * 2654435761ULL + 17ULL);

  struct Sample {
    double t;
    EgoState e;
    V2 p;
    double yaw;
    Command c;
  };
  std::vector<Sample> samples;
  std::vector<EgoState> history;
  EgoState e = sc.ego0;
  std::string outcome = "success", reason;
  const int sub = static_cast<int>(std::lround(kFrameDt / kSubDt));
  auto pose = [&](const EgoState& s) {
    const double h = sc.ref.heading(s.s);
    const V2 p = sc.ref.at(s.s) + s.d * V2{-std::sin(h), std::cos(h)};
    const double yaw = h + std::atan2(s.dd, std::max(s.v, 0.3));
    return std::pair{p, yaw};
  };
  for (int k = 0;; ++k) {
    const double t = k * kFrameDt;
    auto [p, yaw] = pose(e);
    const Command c = sc.control(t, e, p, sc);
    samples.push_back({t, e, p, yaw, c});
    history.push_back(e);
    for (const Agent& ag : sc.agents) {
      if (!ag.present(t)) continue;
      if (overlap(p, yaw, kEgoLength, kEgoWidth, ag.pos(t), ag.yaw, ag.length, ag.width)) {
        outcome = "failure";
        reason = "collision:" + ag.block();
      }
    }
    if (!reason.empty()) break;
    if (sc.done && sc.done(t, e, p, yaw, history)) break;
    if (t >= sc.t_max - 1e-9) {
      reason = sc.final_check(e, p);
      if (!reason.empty()) outcome = "failure";
      break;
    }
    for (int i = 0; i < sub; ++i) {  // integrate the scripted motion over one frame
      double v_cmd = c.v_target;
      if (std::isfinite(c.s_stop)) v_cmd = std::min(v_cmd, std::sqrt(std::max(0.0, 2.0 * 2.2 * (c.s_stop - e.s))));
      double a_des = std::clamp(1.5 * (v_cmd - e.v), -6.0, 2.0);
      if (std::isfinite(c.s_stop)) {  // brake for the stop point without running past it
        const double gap = c.s_stop - e.s;
        if (gap <= 0.02) a_des = -6.0;
        else if (const double a_req = e.v * e.v / (2.0 * gap); a_req > 0.8) a_des = std::min(a_des, -1.15 * a_req);
      }
      e.a += std::clamp(a_des - e.a, -15.0 * kSubDt, 15.0 * kSubDt);
      e.v = std::max(0.0, e.v + e.a * kSubDt);
      if (e.v == 0.0) e.a = std::max(e.a, 0.0);
      e.s += e.v * kSubDt;
      const double lat_gain = std::min(1.0, e.v / 3.0);
      const double ddd = lat_gain * (1.0 * (c.d_target - e.d) - 1.9 * e.dd);
      e.dd += ddd * kSubDt;
      e.d += e.dd * kSubDt;
    }
  }

  // Frames: steering from the yaw rate, predictions, primitive sets and made-up solver numbers.
  json frames = json::array();
  std::set<std::string> seen_sets;
  std::string last_set;
  double residual_boost = 1.0, last_delta = 0.0, last_a = 0.0;
  const std::size_t n = samples.size();
  const int horizon_frames = static_cast<int>(std::lround(kHorizon / kFrameDt));
  for (std::size_t k = 0; k < n; ++k) {
    const Sample& s = samples[k];
    const std::size_t k0 = k == 0 ? 0 : k - 1, k1 = std::min(n - 1, k + 1);
    const double yaw_rate = k1 > k0 ? wrap(samples[k1].yaw - samples[k0].yaw) / (static_cast<double>(k1 - k0) * kFrameDt) : 0.0;
    const double delta =
        s.e.v > 0.3 ? std::clamp(std::atan(kWheelbase * yaw_rate / s.e.v), -0.6, 0.6) : last_delta;
    json agents = json::array();
    json predicted = json::object();
    json ego_pred = json::array();
    for (int i = 0; i <= horizon_frames; ++i) {
      const std::size_t j = k + static_cast<std::size_t>(i);
      if (j < n) {
        ego_pred.push_back({samples[j].p.x, samples[j].p.y});
      } else {  // past the end of the log: extrapolate
        const Sample& l = samples[n - 1];
        const double tau = (static_cast<double>(j) - static_cast<double>(n - 1)) * kFrameDt;
        const V2 q = l.p + (l.e.v * tau) * dir(l.yaw);
        ego_pred.push_back({q.x, q.y});
      }
    }
    predicted["ego"] = ego_pred;
    // The considered agents, nearest first, capped as the Aggregator does.
    std::vector<std::pair<double, const Agent*>> near;
    for (const Agent& ag : sc.agents) {
      if (!ag.present(s.t)) continue;
      const V2 q = ag.pos(s.t);
      agents.push_back({{"id", ag.id}, {"x", q.x}, {"y", q.y}, {"yaw", ag.yaw}});
      const double dist = norm(q - s.p);
      if (!ag.safety.empty() && dist < 80) near.emplace_back(dist, &ag);
    }
    std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    int n_pv = 0, n_cv = 0, n_ped = 0;
    for (const auto& [dist, ag] : near) {
      int& count = ag->safety == "PV" ? n_pv : ag->safety == "CV" ? n_cv : n_ped;
      const int cap = ag->safety == "PV" ? 8 : 3;
      if (count >= cap) continue;
      ++count;
      json traj = json::array();
      const V2 q = ag->pos(s.t);
      const double v = ag->speed_at(s.t);
      for (int i = 0; i <= horizon_frames; i += 2) {
        const V2 r = q + (v * i * kFrameDt) * dir(ag->yaw);
        traj.push_back({r.x, r.y});
      }
      predicted[std::to_string(ag->id)] = traj;
    }
    const int nx = 8 + 4 * (n_pv + n_cv + n_ped);
    const std::string model = s.e.v <= 5.05 ? "KBM" : "DBM";
    const std::string label = set_label(model, s.c, n_pv, n_cv, n_ped);
    const bool changed = label != last_set;
    const bool first_time = seen_sets.insert(label).second;
    if (changed) residual_boost = 300.0;
    last_set = label;
    const double jitter = uniform(noise, 0.0, 1.0);
    // A stretch on the minimal-risk fallback in the middle of the drive (the timeline's red band).
    const bool on_fallback = k > n / 2 && k <= n / 2 + 8;
    const double residual = 2e-6 * (1.0 + 4.0 * jitter) * residual_boost * (1.0 + 0.02 * nx);
    residual_boost = std::max(1.0, residual_boost * 0.45);
    const double build_ms = first_time ? 0.12 + 0.006 * nx : (changed ? 0.02 : 0.004) + 0.0002 * nx;
    const double solve_ms = (0.30 + 0.0045 * nx) * (1.0 + 0.15 * jitter) * (changed ? 1.8 : 1.0);
    const double ddelta = k == 0 ? 0.0 : (delta - last_delta) / kFrameDt;
    const double da = k == 0 ? 0.0 : (s.e.a - last_a) / kFrameDt;
    last_delta = delta;
    last_a = s.e.a;
    frames.push_back({{"t", s.t},
                      {"ego", {{"x", s.p.x}, {"y", s.p.y}, {"yaw", s.yaw}, {"v", s.e.v}, {"delta", delta}, {"a", s.e.a}}},
                      {"agents", agents},
                      {"predicted", predicted},
                      {"primitives", label},
                      {"nx", nx},
                      {"ddelta", ddelta},
                      {"da", da},
                      {"residual", residual},
                      {"build_ms", build_ms},
                      {"solve_ms", solve_ms},
                      {"fallback", on_fallback ? 10 : 0},
                      {"fallback_kind", on_fallback ? "brake_in_lane" : ""}});
  }
  sc.map["reference_path"] = pts(sc.ref.p);
  json agents = json::array();
  for (const Agent& ag : sc.agents)
    agents.push_back({{"id", ag.id}, {"kind", ag.kind}, {"length", ag.length}, {"width", ag.width}});
  json drive = {{"scenario", scenario},
                {"seed", seed},
                {"outcome", outcome},
                {"frame_dt", kFrameDt},
                {"map", sc.map},
                {"ego", {{"length", kEgoLength}, {"width", kEgoWidth}}},
                {"agents", agents},
                {"frames", frames}};
  if (!reason.empty()) drive["reason"] = reason;
  return drive;
}

namespace {

struct Stats {
  std::vector<double> v;
  json to_json() {
    std::sort(v.begin(), v.end());
    double sum = 0;
    for (double x : v) sum += x;
    auto q = [&](double p) { return v[static_cast<std::size_t>(std::floor(p * static_cast<double>(v.size() - 1)))]; };
    return {{"mean", sum / static_cast<double>(v.size())}, {"p50", q(0.5)}, {"p99", q(0.99)}, {"max", v.back()}};
  }
};

void write_json(const fs::path& file, const json& j) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("[fixture] cannot write " + file.string());
  out << j.dump(1) << "\n";
}

}  // namespace

void write_fixture_results(const fs::path& dir, const FixtureOptions& options) {
  fs::create_directories(dir / "drives");
  json scenarios = json::object();
  for (const std::string& name : options.scenarios) {
    Stats build, solve, cycle;
    std::map<int, std::vector<std::pair<double, double>>> by_nx;
    std::set<std::string> sets, primitives;
    json failures = json::array(), saved = json::array();
    int successes = 0;
    for (int i = 0; i < options.drives_per_scenario; ++i) {
      const long long seed = options.base_seed + i;
      const json d = make_drive(name, seed);
      if (d["outcome"] == "success") ++successes;
      else failures.push_back({{"seed", seed}, {"reason", d["reason"]}});
      for (const json& f : d["frames"]) {
        const double b = f["build_ms"], s = f["solve_ms"];
        build.v.push_back(b);
        solve.v.push_back(s);
        cycle.v.push_back(b + s);
        by_nx[f["nx"].get<int>()].emplace_back(b, s);
        const std::string label = f["primitives"];
        sets.insert(label);
        // "{DBM, LK, CS, PV×3}" → DBM, LK, CS, PV
        std::string body = label.substr(1, label.size() - 2);
        std::size_t from = 0;
        while (from <= body.size()) {
          std::size_t to = body.find(", ", from);
          if (to == std::string::npos) to = body.size();
          std::string item = body.substr(from, to - from);
          if (const auto x = item.find("×"); x != std::string::npos) item.resize(x);
          primitives.insert(item);
          from = to + 2;
        }
      }
      const std::string rel = "drives/" + name + "_" + std::to_string(seed) + ".json";
      write_json(dir / rel, d);
      saved.push_back(rel);
    }
    json by_state_dim = json::array();
    for (const auto& [nx, v] : by_nx) {
      double bs = 0, bm = 0, ss = 0, sm = 0;
      for (const auto& [b, s] : v) bs += b, ss += s, bm = std::max(bm, b), sm = std::max(sm, s);
      const double c = static_cast<double>(v.size());
      by_state_dim.push_back({{"nx", nx},
                              {"cycles", v.size()},
                              {"build_mean_ms", bs / c},
                              {"build_max_ms", bm},
                              {"solve_mean_ms", ss / c},
                              {"solve_max_ms", sm}});
    }
    const int drives = options.drives_per_scenario;
    scenarios[name] = {{"drives", drives},
                       {"successes", successes},
                       {"success_rate", drives > 0 ? static_cast<double>(successes) / drives : 0.0},
                       {"failures", failures},
                       {"primitives_used", std::vector<std::string>(primitives.begin(), primitives.end())},
                       {"mpc_sets", std::vector<std::string>(sets.begin(), sets.end())},
                       {"build_ms", build.to_json()},
                       {"solve_ms", solve.to_json()},
                       {"cycle_ms", cycle.to_json()},
                       {"work_per_cycle", {{"mean", 2.0 + 0.25 * successes / std::max(1, drives)}, {"p99", 7}, {"max", 12}}},
                       {"by_state_dim", by_state_dim},
                       {"saved_drives", saved}};
  }
  write_json(dir / "summary.json", {{"machine", "fixture (report/test/fixture.cpp): made-up drives, not a simulation"},
                                    {"build", "fixture"},
                                    {"base_seed", options.base_seed},
                                    {"drives_per_scenario", options.drives_per_scenario},
                                    {"scenarios", scenarios}});
}

}  // namespace mpcb::report::fixture

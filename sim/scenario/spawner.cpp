#include "sim/scenario/spawner.hpp"

#include <functional>
#include <numbers>
#include <optional>

#include "sim/scenario/random.hpp"

namespace mpcb::sim {

namespace {

/// Places agents one by one, enforcing the sanity rules.
class Placer {
 public:
  Placer(const Scenario& sc, std::uint64_t seed, World& world, Random& rng)
      : sc_(sc), seed_(seed), world_(world), rng_(rng) {}

  /// Draws with `draw` until the agent is valid; `label` names it in the error.
  void place(const std::string& label, const std::function<Agent(int id)>& draw,
             const std::function<bool(const Agent&)>& extra_rule = nullptr) {
    const int id = static_cast<int>(world_.agents.size()) + 1;
    for (int attempt = 0; attempt < sc_.spawn.max_attempts; ++attempt) {
      Agent a = draw(id);
      if (valid(a) && (!extra_rule || extra_rule(a))) {
        world_.agents.push_back(std::move(a));
        return;
      }
    }
    throw SpawnError("[mpcb::sim::spawn] scenario " + sc_.name + ", seed " + std::to_string(seed_) +
                     ": could not place " + label + " after " +
                     std::to_string(sc_.spawn.max_attempts) +
                     " attempts (the spawn sanity rules reject every draw)");
  }

  /// The ego as a vehicle of lane `lane` on `path` (for the same-lane gap rule).
  void set_ego_lane(int lane, std::shared_ptr<const ReferencePath> path) {
    ego_lane_ = lane;
    ego_path_ = std::move(path);
  }

 private:
  bool valid(const Agent& a) const {
    const Footprint f = a.footprint_at(0.0);
    if (overlaps(world_.ego_footprint(), f)) return false;
    for (const Agent& b : world_.agents) {
      if (overlaps(f, b.footprint_at(0.0))) return false;
    }
    if (a.kind != AgentKind::kVehicle) return true;
    const auto* ma = std::get_if<PathMotion>(&a.motion);
    if (!ma) return true;
    const double gap = sc_.spawn.min_vehicle_gap;
    if (a.lane >= 0 && a.lane == ego_lane_ && ego_path_ == ma->path) {
      const double s_ego = ego_path_->project(Vec2(world_.ego.x, world_.ego.y)).s;
      if (std::abs(ma->s0 - s_ego) - 0.5 * (a.length + world_.ego_params.length) < gap) return false;
    }
    for (const Agent& b : world_.agents) {
      const auto* mb = std::get_if<PathMotion>(&b.motion);
      if (b.kind != AgentKind::kVehicle || !mb || mb->path != ma->path) continue;
      if (std::abs(ma->s0 - mb->s0) - 0.5 * (a.length + b.length) < gap) return false;
    }
    return true;
  }

  const Scenario& sc_;
  std::uint64_t seed_;
  World& world_;
  Random& rng_;
  int ego_lane_ = -1;
  std::shared_ptr<const ReferencePath> ego_path_;
};

PlantState ego_on(const ReferencePath& path, double s, double speed) {
  PlantState e;
  const Vec2 p = path.point(s);
  e.x = p.x();
  e.y = p.y();
  e.yaw = path.yaw(s);
  e.v = speed;
  return e;
}

void spawn_al(const Scenario& sc, World& w, Placer& placer, Random& rng) {
  const AlSettings& x = sc.al();
  const AgentDimensions& dim = sc.agents;
  const ScenarioRoad& road = *w.road;
  const double half_ego = 0.5 * sc.ego_vehicle.length, half_v = 0.5 * dim.vehicle_length;
  w.ego = ego_on(*road.lane_paths[x.ego_lane], x.ego_s, x.ego_speed);
  placer.set_ego_lane(x.ego_lane, road.lane_paths[x.ego_lane]);
  auto vehicle = [&](int id, int lane, double s, double v) {
    Agent a = make_vehicle(id, road.lane_paths[lane], s, v, 0.0, dim.vehicle_length, dim.vehicle_width);
    a.lane = lane;
    return a;
  };
  placer.place("the lead vehicle", [&](int id) {
    const double gap = rng.uniform(x.lead_gap);
    const double v = rng.uniform(x.lead_speed);
    return vehicle(id, x.ego_lane, x.ego_s + half_ego + gap + half_v, v);
  });
  const int n_target = rng.integer(x.target_count);
  for (int k = 0; k < n_target; ++k) {
    placer.place("target-lane vehicle " + std::to_string(k + 1) + " of " + std::to_string(n_target),
                 [&](int id) {
                   const double rear = x.ego_s - half_ego + rng.uniform(x.target_rear_offset);
                   const double v = rng.uniform(x.target_speed);
                   return vehicle(id, x.target_lane, rear + half_v, v);
                 });
  }
  const int n_behind = rng.integer(x.behind_count);
  for (int k = 0; k < n_behind; ++k) {
    placer.place("vehicle behind " + std::to_string(k + 1) + " of " + std::to_string(n_behind),
                 [&](int id) {
                   const double front = x.ego_s - half_ego - rng.uniform(x.behind_gap);
                   const double v = rng.uniform(x.behind_speed);
                   return vehicle(id, x.ego_lane, front - half_v, v);
                 });
  }
}

void spawn_oa(const Scenario& sc, World& w, Placer& placer, Random& rng) {
  const OaSettings& x = sc.oa();
  const AgentDimensions& dim = sc.agents;
  const ScenarioRoad& road = *w.road;
  w.ego = ego_on(*road.lane_paths[x.ego_lane], x.ego_s, x.ego_speed);
  placer.set_ego_lane(x.ego_lane, road.lane_paths[x.ego_lane]);
  std::vector<int> side_lanes;
  for (int i = 0; i < x.lanes; ++i) {
    if (i != x.ego_lane) side_lanes.push_back(i);
  }
  auto lane_y = [&](int lane) { return road.lane_paths[lane]->point(0.0).y(); };

  const int n_obstacles = rng.integer(x.obstacle_count);
  double previous = x.ego_s;
  for (int k = 0; k < n_obstacles; ++k) {
    double placed = 0.0;
    placer.place("obstacle " + std::to_string(k + 1) + " of " + std::to_string(n_obstacles),
                 [&](int id) {
                   placed = previous + rng.uniform(k == 0 ? x.first_obstacle : x.obstacle_spacing);
                   const double dy = rng.uniform(x.obstacle_lateral);
                   Agent a = make_obstacle(id, Vec2(placed, lane_y(x.ego_lane) + dy), 0.0, dim.obstacle_size);
                   a.lane = x.ego_lane;
                   return a;
                 });
    previous = placed;
  }
  if (!side_lanes.empty() && rng.bernoulli(x.extra_probability)) {
    placer.place("the extra side-lane obstacle", [&](int id) {
      const int lane = side_lanes[rng.integer(0, static_cast<int>(side_lanes.size()) - 1)];
      const double s = x.ego_s + rng.uniform(x.extra_distance);
      Agent a = make_obstacle(id, Vec2(s, lane_y(lane)), 0.0, dim.obstacle_size);
      a.lane = lane;
      return a;
    });
  }
  if (side_lanes.empty()) return;
  const int n_parallel = rng.integer(x.parallel_count);
  for (int k = 0; k < n_parallel; ++k) {
    placer.place("parallel vehicle " + std::to_string(k + 1) + " of " + std::to_string(n_parallel),
                 [&](int id) {
                   const int lane = side_lanes[rng.integer(0, static_cast<int>(side_lanes.size()) - 1)];
                   const double s = x.ego_s + rng.uniform(x.parallel_offset);
                   const double v = rng.uniform(x.parallel_speed);
                   Agent a = make_vehicle(id, road.lane_paths[lane], s, v, 0.0, dim.vehicle_length,
                                          dim.vehicle_width);
                   a.lane = lane;
                   return a;
                 });
  }
}

void spawn_ti(const Scenario& sc, World& w, Placer& placer, Random& rng) {
  const TiSettings& x = sc.ti();
  const AgentDimensions& dim = sc.agents;
  const ScenarioRoad& road = *w.road;
  const double half_ego = 0.5 * sc.ego_vehicle.length;
  w.ego = ego_on(*road.ego_path, road.junction_entry_s - x.ego_front_gap - half_ego, x.ego_speed);

  // Crossing vehicles: the front bumper reaches the junction box (s = entry of lanelet 11 on
  // their path) at the drawn arrival time.
  const auto& cross_path = road.lane_paths[0];
  const double cross_entry = cross_path->project(road.map.get(11).centre_line().front()).s;
  std::vector<double> arrivals;
  const int n_cross = rng.integer(x.crossing_count);
  for (int k = 0; k < n_cross; ++k) {
    double arrival = 0.0;
    placer.place(
        "crossing vehicle " + std::to_string(k + 1) + " of " + std::to_string(n_cross),
        [&](int id) {
          const double v = rng.uniform(x.crossing_speed);
          arrival = rng.uniform(x.crossing_arrival);
          Agent a = make_vehicle(id, cross_path, cross_entry - 0.5 * dim.vehicle_length - v * arrival,
                                 v, 0.0, dim.vehicle_length, dim.vehicle_width);
          a.lane = 0;
          return a;
        },
        [&](const Agent&) {
          for (double t : arrivals) {
            if (std::abs(t - arrival) < x.crossing_separation) return false;
          }
          return true;
        });
    arrivals.push_back(arrival);
  }

  // Pedestrians on the crosswalk of the exit arm, from kerb to kerb.
  const double r = dim.pedestrian_radius, h = 0.5 * x.junction_size;
  const double cx = h + x.crosswalk_distance;
  const double kerb = x.lane_width + r;  // centre just off the road edge
  const int n_ped = rng.integer(x.pedestrian_count);
  const std::size_t first_ped = w.agents.size();
  for (int k = 0; k < n_ped; ++k) {
    placer.place("pedestrian " + std::to_string(k + 1) + " of " + std::to_string(n_ped), [&](int id) {
      const bool southward = rng.bernoulli(0.5);
      WalkMotion m;
      m.speed = rng.uniform(x.pedestrian_speed);
      m.start_time = rng.uniform(x.pedestrian_start);
      const double half_width = std::max(0.0, 0.5 * x.crosswalk_width - r);
      m.start = Vec2(cx + rng.uniform(-half_width, half_width), southward ? kerb : -kerb);
      m.direction = Vec2(0.0, southward ? -1.0 : 1.0);
      return make_pedestrian(id, m, r);
    });
  }
  if (n_ped > 0 && rng.bernoulli(x.stop_probability)) {
    Agent& p = w.agents[first_ped + static_cast<std::size_t>(rng.integer(0, n_ped - 1))];
    auto& m = std::get<WalkMotion>(p.motion);
    m.stop_after = kerb;  // the middle of the road, Y = 0
    m.stop_duration = rng.uniform(x.stop_duration);
  }
}

void spawn_sd(const Scenario& sc, World& w, Placer& placer, Random& rng) {
  const SdSettings& x = sc.sd();
  const double r = sc.agents.pedestrian_radius, half = 0.5 * x.road_width;
  w.ego = ego_on(*w.road->ego_path, x.ego_s, x.ego_speed);
  const int n = rng.integer(x.pedestrian_count);
  for (int k = 0; k < n; ++k) {
    placer.place("pedestrian " + std::to_string(k + 1) + " of " + std::to_string(n), [&](int id) {
      WalkMotion m;
      const bool crossing = rng.bernoulli(x.crossing_probability);
      m.speed = rng.uniform(x.pedestrian_speed);
      m.start_time = rng.uniform(x.pedestrian_start);
      const double pos = rng.uniform(x.pedestrian_position);
      if (crossing) {
        const bool from_left = rng.bernoulli(0.5);  // left = north edge
        m.start = Vec2(pos, from_left ? half + r : -half - r);
        m.direction = Vec2(0.0, from_left ? -1.0 : 1.0);
      } else {
        const bool left_edge = rng.bernoulli(0.5);
        const double e = rng.uniform(x.edge_distance);
        const bool forward = rng.bernoulli(0.5);
        m.start = Vec2(pos, left_edge ? half - e : -half + e);
        m.direction = Vec2(forward ? 1.0 : -1.0, 0.0);
      }
      return make_pedestrian(id, m, r);
    });
  }
}

/// Vehicles that brake hard and pedestrians that turn back (scenario key `erratic`), from a
/// random stream of their own: every agent draws the same numbers whether it is chosen or not,
/// so the choice of one does not shift another's.
void make_erratic(const ErraticSettings& e, std::uint64_t seed, World& w) {
  Random rng(seed ^ 0x6a09e667f3bcc908ULL);
  for (Agent& a : w.agents) {
    if (auto* m = std::get_if<PathMotion>(&a.motion)) {
      const bool chosen = rng.bernoulli(e.braking_probability);
      const double start = rng.uniform(e.braking_time), decel = rng.uniform(e.braking_deceleration);
      const double low = std::min(rng.uniform(e.braking_to_speed), m->speed), hold = rng.uniform(e.braking_hold);
      if (!chosen || m->speed <= 0.0) continue;
      const double resume = start + (m->speed - low) / decel + hold;
      m->speed_changes = {{start, decel, low}, {resume, e.resume_acceleration, m->speed}};
    } else if (auto* walk = std::get_if<WalkMotion>(&a.motion)) {
      const bool chosen = rng.bernoulli(e.turn_back_probability);
      const double after = rng.uniform(e.turn_back_after), pause = rng.uniform(e.turn_back_pause);
      if (!chosen || walk->stop_after >= 0.0 || walk->speed <= 0.0) continue;
      walk->stop_after = after;
      walk->stop_duration = pause;
      walk->turn_back = true;
    }
  }
}

}  // namespace

World spawn(const Scenario& sc, std::uint64_t seed, std::shared_ptr<const ScenarioRoad> road) {
  World w;
  w.road = road ? std::move(road) : std::make_shared<const ScenarioRoad>(build_road(sc));
  w.ego_params = sc.ego_vehicle;
  Random rng(seed);
  Placer placer(sc, seed, w, rng);
  switch (sc.kind) {
    case ScenarioKind::kAL: spawn_al(sc, w, placer, rng); break;
    case ScenarioKind::kOA: spawn_oa(sc, w, placer, rng); break;
    case ScenarioKind::kTI: spawn_ti(sc, w, placer, rng); break;
    case ScenarioKind::kSD: spawn_sd(sc, w, placer, rng); break;
  }
  if (sc.erratic.braking_probability > 0.0 || sc.erratic.turn_back_probability > 0.0) {
    make_erratic(sc.erratic, seed, w);
  }
  return w;
}

}  // namespace mpcb::sim

#include "sim/road/scenario_road.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace mpcb::sim {

namespace {

Lanelet straight_lanelet(int id, const Vec2& from, const Vec2& to, double width) {
  const Vec2 t = (to - from).normalized();
  const Vec2 n(-t.y(), t.x());
  Lanelet l;
  l.id = id;
  l.left = {from + 0.5 * width * n, to + 0.5 * width * n};
  l.right = {from - 0.5 * width * n, to - 0.5 * width * n};
  return l;
}

/// Straight multi-lane road along +X.
void straight_road(ScenarioRoad& road, int lanes, double w, double length, int ego_lane) {
  for (int i = 0; i < lanes; ++i) {
    const double y = (0.5 * (lanes - 1) - i) * w;
    Lanelet l = straight_lanelet(i, Vec2(0, y), Vec2(length, y), w);
    if (i > 0) l.left_neighbour = Neighbour{i - 1, true};
    if (i + 1 < lanes) l.right_neighbour = Neighbour{i + 1, true};
    road.map.add(std::move(l));
  }
  road.map.finalise();
  for (int i = 0; i < lanes; ++i) {
    road.lane_paths.push_back(
        std::make_shared<const ReferencePath>(ReferencePath::from_lanelets(road.map, {i})));
    road.lane_offsets.push_back((ego_lane - i) * w);
  }
  road.ego_path = road.lane_paths[ego_lane];
  road.ego_chain = {ego_lane};
}

void intersection(ScenarioRoad& road, const TiSettings& ti) {
  const double w = ti.lane_width, h = 0.5 * ti.junction_size, A = ti.arm_length, r = ti.turn_radius;
  LaneletMap& m = road.map;
  auto opposite = [](Lanelet& a, Lanelet& b) {
    a.right_neighbour = Neighbour{b.id, false};
    b.right_neighbour = Neighbour{a.id, false};
  };
  Lanelet l1 = straight_lanelet(1, Vec2(-0.5 * w, -h - A), Vec2(-0.5 * w, -h), w);
  Lanelet l2 = straight_lanelet(2, Vec2(0.5 * w, -h), Vec2(0.5 * w, -h - A), w);
  Lanelet l3 = straight_lanelet(3, Vec2(0.5 * w, h + A), Vec2(0.5 * w, h), w);
  Lanelet l4 = straight_lanelet(4, Vec2(-0.5 * w, h), Vec2(-0.5 * w, h + A), w);
  Lanelet l5 = straight_lanelet(5, Vec2(h, 0.5 * w), Vec2(h + A, 0.5 * w), w);
  Lanelet l6 = straight_lanelet(6, Vec2(h + A, -0.5 * w), Vec2(h, -0.5 * w), w);
  Lanelet l7 = straight_lanelet(7, Vec2(-h - A, 0.5 * w), Vec2(-h, 0.5 * w), w);
  Lanelet l8 = straight_lanelet(8, Vec2(-h, -0.5 * w), Vec2(-h - A, -0.5 * w), w);
  opposite(l1, l2);
  opposite(l3, l4);
  opposite(l5, l6);
  opposite(l7, l8);
  l1.successors = {10};
  l3.successors = {11};

  // The right turn: tangent to X = −w/2 (heading north) and Y = w/2 (heading east).
  Lanelet turn;
  turn.id = 10;
  turn.successors = {5};
  {
    const Vec2 centre(-0.5 * w + r, 0.5 * w - r);
    auto add = [&](const Vec2& c, double yaw) {
      const Vec2 n(-std::sin(yaw), std::cos(yaw));
      turn.left.push_back(c + 0.5 * w * n);
      turn.right.push_back(c - 0.5 * w * n);
    };
    const double pi = std::numbers::pi;
    add(Vec2(-0.5 * w, -h), 0.5 * pi);
    const Vec2 tangent_in(-0.5 * w, 0.5 * w - r);
    if (tangent_in.y() + h > 1e-9) add(tangent_in, 0.5 * pi);
    const int arc_points = 61;  // every 1.5°
    for (int i = 1; i < arc_points; ++i) {
      const double phi = pi - 0.5 * pi * i / (arc_points - 1);  // angle about the centre
      add(centre + r * Vec2(std::cos(phi), std::sin(phi)), phi - 0.5 * pi);
    }
    if (h - centre.x() > 1e-9) add(Vec2(h, 0.5 * w), 0.0);
  }
  Lanelet through = straight_lanelet(11, Vec2(0.5 * w, h), Vec2(0.5 * w, -h), w);
  through.successors = {2};
  for (Lanelet* l : {&l1, &l2, &l3, &l4, &l5, &l6, &l7, &l8, &turn, &through}) m.add(std::move(*l));
  m.add_area("junction", Polygon{{Vec2(-h, -h), Vec2(h, -h), Vec2(h, h), Vec2(-h, h)}});
  m.finalise();

  road.ego_chain = {1, 10, 5};
  road.ego_path = std::make_shared<const ReferencePath>(ReferencePath::from_lanelets(m, road.ego_chain));
  road.lane_paths.push_back(
      std::make_shared<const ReferencePath>(ReferencePath::from_lanelets(m, {3, 11, 2})));
  road.lane_offsets = {0.0};
}

}  // namespace

std::pair<double, double> ScenarioRoad::lateral_bounds(double s) const {
  std::size_t k = 0;
  while (k + 1 < ego_chain_s.size() && s >= ego_chain_s[k + 1]) ++k;
  const auto [left, right] = map.lateral_extent(ego_chain[k], ego_path->point(s));
  return {-right, left};
}

ScenarioRoad build_road(const Scenario& sc) {
  ScenarioRoad road;
  switch (sc.kind) {
    case ScenarioKind::kAL: {
      const AlSettings& x = sc.al();
      straight_road(road, x.lanes, x.lane_width, x.road_length, x.ego_lane);
      break;
    }
    case ScenarioKind::kOA: {
      const OaSettings& x = sc.oa();
      straight_road(road, x.lanes, x.lane_width, x.road_length, x.ego_lane);
      break;
    }
    case ScenarioKind::kSD: {
      const SdSettings& x = sc.sd();
      straight_road(road, 1, x.road_width, x.road_length, 0);
      road.stop_line_s = x.stop_line;
      break;
    }
    case ScenarioKind::kTI: {
      intersection(road, sc.ti());
      break;
    }
  }
  for (int id : road.ego_chain) {
    road.ego_chain_s.push_back(road.ego_path->project(road.map.get(id).centre_line().front()).s);
  }
  if (sc.kind == ScenarioKind::kTI) {
    road.junction_entry_s = road.ego_chain_s[1];
    road.junction_exit_s = road.ego_chain_s[2];
    const TiSettings& ti = sc.ti();
    const double h = 0.5 * ti.junction_size, w = ti.lane_width;
    const double L = sc.ego_vehicle.length, W = sc.ego_vehicle.width;
    const double pi = std::numbers::pi;
    road.conflict_areas.push_back(make_conflict_area(
        "crossed lane", OrientedBox{Vec2(0.5 * w, 0.0), -0.5 * pi, 2.0 * h, w}, *road.ego_path, L, W));
    road.conflict_areas.push_back(make_conflict_area(
        "crosswalk", OrientedBox{Vec2(h + ti.crosswalk_distance, 0.0), 0.5 * pi, 2.0 * w, ti.crosswalk_width},
        *road.ego_path, L, W));
  }
  road.drivable = DrivableArea(road.map);
  return road;
}

}  // namespace mpcb::sim

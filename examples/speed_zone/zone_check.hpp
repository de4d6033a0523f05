#pragma once
// What a drive did in the scenario's first zone, from its log: the highest speed while the
// ego's footprint overlapped it, and in which cycles the SpeedZone primitive was in the set.
#include <algorithm>
#include <string>
#include <vector>

#include "sim/drive/drive_log.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/road/scenario_road.hpp"

namespace speed_zone {

struct ZoneSpeeds {
  double max_speed_inside = 0.0;
  int cycles_inside = 0;
  std::vector<double> s;        ///< ego arc length per cycle
  std::vector<bool> selected;   ///< SpeedZone in the cycle's set
};

inline ZoneSpeeds zone_speeds(const mpcb::sim::Scenario& scenario, const mpcb::sim::DriveLog& log) {
  ZoneSpeeds out;
  if (scenario.zones.empty()) return out;
  const mpcb::builder::RoadZone& zone = scenario.zones.front();
  const mpcb::sim::ScenarioRoad road = mpcb::sim::build_road(scenario);
  const double front = scenario.ego_vehicle.length / 2, rear = scenario.ego_vehicle.length / 2;
  for (const mpcb::sim::CycleRecord& c : log.cycles) {
    const double s = road.ego_path->project({c.ego.x, c.ego.y}).s;
    out.s.push_back(s);
    out.selected.push_back(c.primitive_set.find("SpeedZone") != std::string::npos);
    if (s + front >= zone.s_begin && s - rear <= zone.s_end) {
      out.max_speed_inside = std::max(out.max_speed_inside, c.ego.v);
      ++out.cycles_inside;
    }
  }
  return out;
}

}  // namespace speed_zone

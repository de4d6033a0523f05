#pragma once
/// What the MPC Builder receives every control cycle from the layers above it (perception and
/// localisation, route planner). Everything is expressed in the Frenet frame of the reference line
/// the route planner chose: s is arc length along it, d the lateral offset (positive to the left),
/// headings are relative to the line's tangent.

#include <string>
#include <vector>

#include "primitives/curvature_profile.hpp"

namespace mpcb::builder {

/// κ(s) of the reference line (primitives/curvature_profile.hpp).
using CurvatureProfile = primitives::CurvatureProfile;

/// Measured ego state; the same quantities as the ego block of the MPC (see primitives/ego_state.hpp).
struct EgoObservation {
  double s = 0.0, d = 0.0, heading = 0.0;  ///< Frenet pose
  double v = 0.0;                          ///< longitudinal speed [m/s]
  double a = 0.0;                          ///< longitudinal acceleration [m/s²]
  double delta = 0.0;                      ///< front steering angle [rad]
  double vy = 0.0;                         ///< lateral velocity in the body frame [m/s]
  double yaw_rate = 0.0;                   ///< [rad/s]
};

enum class AgentKind { kVehicle, kPedestrian, kObstacle };

struct AgentObservation {
  int id = 0;
  AgentKind kind = AgentKind::kVehicle;
  double s = 0.0, d = 0.0;    ///< Frenet position of the centre
  double vs = 0.0, vd = 0.0;  ///< Frenet velocity
  /// [m/s²] the rate of change of its speed (0: steady, or not known). A vehicle's braking is
  /// predicted on to a standstill (PV, docs/primitives.md).
  double acceleration = 0.0;
  double heading = 0.0;       ///< relative to the reference line
  double length = 4.5, width = 1.8;  ///< footprint; a pedestrian has length = width = 2 r
};

/// A stretch of the reference line the ego must not stand in while another road user needs it: the
/// crossed lane of a junction, a crosswalk. The map gives where it lies along the line; the
/// prediction (perception's, not the MPC's) when others occupy the part the ego's footprint sweeps.
struct ConflictZone {
  /// Ego centre positions between which its footprint overlaps the zone (s_enter ≤ s_exit).
  double s_enter = 0.0, s_exit = 0.0;
  struct Occupancy {
    int agent_id = -1;
    double t_from = 0.0, t_to = 0.0;  ///< [s] from now; t_to is the prediction's end if it stays
  };
  std::vector<Occupancy> occupancy;
};

/// A stretch of road with a rule the library itself does not interpret (a speed limit, road
/// works): the map's or perception's, for the user primitives and selection rules that do.
struct RoadZone {
  std::string kind;                      ///< chosen by whoever writes the rule: "speed_limit"
  int id = 0;
  double s_begin = 0.0, s_end = 0.0;     ///< along the reference line, s_begin ≤ s_end [m]
  double d_right = -1e9, d_left = 1e9;   ///< lateral extent, d_right ≤ d_left [m]
  double value = 0.0;                    ///< the zone's number: a speed limit [m/s], …
};

struct Observation {
  double time = 0.0;
  EgoObservation ego;
  std::vector<AgentObservation> agents;
  CurvatureProfile curvature;
  double d_min = -1.75, d_max = 1.75;  ///< lateral bounds of the drivable road around the line
  std::vector<ConflictZone> conflict_zones;  ///< ahead of or under the ego; empty where there are none
  std::vector<RoadZone> zones;               ///< within sensor range; empty where there are none
  /// μ̂, the tyre–road friction under the ego (estimated by the vehicle; the simulator observes
  /// its plant's). When known (> 0) the tyres transmit at most μ̂ g along the road, and the
  /// controller's acceleration limits are cut to it (builder/friction_limits.hpp); 0: unknown,
  /// the configured limits alone.
  double road_friction = 0.0;

  /// The observed agent with this id, or nullptr (ids are unique in a valid observation).
  const AgentObservation* find_agent(int id) const {
    for (const AgentObservation& a : agents) {
      if (a.id == id) return &a;
    }
    return nullptr;
  }
};

/// Checks that every number of an observation is finite, every range ordered (a zone ends after
/// it begins) and agent ids are unique; throws
/// std::invalid_argument naming the field otherwise.
void validate(const Observation& observation);

}  // namespace mpcb::builder

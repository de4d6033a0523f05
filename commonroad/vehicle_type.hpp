#pragma once
/// CommonRoad's vehicle types (vehiclemodels parameters_vehicle{1,2,3}; ../shared/COMMONROAD.md
/// §7 table) and the plant parameters of a CommonRoad drive: the type's footprint centred on the
/// position CommonRoad reports (the KS model's reference point, rear axle + b: the centre of
/// gravity with l_f = a, l_r = b), and limits that do not exceed the type's (steering rate).

#include <string>
#include <vector>

#include "sim/drive/plant.hpp"

namespace mpcb::commonroad {

struct VehicleType {
  int id = 2;
  std::string name = "BMW_320i";
  double length = 4.508, width = 1.610;
  double a = 1.156, b = 1.423;     ///< CG to front / rear axle [m]
  double delta_max = 1.066;        ///< [rad]
  double delta_rate_max = 0.4;     ///< [rad/s]
  double a_max = 11.5;             ///< [m/s²]
  double v_switch = 7.319;         ///< [m/s]
  double v_min = -13.6, v_max = 50.8;
  double wheelbase() const { return a + b; }
};

/// Types 1–3; throws std::invalid_argument for another id.
VehicleType vehicle_type(int id);

/// Our plant with the type's geometry and limits (the rest: the project's car).
sim::VehicleParams plant_params(const VehicleType& type);

/// The configuration values (`--set` form, sim/batch/configuration.hpp) of CommonRoad runs: the
/// MPC's prediction model gets the type's geometry and steering-rate limit (vehicle.length,
/// width, wheelbase, l_f, l_r, overhangs with the CG centred in the footprint,
/// limits.ddelta_max), and CV's speed cost weight is 0.05 instead of 0.5: in recorded urban
/// traffic oncoming vehicles in their own lanes are CVs within the cost's 20 m nearly all the
/// time, and at 0.5 the ego crawls; and the plan check is off (builder.plan_check.enabled=false):
/// its minimal-risk stop, in front of recorded followers that cannot react, is rear-ended
/// (docs/commonroad.md, "Configuration", has the measurements).
std::vector<std::string> configuration_assignments(const VehicleType& type);

}  // namespace mpcb::commonroad

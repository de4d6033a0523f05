#include "commonroad/vehicle_type.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace mpcb::commonroad {

VehicleType vehicle_type(int id) {
  VehicleType t;
  switch (id) {
    case 1:
      t = {1, "FORD_ESCORT", 4.298, 1.674, 0.8842, 1.5087, 0.910, 0.4, 11.5, 4.755, -13.9, 45.8};
      break;
    case 2:
      break;  // the defaults: BMW 320i
    case 3:
      t = {3, "VW_VANAGON", 4.569, 1.844, 1.1507, 1.3207, 1.023, 0.4, 11.5, 7.824, -11.2, 41.7};
      break;
    default:
      throw std::invalid_argument("CommonRoad vehicle type " + std::to_string(id) + " is not one of 1, 2, 3");
  }
  return t;
}

sim::VehicleParams plant_params(const VehicleType& t) {
  sim::VehicleParams p;
  p.length = t.length;
  p.width = t.width;
  p.lf = t.a;
  p.lr = t.b;
  p.delta_max = std::min(p.delta_max, t.delta_max);
  p.delta_rate_max = std::min(p.delta_rate_max, t.delta_rate_max);
  p.a_max = std::min(p.a_max, t.a_max);
  p.a_min = std::max(p.a_min, -t.a_max);
  return p;
}

std::vector<std::string> configuration_assignments(const VehicleType& t) {
  auto num = [](double v) {
    std::ostringstream s;
    s << std::setprecision(17) << v;
    return s.str();
  };
  const double overhang_f = 0.5 * t.length - t.a, overhang_r = 0.5 * t.length - t.b;
  return {"vehicle.length=" + num(t.length), "vehicle.width=" + num(t.width), "vehicle.wheelbase=" + num(t.a + t.b),
          "vehicle.l_f=" + num(t.a), "vehicle.l_r=" + num(t.b), "vehicle.front_overhang=" + num(overhang_f),
          "vehicle.rear_overhang=" + num(overhang_r), "limits.ddelta_max=" + num(t.delta_rate_max),
          "primitives.cv.speed_cost.q=0.05", "builder.plan_check.enabled=false"};
}

}  // namespace mpcb::commonroad

#pragma once
/// A simple controller for closing the loop in tests (not the MPC): pure pursuit on the Frenet
/// frame with curvature feed-forward for steering, and a P speed controller with ACC and stop
/// modes. It returns rates (δ̇, ȧ), as the MPC Builder does.

#include <algorithm>
#include <cmath>

#include "sim/drive/controller.hpp"
#include "sim/drive/plant.hpp"

namespace mpcb::sim::testing {

class SimpleController : public Controller {
 public:
  explicit SimpleController(const VehicleParams& p, double period = 0.01) : p_(p), period_(period) {}

  /// Ignore the task's speed and lead and drive at this speed instead (to provoke collisions).
  void force_speed(double v) { forced_speed_ = v; }
  int cycles() const { return cycles_; }

  void reset() override { cycles_ = 0; }

  ControlOutput step(const builder::Observation& obs, const builder::TaskCommand& task) override {
    ++cycles_;
    const auto& e = obs.ego;
    const double L = p_.wheelbase();
    // Steering: pure pursuit towards (s + L_d, d_ref), plus the path's curvature.
    const double ld = std::max(5.0, 0.8 * e.v);
    const double kappa = obs.curvature.kappa_at(e.s + 0.5 * ld);
    const double alpha = std::atan2(task.d_ref - e.d, ld) - e.heading;
    const double delta_des = std::atan(L * kappa) + std::atan(2.0 * L * std::sin(alpha) / ld);
    // Speed.
    double a_des = 1.0 * (task.v_ref - e.v);
    if (forced_speed_ >= 0.0) {
      a_des = 2.0 * (forced_speed_ - e.v);
    } else if (task.longitudinal == builder::LongitudinalTask::kAdaptiveCruise) {
      for (const auto& o : obs.agents) {
        if (o.id != task.lead_id) continue;
        const double gap = o.s - e.s - 0.5 * (p_.length + o.length);
        a_des = std::min(a_des, 0.25 * (gap - task.gap) + 0.8 * (o.vs - e.v));
      }
    } else if (task.longitudinal == builder::LongitudinalTask::kStop) {
      const double dist = task.s_stop - 0.4 - (e.s + 0.5 * p_.length);  // aim 0.4 m before the line
      const double v_target = std::sqrt(2.0 * 1.0 * std::max(dist, 0.0));
      a_des = std::min(a_des, 2.0 * (v_target - e.v) - (dist > 0.0 ? e.v * e.v / (2.0 * dist + 1e-3) : 3.0));
      if (e.v < 0.05 && dist < 0.3) a_des = -1.0;  // hold the brake
    }
    a_des = std::clamp(a_des, p_.a_min, p_.a_max);
    ControlOutput out;
    out.ddelta = std::clamp((delta_des - e.delta) / period_, -p_.delta_rate_max, p_.delta_rate_max);
    out.da = std::clamp((a_des - e.a) / period_, -p_.jerk_max, p_.jerk_max);
    out.primitive_set = "{simple}";
    out.state_dimension = 8;
    out.predictions = {{"ego", {e.s, e.s + e.v}, {e.d, e.d}}};
    out.prediction_dt = 1.0;
    return out;
  }

 private:
  VehicleParams p_;
  double period_;
  double forced_speed_ = -1.0;
  int cycles_ = 0;
};

}  // namespace mpcb::sim::testing

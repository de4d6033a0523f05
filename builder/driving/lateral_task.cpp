#include "builder/driving/lateral_task.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "builder/driving/detail/library_type.hpp"
#include "builder/driving/detail/reference_line.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::builder::driving {

namespace {

class LateralBinding final : public PrimitiveBinding {
 public:
  LateralBinding(const ocp::Problem& p, int member, double road_margin, double q_y_pass)
      : curvature_(p, member),
        road_margin_(road_margin),
        q_y_pass_(q_y_pass),
        y_min_(parameter_index(p, member, "y_min")),
        y_max_(parameter_index(p, member, "y_max")),
        y_ref_(find_parameter_index(p, member, "y_ref")),
        q_y_(find_parameter_index(p, member, "q_y")),
        x_o_(find_parameter_index(p, member, "x_o")),
        y_o_(find_parameter_index(p, member, "y_o")) {}

  void write_parameters(const CycleInputs& in, std::span<double> q) const override {
    const Observation& obs = in.observation;
    curvature_.write(obs, q);
    // y_min / y_max are the road edges less road_margin: the lateral rows bound the footprint's
    // corners (primitives/lateral.cpp), which at θ = 0 keeps the centre half a width inside them.
    q[static_cast<std::size_t>(y_min_)] = obs.d_min + road_margin_;
    q[static_cast<std::size_t>(y_max_)] = obs.d_max - road_margin_;
    if (y_ref_ >= 0) q[static_cast<std::size_t>(y_ref_)] = in.task.d_ref;
    if (const AgentObservation* a = x_o_ >= 0 ? obs.find_agent(in.task.avoid_id) : nullptr) {
      q[static_cast<std::size_t>(x_o_)] = a->s;
      if (y_o_ >= 0) q[static_cast<std::size_t>(y_o_)] = a->d;
    }
    if (x_o_ >= 0 && y_ref_ >= 0 && q_y_ >= 0) {
      // Avoid: towards the passing side's lane centre once one is chosen, else no reference.
      const bool side = std::isfinite(in.task.pass_d);
      q[static_cast<std::size_t>(q_y_)] = side ? q_y_pass_ : 0.0;
      if (side) q[static_cast<std::size_t>(y_ref_)] = in.task.pass_d;
    }
  }

 private:
  CurvatureWriter curvature_;
  double road_margin_, q_y_pass_;
  int y_min_, y_max_, y_ref_, q_y_, x_o_, y_o_;
};

}  // namespace

void register_lateral_types(PrimitivePool& pool, const primitives::Config& config) {
  namespace p = primitives;
  const double margin = config.limits.road_margin, q_y_pass = config.avoid.q_y_pass;
  const auto bind = [margin, q_y_pass](const ocp::Problem& q, int member) {
    return std::make_unique<LateralBinding>(q, member, margin, q_y_pass);
  };
  pool.add(std::make_shared<LibraryType>(
      p::kLk, Role::kLateral, [config](const PrimitiveRequest&) { return p::make_lk(config, 0.0); }, bind));
  pool.add(std::make_shared<LibraryType>(
      p::kAvoid, Role::kLateral, [config](const PrimitiveRequest&) { return p::make_avoid(config, 0.0, 0.0); }, bind));
  pool.add(std::make_shared<LibraryType>(
      p::kLc, Role::kLateral,
      [config](const PrimitiveRequest& r) {
        return p::make_lc(config, 0.0, r.reads_block.empty() ? std::nullopt : std::optional<std::string>(r.reads_block));
      },
      bind));
}

void LateralTaskRule::select(const Observation& obs, const TaskCommand& task, PrimitiveSet& set) {
  const char* type = primitives::kLk;
  std::string target_block;
  switch (task.lateral) {
    case LateralTask::kLaneKeep:
      merged_ = false;
      break;
    case LateralTask::kAvoid: {
      merged_ = false;
      type = primitives::kAvoid;
      if (!obs.find_agent(task.avoid_id)) throw selection_error("the task avoids obstacle " + std::to_string(task.avoid_id) + ", which is not observed");
      break;
    }
    case LateralTask::kLaneChange: {
      type = primitives::kLc;
      // LC keeps its distance to the nearest considered vehicle in the target lane, if any;
      // once the ego has merged, to the nearest one ahead of it (the PV circles alone would let
      // it close up to ≈ 1.3 m behind a slower car).
      if (merged_ && merged_d_ref_ != task.d_ref) merged_ = false;
      if (!merged_ && std::abs(obs.ego.d - task.d_ref) <= merged_offset_) {
        merged_ = true;
        merged_d_ref_ = task.d_ref;
      }
      const PrimitiveRequest* target = nullptr;
      double best = 1e300;
      for (const PrimitiveRequest& r : set.requests) {
        if (r.type != primitives::kPv || r.agent < 0) continue;
        const AgentObservation& a = obs.agents[static_cast<std::size_t>(r.agent)];
        if (merged_ && a.s <= obs.ego.s) continue;
        const double dist = std::abs(a.s - obs.ego.s);
        if (std::abs(a.d - task.d_ref) < 1.0 && dist < best) {
          best = dist;
          target = &r;
        }
      }
      if (target) target_block = target->block;
      break;
    }
  }
  set.requests.emplace_back();
  set.requests.back().type = type;
  set.requests.back().reads_block = std::move(target_block);
}

}  // namespace mpcb::builder::driving

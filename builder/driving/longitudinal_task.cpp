#include "builder/driving/longitudinal_task.hpp"

#include <stdexcept>

#include "builder/driving/detail/library_type.hpp"
#include "builder/friction_limits.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::builder::driving {

namespace {

/// Parameter `name` of the member, written from the task every cycle (or −1: none); the
/// acceleration bounds from the limits and the observed road friction.
class LongitudinalBinding final : public PrimitiveBinding {
 public:
  LongitudinalBinding(const ocp::Problem& p, int member, const primitives::LimitsConfig& limits)
      : limits_(limits),
        v_ref_(find_parameter_index(p, member, "v_ref")),
        d_acc_(find_parameter_index(p, member, "d_acc")),
        lead_length_(find_parameter_index(p, member, "lead_length")),
        x_stop_(find_parameter_index(p, member, "x_stop")),
        a_min_(find_parameter_index(p, member, "a_min")),
        a_max_(find_parameter_index(p, member, "a_max")),
        grip_(find_parameter_index(p, member, "grip")) {}

  void write_parameters(const CycleInputs& in, std::span<double> q) const override {
    const auto [a_min, a_max] = acceleration_limits(limits_, in.observation);
    if (a_min_ >= 0) q[static_cast<std::size_t>(a_min_)] = a_min;
    if (a_max_ >= 0) q[static_cast<std::size_t>(a_max_)] = a_max;
    if (grip_ >= 0) q[static_cast<std::size_t>(grip_)] = limits_.grip_use * road_grip(in.observation, 1.0);
    if (v_ref_ >= 0) q[static_cast<std::size_t>(v_ref_)] = in.task.v_ref;
    if (d_acc_ >= 0) q[static_cast<std::size_t>(d_acc_)] = in.task.gap;
    if (x_stop_ >= 0) q[static_cast<std::size_t>(x_stop_)] = in.task.s_stop;
    if (const AgentObservation* lead = lead_length_ >= 0 ? in.observation.find_agent(in.task.lead_id) : nullptr) {
      q[static_cast<std::size_t>(lead_length_)] = lead->length;
    }
  }

 private:
  primitives::LimitsConfig limits_;
  int v_ref_, d_acc_, lead_length_, x_stop_, a_min_, a_max_, grip_;
};

/// The slot number of an agent block "pv/3" → 3.
int slot_of(const std::string& block, const char* kind) {
  const std::string prefix = std::string(kind) + "/";
  if (block.rfind(prefix, 0) != 0) {
    throw std::invalid_argument("[mpcb::builder] block '" + block + "' is not a '" + prefix + "…' block");
  }
  return std::stoi(block.substr(prefix.size()));
}

}  // namespace

void register_longitudinal_types(PrimitivePool& pool, const primitives::Config& config) {
  namespace p = primitives;
  const auto bind = [limits = config.limits](const ocp::Problem& q, int member) {
    return std::make_unique<LongitudinalBinding>(q, member, limits);
  };
  pool.add(std::make_shared<LibraryType>(
      p::kCs, Role::kLongitudinal, [config](const PrimitiveRequest&) { return p::make_cs(config, 0.0); }, bind));
  pool.add(std::make_shared<LibraryType>(
      p::kAcc, Role::kLongitudinal,
      [config](const PrimitiveRequest& r) { return p::make_acc(config, slot_of(r.reads_block, p::kPvBlock)); }, bind));
  pool.add(std::make_shared<LibraryType>(
      p::kStop, Role::kLongitudinal, [config](const PrimitiveRequest&) { return p::make_stop(config, 0.0); }, bind));
}

void LongitudinalTaskRule::select(const Observation& obs, const TaskCommand& task, PrimitiveSet& set) {
  const char* type = primitives::kCs;
  std::string lead_block;
  switch (task.longitudinal) {
    case LongitudinalTask::kConstantSpeed: break;
    case LongitudinalTask::kStop: type = primitives::kStop; break;
    case LongitudinalTask::kAdaptiveCruise: {
      type = primitives::kAcc;
      const AgentObservation* lead = obs.find_agent(task.lead_id);
      if (!lead) throw selection_error("the task follows lead vehicle " + std::to_string(task.lead_id) + ", which is not observed");
      if (lead->kind != AgentKind::kVehicle) {
        throw selection_error("the task follows agent " + std::to_string(task.lead_id) + ", which is not a vehicle");
      }
      const PrimitiveRequest* r = set.find_track(task.lead_id);
      if (!r || r->block.empty()) {
        throw selection_error("the task follows lead vehicle " + std::to_string(task.lead_id) +
                    ", which no rule before the longitudinal task gave a block");
      }
      lead_block = r->block;
      break;
    }
  }
  set.requests.emplace_back();
  set.requests.back().type = type;
  set.requests.back().reads_block = std::move(lead_block);
}

}  // namespace mpcb::builder::driving

#include "builder/driving/agent_safety.hpp"

#include <algorithm>
#include <cmath>

#include "builder/driving/detail/library_type.hpp"
#include "builder/driving/detail/reference_line.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::builder::driving {

namespace {

/// The index in obs.agents of the agent with this id, or −1.
int agent_index(const Observation& obs, int id) {
  const AgentObservation* a = obs.find_agent(id);
  return a ? static_cast<int>(a - obs.agents.data()) : -1;
}

enum class AgentModel { kParallel, kCrossing, kPedestrian };

class AgentBinding final : public PrimitiveBinding {
 public:
  AgentBinding(const ocp::Problem& p, int member, AgentModel model)
      : curvature_(CurvatureWriter::find(p, member)),
        model_(model),
        block_(block_offset(p, member)),
        heading_(find_parameter_index(p, member, "heading")),
        length_(find_parameter_index(p, member, "length")),
        width_(find_parameter_index(p, member, "width")),
        radius_(find_parameter_index(p, member, "radius")),
        braking_(find_parameter_index(p, member, "braking")) {}

  void write_parameters(const CycleInputs& in, std::span<double> q) const override {
    const AgentObservation& a = agent(in);
    if (curvature_) curvature_->write(in.observation, q);  // CV: the path turns under it
    if (heading_ >= 0) q[static_cast<std::size_t>(heading_)] = a.heading;
    if (length_ >= 0) q[static_cast<std::size_t>(length_)] = a.length;
    if (width_ >= 0) q[static_cast<std::size_t>(width_)] = a.width;
    if (radius_ >= 0) q[static_cast<std::size_t>(radius_)] = 0.5 * a.width;
    // PV: braking harder than a steady drive's wobble goes on to a standstill; speeding up is
    // not predicted on (it does not last, and a faster lead only opens the gap).
    if (braking_ >= 0) q[static_cast<std::size_t>(braking_)] = a.acceleration < kBrakingFrom ? a.acceleration : 0.0;
  }

  void write_initial_state(const CycleInputs& in, std::span<double> x0) const override {
    const AgentObservation& a = agent(in);
    double* x = x0.data() + block_;
    if (model_ == AgentModel::kCrossing) {
      // Heading and world speed: (1 − κ d) vs is the speed along the tangent.
      namespace cv = primitives::crossing;
      const double along = (1.0 - in.observation.curvature.kappa_at(a.s) * a.d) * a.vs;
      x[cv::kX] = a.s;
      x[cv::kY] = a.d;
      x[cv::kHeading] = a.heading;
      x[cv::kSpeed] = std::hypot(along, a.vd);
    } else {
      namespace ag = primitives::agent;
      x[ag::kX] = a.s;
      x[ag::kY] = a.d;
      x[ag::kVx] = a.vs;
      x[ag::kVy] = a.vd;
    }
  }

 private:
  static const AgentObservation& agent(const CycleInputs& in) {
    return in.observation.agents.at(static_cast<std::size_t>(in.request.agent));
  }
  std::optional<CurvatureWriter> curvature_;
  AgentModel model_;
  static constexpr double kBrakingFrom = -0.5;  // [m/s²]
  int block_, heading_, length_, width_, radius_, braking_;
};

/// One agent type: primitive `make(config, slot)` (its block is the slot's), bound as `model`.
void add_agent_type(PrimitivePool& pool, const char* name, AgentModel model,
                    ocp::Primitive (*make)(const primitives::Config&, int), const primitives::Config& config) {
  pool.add(std::make_shared<LibraryType>(
      name, Role::kSafety, [make, config](const PrimitiveRequest& r) { return make(config, r.slot); },
      [model](const ocp::Problem& p, int member) { return std::make_unique<AgentBinding>(p, member, model); }));
}

}  // namespace

void register_agent_types(PrimitivePool& pool, const primitives::Config& config) {
  namespace p = primitives;
  add_agent_type(pool, p::kPv, AgentModel::kParallel, &p::make_pv, config);
  add_agent_type(pool, p::kCv, AgentModel::kCrossing, &p::make_cv, config);
  add_agent_type(pool, p::kPed, AgentModel::kPedestrian, &p::make_ped, config);
}

void AgentSafetyRule::select(const Observation& obs, const TaskCommand& task, PrimitiveSet& set) {
  const int lead = task.longitudinal == LongitudinalTask::kAdaptiveCruise ? agent_index(obs, task.lead_id) : -1;
  const int avoided = task.lateral == LateralTask::kAvoid ? agent_index(obs, task.avoid_id) : -1;
  candidates_.clear();
  for (std::size_t i = 0; i < obs.agents.size(); ++i) {
    const AgentObservation& a = obs.agents[i];
    if (static_cast<int>(i) == avoided) continue;  // the Avoid primitive handles it
    const double dist = std::hypot(a.s - obs.ego.s, a.d - obs.ego.d);
    if (static_cast<int>(i) == lead) {
      candidates_.emplace_back(-1.0, static_cast<int>(i));  // first, whatever its distance
    } else if (dist <= settings_.consider_distance) {
      candidates_.emplace_back(dist, static_cast<int>(i));
    }
  }
  std::sort(candidates_.begin(), candidates_.end());

  auto model_of = [&](int index) {
    const AgentObservation& a = obs.agents[static_cast<std::size_t>(index)];
    if (index == lead) return AgentModel::kParallel;
    if (a.kind == AgentKind::kPedestrian) return AgentModel::kPedestrian;
    if (a.kind == AgentKind::kVehicle && std::cos(a.heading) < std::cos(settings_.crossing_heading)) {
      return AgentModel::kCrossing;
    }
    return AgentModel::kParallel;
  };
  // Slots per kind, nearest first, up to the caps; then the requests kind by kind.
  int counts[3] = {0, 0, 0};
  const int caps[3] = {settings_.max_parallel, settings_.max_crossing, settings_.max_pedestrians};
  kinds_.clear();
  for (const auto& [dist, index] : candidates_) {
    const int k = static_cast<int>(model_of(index));
    const bool fits = counts[k] < caps[k] || index == lead;
    kinds_.push_back(fits ? k : -1);
    if (fits) ++counts[k];
  }
  static const char* const kTypes[3] = {primitives::kPv, primitives::kCv, primitives::kPed};
  static const char* const kBlocks[3] = {primitives::kPvBlock, primitives::kCvBlock, primitives::kPedBlock};
  for (int k = 0; k < 3; ++k) {
    int slot = 0;
    for (std::size_t c = 0; c < candidates_.size(); ++c) {
      if (kinds_[c] != k) continue;
      const int index = candidates_[c].second;
      set.requests.emplace_back();
      PrimitiveRequest& r = set.requests.back();
      r.type = kTypes[k];
      r.slot = slot;
      r.block = kBlocks[k];
      r.block += '/';
      r.block += std::to_string(slot);
      r.agent = index;
      r.track_id = obs.agents[static_cast<std::size_t>(index)].id;
      ++slot;
    }
  }
}

}  // namespace mpcb::builder::driving

#include "builder/driving/agent_safety.hpp"

#include <algorithm>
#include <cmath>

#include "builder/driving/detail/reference_line.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::builder::driving {

namespace {

int find_agent(const Observation& obs, int id) {
  for (std::size_t i = 0; i < obs.agents.size(); ++i) {
    if (obs.agents[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

enum class AgentModel { kParallel, kCrossing, kPedestrian };

class AgentBinding final : public PrimitiveBinding {
 public:
  AgentBinding(const ocp::Problem& p, int member, const std::string& block, AgentModel model)
      : curvature_(CurvatureWriter::find(p, member)),
        model_(model),
        block_(block_offset(p, member, block)),
        heading_(find_parameter_index(p, member, "heading")),
        length_(find_parameter_index(p, member, "length")),
        width_(find_parameter_index(p, member, "width")),
        radius_(find_parameter_index(p, member, "radius")) {}

  void write_parameters(const CycleInputs& in, std::span<double> q) const override {
    const AgentObservation& a = agent(in);
    if (curvature_) curvature_->write(in.observation, q);  // CV: the path turns under it
    if (heading_ >= 0) q[static_cast<std::size_t>(heading_)] = a.heading;
    if (length_ >= 0) q[static_cast<std::size_t>(length_)] = a.length;
    if (width_ >= 0) q[static_cast<std::size_t>(width_)] = a.width;
    if (radius_ >= 0) q[static_cast<std::size_t>(radius_)] = 0.5 * a.width;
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
  int block_, heading_, length_, width_, radius_;
};

class AgentType final : public PrimitiveType {
 public:
  using Maker = ocp::Primitive (*)(const primitives::Config&, int);
  AgentType(const char* name, const char* block_kind, AgentModel model, Maker maker,
            const primitives::Config& config)
      : PrimitiveType(name, Role::kSafety), block_kind_(block_kind), model_(model),
        maker_(maker), config_(config) {}
  ocp::Primitive make(const PrimitiveRequest& r) const override { return maker_(config_, r.slot); }
  std::unique_ptr<PrimitiveBinding> bind(const ocp::Problem& p, int member) const override {
    // The slot is the instance's: "PV(3)" brings "pv/3".
    const std::string& instance = p.members()[static_cast<std::size_t>(member)].name;
    const std::string slot = instance.substr(name().size() + 1, instance.size() - name().size() - 2);
    return std::make_unique<AgentBinding>(p, member, std::string(block_kind_) + "/" + slot, model_);
  }

 private:
  const char* block_kind_;
  AgentModel model_;
  Maker maker_;
  primitives::Config config_;
};

}  // namespace

void register_agent_types(PrimitivePool& pool, const primitives::Config& config) {
  namespace p = primitives;
  pool.add(std::make_shared<AgentType>(p::kPv, p::kPvBlock, AgentModel::kParallel, &p::make_pv, config));
  pool.add(std::make_shared<AgentType>(p::kCv, p::kCvBlock, AgentModel::kCrossing, &p::make_cv, config));
  pool.add(std::make_shared<AgentType>(p::kPed, p::kPedBlock, AgentModel::kPedestrian, &p::make_ped, config));
}

void AgentSafetyRule::select(const Observation& obs, const TaskCommand& task, PrimitiveSet& set) {
  const int lead = task.longitudinal == LongitudinalTask::kAdaptiveCruise ? find_agent(obs, task.lead_id) : -1;
  const int avoided = task.lateral == LateralTask::kAvoid ? find_agent(obs, task.avoid_id) : -1;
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

#include "speed_zone.hpp"

#include <algorithm>

#include "primitives/ego_state.hpp"

namespace speed_zone {

namespace {

using namespace mpcb;
using builder::CycleInputs;
using builder::PrimitiveRequest;

constexpr const char* kType = "SpeedZone";
/// The gate is σ(3) = 0.95 at the zone's edges: the ramp lies outside the zone.
constexpr double kEdgeShift = 3.0;

/// σ(z) written once for double and the AD types (tanh has no overflow).
template <class T>
T sigma(const T& z) {
  using std::tanh;
  return 0.5 * (1.0 + tanh(0.5 * z));
}

class SpeedZoneBinding final : public builder::PrimitiveBinding {
 public:
  SpeedZoneBinding(const ocp::Problem& p, int member)
      : s_begin_(builder::parameter_index(p, member, "s_begin")),
        s_end_(builder::parameter_index(p, member, "s_end")),
        v_max_(builder::parameter_index(p, member, "v_max")) {}

  void write_parameters(const CycleInputs& in, std::span<double> q) const override {
    const builder::RoadZone& z = in.observation.zones.at(static_cast<std::size_t>(in.request.zone));
    q[static_cast<std::size_t>(s_begin_)] = z.s_begin;
    q[static_cast<std::size_t>(s_end_)] = z.s_end;
    q[static_cast<std::size_t>(v_max_)] = z.value;
  }

 private:
  int s_begin_, s_end_, v_max_;
};

class SpeedZoneType final : public builder::PrimitiveType {
 public:
  SpeedZoneType(const Settings& settings, double cg_to_front, double cg_to_rear)
      : PrimitiveType(kType, builder::Role::kUser),
        settings_(settings),
        front_(cg_to_front),
        rear_(cg_to_rear) {}

  ocp::Primitive make(const PrimitiveRequest& request) const override {
    ocp::Primitive p(request.instance_name());
    const int ib = p.add_parameter("s_begin", 0.0);
    const int ie = p.add_parameter("s_end", 0.0);
    const int iv = p.add_parameter("v_max", 0.0);
    const double front = front_, rear = rear_, width = settings_.edge_width;
    namespace ego = primitives::ego;
    p.add_inequality("speed_limit", ocp::make_function<2, 1>([=](const auto* a, const double* q, auto* y) {
                       const auto& s = a[0];
                       const auto inside = sigma((s + front - q[ib]) / width + kEdgeShift) *
                                           sigma((q[ie] - (s - rear)) / width + kEdgeShift);
                       y[0] = inside * (a[1] - q[iv]);
                     }),
                     {ego::var(ego::kX), ego::var(ego::kV)});
    return p;
  }
  std::unique_ptr<builder::PrimitiveBinding> bind(const ocp::Problem& p, int member) const override {
    return std::make_unique<SpeedZoneBinding>(p, member);
  }

 private:
  Settings settings_;
  double front_, rear_;
};

class SpeedZoneRule final : public builder::SelectionRule {
 public:
  SpeedZoneRule(const Settings& settings, double cg_to_front, double cg_to_rear)
      : settings_(settings), front_(cg_to_front), rear_(cg_to_rear) {}
  std::string name() const override { return "speed zones"; }
  void select(const builder::Observation& obs, const builder::TaskCommand&, builder::PrimitiveSet& set) override {
    const std::vector<int> zones = selected_zones(obs, settings_, front_, rear_);
    for (std::size_t k = 0; k < zones.size(); ++k) {
      set.requests.emplace_back();
      PrimitiveRequest& r = set.requests.back();
      r.type = kType;
      r.slot = static_cast<int>(k);
      r.zone = zones[k];
    }
  }

 private:
  Settings settings_;
  double front_, rear_;
};

}  // namespace

std::vector<int> selected_zones(const builder::Observation& obs, const Settings& settings,
                                double cg_to_front, double cg_to_rear) {
  std::vector<int> picked;
  for (std::size_t i = 0; i < obs.zones.size(); ++i) {
    const builder::RoadZone& z = obs.zones[i];
    const bool ahead_enough = z.s_begin - (obs.ego.s + cg_to_front) <= settings.lookahead;
    const bool not_passed = z.s_end >= obs.ego.s - cg_to_rear;
    if (z.kind == settings.kind && ahead_enough && not_passed) picked.push_back(static_cast<int>(i));
  }
  std::stable_sort(picked.begin(), picked.end(), [&](int a, int b) {
    return obs.zones[static_cast<std::size_t>(a)].s_begin < obs.zones[static_cast<std::size_t>(b)].s_begin;
  });
  if (static_cast<int>(picked.size()) > settings.max_zones) picked.resize(static_cast<std::size_t>(settings.max_zones));
  return picked;
}

void register_speed_zone(builder::MpcBuilder& b, const Settings& settings) {
  const auto& vehicle = b.settings().primitives.vehicle;
  b.pool().add(std::make_shared<SpeedZoneType>(settings, vehicle.cg_to_front(), vehicle.cg_to_rear()));
  b.aggregator().add_rule(std::make_unique<SpeedZoneRule>(settings, vehicle.cg_to_front(), vehicle.cg_to_rear()));
}

}  // namespace speed_zone

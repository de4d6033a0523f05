#include "builder/driving/ego_model.hpp"

#include "builder/driving/detail/library_type.hpp"
#include "builder/driving/detail/reference_line.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::builder::driving {

namespace {

class EgoModelBinding final : public PrimitiveBinding {
 public:
  EgoModelBinding(const ocp::Problem& p, int member)
      : curvature_(p, member), ego_(block_offset(p, member, primitives::kEgoBlock)) {}

  void write_parameters(const CycleInputs& in, std::span<double> parameters) const override {
    curvature_.write(in.observation, parameters);
  }
  void write_initial_state(const CycleInputs& in, std::span<double> x0) const override {
    namespace ego = primitives::ego;
    const EgoObservation& e = in.observation.ego;
    double* x = x0.data() + ego_;
    x[ego::kX] = e.s;
    x[ego::kY] = e.d;
    x[ego::kTheta] = e.heading;
    x[ego::kV] = e.v;
    x[ego::kA] = e.a;
    x[ego::kDelta] = e.delta;
    x[ego::kVy] = e.vy;
    x[ego::kR] = e.yaw_rate;
  }

 private:
  CurvatureWriter curvature_;
  int ego_;
};

}  // namespace

void register_ego_model_types(PrimitivePool& pool, const primitives::Config& config) {
  const auto bind = [](const ocp::Problem& p, int member) { return std::make_unique<EgoModelBinding>(p, member); };
  pool.add(std::make_shared<LibraryType>(
      primitives::kKbm, Role::kEgoModel, [config](const PrimitiveRequest&) { return primitives::make_kbm(config); }, bind));
  pool.add(std::make_shared<LibraryType>(
      primitives::kDbm, Role::kEgoModel, [config](const PrimitiveRequest&) { return primitives::make_dbm(config); }, bind));
}

void EgoModelRule::select(const Observation& obs, const TaskCommand&, PrimitiveSet& set) {
  const double v = obs.ego.v;
  if (kinematic_ && v > max_speed_ + hysteresis_) kinematic_ = false;
  if (!kinematic_ && v <= max_speed_ - hysteresis_) kinematic_ = true;
  set.requests.emplace_back();
  set.requests.back().type = kinematic_ ? primitives::kKbm : primitives::kDbm;
}

}  // namespace mpcb::builder::driving

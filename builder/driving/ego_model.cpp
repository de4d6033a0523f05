#include "builder/driving/ego_model.hpp"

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

class EgoModelType final : public PrimitiveType {
 public:
  using Maker = ocp::Primitive (*)(const primitives::Config&);
  EgoModelType(const char* name, Maker maker, const primitives::Config& config)
      : PrimitiveType(name, Role::kEgoModel), maker_(maker), config_(config) {}
  ocp::Primitive make(const PrimitiveRequest&) const override { return maker_(config_); }
  std::unique_ptr<PrimitiveBinding> bind(const ocp::Problem& p, int member) const override {
    return std::make_unique<EgoModelBinding>(p, member);
  }

 private:
  Maker maker_;
  primitives::Config config_;
};

}  // namespace

void register_ego_model_types(PrimitivePool& pool, const primitives::Config& config) {
  pool.add(std::make_shared<EgoModelType>(primitives::kKbm, &primitives::make_kbm, config));
  pool.add(std::make_shared<EgoModelType>(primitives::kDbm, &primitives::make_dbm, config));
}

void EgoModelRule::select(const Observation& obs, const TaskCommand&, PrimitiveSet& set) {
  const double v = obs.ego.v;
  if (kinematic_ && v > max_speed_ + hysteresis_) kinematic_ = false;
  if (!kinematic_ && v <= max_speed_ - hysteresis_) kinematic_ = true;
  set.requests.emplace_back();
  set.requests.back().type = kinematic_ ? primitives::kKbm : primitives::kDbm;
}

}  // namespace mpcb::builder::driving

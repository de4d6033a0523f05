// The user's SpeedZone primitive: its rule selects it exactly when it should, and in closed loop
// its limit holds along the drive, which differs from the drive without it.
#include <gtest/gtest.h>

#include "sim/drive/drive_runner.hpp"
#include "sim/drive/mpc_controller.hpp"
#include "sim/scenario/scenario_parser.hpp"
#include "speed_zone.hpp"
#include "zone_check.hpp"

namespace speed_zone {
namespace {

using namespace mpcb;

builder::RoadZone zone(const std::string& kind, double s_begin, double s_end, double value) {
  builder::RoadZone z;
  z.kind = kind;
  z.s_begin = s_begin;
  z.s_end = s_end;
  z.value = value;
  return z;
}

TEST(SpeedZoneRule, SelectsAZoneFromLookaheadBeforeItUntilTheRearBumperLeavesIt) {
  const Settings settings;  // lookahead 40 m, two zones at most
  const double front = 2.25, rear = 2.25;
  builder::Observation o;
  o.zones = {zone("speed_limit", 100.0, 150.0, 3.0)};
  auto picked_at = [&](double s) {
    o.ego.s = s;
    return selected_zones(o, settings, front, rear);
  };
  EXPECT_TRUE(picked_at(57.0).empty());                           // 40.75 m ahead of the bumper
  EXPECT_EQ(picked_at(58.0), std::vector<int>{0});                // 39.75 m ahead
  EXPECT_EQ(picked_at(120.0), std::vector<int>{0});               // inside
  EXPECT_EQ(picked_at(152.0), std::vector<int>{0});               // rear bumper still inside
  EXPECT_TRUE(picked_at(152.5).empty());                          // left behind
  o.zones.push_back(zone("road_works", 110.0, 120.0, 0.0));       // another kind: not ours
  o.zones.push_back(zone("speed_limit", 90.0, 95.0, 5.0));
  o.zones.push_back(zone("speed_limit", 80.0, 85.0, 5.0));
  EXPECT_EQ(picked_at(70.0), (std::vector<int>{3, 2}));           // nearest first, capped at two
}

TEST(SpeedZone, RegisteredFromUserCodeTheBuilderComposesItWhereTheRuleSaysAndTheDriveKeepsTheLimit) {
  const sim::Scenario scenario = sim::load_scenario(MPCB_SPEED_ZONE_SCENARIO);
  ASSERT_EQ(scenario.zones.size(), 1u);
  const double limit = scenario.zones[0].value;
  for (const bool with_zone : {true, false}) {
    sim::MpcController controller(sim::MpcControllerSettings{});
    if (with_zone) register_speed_zone(controller.builder());
    const sim::DriveResult r = sim::run_drive(scenario, 0, controller);
    const ZoneSpeeds z = zone_speeds(scenario, r.log);
    ASSERT_GT(z.cycles_inside, 1000) << "the drive passes through the zone";
    if (!with_zone) {
      // The library alone does not know the zone: the ego keeps its reference speed through it.
      EXPECT_GT(z.max_speed_inside, limit + 1.5);
      EXPECT_EQ(std::count(z.selected.begin(), z.selected.end(), true), 0);
      continue;
    }
    EXPECT_TRUE(r.success) << r.reason << " " << r.message;
    // The relaxed barrier settles ≈ 0.03 m/s above the bound (against CS's pull to its
    // reference); the exit adds a few cm/s.
    EXPECT_LE(z.max_speed_inside, limit + 0.1);
    const Settings settings;
    const double front = scenario.ego_vehicle.length / 2, rear = front;
    for (std::size_t k = 0; k < z.s.size(); ++k) {
      const bool should = z.s[k] + front >= scenario.zones[0].s_begin - settings.lookahead &&
                          z.s[k] - rear <= scenario.zones[0].s_end;
      ASSERT_EQ(z.selected[k], should) << "cycle " << k << " at s = " << z.s[k];
    }
  }
}

TEST(SpeedZone, RegisteringTwiceIsRefusedAndABuilderWithoutItIgnoresTheZone) {
  builder::MpcBuilder plain{builder::MpcBuilderSettings{}};
  builder::MpcBuilder with{builder::MpcBuilderSettings{}};
  register_speed_zone(with);
  EXPECT_THROW(register_speed_zone(with), std::invalid_argument);  // the type's name is taken
  builder::Observation o;
  o.ego.v = 3.0;
  o.zones = {zone("speed_limit", 10.0, 50.0, 2.0)};
  builder::TaskCommand t;
  t.v_ref = 3.0;
  EXPECT_EQ(with.step(o, t).set_summary, "{KBM, LK, CS, SpeedZone}");
  EXPECT_EQ(plain.step(o, t).set_summary, "{KBM, LK, CS}");
}

/// A rule asking for a type nobody registered.
class TeleportRule final : public builder::SelectionRule {
 public:
  std::string name() const override { return "teleport"; }
  void select(const builder::Observation&, const builder::TaskCommand&, builder::PrimitiveSet& set) override {
    set.requests.emplace_back();
    set.requests.back().type = "Teleport";
  }
};

TEST(SpeedZone, ARuleRequestingAnUnregisteredTypeIsAClearError) {
  builder::MpcBuilder b{builder::MpcBuilderSettings{}};
  b.aggregator().add_rule(std::make_unique<TeleportRule>());
  builder::Observation o;
  builder::TaskCommand t;
  try {
    b.step(o, t);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown primitive 'Teleport'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace speed_zone

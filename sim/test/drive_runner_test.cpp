#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/drive/drive_runner.hpp"
#include "sim/test/simple_controller.hpp"

namespace mpcb::sim {
namespace {

using testing::SimpleController;

Scenario without_agents(ScenarioKind kind) {
  Scenario sc = default_scenario(kind);
  std::visit(
      [](auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, AlSettings>) {
          x.target_count = {0, 0};
          x.behind_count = {0, 0};
        }
        if constexpr (std::is_same_v<T, TiSettings>) {
          x.crossing_count = {0, 0};
          x.pedestrian_count = {0, 0};
        }
        if constexpr (std::is_same_v<T, SdSettings>) x.pedestrian_count = {0, 0};
      },
      sc.settings);
  return sc;
}

TEST(DriveRunner, SdWithoutPedestriansStopsAtTheStopLine) {
  const Scenario sc = without_agents(ScenarioKind::kSD);
  SimpleController ctl(sc.ego_vehicle);
  const DriveResult r = run_drive(sc, 1, ctl);
  EXPECT_TRUE(r.success) << r.reason << " at t = " << r.end_time;
  const double front = r.log.final_ego.x + 2.25;
  EXPECT_LE(front, 130.0);
  EXPECT_GE(front, 129.0);
  EXPECT_LT(r.log.final_ego.v, 0.05);
  EXPECT_LT(r.end_time, 60.0);
  EXPECT_EQ(r.cycles, static_cast<int>(r.log.cycles.size()));
  EXPECT_EQ(r.log.cycles.back().task.longitudinal, builder::LongitudinalTask::kStop);
}

TEST(DriveRunner, AlRammingTheLeadEndsInACollisionWithIt) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  SimpleController ctl(sc.ego_vehicle);
  ctl.force_speed(30.0);
  const DriveResult r = run_drive(sc, 2, ctl);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "collision:vehicle/1");  // the lead is spawned first
  EXPECT_EQ(r.agent_id, 1);
  EXPECT_LT(r.end_time, 10.0);
}

TEST(DriveRunner, AlLaneChangeOnAnEmptyTargetLaneSucceedsAtThirtySeconds) {
  const Scenario sc = without_agents(ScenarioKind::kAL);
  SimpleController ctl(sc.ego_vehicle);
  const DriveResult r = run_drive(sc, 3, ctl, DriveOptions{false, {}});
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_NEAR(r.end_time, 30.0, 1e-6);
  EXPECT_TRUE(r.log.cycles.empty());
}

TEST(DriveRunner, TiTurnWithoutTrafficSucceeds) {
  const Scenario sc = without_agents(ScenarioKind::kTI);
  SimpleController ctl(sc.ego_vehicle);
  const DriveResult r = run_drive(sc, 4, ctl);
  EXPECT_TRUE(r.success) << r.reason << " at t = " << r.end_time;
  EXPECT_GT(r.log.final_ego.x, 3.5 + 30.0);
}

TEST(DriveRunner, TimeoutWhenTheTaskIsNotDone) {
  Scenario sc = without_agents(ScenarioKind::kTI);
  std::get<TiSettings>(sc.settings).time_limit = 2.0;
  SimpleController ctl(sc.ego_vehicle);
  const DriveResult r = run_drive(sc, 4, ctl, DriveOptions{false, {}});
  EXPECT_EQ(r.reason, "timeout");
  EXPECT_NEAR(r.end_time, 2.0, 1e-9);
  EXPECT_EQ(r.cycles, 200);
}

class NanController : public Controller {
 public:
  ControlOutput step(const builder::Observation&, const builder::TaskCommand&) override {
    ControlOutput o;
    if (++n_ > 3) o.ddelta = std::nan("");
    return o;
  }
  int n_ = 0;
};

class ThrowingController : public Controller {
 public:
  ControlOutput step(const builder::Observation&, const builder::TaskCommand&) override {
    throw std::runtime_error("no solution");
  }
};

class FailingController : public Controller {
 public:
  ControlOutput step(const builder::Observation&, const builder::TaskCommand&) override {
    ControlOutput o;
    o.status = ControlStatus::kFailed;
    o.message = "infeasible";
    return o;
  }
};

TEST(DriveRunner, ControllerFailuresAreSolverFailures) {
  const Scenario sc = without_agents(ScenarioKind::kSD);
  NanController nan_ctl;
  DriveResult r = run_drive(sc, 0, nan_ctl);
  EXPECT_EQ(r.reason, "solver_failure");
  EXPECT_EQ(r.cycles, 4);
  EXPECT_NE(r.message.find("non-finite"), std::string::npos);
  ThrowingController throw_ctl;
  r = run_drive(sc, 0, throw_ctl);
  EXPECT_EQ(r.reason, "solver_failure");
  EXPECT_NE(r.message.find("no solution"), std::string::npos);
  FailingController fail_ctl;
  r = run_drive(sc, 0, fail_ctl);
  EXPECT_EQ(r.reason, "solver_failure");
  EXPECT_NE(r.message.find("infeasible"), std::string::npos);
}

/// Records the order of engage() and step() calls and the time each one saw.
class EngageRecorder : public Controller {
 public:
  void engage(const builder::Observation& o, const builder::TaskCommand&) override {
    calls.push_back("engage@" + std::to_string(o.time));
  }
  ControlOutput step(const builder::Observation& o, const builder::TaskCommand&) override {
    if (calls.size() < 3) calls.push_back("step@" + std::to_string(o.time));
    return {};
  }
  std::vector<std::string> calls;
};

class EngageFails : public Controller {
 public:
  void engage(const builder::Observation&, const builder::TaskCommand&) override {
    throw std::runtime_error("cannot converge");
  }
  ControlOutput step(const builder::Observation&, const builder::TaskCommand&) override {
    ADD_FAILURE() << "stepped after a failed engage";
    return {};
  }
};

TEST(DriveRunner, ControllerEngagesOnceOnTheFirstObservationBeforeTheClockStarts) {
  Scenario sc = without_agents(ScenarioKind::kSD);
  EngageRecorder rec;
  const DriveResult r = run_drive(sc, 0, rec);
  ASSERT_GE(rec.calls.size(), 3u);
  EXPECT_EQ(rec.calls[0], "engage@" + std::to_string(0.0));
  EXPECT_EQ(rec.calls[1], "step@" + std::to_string(0.0));
  EXPECT_NE(rec.calls[2].rfind("step@", 0), std::string::npos);
  EXPECT_GE(r.engage_time, 0.0);
  EngageFails fails;
  const DriveResult f = run_drive(sc, 0, fails);
  EXPECT_EQ(f.reason, "solver_failure");
  EXPECT_NE(f.message.find("cannot converge"), std::string::npos);
  EXPECT_EQ(f.cycles, 0);
}

TEST(DriveRunner, SameSeedSameDriveAndLogFormat) {
  Scenario sc = default_scenario(ScenarioKind::kOA);
  sc.oa();  // OA with its traffic, cut short
  std::get<OaSettings>(sc.settings).time_limit = 1.5;
  SimpleController a(sc.ego_vehicle), b(sc.ego_vehicle);
  const DriveResult ra = run_drive(sc, 11, a), rb = run_drive(sc, 11, b);
  const nlohmann::json ja = to_json(ra.log), jb = to_json(rb.log);
  EXPECT_EQ(ja.dump(), jb.dump());
  EXPECT_EQ(ja["format"], "mpcb-drive-log/1");
  EXPECT_EQ(ja["scenario"], "OA");
  EXPECT_EQ(ja["seed"], 11);
  EXPECT_EQ(ja["result"]["reason"], "timeout");
  ASSERT_EQ(ja["cycles"].size(), 150u);
  const auto& c0 = ja["cycles"][0];
  EXPECT_EQ(c0["ego"].size(), 8u);
  EXPECT_EQ(c0["agents"].size(), ja["agents"].size());
  EXPECT_EQ(c0["task"]["lateral"], "LK");
  EXPECT_EQ(c0["primitive_set"], "{simple}");
  EXPECT_EQ(c0["state_dim"], 8);
  EXPECT_EQ(ja["predictions"].size(), 15u);  // every 10th cycle
  EXPECT_EQ(ja["predictions"][0]["trajectories"][0]["xy"].size(), 2u);
  EXPECT_FALSE(ja["road"].empty());
  const DriveResult rc = run_drive(sc, 12, a);
  EXPECT_NE(to_json(rc.log).dump(), ja.dump());
}

TEST(DriveLog, WritesJsonThatReadsBack) {
  Scenario sc = without_agents(ScenarioKind::kSD);
  std::get<SdSettings>(sc.settings).time_limit = 0.5;
  SimpleController ctl(sc.ego_vehicle);
  const DriveResult r = run_drive(sc, 5, ctl);
  const auto path = std::filesystem::temp_directory_path() / ("mpcb_sim_drive_log_test_" + std::to_string(::getpid()) + ".json");
  write_json(r.log, path.string());
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::filesystem::remove(path);
  EXPECT_EQ(j["cycles"].size(), 50u);
  EXPECT_EQ(j["result"]["reason"], "timeout");
  EXPECT_DOUBLE_EQ(j["cycles"][0]["ego"][3].get<double>(), 5.0);
  EXPECT_THROW(write_json(r.log, "/nonexistent/dir/x.json"), std::runtime_error);
}

}  // namespace
}  // namespace mpcb::sim

// Closed-loop drives of the shared CommonRoad files with the MPC Builder (label closed_loop).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "commonroad/cr_drive.hpp"
#include "commonroad/importer.hpp"
#include "commonroad/solution_writer.hpp"
#include "commonroad/traffic_side.hpp"
#include "sim/batch/configuration.hpp"
#include "sim/drive/mpc_controller.hpp"

namespace mpcb::commonroad {
namespace {

const std::string kData = MPCB_COMMONROAD_DATA;

std::unique_ptr<sim::MpcController> controller() {
  return std::make_unique<sim::MpcController>(sim::load_configuration("", configuration_assignments(vehicle_type(2))));
}

DriveSettings settings() {
  DriveSettings s;
  s.record_log = false;
  return s;
}

class SharedProblem : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedProblem, isValidByCommonRoadsVerdictAndItsSolutionFileByTheSchema) {
  const Scenario sc = import_file(kData + "/" + GetParam() + ".xml");
  auto c = controller();
  const DriveOutcome d = drive_problem(sc, sc.problems.at(0), *c, settings());
  EXPECT_TRUE(d.verdict.valid) << d.verdict.reason << " at step " << d.verdict.failing_step << " (end " << d.end << ", " << d.message
                               << "), route " << d.route.describe();
  EXPECT_TRUE(d.verdict.feasibility.feasible) << d.verdict.feasibility.max_dx << " " << d.verdict.feasibility.max_dy << " "
                                              << d.verdict.feasibility.max_dpsi;
  EXPECT_EQ(d.trajectory.front().time, 0);
  EXPECT_EQ(d.trajectory.front().x, sc.problems[0].initial.position.x());
  SolutionFile s;
  s.scenario_benchmark_id = sc.benchmark_id;
  s.problems.push_back({sc.problems[0].id, d.trajectory});
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("mpcb_drive_test_" + GetParam() + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << solution_xml(s);
  const std::string cmd = "xmllint --noout --schema " + kData + "/CommonRoadSolution_schema.xsd " + file.string() + " 2>/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::filesystem::remove(file);
}

INSTANTIATE_TEST_SUITE_P(CommonRoadDrive, SharedProblem,
                         ::testing::Values("FRA_Anglet-1_1_T-1", "USA_Peach-4_8_T-1", "ARG_Carcarana-4_5_T-1"));

// Right-hand traffic and its mirror image (left-hand) drive alike.
TEST(CommonRoadDrive, theMirroredFileGivesTheMirroredDrive) {
  const Scenario sc = import_file(kData + "/USA_Peach-4_8_T-1.xml");
  const Scenario m = mirrored(sc);
  ASSERT_EQ(traffic_side(m), TrafficSide::kLeft);
  auto c = controller();
  const DriveOutcome a = drive_problem(sc, sc.problems[0], *c, settings());
  const DriveOutcome b = drive_problem(m, m.problems[0], *c, settings());
  EXPECT_EQ(a.verdict.valid, b.verdict.valid);
  EXPECT_EQ(a.verdict.reason, b.verdict.reason);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    worst = std::max({worst, std::fabs(a.trajectory[k].x - b.trajectory[k].x), std::fabs(a.trajectory[k].y + b.trajectory[k].y),
                      std::fabs(a.trajectory[k].orientation + b.trajectory[k].orientation)});
  }
  // Alike, not bit-identical: the mirrored map's geometry differs from the original's in the last
  // bits, and 5 s of closed loop grow that to centimetres (0.017 m with the vehicle rows under
  // forward AD, 0.055 m with their hand-written pose derivatives, both mirror-symmetric in their
  // arithmetic).
  EXPECT_LT(worst, 0.1);
}

}  // namespace
}  // namespace mpcb::commonroad

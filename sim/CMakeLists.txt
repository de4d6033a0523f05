# The simulator: roads, plant, agents, scenarios, behaviour, end conditions, drive runner, and the
# statistics of a run.
add_library(mpcb_sim
  geometry.cpp
  collision.cpp
  conflict_zone.cpp
  lanelet.cpp
  reference_path.cpp
  frenet.cpp
  drivable_area.cpp
  plant.cpp
  agents.cpp
  scenario.cpp
  scenario_parser.cpp
  scenario_road.cpp
  spawner.cpp
  behaviour.cpp
  observation_builder.cpp
  success.cpp
  drive_log.cpp
  drive_runner.cpp
  timing_histogram.cpp
  work_histogram.cpp
  scenario_summary.cpp
  replay_export.cpp
  batch_runner.cpp
)
target_include_directories(mpcb_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpcb_sim PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)

# The MPC Builder as the simulator's controller (the simulator itself does not depend on the MPC).
add_library(mpcb_sim_mpc mpc_controller.cpp configuration.cpp)
target_link_libraries(mpcb_sim_mpc PUBLIC mpcb_sim mpcb_builder)

add_executable(sim_tests
  test/collision_test.cpp
  test/conflict_zone_test.cpp
  test/reference_path_test.cpp
  test/plant_test.cpp
  test/scenario_parser_test.cpp
  test/scenario_road_test.cpp
  test/spawner_test.cpp
  test/behaviour_test.cpp
  test/success_test.cpp
  test/drive_runner_test.cpp
  test/scenario_summary_test.cpp
  test/batch_runner_test.cpp
)
target_link_libraries(sim_tests PRIVATE mpcb_sim GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE MPCB_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(sim_tests)

# The whole configuration file (sim/configuration.hpp).
add_executable(sim_configuration_tests test/configuration_test.cpp)
target_link_libraries(sim_configuration_tests PRIVATE mpcb_sim_mpc GTest::gtest_main)
target_compile_definitions(sim_configuration_tests PRIVATE
                           MPCB_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/default.yaml")
gtest_discover_tests(sim_configuration_tests)

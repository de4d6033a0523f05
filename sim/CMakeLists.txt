# The simulator, by part: road/, agents/, scenario/, drive/, batch/.
add_library(mpcb_sim
  # road/: geometry, reference paths and Frenet frames, lanelets, the drivable area, conflict
  # areas, and the road of each scenario kind
  road/geometry.cpp road/frenet.cpp road/reference_path.cpp road/lanelet.cpp
  road/drivable_area.cpp road/conflict_zone.cpp road/scenario_road.cpp
  # agents/: other road users' motion and footprints, collisions
  agents/agents.cpp agents/collision.cpp
  # scenario/: the scenario structs and files, spawning, the behaviour layer, success rules
  scenario/scenario.cpp scenario/scenario_parser.cpp scenario/spawner.cpp scenario/behaviour.cpp
  scenario/success.cpp
  # drive/: the plant, the observation, one closed-loop drive and its log and replay
  drive/plant.cpp drive/observation_builder.cpp drive/drive_log.cpp drive/drive_runner.cpp
  drive/failure_explanation.cpp
  drive/replay_export.cpp
  # hindsight/: whether a failed drive was avoidable (an offline IPOPT search for a safe plan)
  hindsight/safe_plan_check.cpp
  # batch/: many drives on many threads, their summaries and histograms
  batch/batch_runner.cpp batch/results_dir.cpp batch/atomic_file.cpp batch/scenario_summary.cpp
  batch/timing_histogram.cpp
  batch/work_histogram.cpp batch/process_memory.cpp
)
target_include_directories(mpcb_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpcb_sim PUBLIC mpcb_config_io Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE PkgConfig::IPOPT)
# IPOPT's headers are not warning-clean under our flags.
set_source_files_properties(hindsight/safe_plan_check.cpp PROPERTIES COMPILE_OPTIONS "-Wno-shadow;-Wno-conversion;-Wno-unused-parameter")

# The MPC Builder as the simulator's controller (the simulator itself does not depend on the MPC).
add_library(mpcb_sim_mpc drive/mpc_controller.cpp batch/configuration.cpp)
target_link_libraries(mpcb_sim_mpc PUBLIC mpcb_sim mpcb_builder)

add_executable(sim_tests
  test/collision_test.cpp
  test/agents_test.cpp
  test/failure_explanation_test.cpp
  test/safe_plan_check_test.cpp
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
  test/atomic_file_test.cpp
)
target_link_libraries(sim_tests PRIVATE mpcb_sim GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE MPCB_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(sim_tests)

# The whole configuration file (sim/batch/configuration.hpp).
add_executable(sim_configuration_tests test/configuration_test.cpp)
target_link_libraries(sim_configuration_tests PRIVATE mpcb_sim_mpc GTest::gtest_main)
target_compile_definitions(sim_configuration_tests PRIVATE
                           MPCB_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/default.yaml")
gtest_discover_tests(sim_configuration_tests)

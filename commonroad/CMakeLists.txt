# CommonRoad scenario files: import, drive with the MPC Builder, judge as CommonRoad judges, write
# solution files (docs/commonroad.md). Depends on the simulator; the simulator does not depend on it.
find_package(pugixml REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Boost.Geometry (header-only)

add_library(mpcb_commonroad
  # the file: model and reader
  cr_scenario.cpp importer.cpp
  # the map: polygons, route, reference path, traffic side
  road_area.cpp route.cpp reference_line.cpp traffic_side.cpp
  # the drive: vehicle type, recorded agents, task from the goal, closed loop
  vehicle_type.cpp recorded_agents.cpp goal_task.cpp cr_drive.cpp
  # the judge and the outputs
  ks_feasibility.cpp judge.cpp solution_writer.cpp replay.cpp replacement.cpp
)
target_include_directories(mpcb_commonroad PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpcb_commonroad PUBLIC mpcb_sim_mpc pugixml::pugixml Boost::headers)
# Boost 1.74's geometry headers include headers it has itself deprecated (a #pragma message each).
target_compile_definitions(mpcb_commonroad PUBLIC BOOST_ALLOW_DEPRECATED_HEADERS)

add_executable(commonroad_tests
  test/importer_test.cpp test/judge_test.cpp
)
target_link_libraries(commonroad_tests PRIVATE mpcb_commonroad GTest::gtest_main)
target_compile_definitions(commonroad_tests PRIVATE MPCB_COMMONROAD_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(commonroad_tests)

# Closed-loop drives of the shared files (the MPC in the loop): label closed_loop, so
# `make test-sanitize` skips them.
add_executable(commonroad_drive_tests test/drive_test.cpp)
target_link_libraries(commonroad_drive_tests PRIVATE mpcb_commonroad GTest::gtest_main)
target_compile_definitions(commonroad_drive_tests PRIVATE MPCB_COMMONROAD_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(commonroad_drive_tests PROPERTIES LABELS closed_loop)

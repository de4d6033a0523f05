# Examples, built with everything else so they cannot rot; each runs as a test.
add_executable(custom_primitive custom_primitive.cpp)
target_link_libraries(custom_primitive PRIVATE mpcb_primitives)
add_test(NAME example.custom_primitive COMMAND custom_primitive)
add_test(NAME example.custom_primitive_with_config
         COMMAND custom_primitive ${PROJECT_SOURCE_DIR}/config/default.yaml)

# A user primitive with its selection rule, driven in closed loop (examples/speed_zone/).
add_library(speed_zone speed_zone/speed_zone.cpp)
target_include_directories(speed_zone PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/speed_zone)
target_link_libraries(speed_zone PUBLIC mpcb_builder)
target_compile_definitions(speed_zone PUBLIC
                           MPCB_SPEED_ZONE_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/speed_zone/school_zone.yaml")
add_executable(speed_zone_drive speed_zone/main.cpp)
target_link_libraries(speed_zone_drive PRIVATE speed_zone mpcb_sim mpcb_sim_mpc)
add_executable(speed_zone_tests speed_zone/speed_zone_test.cpp)
target_link_libraries(speed_zone_tests PRIVATE speed_zone mpcb_sim mpcb_sim_mpc GTest::gtest_main)
gtest_discover_tests(speed_zone_tests TEST_FILTER "-SpeedZone.RegisteredFromUserCode*")
gtest_discover_tests(speed_zone_tests TEST_FILTER "SpeedZone.RegisteredFromUserCode*"
                     PROPERTIES LABELS closed_loop)
add_test(NAME example.speed_zone_drive COMMAND speed_zone_drive)
set_tests_properties(example.speed_zone_drive PROPERTIES LABELS closed_loop)

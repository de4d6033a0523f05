add_library(mpcb_builder observation.cpp primitive_set.cpp primitive_type.cpp primitive_pool.cpp aggregator.cpp
                         composer.cpp gap_acceptance.cpp mpc_builder.cpp config.cpp
                         plan_check.cpp minimal_risk.cpp stall_watch.cpp
                         driving/driving_library.cpp driving/detail/reference_line.cpp driving/ego_model.cpp
                         driving/agent_safety.cpp driving/lateral_task.cpp driving/longitudinal_task.cpp)
target_include_directories(mpcb_builder PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpcb_builder PUBLIC mpcb_ocp mpcb_primitives mpcb_solver mpcb_config_io)

add_executable(builder_tests test/aggregator_test.cpp test/composer_test.cpp test/gap_acceptance_test.cpp
                             test/mpc_builder_test.cpp test/observation_test.cpp test/fallback_test.cpp
                             test/stall_watch_test.cpp)
target_link_libraries(builder_tests PRIVATE mpcb_builder GTest::gtest_main)
gtest_discover_tests(builder_tests)

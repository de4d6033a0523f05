# The eleven primitives of Table I, and their configuration (config/default.yaml).
add_library(mpcb_primitives config.cpp curvature.cpp ego_dynamics.cpp lateral.cpp longitudinal.cpp
                            safety.cpp)
target_link_libraries(mpcb_primitives PUBLIC mpcb_ocp mpcb_config_io)

add_executable(primitives_tests test/config_test.cpp test/formula_test.cpp
                                test/derivative_test.cpp test/composition_test.cpp
                                test/dynamics_test.cpp test/safety_test.cpp
                                test/curvature_test.cpp test/straight_road_terms_test.cpp)
target_link_libraries(primitives_tests PRIVATE mpcb_primitives GTest::gtest_main)
target_compile_definitions(primitives_tests PRIVATE
                           MPCB_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/default.yaml")
gtest_discover_tests(primitives_tests)

# Its own program: it replaces the global operator new to count allocations.
add_executable(primitives_allocation_tests test/allocation_test.cpp)
target_link_libraries(primitives_allocation_tests PRIVATE mpcb_primitives GTest::gtest_main)
gtest_discover_tests(primitives_allocation_tests)

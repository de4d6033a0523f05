add_library(mpcb_ocp primitive.cpp problem.cpp)
target_include_directories(mpcb_ocp PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(mpcb_ocp SYSTEM PUBLIC ${XSIMD_INCLUDE_DIR})

add_executable(ocp_tests test/primitive_test.cpp test/problem_test.cpp test/derivative_test.cpp
                         test/allocation_test.cpp test/batch_test.cpp test/lane_test.cpp)
target_link_libraries(ocp_tests PRIVATE mpcb_ocp GTest::gtest_main)
gtest_discover_tests(ocp_tests)

# The solver part: matrix-free GMRES, single-shooting C/GMRES on ocp::Problem, the relaxed
# barrier, the IPOPT reference, and the verification problems.
add_library(mpcb_solver settings.cpp cgmres.cpp stage_worker.cpp discrete_cost.cpp ipopt_reference.cpp
                        verify/verify_problems.cpp verify/verify.cpp bench_problem.cpp)
target_include_directories(mpcb_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpcb_solver PUBLIC mpcb_ocp Eigen3::Eigen Threads::Threads PRIVATE PkgConfig::IPOPT)
# IPOPT's headers are not warning-clean under our flags.
set_source_files_properties(ipopt_reference.cpp PROPERTIES COMPILE_OPTIONS "-Wno-shadow;-Wno-conversion;-Wno-unused-parameter")

add_executable(solver_tests test/gmres_test.cpp test/relaxed_barrier_test.cpp
                            test/settings_test.cpp test/cgmres_test.cpp test/verify_test.cpp
                            test/closed_loop_test.cpp test/switch_test.cpp test/failure_test.cpp)
target_link_libraries(solver_tests PRIVATE mpcb_solver GTest::gtest_main)
gtest_discover_tests(solver_tests DISCOVERY_TIMEOUT 30)

# The real-time solver: matrix-free GMRES, single-shooting C/GMRES on ocp::Problem with the
# relaxed barrier. What the controller links, and nothing else.
add_library(mpcb_solver settings.cpp cgmres.cpp detail/stage_worker.cpp)
target_include_directories(mpcb_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpcb_solver PUBLIC mpcb_ocp Threads::Threads)

# What checks and measures it, off the real-time path (reference/): the IPOPT reference, the
# verification problems with their closed-form or IPOPT optima, the synthetic bench problem.
add_library(mpcb_solver_reference reference/discrete_cost.cpp reference/ipopt_reference.cpp
                                  reference/verify_problems.cpp reference/verify.cpp
                                  reference/bench_problem.cpp)
target_link_libraries(mpcb_solver_reference PUBLIC mpcb_solver Eigen3::Eigen PRIVATE PkgConfig::IPOPT)
# IPOPT's headers are not warning-clean under our flags.
set_source_files_properties(reference/ipopt_reference.cpp PROPERTIES COMPILE_OPTIONS "-Wno-shadow;-Wno-conversion;-Wno-unused-parameter")

add_executable(solver_tests test/gmres_test.cpp test/relaxed_barrier_test.cpp
                            test/settings_test.cpp test/cgmres_test.cpp test/verify_test.cpp
                            test/closed_loop_test.cpp test/switch_test.cpp test/failure_test.cpp)
target_link_libraries(solver_tests PRIVATE mpcb_solver_reference GTest::gtest_main)
gtest_discover_tests(solver_tests DISCOVERY_TIMEOUT 30)

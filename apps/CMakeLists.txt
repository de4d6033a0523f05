# The bench problem of driving primitives: here, since mpcb_solver must not depend on
# mpcb_primitives.
add_library(mpcb_driving_bench driving_bench_problem.cpp)
target_link_libraries(mpcb_driving_bench PUBLIC mpcb_primitives mpcb_solver_reference)

add_executable(mpcb mpcb.cpp run_command.cpp stop_signal.cpp merge_command.cpp compare_command.cpp summary_file.cpp compose_command.cpp
                    verify_command.cpp bench_command.cpp report_command.cpp commonroad_command.cpp)
target_link_libraries(mpcb PRIVATE mpcb_commonroad mpcb_sim_mpc mpcb_builder mpcb_solver_reference mpcb_driving_bench mpcb_report
                                   CLI11::CLI11 nlohmann_json::nlohmann_json)

# The paper's worked example: KBM ⊕ LK ⊕ CS ⊕ PED gives X_ego × X_ped, J = J_LK + J_CS (+ PED's
# speed cost of Table I) and g = [g_LK, g_CS, g_PED].
add_test(NAME mpcb.compose_worked_example COMMAND mpcb compose KBM LK CS PED)
set_tests_properties(mpcb.compose_worked_example PROPERTIES PASS_REGULAR_EXPRESSION
  "X = X_ego x X_ped/0   \\(state dimension 12\\).*J = J_LK \\+ J_CS \\+ J_PED\\(0\\).*g = \\[g_LK, g_CS, g_PED\\(0\\)\\]")
add_test(NAME mpcb.compose_rejects_two_lateral COMMAND mpcb compose KBM LK LC CS)
set_tests_properties(mpcb.compose_rejects_two_lateral PROPERTIES PASS_REGULAR_EXPRESSION
  "mpcb: .*more than one lateral primitive.*'LK', 'LC'")
add_test(NAME mpcb.compose_rejects_unknown COMMAND mpcb compose KBM LK Teleport)
set_tests_properties(mpcb.compose_rejects_unknown PROPERTIES PASS_REGULAR_EXPRESSION
  "mpcb: .*unknown primitive 'Teleport'; the pool has: ACC, Avoid, CS, CV, DBM, KBM, LC, LK, PED, PV, Stop")
add_test(NAME mpcb.compose_rejects_acc_without_lead COMMAND mpcb compose KBM LK ACC)
set_tests_properties(mpcb.compose_rejects_acc_without_lead PROPERTIES PASS_REGULAR_EXPRESSION
  "mpcb: .*'ACC'.*reads block 'pv/0', which no primitive")

# C/GMRES against the reference optima; exits non-zero when the largest relative cost gap is ≥ 1e-4.
add_test(NAME mpcb.verify COMMAND mpcb verify)

# The runs below and the report's (report/CMakeLists.txt) write fresh results directories: one
# left by an earlier `make test` would be continued, its drives not driven again (or refused as
# another run's after a change of format).
add_test(NAME test_outputs.fresh
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_BINARY_DIR}/scenario_test ${CMAKE_BINARY_DIR}/config_test
                 ${CMAKE_BINARY_DIR}/report_test)
set_tests_properties(test_outputs.fresh PROPERTIES FIXTURES_SETUP fresh_outputs)

# One drive of each scenario with the MPC Builder in the loop; its outcome is checked. The seeds are
# drives that succeed with today's build (docs/results.md): a regression in any part shows here.
# OA 89 stands beside its obstacle for good unless the stall watch discards the plan
# (builder/stall_watch.hpp; it fails with --set builder.stall_watch.enabled=false).
# Labelled closed_loop: at sanitizer speed these take many minutes, so `make test-sanitize` skips them.
foreach(drive "AL;0" "OA;0" "TI;2" "SD;2" "OA;89")
  list(GET drive 0 scenario)
  list(GET drive 1 seed)
  add_test(NAME mpcb.run_${scenario}_seed_${seed}
           COMMAND mpcb run --scenario ${scenario} --drives 1 --seed ${seed} --jobs 1
                   --out ${CMAKE_BINARY_DIR}/scenario_test/${scenario}_${seed})
  set_tests_properties(mpcb.run_${scenario}_seed_${seed} PROPERTIES LABELS closed_loop FIXTURES_REQUIRED fresh_outputs
                       PASS_REGULAR_EXPRESSION "\n${scenario} +1 +1 +100.0 %")
endforeach()

# The configuration on the command line: an unknown --set key is refused with the keys known there;
# shards run with different configurations are not merged (no drive needed: --drives 0).
set(config_test_dir ${CMAKE_BINARY_DIR}/config_test)
add_test(NAME mpcb.run_rejects_unknown_set_key
         COMMAND mpcb run --drives 0 --set gap_acceptance.enable=false --out ${config_test_dir}/unknown)
set_tests_properties(mpcb.run_rejects_unknown_set_key PROPERTIES PASS_REGULAR_EXPRESSION
  "mpcb: .*--set gap_acceptance.enable=false: key 'gap_acceptance.enable' is unknown \\(known in 'gap_acceptance': enabled,")
add_test(NAME mpcb.merge_setup_default COMMAND mpcb run --scenario SD --drives 0 --out ${config_test_dir}/default)
add_test(NAME mpcb.merge_setup_zeta
         COMMAND mpcb run --scenario SD --drives 0 --set solver.zeta=50 --out ${config_test_dir}/zeta)
set_tests_properties(mpcb.merge_setup_default mpcb.merge_setup_zeta PROPERTIES FIXTURES_SETUP merge_setups
                     FIXTURES_REQUIRED fresh_outputs)
add_test(NAME mpcb.merge_rejects_other_configuration
         COMMAND mpcb merge ${config_test_dir}/merged ${config_test_dir}/default ${config_test_dir}/zeta)
set_tests_properties(mpcb.merge_rejects_other_configuration PROPERTIES FIXTURES_REQUIRED merge_setups
  PASS_REGULAR_EXPRESSION "mpcb: .*zeta: configuration hash [0-9a-f]+ differs from [0-9a-f]+ of .*default \\(differing keys: solver.zeta\\)")

# Bad command lines are refused with the option and the reason, before any work is done.
foreach(bad "bench_dims_zero;bench;--dims;0;--dims: state dimension 0 is not 8 \\+ 4 K"
            "verify_unknown_problem;verify;--problem;nope;--problem: nope not in \\{lq,lq_equality,bicycle,obstacle\\}"
            "run_jobs_zero;run;--jobs;0;--jobs: Value 0 not in range 1 to 256"
            "run_scenario_and_file;run;--scenario;TI;--scenario-file;x.yaml;--scenario excludes --scenario-file"
            "run_drives_unbounded;run;--drives;2000000;--drives: Value 2000000 not in range 0 to 1000000"
            "compare_missing_dir;compare;no/such/a;no/such/b;mpcb compare: error: no/such/a: not a directory")
  list(GET bad 0 name)
  list(POP_FRONT bad)
  list(POP_BACK bad expected)
  add_test(NAME mpcb.rejects_${name} COMMAND mpcb ${bad})
  set_tests_properties(mpcb.rejects_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endforeach()

# Bad inputs that need files to set up (apps/test/refusals_test.sh): each refused before any drive,
# with the file, option or shard named.
foreach(case out_empty out_is_a_file out_locked out_holds_other_results config_device config_directory
             scenario_directory scenario_name_escapes scenario_names_twice merge_overlap merge_missing
             merge_other_seed merge_other_scenario merge_path_escapes report_path_escapes report_out_directory)
  add_test(NAME mpcb.rejects_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/refusals_test.sh $<TARGET_FILE:mpcb>
                   ${CMAKE_BINARY_DIR}/refusals ${PROJECT_SOURCE_DIR} ${case})
endforeach()

# Nothing lost (apps/test/run_*_test.sh): kill -9 and SIGINT keep the finished drives, the same
# command continues the run to the uninterrupted run's summary; a full disk is an error naming the file.
add_test(NAME mpcb.run_resumes_after_kill_and_sigint
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/run_resume_test.sh $<TARGET_FILE:mpcb>
                 ${CMAKE_BINARY_DIR}/resume_test ${CMAKE_CURRENT_SOURCE_DIR}/test/outcome.jq)
add_test(NAME mpcb.run_write_error_is_an_error
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/run_write_error_test.sh $<TARGET_FILE:mpcb>
                 ${CMAKE_BINARY_DIR}/write_error_test)
set_tests_properties(mpcb.run_resumes_after_kill_and_sigint mpcb.run_write_error_is_an_error
                     PROPERTIES LABELS closed_loop)

# Beyond one machine (docs/batch.md): four shards through GNU parallel, merged, equal one run.
add_test(NAME mpcb.parallel_shards_merge_to_one_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/parallel_shards_test.sh $<TARGET_FILE:mpcb>
                 ${CMAKE_BINARY_DIR}/parallel_test ${CMAKE_CURRENT_SOURCE_DIR}/test/outcome.jq ${PROJECT_SOURCE_DIR})
set_tests_properties(mpcb.parallel_shards_merge_to_one_run PROPERTIES LABELS closed_loop)

# The soak's checker (docs/batch.md): passes a clean run, fails a missing record, a non-finite
# value, growing memory.
add_test(NAME mpcb.soak_check_judges_a_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/soak_check_test.sh $<TARGET_FILE:mpcb>
                 ${PROJECT_SOURCE_DIR}/scripts/soak_check.py ${CMAKE_BINARY_DIR}/soak_check_test)
set_tests_properties(mpcb.soak_check_judges_a_run PROPERTIES LABELS closed_loop)

# CommonRoad (docs/commonroad.md): the three shared files driven, judged and written; every
# solution file valid against the solution XSD; a file of another version refused before driving.
set(cr_data ${PROJECT_SOURCE_DIR}/commonroad/data)
add_test(NAME mpcb.commonroad_shared_files
         COMMAND mpcb commonroad ${cr_data}/FRA_Anglet-1_1_T-1.xml ${cr_data}/USA_Peach-4_8_T-1.xml
                 ${cr_data}/ARG_Carcarana-4_5_T-1.xml --out ${CMAKE_BINARY_DIR}/commonroad_test)
set_tests_properties(mpcb.commonroad_shared_files PROPERTIES LABELS closed_loop FIXTURES_SETUP commonroad_run
                     PASS_REGULAR_EXPRESSION "planning problems: 3 of 3 valid")
add_test(NAME mpcb.commonroad_solutions_match_the_schema
         COMMAND sh -c "xmllint --noout --schema ${cr_data}/CommonRoadSolution_schema.xsd ${CMAKE_BINARY_DIR}/commonroad_test/solutions/*.xml")
set_tests_properties(mpcb.commonroad_solutions_match_the_schema PROPERTIES LABELS closed_loop FIXTURES_REQUIRED commonroad_run)
add_test(NAME mpcb.commonroad_report COMMAND mpcb report ${CMAKE_BINARY_DIR}/commonroad_test
                                            --out ${CMAKE_BINARY_DIR}/commonroad_test/report.html)
set_tests_properties(mpcb.commonroad_report PROPERTIES LABELS closed_loop FIXTURES_REQUIRED commonroad_run
                     PASS_REGULAR_EXPRESSION "report: wrote .*report.html")
add_test(NAME mpcb.commonroad_rejects_2018b
         COMMAND mpcb commonroad ${PROJECT_SOURCE_DIR}/commonroad/test/data/version_2018b.xml
                 --out ${CMAKE_BINARY_DIR}/commonroad_refused)
set_tests_properties(mpcb.commonroad_rejects_2018b PROPERTIES WILL_FAIL FALSE PASS_REGULAR_EXPRESSION
  "mpcb: .*version_2018b.xml:2: commonRoad: commonRoadVersion 2018b is the older, different layout")

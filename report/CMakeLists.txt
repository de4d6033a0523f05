# The report: results DIR → one self-contained HTML file (docs/report.md).
add_library(mpcb_report report.cpp results.cpp comparison.cpp)
target_include_directories(mpcb_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpcb_report PUBLIC nlohmann_json::nlohmann_json)
# The front end (template, viewer, node_modules after `npm ci`) is read at run time from here,
# unless MPCB_REPORT_WEB_DIR (environment) or ReportOptions::web_dir says otherwise.
target_compile_definitions(mpcb_report PRIVATE MPCB_REPORT_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web")

# Fixture results in the documented format, until real runs of the simulator land.
add_library(mpcb_report_fixture test/fixture.cpp)
target_include_directories(mpcb_report_fixture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpcb_report_fixture PUBLIC nlohmann_json::nlohmann_json)
add_executable(report_fixture test/fixture_main.cpp)
target_link_libraries(report_fixture PRIVATE mpcb_report_fixture)

add_executable(report_tests test/report_test.cpp test/comparison_test.cpp)
target_link_libraries(report_tests PRIVATE mpcb_report mpcb_report_fixture GTest::gtest_main)
gtest_discover_tests(report_tests)

# Browser test (Debian's Chromium driven by playwright-core): a small real run writes the results,
# `mpcb report` the page, then node opens it. MPCB_REPORT_TEST_RESULTS points it at another run.
set(MPCB_REPORT_TEST_RESULTS "" CACHE PATH "Results DIR for the report's browser test (empty: a small run)")
find_program(MPCB_NODE node)
if(NOT MPCB_NODE)
  set(MPCB_NODE node)
  message(WARNING "node not found: the report's browser test will fail (scripts/setup.sh installs nodejs)")
endif()
set(report_test_dir ${CMAKE_BINARY_DIR}/report_test)
if(MPCB_REPORT_TEST_RESULTS)
  set(report_results ${MPCB_REPORT_TEST_RESULTS})
else()
  set(report_results ${report_test_dir}/results)
  # A real small run: two drives of a short SD scenario with the MPC Builder in the loop.
  add_test(NAME report_small_run
           COMMAND mpcb run --scenario-file ${CMAKE_CURRENT_SOURCE_DIR}/test/small_run.yaml
                   --drives 2 --seed 0 --jobs 2 --out ${report_results})
  set_tests_properties(report_small_run PROPERTIES FIXTURES_SETUP report_results FIXTURES_REQUIRED fresh_outputs)
  # The same drives in the paper's set-up (gap acceptance off): the report's baseline row.
  set(report_baseline ${report_test_dir}/paper-setup)
  add_test(NAME report_small_run_paper_setup
           COMMAND mpcb run --scenario-file ${CMAKE_CURRENT_SOURCE_DIR}/test/small_run.yaml
                   --drives 2 --seed 0 --jobs 2 --set gap_acceptance.enabled=false --out ${report_baseline})
  set_tests_properties(report_small_run_paper_setup PROPERTIES FIXTURES_SETUP report_results
                       FIXTURES_REQUIRED fresh_outputs)
  set(report_baseline_args --baseline ${report_baseline})
endif()
add_test(NAME report_html COMMAND mpcb report ${report_results} ${report_baseline_args}
                                  --out ${report_test_dir}/report.html)
set_tests_properties(report_html PROPERTIES FIXTURES_SETUP report_html FIXTURES_REQUIRED report_results)
add_test(NAME report_browser
         COMMAND ${MPCB_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/test/browser_test.mjs ${report_results}
                 ${report_test_dir}/report.html ${report_test_dir}/report_screenshot.png ${report_baseline})
set_tests_properties(report_browser PROPERTIES FIXTURES_REQUIRED "report_results;report_html" TIMEOUT 90)

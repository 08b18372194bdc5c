# reports/: renders what the studies wrote (README.md in this folder). A report is always
# read -> render; it never recomputes a number.
execute_process(COMMAND git describe --always --dirty
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE ROT_REPORT_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT ROT_REPORT_GIT_REVISION)
  set(ROT_REPORT_GIT_REVISION "unknown")
endif()

add_library(rot_reports STATIC
  src/dataset.cpp
  src/figure.cpp
  src/render.cpp
  src/sections/output.cpp
  src/sections/header.cpp
  src/sections/ledger.cpp
  src/sections/thorough.cpp
  src/sections/drift.cpp
  src/sections/reynolds.cpp
  src/sections/drift_sweep.cpp
  src/sections/accuracy.cpp
  src/sections/interpolation.cpp
  src/sections/gimbal.cpp
  src/sections/cost.cpp
  src/sections/blend.cpp
  src/sections/resample.cpp
  src/sections/peers.cpp
  src/sections/gate.cpp
  src/readme.cpp
  src/baseline.cpp)
target_include_directories(rot_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# studies/common/fit.hpp (header only): the growth-law fit the drift study uses, for sweep.hpp.
target_include_directories(rot_reports PRIVATE ${CMAKE_SOURCE_DIR}/studies)
target_link_libraries(rot_reports
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt rot_project_options)
target_compile_definitions(rot_reports PRIVATE
  ROT_REPORT_TOOL_VERSION="${PROJECT_VERSION}"
  ROT_REPORT_GIT_REVISION="${ROT_REPORT_GIT_REVISION}")
target_compile_features(rot_reports PUBLIC cxx_std_20)

# Tests (label report): the renderer on the committed fixtures, opened in headless Chromium;
# bad input; the regression gate.
find_program(ROT_GNUPLOT gnuplot)
find_program(ROT_CHROMIUM NAMES chromium chromium-browser)
rot_add_test(rot_report_test
  SOURCES tests/report_test.cpp
  LABELS report
  LIBS rot_reports nlohmann_json::nlohmann_json)
target_compile_definitions(rot_report_test PRIVATE
  ROT_REPORT_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/tests/fixtures"
  ROT_REPORT_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/test-out"
  ROT_CHROMIUM="${ROT_CHROMIUM}"
  ROT_REPORT_LAYOUT_PROBE="${CMAKE_CURRENT_SOURCE_DIR}/tests/layout_probe.js")

# The recorded drift sweep (studies/drift/last-run/drift-sweep): its size, and the report's
# and SWEEP.md's law table, summary, cost and projection recomputed from its files.
rot_add_test(rot_sweep_test
  SOURCES tests/sweep_test.cpp
  LABELS report
  LIBS rot_reports nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(rot_sweep_test PRIVATE ${CMAKE_SOURCE_DIR}/studies)
target_compile_definitions(rot_sweep_test PRIVATE
  ROT_DRIFT_LAST_RUN="${CMAKE_SOURCE_DIR}/studies/drift/last-run"
  ROT_REPORT_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/test-out")

# The quick studies -> report -> regression gate -> Chromium, through the built rotcheck
# (skipped, exit 77, while `rotcheck study drift/accuracy` or reports/baseline.json are missing).
add_test(NAME report.quick_studies_gate
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/quick_pipeline.sh $<TARGET_FILE:rotcheck>
          $<TARGET_FILE:rot_report_test> ${CMAKE_CURRENT_SOURCE_DIR}/baseline.json
          ${CMAKE_CURRENT_BINARY_DIR}/quick-pipeline)
set_tests_properties(report.quick_studies_gate PROPERTIES LABELS report SKIP_RETURN_CODE 77 TIMEOUT 900)
# The gate fails on a drift constant changed by 1.5x (a doctored drift_fits.csv) and passes
# the unchanged run (drift_gate_test.sh; one `study drift --preset gate` run).
add_test(NAME report.drift_gate_sees_1.5x
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/drift_gate_test.sh $<TARGET_FILE:rotcheck>
          ${CMAKE_CURRENT_BINARY_DIR}/drift-gate-test)
set_tests_properties(report.drift_gate_sees_1.5x PROPERTIES LABELS report TIMEOUT 300)

# `rotcheck report` on bad input names the file on stderr and still writes the page.
add_test(NAME report.cli_names_bad_file
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_bad_input.sh $<TARGET_FILE:rotcheck>
          ${CMAKE_CURRENT_SOURCE_DIR}/tests/fixtures/study ${CMAKE_CURRENT_BINARY_DIR}/cli-bad-input)
set_tests_properties(report.cli_names_bad_file PROPERTIES LABELS report TIMEOUT 300)

# CLI tests (label cli): GoogleTest running the built rotcheck binary, whose path is passed as
# a compile definition.
rot_add_test(rotcheck_cli_test
  SOURCES cli_test.cpp
  LABELS cli
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(rotcheck_cli_test PRIVATE ROTCHECK_BINARY="$<TARGET_FILE:rotcheck>" ROT_MOCAP_DIR="${PROJECT_SOURCE_DIR}/data/mocap")
add_dependencies(rotcheck_cli_test rotcheck)
# `rotcheck prove`: runs the built property executables, so it depends on them.
rot_add_test(rotcheck_prove_test
  SOURCES prove_test.cpp
  LABELS cli
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(rotcheck_prove_test PRIVATE ROTCHECK_BINARY="$<TARGET_FILE:rotcheck>"
  ROT_REPORT_FIXTURES="${PROJECT_SOURCE_DIR}/reports/tests/fixtures/study" ROT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rotcheck_prove_test rotcheck rot_properties_algebra rot_properties_rotation
                 rot_properties_euler rot_properties_slerp rot_properties_regressions)
# The numbers of the study READMEs against the study outputs they name (rotcheck readme): a
# result that changes without its README failing here, both values side by side.
add_test(NAME readme.numbers_come_from_the_data
  COMMAND rotcheck readme --root ${PROJECT_SOURCE_DIR}
          ${PROJECT_SOURCE_DIR}/studies/accuracy/README.md ${PROJECT_SOURCE_DIR}/studies/lecture/README.md
          ${PROJECT_SOURCE_DIR}/studies/drift/README.md
          ${PROJECT_SOURCE_DIR}/studies/blend/README.md ${PROJECT_SOURCE_DIR}/studies/resample/README.md
          ${PROJECT_SOURCE_DIR}/studies/reynolds/README.md ${PROJECT_SOURCE_DIR}/studies/drift/SWEEP.md
          ${PROJECT_SOURCE_DIR}/properties/peers/README.md ${PROJECT_SOURCE_DIR}/studies/bench/README.md
          ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(readme.numbers_come_from_the_data PROPERTIES LABELS report)

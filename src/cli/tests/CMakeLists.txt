# CLI tests (label cli): GoogleTest running the built rotcheck binary, whose path is passed as
# a compile definition.
rot_add_test(rotcheck_cli_test
  SOURCES cli_test.cpp
  LABELS cli
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(rotcheck_cli_test PRIVATE ROTCHECK_BINARY="$<TARGET_FILE:rotcheck>")
add_dependencies(rotcheck_cli_test rotcheck)

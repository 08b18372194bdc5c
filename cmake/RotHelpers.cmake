# Helpers for rotcheck's own targets: warnings and sanitizers are set here, on our targets
# only, and never leak through rot::rot's interface.

add_library(rot_project_options INTERFACE)
target_compile_options(rot_project_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wdouble-promotion
  $<$<BOOL:${ROT_WARNINGS_AS_ERRORS}>:-Werror>)
if(ROT_SANITIZE)
  target_compile_options(rot_project_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(rot_project_options INTERFACE -fsanitize=address,undefined)
endif()

# The reproducible gate (issue 15): every test that links RapidCheck runs under CTest with
# RC_PARAMS=seed=ROT_PROPERTY_SEED unless the caller's environment has RC_PARAMS (then the
# caller's wins: support/scalars.hpp, apply_default_rc_params). `make test` prints the seed;
# `make properties-thorough` passes a random one of its own. Property runs leave their
# outcome and regime counts in ROT_PROPERTY_RECORDS_DIR (support/check.hpp, write_record),
# read by tools/show-regimes.sh and tools/property-summary.sh.
set(ROT_PROPERTY_SEED "20261216" CACHE STRING "RapidCheck seed of the property tests under CTest (when RC_PARAMS is unset)")
set(ROT_PROPERTY_RECORDS_DIR "${CMAKE_BINARY_DIR}/property-records")
file(MAKE_DIRECTORY "${ROT_PROPERTY_RECORDS_DIR}")

# rot_add_test(NAME SOURCES src... LABELS label... [LIBS lib...] [TIMEOUT s])
# One GoogleTest executable, its tests discovered into CTest with the given labels.
function(rot_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LABELS;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  # Test executables are dominated by template instantiation (four scalar types, RapidCheck,
  # Boost.Multiprecision); ROT_TEST_COMPILE_OPTIONS (the ci preset sets -O1 -g0) cuts their
  # build time by about a third. Results are bit-identical: x86-64 SSE2 arithmetic without
  # -ffast-math does not depend on the optimization level.
  target_compile_options(${name} PRIVATE ${ROT_TEST_COMPILE_OPTIONS})
  target_link_libraries(${name} PRIVATE rot::rot rot_project_options GTest::gtest GTest::gtest_main ${ARG_LIBS})
  set(env "")
  if("rapidcheck" IN_LIST ARG_LIBS)
    # Two properties with one value each: a two-element ENVIRONMENT list does not survive
    # gtest_discover_tests' re-quoting (its second element is dropped).
    set(env ENVIRONMENT "ROT_PROPERTY_DEFAULT_RC_PARAMS=seed=${ROT_PROPERTY_SEED}"
            ENVIRONMENT_MODIFICATION "ROT_PROPERTY_RECORDS=set:${ROT_PROPERTY_RECORDS_DIR}")
  endif()
  gtest_discover_tests(${name}
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT} ${env}
    DISCOVERY_TIMEOUT 120
    DISCOVERY_MODE PRE_TEST)
endfunction()

# rot_add_property(NAME SOURCES src... [LABELS extra...] [LIBS lib...])
# A RapidCheck property suite run through GoogleTest; always labelled `property`.
# TIMEOUT 1800: the thorough profile runs 100x the quick profile's cases; its slowest test,
# UniformRotations/cpp_bin_float_50 (10 000 samples of 400 rotations), ran past the default
# 600 s on the shared 2-core machine (MPFR-256: 312 s). Quick-profile tests take < 1 s.
function(rot_add_property name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;LIBS" ${ARGN})
  rot_add_test(${name} SOURCES ${ARG_SOURCES} LABELS property ${ARG_LABELS}
               LIBS rapidcheck rot_property_support ${ARG_LIBS} TIMEOUT 1800)
endfunction()

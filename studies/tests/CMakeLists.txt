# The fast study tests (label study): each runs a tiny configuration in seconds.
rot_add_test(rot_study_drift_test
  SOURCES drift_test.cpp
  LABELS study
  LIBS rot_studies rot::multiprecision
  TIMEOUT 300)
# The CLI tests run the rotcheck binary (refusals, exit codes).
if(TARGET rotcheck OR EXISTS ${CMAKE_SOURCE_DIR}/src/cli/CMakeLists.txt)
  target_compile_definitions(rot_study_drift_test PRIVATE ROTCHECK_EXE="$<TARGET_FILE:rotcheck>")
  add_dependencies(rot_study_drift_test rotcheck)  # the CLI tests must not run a stale binary
endif()
# The numbers of studies/drift/README.md's result tables against the committed runs
# (studies/drift/last-run/): reads files only, no study run.
rot_add_test(rot_study_drift_readme_test
  SOURCES drift_readme_test.cpp
  LABELS study
  LIBS rot_studies
  TIMEOUT 60)
target_compile_definitions(rot_study_drift_readme_test PRIVATE ROT_DRIFT_DIR="${CMAKE_SOURCE_DIR}/studies/drift")
# The per-operation error split of renormalized double quaternion chains, normalize formula
# by formula (the README's "Renormalized quaternions"): a few seconds, no study run.
rot_add_test(rot_study_drift_normalize_test
  SOURCES drift_normalize_test.cpp
  LABELS study
  LIBS rot_studies
  TIMEOUT 120)
# The accuracy and lecture studies (studies/accuracy, studies/lecture): quick presets and
# their invariants.
rot_add_test(rot_study_accuracy_test
  SOURCES accuracy_test.cpp
  LABELS study
  LIBS rot_studies rot::multiprecision
  TIMEOUT 300)
# The peers comparison of the accuracy study (Eigen and glm beside rot, ops_peers.cpp).
rot_add_test(rot_study_accuracy_peers_test
  SOURCES accuracy_peers_test.cpp
  LABELS study
  LIBS rot_studies rot::multiprecision
  TIMEOUT 120)
rot_add_test(rot_study_lecture_test
  SOURCES lecture_test.cpp
  LABELS study
  LIBS rot_studies rot::multiprecision
  TIMEOUT 120)
# The blending study (studies/blend): one clip pair at one weight, its invariants.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/blend_test.cpp)
  rot_add_test(rot_study_blend_test
    SOURCES blend_test.cpp
    LABELS study
    LIBS rot_studies
    TIMEOUT 120)
endif()
# The resampling study (studies/resample): one clip at k = 4 and 8, its invariants.
rot_add_test(rot_study_resample_test
  SOURCES resample_test.cpp
  LABELS study
  LIBS rot_studies
  TIMEOUT 120)
# The Reynolds 2020 reproduction (studies/reynolds): quick preset, his schedule, the palindrome
# law and its broken variants.
rot_add_test(rot_study_reynolds_test
  SOURCES reynolds_test.cpp
  LABELS study
  LIBS rot_studies
  TIMEOUT 120)
# The benchmark's input visiting orders (studies/bench/bench_pattern.hpp; the benchmark itself
# is built only by the release preset, its orders are checked in every build).
rot_add_test(rot_bench_pattern_test
  SOURCES bench_pattern_test.cpp
  LABELS study
  TIMEOUT 60)
target_include_directories(rot_bench_pattern_test PRIVATE ${CMAKE_SOURCE_DIR}/studies/bench)

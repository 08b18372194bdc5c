# The rotcheck command-line tool: the one place that wires the stages together.
add_executable(rotcheck main.cpp convert.cpp opcount.cpp study_drift.cpp)
target_link_libraries(rotcheck PRIVATE rot::rot rot_project_options CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# `rotcheck mean` and `rotcheck align` (rot/mean.hpp, rot/align.hpp)
target_sources(rotcheck PRIVATE fit.cpp)
# `rotcheck resample` and `rotcheck study resample` (studies/resample: the reconstruction they share)
target_sources(rotcheck PRIVATE resample.cpp study_resample.cpp)
# `rotcheck report` (reports/README.md)
target_sources(rotcheck PRIVATE report.cpp readme.cpp)
target_link_libraries(rotcheck PRIVATE rot_reports)
target_link_libraries(rotcheck PRIVATE rot_studies)
# `rotcheck blend` and `rotcheck study blend` (studies/blend/README.md)
target_sources(rotcheck PRIVATE blend.cpp study_blend.cpp)
# `rotcheck study accuracy` (studies/accuracy/README.md)
target_sources(rotcheck PRIVATE study_accuracy.cpp study_lecture.cpp)
# `rotcheck study reynolds` (studies/reynolds/README.md)
target_sources(rotcheck PRIVATE study_reynolds.cpp)
# `rotcheck prove` (src/cli/prove.cpp): runs the built property executables as subprocesses.
# The claim ledger (ledger.hpp): the claims as records with decision rules (claims.cpp).
target_sources(rotcheck PRIVATE prove.cpp ledger.cpp claims.cpp)
# The properties' folder and the default evidence folder (where `make report` writes the study
# outputs), on prove.cpp only (a target-wide definition would rebuild all of rotcheck).
set_source_files_properties(prove.cpp PROPERTIES
  COMPILE_DEFINITIONS "ROT_PROPERTIES_DIR=\"$<TARGET_FILE_DIR:rot_properties_algebra>\";ROT_DEFAULT_EVIDENCE_DIR=\"${PROJECT_SOURCE_DIR}/build/studies\"")
# `rotcheck peers` (src/cli/peers.cpp): runs the built rot_peers executable as a subprocess.
target_sources(rotcheck PRIVATE peers.cpp)
set_source_files_properties(peers.cpp PROPERTIES COMPILE_DEFINITIONS "ROT_PEERS_EXE=\"$<TARGET_FILE:rot_peers>\"")
# With ROT_ECOSYSTEM_PEERS (make peers), `rotcheck peers --ecosystem` also runs the ecosystem
# executables (../../properties/peers/ecosystem.cmake), ':'-separated.
if(TARGET rot_peers_ecosystem)
  set(ROT_ECO_EXES "$<TARGET_FILE:rot_peers_ecosystem>")
  if(TARGET rot_peers_ecosystem_bullet_float)
    string(APPEND ROT_ECO_EXES ":$<TARGET_FILE:rot_peers_ecosystem_bullet_float>")
  endif()
  set_property(SOURCE peers.cpp APPEND PROPERTY COMPILE_DEFINITIONS "ROT_PEERS_ECOSYSTEM_EXES=\"${ROT_ECO_EXES}\"")
endif()
# CLI tests (label cli): run the built rotcheck binary.
add_subdirectory(tests)

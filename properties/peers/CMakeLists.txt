# peers: the adapter laws (../rot_check) over rot, Eigen and glm, the differential
# comparison, and the test of the installed package by an example consumer (README.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)

set(ROT_PEERS_GIT_REVISION "unknown")
find_program(ROT_PEERS_GIT git)
if(ROT_PEERS_GIT)
  execute_process(COMMAND ${ROT_PEERS_GIT} describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE ROT_PEERS_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()

# One TU per peer so that they compile in parallel; double and float only (the peers' types).
rot_add_test(rot_peers
  SOURCES peers_main.cpp peer_rot.cpp peer_eigen.cpp peer_glm.cpp differential.cpp differential_test.cpp differential_classified_test.cpp peer_findings_test.cpp
  LABELS peers
  LIBS rapidcheck rot_property_support Eigen3::Eigen glm::glm nlohmann_json::nlohmann_json)
set_source_files_properties(peers_main.cpp PROPERTIES
  COMPILE_DEFINITIONS "ROT_PEERS_GIT_REVISION=\"${ROT_PEERS_GIT_REVISION}\"")
# Where the test profile trades run time for build time (ROT_TEST_COMPILE_OPTIONS, the ci
# and asan presets), the peers build at -O0: 30% less compile time, the run stays ~2 s.
if(ROT_TEST_COMPILE_OPTIONS)
  target_compile_options(rot_peers PRIVATE -O0)
endif()

# The installed package in use (../../tests/consumer): cmake --install into the build tree,
# the example project configured and built against it, its deliberate bug caught.
add_test(NAME consumer.installedGateCatchesTheToyBug
         COMMAND ${CMAKE_COMMAND} -DROT_BUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_BINARY_DIR}/consumer
                 -DSRC=${CMAKE_SOURCE_DIR}/tests/consumer "-DGEN=${CMAKE_GENERATOR}" -DCXX=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_SOURCE_DIR}/tests/consumer/run_consumer.cmake)
set_tests_properties(consumer.installedGateCatchesTheToyBug PROPERTIES LABELS consumer TIMEOUT 900)

# `rotcheck peers --out DIR` (src/cli/peers.cpp) writes peers.json as API.md describes.
add_test(NAME peers.rotcheckPeersWritesPeersJson
         COMMAND ${CMAKE_COMMAND} -DROTCHECK=$<TARGET_FILE:rotcheck> -DOUT=${CMAKE_BINARY_DIR}/peers-out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_peers_json.cmake)
set_tests_properties(peers.rotcheckPeersWritesPeersJson PROPERTIES LABELS "peers;cli" TIMEOUT 300)
# A library not installed is listed with its apt line, not dropped (check_not_installed.cmake).
add_test(NAME peers.notInstalledLibrariesAreListed
         COMMAND ${CMAKE_COMMAND} -DROTCHECK=$<TARGET_FILE:rotcheck> -DOUT=${CMAKE_BINARY_DIR}/peers-not-installed
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_not_installed.cmake)
set_tests_properties(peers.notInstalledLibrariesAreListed PROPERTIES LABELS "peers;cli" TIMEOUT 300)

# The ecosystem's rotation libraries (issue 18; make peers): optional, OFF by default so that
# `make test` is not made longer. Each library found adds its adapter's laws (peer_<lib>.cpp)
# and its known-answer tests (<lib>_known_answers_test.cpp) to rot_peers_ecosystem; a library
# not found is skipped with the Debian package to install (tools/deps-peers.sh).
if(ROT_ECOSYSTEM_PEERS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/ecosystem.cmake)
endif()

# A library the build does not have is listed, not dropped: an ecosystem executable that
# reports one under "not_installed" (as rot_peers_ecosystem does for each library CMake did
# not find, ecosystem.cmake) makes `rotcheck peers --ecosystem` print it with its apt line and
# keep it in peers.json, and the report names it. The executable here is a stand-in that
# prints only that list, so that this runs in the default build (make test).
#   cmake -DROTCHECK=... -DOUT=... -P check_not_installed.cmake
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(fake ${OUT}/fake_ecosystem.sh)
file(WRITE ${fake} "#!/bin/sh\necho '{\"peers\": [], \"differential\": [], \"not_installed\": [{\"peer\": \"OGRE\", \"install\": \"apt-get install libogre-1.12-dev\"}]}'\n")
file(CHMOD ${fake} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
execute_process(COMMAND ${CMAKE_COMMAND} -E env ROT_PEERS_ECOSYSTEM_EXES=${fake} ${ROTCHECK} peers --ecosystem --out ${OUT}/study
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rotcheck peers --ecosystem failed (${rc}): ${err}")
endif()
if(NOT out MATCHES "OGRE: not installed \\(apt-get install libogre-1\\.12-dev\\)")
  message(FATAL_ERROR "the text does not list OGRE as not installed:\n${out}")
endif()
file(READ ${OUT}/study/peers.json j)
string(JSON peer GET "${j}" not_installed 0 peer)
string(JSON install GET "${j}" not_installed 0 install)
if(NOT peer STREQUAL "OGRE" OR NOT install STREQUAL "apt-get install libogre-1.12-dev")
  message(FATAL_ERROR "peers.json's not_installed is '${peer}' / '${install}'")
endif()
execute_process(COMMAND ${ROTCHECK} report --in ${OUT}/study --out ${OUT}/report RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
file(READ ${OUT}/report/index.html html)
if(NOT html MATCHES "Not installed, so not checked: OGRE \\(apt-get install libogre-1\\.12-dev\\)")
  message(FATAL_ERROR "the report does not name OGRE as not installed")
endif()
message(STATUS "a library not installed is listed with its apt line in the text, peers.json and the report")

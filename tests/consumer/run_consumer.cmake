# The consumer test (CTest label consumer): install rot into a folder of the build tree,
# configure and build this example project against the installed package, and check that
# the gate catches the toy type's deliberate bug with a shrunk counterexample while the
# fixed type passes every law.
#   cmake -DROT_BUILD=... -DWORK=... -DSRC=... -DGEN=... -DCXX=... -P run_consumer.cmake
foreach(v ROT_BUILD WORK SRC GEN CXX)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_consumer.cmake: -D${v}=... is missing")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
endfunction()

run("install" ${CMAKE_COMMAND} --install ${ROT_BUILD} --prefix ${WORK}/prefix --component rot_dev)
# -O0: this test checks that the package works, not speed; compile time is what counts.
run("configure" ${CMAKE_COMMAND} -S ${SRC} -B ${WORK}/build -G ${GEN} -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0)
run("build" ${CMAKE_COMMAND} --build ${WORK}/build)

set(gate ${WORK}/build/toy_gate)
set(ENV{RC_PARAMS} "seed=20260001")

execute_process(COMMAND ${gate} --gtest_filter=Toy.* RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer: the fixed toy type fails the gate:\n${out}\n${err}")
endif()
string(REGEX MATCHALL "OK, passed [0-9]+ tests" passed "${out}")
list(LENGTH passed n_passed)
message(STATUS "fixed toy type: ${n_passed} laws hold (the 2 Euler laws and the 8 optional capabilities are not declared: skipped)")

execute_process(COMMAND ${gate} --gtest_filter=ToyWithBug.* RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "consumer: the gate did NOT catch the deliberate bug:\n${out}")
endif()
foreach(expected "Falsifiable after" "ToyWithBug.compositionMatchesTheHamiltonProduct" "it is b\\*a: the order is swapped"
                 "shrinks" "q = \\(")
  if(NOT out MATCHES "${expected}")
    message(FATAL_ERROR "consumer: the gate's output lacks '${expected}':\n${out}")
  endif()
endforeach()
string(REGEX MATCH "Falsifiable after [^\n]*\n[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*" first "${out}")
message(STATUS "the gate caught the bug:\n${first}")

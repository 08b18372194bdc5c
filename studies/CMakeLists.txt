# studies: the study engines (generate -> run -> measure -> write tidy CSV + a JSON sidecar).
# One static library, rot_studies, that the rotcheck CLI links; each study adds its sources
# to it from its own folder:
#   common/    shared utilities (atomic writes, CSV, sidecar, progress, SIGINT, thread pool,
#              checkpoints, least squares)
#   drift/     `rotcheck study drift`  (error growth of long composition chains)
#   reynolds/  `rotcheck study reynolds` (Reynolds 2020 reproduced)
#   accuracy/  `rotcheck study accuracy`, lecture/ `rotcheck study lecture` (when present)
#   tests/     the fast study tests (label study)
find_package(Threads REQUIRED)

add_library(rot_studies STATIC
  common/study_io.cpp
  common/progress.cpp
  common/interrupt.cpp)
target_include_directories(rot_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rot_studies
  PUBLIC rot::rot rot::multiprecision nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
  PRIVATE rot_project_options)

# Provenance for the JSON sidecars: `git describe --always --dirty` at configure time, the
# compiler and the flags of this build type.
find_package(Git QUIET)
set(ROT_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE ROT_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(NOT ROT_GIT_REVISION)
    set(ROT_GIT_REVISION "unknown")
  endif()
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" _rot_build_type_upper)
set(_rot_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_rot_build_type_upper}}")
string(STRIP "${_rot_flags}" _rot_flags)
set_source_files_properties(common/study_io.cpp PROPERTIES COMPILE_DEFINITIONS
  "ROT_STUDY_VERSION=\"${PROJECT_VERSION}\";ROT_STUDY_GIT_REVISION=\"${ROT_GIT_REVISION}\";ROT_STUDY_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";ROT_STUDY_CXX_FLAGS=\"${_rot_flags}\";ROT_STUDY_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")

add_subdirectory(drift)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/CMakeLists.txt)
  add_subdirectory(accuracy)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lecture/CMakeLists.txt)
  add_subdirectory(lecture)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/blend/CMakeLists.txt)
  add_subdirectory(blend)  # `rotcheck study blend` (studies/blend/README.md)
endif()
add_subdirectory(resample)  # `rotcheck study resample` and the frame reconstruction of `rotcheck resample` (studies/resample/README.md)
add_subdirectory(reynolds)  # `rotcheck study reynolds` (studies/reynolds/README.md)
if(ROT_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

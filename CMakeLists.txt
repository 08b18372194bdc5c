cmake_minimum_required(VERSION 3.25)
project(rotcheck VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "A reference library for 3D rotations and the machinery that proves it right")

# The pipeline is the architecture (docs/STYLE.md):
#   src/rot      the reference library (INTERFACE target rot::rot, standard library only)
#   src/lecture  the lecture's formulas as written, beside the library, not in it
#   properties/  RapidCheck + GoogleTest suites over the library
#   studies/     study engines that write tidy CSV + a JSON sidecar
#   reports/     renders what the studies wrote
#   src/cli      `rotcheck`, the one place that wires the stages together

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ROT_WARNINGS_AS_ERRORS "Treat warnings as errors on rotcheck's own targets" OFF)
option(ROT_SANITIZE "Build rotcheck's own targets with AddressSanitizer + UBSan" OFF)
option(ROT_BUILD_TESTS "Build the tests, properties and studies" ON)
option(ROT_BUILD_BENCH "Build the benchmarks (studies/bench)" OFF)
option(ROT_ECOSYSTEM_PEERS "Build rot_peers_ecosystem: the adapter laws over Bullet, tf2, Assimp, OSG, OGRE, Irrlicht, KDL, Ceres, Boost.QVM (make peers)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(RotHelpers)

# ---- the library ---------------------------------------------------------------------
add_library(rot INTERFACE)
add_library(rot::rot ALIAS rot)
target_include_directories(rot INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:include>)
target_compile_features(rot INTERFACE cxx_std_20)

include(RotInstall)  # cmake --install: rot::rot and rot::check for find_package(rot)

if(NOT ROT_BUILD_TESTS)
  return()
endif()

# ---- dependencies: Debian 12 packages only, found, never downloaded ------------------
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_library(ROT_MPFR_LIBRARY mpfr REQUIRED)
find_library(ROT_GMP_LIBRARY gmp REQUIRED)
find_path(ROT_MPFR_INCLUDE mpfr.h REQUIRED)

# Boost.Multiprecision with its MPFR backend: the high-precision reference.
add_library(rot_multiprecision INTERFACE)
add_library(rot::multiprecision ALIAS rot_multiprecision)
target_link_libraries(rot_multiprecision INTERFACE rot::rot Boost::headers
                      ${ROT_MPFR_LIBRARY} ${ROT_GMP_LIBRARY})
target_include_directories(rot_multiprecision INTERFACE ${ROT_MPFR_INCLUDE})

enable_testing()
include(GoogleTest)

add_subdirectory(src/tests)
add_subdirectory(properties)
add_subdirectory(properties/peers)  # issue 8: the laws over Eigen, glm and a user's type
add_subdirectory(studies)
add_subdirectory(reports)
add_subdirectory(src/cli)
add_subdirectory(tests/cluster)  # issue 17: a throw-away Slurm runs a sweep

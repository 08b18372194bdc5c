# studies/bench: rot side by side with Eigen and glm, and the reference-chain step costs
# (issue 7, README.md). Added by studies/CMakeLists.txt when ROT_BUILD_BENCH is ON (the
# `release` preset). Two executables from the same sources:
#   rot_bench         the build type's flags (release preset: -O2 -DNDEBUG), with the
#                     reference-chain benchmarks
#   rot_bench_native  the same operations at -O3 -march=native (no reference chains)
find_package(benchmark REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_library(ROT_QUADMATH_LIBRARY quadmath
             HINTS /usr/lib/gcc/x86_64-linux-gnu/12 /usr/lib/gcc/x86_64-linux-gnu/13)
if(NOT ROT_QUADMATH_LIBRARY)
  set(ROT_QUADMATH_LIBRARY quadmath)  # the GCC driver finds it in its own library folder
endif()

# ROT_GIT_REVISION and _rot_flags come from studies/CMakeLists.txt (the sidecars' provenance).
function(rot_add_bench name variant extra_flags)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${extra_flags})
  # gnu++20: Boost's float128 needs GCC's __float128 and its Q literals.
  set_target_properties(${name} PROPERTIES CXX_EXTENSIONS ON)
  string(REPLACE ";" " " _extra "${extra_flags}")
  string(STRIP "${_rot_flags} ${_extra}" _flags)
  target_compile_definitions(${name} PRIVATE
    ROT_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
    ROT_BENCH_FLAGS="${_flags}"
    ROT_BENCH_GIT_REVISION="${ROT_GIT_REVISION}"
    ROT_BENCH_VARIANT="${variant}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(${name} PRIVATE rot::rot Eigen3::Eigen glm::glm benchmark::benchmark
                        rot_project_options)
endfunction()

rot_add_bench(rot_bench O2 ""
  bench_main.cpp bench_ops.cpp bench_reference.cpp)
target_compile_definitions(rot_bench PRIVATE ROT_BENCH_REFERENCE)
target_link_libraries(rot_bench PRIVATE rot::multiprecision ${ROT_QUADMATH_LIBRARY})

rot_add_bench(rot_bench_native O3-native "-O3;-march=native"
  bench_main.cpp bench_ops.cpp)

# Installing rot (issue 8): `cmake --install BUILD [--prefix P]` puts
#   include/rot/*.hpp                         the library            -> rot::rot
#   include/lecture/*.hpp                     the lecture's formulas as written, outside
#                                             the library (the property suite checks them)
#   include/rotcheck/{support,laws,rot_check} the property suite     -> rot::check
#   lib/cmake/rot/rotConfig.cmake (+ version, targets)
# so that a consumer writes find_package(rot REQUIRED COMPONENTS check). rot::check carries
# its dependencies (RapidCheck, GoogleTest, Boost.Multiprecision, MPFR, GMP), found again in
# the consumer by rotConfig.cmake through find_dependency. Every rule is in the install
# component `rot_dev` (cmake --install BUILD --component rot_dev installs exactly this).
include(CMakePackageConfigHelpers)

set(ROT_INSTALL_CMAKEDIR lib/cmake/rot)

install(TARGETS rot EXPORT rotTargets COMPONENT rot_dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/rot DESTINATION include COMPONENT rot_dev FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/lecture DESTINATION include COMPONENT rot_dev FILES_MATCHING PATTERN "*.hpp")
install(EXPORT rotTargets NAMESPACE rot:: DESTINATION ${ROT_INSTALL_CMAKEDIR} COMPONENT rot_dev)

# rot::check: the adapter laws with the generators, oracle and tolerances they use.
add_library(rot_check INTERFACE)
add_library(rot::check ALIAS rot_check)
set_target_properties(rot_check PROPERTIES EXPORT_NAME check)
target_include_directories(rot_check INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/properties>
  $<INSTALL_INTERFACE:include/rotcheck>)
target_link_libraries(rot_check INTERFACE rot rapidcheck GTest::gtest Boost::headers mpfr gmp)
install(TARGETS rot_check EXPORT rotCheckTargets COMPONENT rot_dev)
foreach(dir support laws rot_check)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/properties/${dir} DESTINATION include/rotcheck COMPONENT rot_dev
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(EXPORT rotCheckTargets NAMESPACE rot:: DESTINATION ${ROT_INSTALL_CMAKEDIR} COMPONENT rot_dev)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rotConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rotConfig.cmake INSTALL_DESTINATION ${ROT_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rotConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/rotConfig.cmake ${PROJECT_BINARY_DIR}/rotConfigVersion.cmake
        DESTINATION ${ROT_INSTALL_CMAKEDIR} COMPONENT rot_dev)

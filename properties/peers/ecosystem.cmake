# rot_peers_ecosystem (label ecosystem): one peer_<lib>.cpp and one <lib>_known_answers_test.cpp
# per library found. Included from CMakeLists.txt when ROT_ECOSYSTEM_PEERS is ON.
find_package(PkgConfig REQUIRED)

set(ROT_ECO_SOURCES ecosystem_main.cpp differential.cpp differential_classified_test.cpp peer_findings_test.cpp)
set(ROT_ECO_LIBS rapidcheck rot_property_support nlohmann_json::nlohmann_json)
set(ROT_ECO_FOUND "")
set(ROT_ECO_SKIPPED "")

# rot_eco_skip(<library> <debian package>)
macro(rot_eco_skip lib pkg)
  message(STATUS "rot_peers_ecosystem: ${lib} not found, skipped (Debian: apt-get install ${pkg}, or make peers)")
  list(APPEND ROT_ECO_SKIPPED "${lib}=${pkg}")
endmacro()
# rot_eco_add(<library> <tag> <link libs...>): peer_<tag>.cpp and <tag>_known_answers_test.cpp.
macro(rot_eco_add lib tag)
  list(APPEND ROT_ECO_SOURCES peer_${tag}.cpp ${tag}_known_answers_test.cpp)
  list(APPEND ROT_ECO_LIBS ${ARGN})
  list(APPEND ROT_ECO_FOUND ${lib})
endmacro()

# Bullet (libbullet-dev) ships two builds, bullet.pc (btScalar = float) and bullet-float64.pc
# (-DBT_USE_DOUBLE_PRECISION, btScalar = double). btQuaternion is one class name in both: the
# two cannot share an executable (ODR), so the double build is checked in rot_peers_ecosystem
# and the float build in rot_peers_ecosystem_bullet_float.
pkg_check_modules(ROT_BULLET64 QUIET IMPORTED_TARGET bullet-float64)
pkg_check_modules(ROT_BULLET32 QUIET IMPORTED_TARGET bullet)
if(ROT_BULLET64_FOUND)
  rot_eco_add(Bullet bullet PkgConfig::ROT_BULLET64)
else()
  rot_eco_skip(Bullet libbullet-dev)
endif()

# tf2 (libtf2-dev): its LinearMath headers only (inline; libtf2 itself is not linked).
pkg_check_modules(ROT_TF2 QUIET tf2)
find_path(ROT_TF2_INCLUDE tf2/LinearMath/Quaternion.h)
if(ROT_TF2_INCLUDE)
  rot_eco_add(tf2 tf2)
  set_source_files_properties(peer_tf2.cpp PROPERTIES COMPILE_DEFINITIONS "ROT_TF2_VERSION=\"${ROT_TF2_VERSION}\"")
else()
  rot_eco_skip(tf2 libtf2-dev)
endif()

# Assimp (libassimp-dev): its math headers only (templates; libassimp itself is not linked).
pkg_check_modules(ROT_ASSIMP QUIET assimp)
find_path(ROT_ASSIMP_INCLUDE assimp/quaternion.inl)
if(ROT_ASSIMP_INCLUDE)
  rot_eco_add(Assimp assimp)
  set_source_files_properties(peer_assimp.cpp PROPERTIES COMPILE_DEFINITIONS "ROT_ASSIMP_VERSION=\"${ROT_ASSIMP_VERSION}\"")
else()
  rot_eco_skip(Assimp libassimp-dev)
endif()

# OpenSceneGraph (libopenscenegraph-dev): osg::Quat, osg::Matrixd; slerp and the matrix
# conversions live in libosg.
pkg_check_modules(ROT_OSG QUIET IMPORTED_TARGET openscenegraph-osg)
if(ROT_OSG_FOUND)
  rot_eco_add(OpenSceneGraph osg PkgConfig::ROT_OSG)
  list(APPEND ROT_ECO_SOURCES osg_naive_adapter_test.cpp)  # the README's walkthrough
else()
  rot_eco_skip(OpenSceneGraph libopenscenegraph-dev)
endif()

# OGRE 1.12 (libogre-1.12-dev): Ogre::Quaternion, Ogre::Matrix3; links libOgreMain.
pkg_check_modules(ROT_OGRE QUIET IMPORTED_TARGET OGRE)
if(ROT_OGRE_FOUND)
  rot_eco_add(OGRE ogre PkgConfig::ROT_OGRE)
else()
  rot_eco_skip(OGRE libogre-1.12-dev)
endif()

# Irrlicht (libirrlicht-dev): quaternion.h and matrix4.h are inline; libIrrlicht is not linked.
find_path(ROT_IRRLICHT_INCLUDE irrlicht/quaternion.h)
if(ROT_IRRLICHT_INCLUDE)
  rot_eco_add(Irrlicht irrlicht)
else()
  rot_eco_skip(Irrlicht libirrlicht-dev)
endif()

# Orocos KDL (liborocos-kdl-dev): KDL::Rotation; links liborocos-kdl (its .pc adds Eigen's path).
pkg_check_modules(ROT_KDL QUIET IMPORTED_TARGET orocos-kdl)
if(ROT_KDL_FOUND)
  rot_eco_add(KDL kdl PkgConfig::ROT_KDL)
else()
  rot_eco_skip(KDL liborocos-kdl-dev)
endif()

# Ceres (libceres-dev): rotation.h is templates; Ceres::ceres brings its include paths (glog).
find_package(Ceres QUIET)
if(Ceres_FOUND)
  rot_eco_add(Ceres ceres Ceres::ceres)
else()
  rot_eco_skip(Ceres libceres-dev)
endif()

# Boost.QVM (libboost-dev, already a rotcheck dependency): header-only.
find_path(ROT_QVM_INCLUDE boost/qvm/quat.hpp)
if(ROT_QVM_INCLUDE)
  rot_eco_add(Boost.QVM qvm)
else()
  rot_eco_skip(Boost.QVM libboost-dev)
endif()

if(ROT_ECO_FOUND)
  message(STATUS "rot_peers_ecosystem: checking ${ROT_ECO_FOUND}")
endif()
rot_add_test(rot_peers_ecosystem SOURCES ${ROT_ECO_SOURCES} LABELS ecosystem LIBS ${ROT_ECO_LIBS})
if(ROT_TEST_COMPILE_OPTIONS)
  target_compile_options(rot_peers_ecosystem PRIVATE -O0)  # as rot_peers: build time over run time
endif()
# The libraries not found, "Lib=package,...": rot_peers_ecosystem --json lists them as not
# installed, with the apt line (peers.json "not_installed").
string(REPLACE ";" "," ROT_ECO_NOT_INSTALLED "${ROT_ECO_SKIPPED}")
target_compile_definitions(rot_peers_ecosystem PRIVATE ROT_ECO_NOT_INSTALLED="${ROT_ECO_NOT_INSTALLED}")

if(ROT_BULLET32_FOUND)
  rot_add_test(rot_peers_ecosystem_bullet_float SOURCES ecosystem_main.cpp differential.cpp peer_findings_test.cpp peer_bullet.cpp bullet_known_answers_test.cpp
               LABELS ecosystem LIBS rapidcheck rot_property_support nlohmann_json::nlohmann_json PkgConfig::ROT_BULLET32)
  if(ROT_TEST_COMPILE_OPTIONS)
    target_compile_options(rot_peers_ecosystem_bullet_float PRIVATE -O0)
  endif()
endif()

# `rotcheck peers --ecosystem`: --json is peers.json, and every failure in it is classified
# (check_ecosystem_json.cmake).
add_test(NAME peers.ecosystemTableIsCompleteAndClassified
         COMMAND ${CMAKE_COMMAND} -DROTCHECK=$<TARGET_FILE:rotcheck> -DOUT=${CMAKE_BINARY_DIR}/peers-ecosystem-out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ecosystem_json.cmake)
set_tests_properties(peers.ecosystemTableIsCompleteAndClassified PROPERTIES LABELS "ecosystem;cli" TIMEOUT 600)

# One target for `make peers`: every ecosystem executable this configuration has.
add_custom_target(rot_ecosystem_peers)
add_dependencies(rot_ecosystem_peers rot_peers_ecosystem)
if(TARGET rot_peers_ecosystem_bullet_float)
  add_dependencies(rot_ecosystem_peers rot_peers_ecosystem_bullet_float)
endif()

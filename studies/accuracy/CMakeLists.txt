# The accuracy study's sources, added to the studies library rot_studies (studies/CMakeLists.txt).
target_sources(rot_studies PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/accuracy.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ops_conversions.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ops_euler.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ops_peers.cpp)
# Eigen and glm only in the peers comparison (ops_peers.cpp), never in src/rot.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
target_link_libraries(rot_studies PRIVATE Eigen3::Eigen glm::glm)

# The accuracy study's sources, added to the studies library rot_studies (studies/CMakeLists.txt).
target_sources(rot_studies PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/accuracy.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ops_conversions.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ops_euler.cpp)

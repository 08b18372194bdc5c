# The resampling study's sources (`rotcheck study resample`, studies/resample/README.md) and the
# reconstruction of dropped frames it shares with `rotcheck resample` (reconstruct.hpp), added
# to the studies library rot_studies (studies/CMakeLists.txt).
# ROT_MOCAP_DIR: the default folder of the CMU clips (data/mocap in the repository).
target_sources(rot_studies PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/reconstruct.cpp ${CMAKE_CURRENT_SOURCE_DIR}/resample.cpp)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/resample.cpp TARGET_DIRECTORY rot_studies
  PROPERTIES COMPILE_DEFINITIONS "ROT_MOCAP_DIR=\"${PROJECT_SOURCE_DIR}/data/mocap\"")

# Known-answer tests of the library (label known-answer), one file per concept.
rot_add_test(rot_known_answer_core
  SOURCES quaternion_test.cpp matrix_test.cpp
  LABELS known-answer
  LIBS rot::multiprecision)

# The counting scalar Counted<double> (counted.hpp): the library instantiates with it and the
# counts of the written-out formulas are the ones read off the code (C24, C25).
# The fast paths of issue 7 against the formulas they replace (fast_paths_test.cpp).
rot_add_test(rot_known_answer_fast_paths
  SOURCES fast_paths_test.cpp
  LABELS known-answer
  LIBS rot::multiprecision)

rot_add_test(rot_known_answer_counted
  SOURCES counted_test.cpp
  LABELS known-answer)
rot_add_test(rot_known_answer_euler
  SOURCES euler_test.cpp
  LABELS known-answer
  LIBS rot::multiprecision)

# The library helper's known-answer tests (one executable per concept so that they compile
# in parallel), each against the MPFR-256 oracle of mp_oracle.hpp.
rot_add_test(rot_known_answer_conversions
  SOURCES conversions_test.cpp
  LABELS known-answer
  LIBS rot::multiprecision)

# BVH reader/writer, forward kinematics and clip blending (issue 9) on the real CMU clips in
# data/mocap (in the repository; a missing clip fails the test).
rot_add_test(rot_known_answer_bvh
  SOURCES bvh_test.cpp
  LABELS known-answer
  LIBS rot::multiprecision)
target_compile_definitions(rot_known_answer_bvh PRIVATE ROT_MOCAP_DIR="${PROJECT_SOURCE_DIR}/data/mocap")
rot_add_test(rot_known_answer_distance
  SOURCES distance_test.cpp
  LABELS known-answer
  LIBS rot::multiprecision)
rot_add_test(rot_known_answer_random
  SOURCES random_test.cpp
  LABELS known-answer
  LIBS rot::multiprecision)
rot_add_test(rot_known_answer_slerp
  SOURCES slerp_test.cpp
  LABELS known-answer
  LIBS rot::multiprecision)

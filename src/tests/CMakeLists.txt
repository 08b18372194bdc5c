# Known-answer tests of the library (label known-answer), one file per concept.
rot_add_test(rot_known_answer_core
  SOURCES quaternion_test.cpp matrix_test.cpp
  LABELS known-answer
  LIBS rot::multiprecision)

# properties: RapidCheck laws over every scalar type, run through GoogleTest (README.md).
#
# rot_property_support: the reusable part (scalar list, oracle, generators, tolerances, the
# rc::check wrapper) and the property bodies in laws/, shared by the GoogleTest suites and by
# `rotcheck prove`. Suites are split over several executables to keep compile times down.
add_library(rot_property_support INTERFACE)
target_include_directories(rot_property_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rot_property_support INTERFACE rot::rot rot::multiprecision rapidcheck GTest::gtest)

rot_add_property(rot_properties_algebra
  SOURCES algebra_test.cpp complex_test.cpp)
rot_add_property(rot_properties_rotation
  SOURCES rotation_test.cpp conversions_test.cpp)
rot_add_property(rot_properties_euler
  SOURCES euler_test.cpp)
rot_add_property(rot_properties_slerp
  SOURCES slerp_test.cpp counterexamples_test.cpp uniform_test.cpp)
rot_add_property(rot_properties_regressions
  SOURCES regressions_test.cpp)
# Rotations from vectors, means and smooth curves (laws/curves.hpp) with their known answers.
rot_add_property(rot_properties_curves
  SOURCES curves_test.cpp curves_known_answers_test.cpp)

# law-power: every law run against a broken implementation (broken/), expected to be falsified
# for its own reason; double only, a few seconds. Not a rot_properties_* executable: `rotcheck
# prove` reads only those.
rot_add_test(rot_law_power
  SOURCES law_power_test.cpp
  LABELS law-power
  LIBS rapidcheck rot_property_support)
# The same for the installable gate's adapter laws (rot_check/laws.hpp): one broken adapter
# of rot's quaternion per law.
rot_add_test(rot_law_power_gate
  SOURCES rot_check/law_power_test.cpp
  LABELS law-power
  LIBS rapidcheck rot_property_support)
# The convention hints (rot_check/hints.hpp) on adapters with one wrong convention each.
rot_add_test(rot_check_hints
  SOURCES rot_check/hints_test.cpp
  LABELS law-power
  LIBS rapidcheck rot_property_support)

// tf2::Quaternion under the adapter laws. The known failures are findings about tf2,
// asserted so that a change in tf2 is noticed.
#include "tf2_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "storage x,y,z,w; constructor Quaternion(x,y,z,w) (Quaternion.h:38)",
    "q1*q2 Hamilton (Quaternion.h:365); quatRotate(q,v) = q v q^-1 active, conjugate inverse (:438, :259)",
    "Matrix3x3 rows m_el[3] (Matrix3x3.h:36); setRotation/getRotation (:148, :245)",
    "slerp: shortest path, theta = acos(|q1.q2|); returns q1 only for theta == 0 (Quaternion.h:316-340)",
    "getRPY(roll,pitch,yaw) = intrinsic ZYX (yaw z, pitch y, roll x); lock: yaw = 0, roll = atan2(m21, m22) (Matrix3x3.h:294-369)",
    "getAngle = 2 acos(w) in [0, 2pi], getAxis = V/sqrt(1-w^2); Quaternion(axis, angle) divides by |axis|; angleShortestPath = "
    "2 acos(|a.b|/|a||b|); normalized() = q/length() (Quaternion.h:63-70, :206-256)"};
// Bug (inaccuracy): getEulerYPR (Matrix3x3.h:309, :333) reads the pitch from m20 alone, by the
// test |m20| >= 1 and -asin(m20): within sqrt(eps) of the lock m20 rounds to +-1 and the pitch
// loses up to sqrt(eps). Seed 20260001: b = -pi/2 + 2^-42 gives (0, -pi/2, 0), 1024 eps off.
// Bug: slerp (Quaternion.h:316-339) returns *this, whatever t, when theta =
// angleShortestPath(q)/2 is 0 (:319, :338); angleShortestPath is 2 acos(q1.q2/s) (:220-227),
// and acos of a dot within eps of 1 is 0 for angles below about sqrt(eps). Seed 20260001
// (close endpoints): q0 = (2.9e-11, 1, 0, 0), q1 = (-2.9e-11, 1, 0, 0), slerp(q0, q1, 1) = q0,
// 262144 eps off.
const std::string slerp_close =
    "bug: slerp returns *this, whatever t, when theta = angleShortestPath/2 is 0 (Quaternion.h:319, :338), which its "
    "acos (Quaternion.h:225-227) gives for endpoints closer than about sqrt(eps)";
const std::vector<rot::check::known_failure> known = {
    {"eulerAnglesReproduceTheRotation",
     "bug: getRPY/getEulerYPR (Matrix3x3.h:309, :333) take the pitch from m20 alone (|m20| >= 1 test, -asin(m20)): "
     "near gimbal lock the pitch loses sqrt(eps), the rebuilt rotation is ~1024 eps off; once m20 rounds to +-1 the lock "
     "branch (Matrix3x3.h:309-326) sets yaw = 0 and roll = atan2(m21, m22) of two rounding-noise entries, and the "
     "rotation rebuilt can be wrong by O(1) (the differential's worst ZYX input)"},
    {"slerpStartsAtTheFirstAndEndsAtTheSecond", slerp_close},
    {"slerpMatchesTheShortestGeodesic", slerp_close},
    {"slerpHasConstantAngularSpeed", slerp_close},
    // Bug (inaccuracy): getAngle() = 2 acos(w) (Quaternion.h:230-234) loses sqrt(eps) where w is
    // near 1. Seed 20260001: q = (0.99999853968513674, 0.001708984375, 0, 0) (|V| = 7/256*2^-4)
    // gives 0.0034179704137693389 for 0.0034179704137711612: 8.2 eps, bound 5.7 (w = 1 exactly,
    // |V| up to ~1e-8, gives 0: millions of eps).
    {"rotationAngleMatchesTheOracle",
     "bug: getAngle() = 2 acos(w) (Quaternion.h:230-234) loses sqrt(eps) for small angles (w near 1): 8.2 eps at an angle of "
     "3.4e-3, the whole angle once w rounds to 1"},
    // Bug (inaccuracy): the same getAngle(), with getAxis() (Quaternion.h:249-256) returning
    // (1, 0, 0) for 1 - w^2 < 10 eps. Seed 20260001: q = (0.99999999953433871, 3.0517578125e-05,
    // 0, 0) gives angle 6.103515625236848e-05 about (1, 0, 0); the rotation back is 16 eps off,
    // bound 5.9.
    {"axisAngleReproducesTheRotation",
     "bug: getAngle() = 2 acos(w) (Quaternion.h:230-234) and getAxis()'s (1, 0, 0) below 1 - w^2 = 10 eps (:249-256): "
     "small rotations come back 16 eps to millions of eps off"},
    // Bug (inaccuracy): angleShortestPath = 2 acos(|a.b|/(|a||b|)) (Quaternion.h:220-228): the dot
    // rounds to 1 for rotations closer than ~1e-8. Seed 20260001: a = 1, b = (1, 2.3e-10, 0, 0)
    // gives 0 for 4.66e-10: 2.1e6 eps, bound 15.8.
    {"angularDistanceMatchesTheOracle",
     "bug: angleShortestPath = 2 acos(|a.b|/(|a||b|)) (Quaternion.h:220-228) returns 0 for rotations closer than ~1e-8 "
     "(2.1e6 eps at 4.7e-10)"}};
const bool registered = rot_peers::add_peer<tf2::Quaternion>("tf2", ROT_TF2_VERSION, conventions, known);
}  // namespace

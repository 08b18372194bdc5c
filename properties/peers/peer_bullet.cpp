// Bullet's btQuaternion under the adapter laws, for the btScalar of this executable's build
// (double in rot_peers_ecosystem, float in rot_peers_ecosystem_bullet_float; ecosystem.cmake).
// The known failures are findings about Bullet, asserted so that a change in Bullet is noticed.
#include "bullet_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "storage x,y,z,w; constructor btQuaternion(x,y,z,w) (btQuaternion.h:82)",
    "q1*q2 Hamilton (btQuaternion.h:712); quatRotate(q,v) = q v q^-1 active, conjugate inverse (:926, :497)",
    "btMatrix3x3 rows m_el[3] (btMatrix3x3.h:52); setRotation/getRotation (:215, :420)",
    "slerp: shortest path; returns q1 for |q1.q2| >= 1-SIMD_EPSILON (btQuaternion.h:577-605)",
    "getEulerYPR = intrinsic ZYX (yaw z, pitch y, roll x), atan2/asin/atan2 (btMatrix3x3.h:526)",
    "getAngle = 2 acos(w) in [0, 2pi], getAxis = V/sqrt(1-w^2); btQuaternion(axis, angle) divides by |axis|; angleShortestPath = "
    "2 acos(|a.b|/|a||b|); normalized() = q/length() (btQuaternion.h:108-115, :442-493)"};
// Bug: getEulerYPR (btMatrix3x3.h:529-531) takes yaw = atan2(m10, m00) and roll = atan2(m21, m22),
// four entries that are all O(cos pitch), i.e. rounding noise at and near pitch = +-pi/2, and
// pitch = asin(-m20), which loses sqrt(eps) there; the entries that carry yaw +- roll at the
// lock (m01, m02, m11, m12) are never read. Seed 20260001: b = -pi/2 + 2^-42 gives
// (pi, -pi/2, pi), 1024 eps off (double); at the lock with c = 1/4096, 2047 eps off (float).
// Bug: slerp (btQuaternion.h:577-605) returns *this unchanged, whatever t, once
// |q1.q2|/(|q1||q2|) >= 1 - SIMD_EPSILON (:585, :604), against its own comment "if t=1 the
// result is q" (:575): for endpoints within about 2 sqrt(2 eps) of each other slerp(a, b, 1)
// is a. Seed 20260001 (close endpoints): q0 = (2.9e-11, 1, 0, 0), q1 = (-2.9e-11, 1, 0, 0),
// slerp(q0, q1, 1) = q0, 262144 eps off (double); the float build fails the same three laws.
const std::string slerp_close =
    "bug: slerp returns the first endpoint unchanged, whatever t, once |q1.q2| >= 1 - SIMD_EPSILON (btQuaternion.h:585, :604), "
    "against its comment 'if t=1 the result is q' (btQuaternion.h:575)";
const std::vector<rot::check::known_failure> known = {
    {"eulerAnglesReproduceTheRotation",
     "bug: getEulerYPR (btMatrix3x3.h:529-531) reads yaw and roll from atan2 of O(cos pitch) entries and pitch from asin(-m20): "
     "at and near gimbal lock the angles do not reproduce the rotation"},
    {"slerpStartsAtTheFirstAndEndsAtTheSecond", slerp_close},
    {"slerpMatchesTheShortestGeodesic", slerp_close},
    {"slerpHasConstantAngularSpeed", slerp_close},
    // Bug (inaccuracy): getAngle() = 2 acos(w) (btQuaternion.h:468-472) loses sqrt(eps) near
    // w = 1. Seed 20260001: double, q = (0.99999853968513674, 0.001708984375, 0, 0) gives
    // 0.0034179704137693389 for 0.0034179704137711612, 8.2 eps (bound 5.7); float, q = (1,
    // 1.22070312e-4, 0, 0) gives 0 for 2.44140625e-4, 2048 eps.
    {"rotationAngleMatchesTheOracle",
     "bug: getAngle() = 2 acos(w) (btQuaternion.h:468-472) loses sqrt(eps) for small angles: 8.2 eps (double) at 3.4e-3, "
     "the whole angle (2048 eps, float) once w rounds to 1"},
    // Bug (inaccuracy): getAngle() again, and getAxis() (btQuaternion.h:486-493) returning (1, 0, 0)
    // below 1 - w^2 = 10 SIMD_EPSILON. Seed 20260001: double, q = (0.99999999953433871,
    // 3.0517578125e-05, 0, 0), 16 eps off (bound 5.9); float, q = (1, 3.81469727e-06, 0, 0) gives
    // angle 0, 32 eps off.
    {"axisAngleReproducesTheRotation",
     "bug: getAngle() = 2 acos(w) (btQuaternion.h:468-472) and getAxis()'s (1, 0, 0) below 1 - w^2 = 10 SIMD_EPSILON "
     "(:486-493): small rotations come back 16 eps (double) to 32 eps (float) off and more"},
    // Bug (inaccuracy): angleShortestPath = 2 acos(|a.b|/(|a||b|)) (btQuaternion.h:457-466).
    // Seed 20260001: double, a = 1, b = (1, 2.3e-10, 0, 0) gives 0 for 4.66e-10, 2.1e6 eps
    // (bound 15.8); float, a = (1, 3.7e-9, 0, 0), b = (1, 1.22074038e-4, 0, 0) gives 0 for
    // 2.44e-4, 2048 eps.
    {"angularDistanceMatchesTheOracle",
     "bug: angleShortestPath = 2 acos(|a.b|/(|a||b|)) (btQuaternion.h:457-466) returns 0 for close rotations "
     "(2.1e6 eps at 4.7e-10 in double, 2048 eps at 2.4e-4 in float)"}};
const bool registered = rot_peers::add_peer<btQuaternion>("Bullet", rot_peers::bullet_version(), conventions, known);
}  // namespace

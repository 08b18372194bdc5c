// glm's dquat and quat under the adapter laws. The known failures are findings about glm
// (README.md), asserted so that a change in glm is noticed.
#include "glm_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "storage x,y,z,w; constructor qua(w,x,y,z)",
    "q1*q2 Hamilton, q*v active; mat3_cast/quat_cast column-major m[col][row]",
    "slerp: shortest path; mix() for x.y > 1-eps without renormalising (glm::mix is not checked)",
    "eulerAngles = (pitch x, yaw y, roll z), R = Rz(roll) Ry(yaw) Rx(pitch): intrinsic ZYX (roll, yaw, pitch)",
    "angle(q) of q itself in [0, 2pi], axis(q) = V/sqrt(1-w^2), angleAxis(a, n) with n unit, normalize (ext/quaternion_*.inl)"};
// yaw() = asin(-2(xz - wy)) loses sqrt(eps) of the middle angle near +-pi/2, and pitch()/roll()
// at the lock are atan2 of two rounding-noise values; the rotation rebuilt from the angles
// is off by ~1e-13 (double, 1e-10 from lock) up to a half turn (float, at lock).
const rot::check::known_failure euler_lock{"eulerAnglesReproduceTheRotation",
                                           "bug: eulerAngles near gimbal lock does not reproduce the rotation: yaw() is asin of the "
                                           "middle angle's sine (gtc/quaternion.inl:37), pitch() and roll() atan2 of rounding noise "
                                           "(gtc/quaternion.inl:18, :31)"};
// pitch() at the singularity returns 2*atan2(x, w), in (-2pi, 2pi]: outside atan2's range.
const rot::check::known_failure euler_range{"eulerAnglesAreInTheDeclaredRanges",
                                            "bug: pitch() at gimbal lock returns 2*atan2(x, w) (gtc/quaternion.inl:28-29), in (-2pi, 2pi], "
                                            "outside atan2's [-pi, pi]"};
// Bug: angle(q) (quaternion_trigonometric.inl:8-10) takes 2 asin(|V|) whenever |w| > cos(1/2),
// whatever the sign of w: for w < -cos(1/2) it returns the rotation's angle theta, while
// axis(q) (:17-24) returns V/|V|, the axis of q itself, whose angle is 2pi - theta: (angle(q),
// axis(q)) is the inverse rotation. (For w > -cos(1/2) the acos branch returns q's own angle,
// so angle(q) jumps from ~1.0 to ~5.3 at w = -cos(1/2).) Seed 20260001: q = unit(-2, 1, 0, 0)
// = (-0.894, 0.447, 0, 0) gives (0.927, (1, 0, 0)), the rotation back is (0.894, 0.447, 0, 0)
// against +-q: 4.03e15 eps off (double; float 7.5e6 eps), bound 5.9. Seen at 3000 cases too
// (seed 7): near w = +-1 axis(q) = V/sqrt(1 - w^2) is off unit length, 1 - w^2 having lost its
// digits (|axis| = 1.0039 at an angle of 1.6e-7: 7.3e8 eps, double).
const rot::check::known_failure axis_angle{"axisAngleReproducesTheRotation",
                                           "bug: angle(q) takes 2 asin(|V|) for |w| > cos(1/2) whatever the sign of w "
                                           "(quaternion_trigonometric.inl:8-10) while axis(q) keeps q's own axis (:17-24): for "
                                           "w < -cos(1/2) the pair is the inverse rotation; near w = +-1 the axis V/sqrt(1 - w^2) is off unit length"};
const std::vector<rot::check::known_failure> known_double = {euler_lock, euler_range, axis_angle};
const std::vector<rot::check::known_failure> known_float = {euler_lock, euler_range, axis_angle};
const bool registered_d = rot_peers::add_peer<glm::dquat>("glm", rot_peers::glm_version(), conventions, known_double);
const bool registered_f = rot_peers::add_peer<glm::quat>("glm", rot_peers::glm_version(), conventions, known_float);
}  // namespace

// glm's dquat and quat under the adapter laws. The known failures are findings about glm
// (README.md), asserted so that a change in glm is noticed.
#include "glm_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "storage x,y,z,w; constructor qua(w,x,y,z)",
    "q1*q2 Hamilton, q*v active; mat3_cast/quat_cast column-major m[col][row]",
    "slerp: shortest path; mix() for x.y > 1-eps without renormalising (glm::mix is not checked)",
    "eulerAngles = (pitch x, yaw y, roll z), R = Rz(roll) Ry(yaw) Rx(pitch): intrinsic ZYX (roll, yaw, pitch)"};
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
const std::vector<rot::check::known_failure> known_double = {euler_lock, euler_range};
const std::vector<rot::check::known_failure> known_float = {euler_lock, euler_range};
const bool registered_d = rot_peers::add_peer<glm::dquat>("glm", rot_peers::glm_version(), conventions, known_double);
const bool registered_f = rot_peers::add_peer<glm::quat>("glm", rot_peers::glm_version(), conventions, known_float);
}  // namespace

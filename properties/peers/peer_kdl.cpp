// Orocos KDL's KDL::Rotation (matrix-first) under the adapter laws. The known failures are
// findings about KDL, asserted so that a change in KDL is noticed.
#include "kdl_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "matrix-first: the type is KDL::Rotation, data[i*3+j] row i column j (frames.hpp:304, frames.inl:488)",
    "in/out through Rotation::Quaternion(x,y,z,w) and GetQuaternion (frames.hpp:417-423)",
    "R*v active on columns (frames.inl:526); a*b matrix product; Inverse() the transpose (frames.inl:637)",
    "no SLERP: a * Rot2(axis, t*angle) of (a^-1 b).GetRotAngle (frames.hpp:370-387), angle in [0, pi]",
    "GetRPY = intrinsic ZYX (yaw, pitch, roll) (frames.hpp:437-455); GetEulerZYZ = intrinsic ZYZ (frames.hpp:400-415)",
    "GetRotAngle in [0, pi] (frames.hpp:379-387); Rot(axis, angle), axis need not be unit (:366-370); GetRot() rotation "
    "vector (:375-377)"};
// Documented convention (matrix-first): a KDL::Rotation does not carry the quaternion's sign;
// GetQuaternion (frames.hpp:421-423) picks one, so the laws that compare quaternions exactly
// (not up to sign) fail on sign alone. Seed 20260001: q = (-1, -3.7e-9, 0, 0) reads back as
// (1, 3.7e-9, 0, 0); compose(1, -k) gives +k; slerp(q, q, 0) of q = (-h, h, 0, 0) gives -q.
const std::string sign = "documented convention: matrix-first, the sign of q is not stored; GetQuaternion picks one (frames.hpp:421-423)";
// Bug (inaccuracy, marginal): near the lock GetRPY's yaw and roll come out of matrix entries
// of size cos(pitch) that carry rounding noise of the quaternion-to-matrix step (GetRPY is
// compiled in frames.cpp, not installed; checked with a standalone program: no snapping to
// roll = 0 before the exact lock). Seed 20260001: yaw 0, pitch -pi/2 + 2^-41, roll 40/4096
// come back as (40/4096, -pi/2 + 2^-41, 0), yaw and roll swapped: 20.0 eps off, bound 19.8.
const std::vector<rot::check::known_failure> known = {
    {"componentsRoundTripExactly", sign},
    {"compositionMatchesTheHamiltonProduct", sign},
    {"compositionIsAssociative", sign},
    {"inverseMatchesTheOracle", sign},
    {"slerpStartsAtTheFirstAndEndsAtTheSecond", sign},
    {"slerpMatchesTheShortestGeodesic", sign},
    {"slerpHasConstantAngularSpeed", sign},
    {"eulerAnglesReproduceTheRotation",
     "bug (inaccuracy, marginal): near gimbal lock GetRPY (frames.hpp:455) splits yaw and roll from O(cos pitch) matrix "
     "entries: 20.0 eps off against the bound 19.8 at pitch = -pi/2 + 2^-41"},
    // Documented convention: GetRotAngle(axis, eps = epsilon) (frames.hpp:379-387) treats a rotation
    // within eps of the identity as angle 0 with axis +-Z. Seed 20260001: q = (1, 9.3e-10, 0, 0)
    // gives angle 0 for 1.86e-9: 8.4e6 eps, bound 5.7 (and, as an axis-angle pair, (0, (0, 0, 1)):
    // the rotation back 4.2e6 eps off, bound 5.9).
    {"rotationAngleMatchesTheOracle",
     "documented convention: GetRotAngle(axis, eps = epsilon) returns angle 0 for rotations within eps of the identity "
     "(frames.hpp:379-387): 1.9e-9 reads as 0"},
    {"axisAngleReproducesTheRotation",
     "documented convention: GetRotAngle(axis, eps = epsilon) returns angle 0 and axis +-Z within eps of the identity "
     "(frames.hpp:379-387)"},
    // Bug: GetRot() (frames.hpp:375-377), "a vector with the direction of the equiv. axis and its
    // norm is angle", is 0 for small rotations, which its comment does not state. Seed 20260001:
    // q = (1, 9.3132257461547852e-10, 0, 0) gives (0, 0, 0) for (1.86e-9, 0, 0): relative error 1,
    // 4.5e15 eps against the bound 7.55.
    {"rotationVectorMatchesTheOracle",
     "bug: GetRot() (frames.hpp:375-377) returns the zero vector for a rotation by 1.9e-9 (relative error 1); its comment "
     "promises the axis times the angle"}};
const bool registered = rot_peers::add_peer<KDL::Rotation>("KDL", KDL_VERSION_STRING, conventions, known);
}  // namespace

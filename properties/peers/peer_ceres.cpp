// Ceres' rotation.h (on T[4], rot_peers::CeresQuat) under the adapter laws, double and float.
// The known failures are findings about Ceres, asserted so that a change in Ceres is noticed.
#include "ceres_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "T[4] = w,x,y,z (rotation.h:470-492, :559-568)",
    "QuaternionProduct(z,w) Hamilton z.w (rotation.h:559); UnitQuaternionRotatePoint = R(q) pt, unit q (:176-188)",
    "QuaternionToRotation writes ROW major (:165-170); RotationMatrixToQuaternion(const T*) reads COLUMN major (:99-103): "
    "from_matrix uses RowMajorAdapter3x3",
    "no SLERP: a*exp(t log(a* b')), b' = +-b with a.b' >= 0, via QuaternionToAngleAxis/AngleAxisToQuaternion",
    "no Euler extraction (only EulerAnglesToRotationMatrix)",
    "rotation vector: QuaternionToAngleAxis (|v| <= pi) and AngleAxisToQuaternion (rotation.h:249-321)"};
// Bug: QuaternionToAngleAxis's branch for |V|^2 = 0 (rotation.h:312-320, reached when the
// squares underflow) returns 2V, without the w < 0 flip of the main branch (:303-305): for w < 0
// it is the inverse rotation. Seed 20260001: double, q = (-1, -6.9461210921408671e-164, -0, -0)
// gives (-1.389e-163, 0, 0) for (+1.389e-163, 0, 0): relative error 2 (9.0e15 eps, bound 7.55);
// float, q = (-1, -8.27180613e-25, 0, 0), the same (1.7e7 eps).
const rot::check::known_failure rotvec_sign{
    "rotationVectorMatchesTheOracle",
    "bug: QuaternionToAngleAxis's |V|^2 = 0 branch (rotation.h:312-320, squares underflowed) returns 2V without the w < 0 "
    "flip of the main branch (:303-305): for q = (-1, -tiny) the rotation vector of the inverse rotation"};
const std::vector<rot::check::known_failure> known_double = {rotvec_sign};
const std::vector<rot::check::known_failure> known_float = {rotvec_sign};
const bool registered_d = rot_peers::add_peer<rot_peers::CeresQuat<double>>("Ceres", CERES_VERSION_STRING, conventions, known_double);
const bool registered_f = rot_peers::add_peer<rot_peers::CeresQuat<float>>("Ceres", CERES_VERSION_STRING, conventions, known_float);
}  // namespace

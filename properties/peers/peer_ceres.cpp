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
    "no Euler extraction (only EulerAnglesToRotationMatrix)"};
const std::vector<rot::check::known_failure> known_double = {};
const std::vector<rot::check::known_failure> known_float = {};
const bool registered_d = rot_peers::add_peer<rot_peers::CeresQuat<double>>("Ceres", CERES_VERSION_STRING, conventions, known_double);
const bool registered_f = rot_peers::add_peer<rot_peers::CeresQuat<float>>("Ceres", CERES_VERSION_STRING, conventions, known_float);
}  // namespace

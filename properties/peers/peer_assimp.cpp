// Assimp's aiQuaterniont<double> and aiQuaterniont<float> under the adapter laws. The known
// failures are findings about Assimp, asserted so that a change in Assimp is noticed.
#include "assimp_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "members w,x,y,z; constructor aiQuaterniont(w,x,y,z) (quaternion.h:68, :125)",
    "q1*q2 Hamilton (quaternion.inl:280); Rotate(v) = q v q* active (:300); no inverse, the conjugate is used",
    "aiMatrix3x3t row-major a1..c3 (matrix3x3.h:62); GetMatrix assumes |q| = 1 (quaternion.inl:170); Shepperd from matrix (:107)",
    "Interpolate: shortest path; linear blend without renormalising for 1 - cos(theta) <= 1e-4 (quaternion.inl:222-259)",
    "Decompose: Euler (x,y,z) with M = Rz Ry Rx = intrinsic ZYX (z,y,x) (matrix4x4.inl:416-465)"};
// Bug (inaccuracy): Decompose takes the middle angle as asin(-m20) (matrix4x4.inl:439), whose
// condition number 1/cos(y) grows without bound at the lock; within sqrt(eps) of it m20 rounds
// to -+1. Seed 20260001: double, y = -pi/2 + 2^-42 returned as -pi/2, 1024 eps off; float,
// y = -pi/2 + 2^-5, 21.2 eps against the bound 20.5.
const rot::check::known_failure euler_asin{"eulerAnglesReproduceTheRotation",
                                           "bug: aiMatrix4x4t::Decompose takes the middle angle as asin(-m20) (matrix4x4.inl:439): "
                                           "near gimbal lock it loses up to sqrt(eps), the rebuilt rotation is beyond the bound"};
// Bug (inaccuracy): Interpolate (quaternion.inl:222-259) blends linearly for 1 - cos(theta) <=
// 1e-4 (:240, :248) and does not normalise: the result's norm is short by about
// t(1-t)(1 - cos theta). Seed 20260001 (close endpoints, double): q1 = q0 (1, 6.1e-5, 0, 0)
// (|V| = 2^-14), t = 1/1024: 8184 eps off, the norm defect t(1-t)(1 - cos theta) exactly.
const rot::check::known_failure slerp_lerp{"slerpMatchesTheShortestGeodesic",
                                           "bug: Interpolate switches to a linear blend it does not normalise for 1 - cos(theta) <= "
                                           "1e-4 (quaternion.inl:240, :248): the result is short of unit norm by t(1-t)(1-cos theta)"};
const std::vector<rot::check::known_failure> known_double = {euler_asin, slerp_lerp};
const std::vector<rot::check::known_failure> known_float = {euler_asin};
const bool registered_d = rot_peers::add_peer<aiQuaterniont<double>>("Assimp", ROT_ASSIMP_VERSION, conventions, known_double);
const bool registered_f = rot_peers::add_peer<aiQuaterniont<float>>("Assimp", ROT_ASSIMP_VERSION, conventions, known_float);
}  // namespace

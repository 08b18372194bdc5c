// Irrlicht's irr::core::quaternion (f32) under the adapter laws. The known failures are
// findings about Irrlicht, asserted so that a change in Irrlicht is noticed.
#include "irrlicht_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "members X,Y,Z,W; constructor quaternion(x,y,z,w) (quaternion.h:34, :179)",
    "a*b = Hamilton b.a: a applied first (quaternion.h:294-303); compose(a, b) = b*a; q*v active (:634)",
    "matrix4 M[row*4+col] on row vectors (matrix4.h:69, :1101): getMatrix is the transpose of the column-vector matrix",
    "slerp: shortest path by negating q1; unnormalised lerp for q1.q2 > 0.95 (quaternion.h:531-552)",
    "toEuler = intrinsic ZYX (Z, Y, X); lock branch within 1e-6 of +-1 (quaternion.h:596-631)"};
// Seed 20260001 counterexamples: from_matrix of the half turn (0, h, h, 0) gives the identity;
// slerp(1, (-1, -3.7e-9, 0, 0), 0) = -1; toEuler at b = -pi/2 + 2^-6 is 33 eps off (bound 20.7);
// toEuler of R_y(-pi/2) (q = (-h, 0, h, 0)) returns Z = 2 atan2(X, W) = 2 pi.
const std::string slerp_sign =
    "bug: slerp makes the path short by negating q1, not q2 (quaternion.h:537-541), so slerp(q1, q2, 0) = -q1 where its "
    "comment promises q1 (:146-148); and for q1.q2 > 0.95 it is an unnormalised lerp (:550-551, KAT)";
const std::vector<rot::check::known_failure> known = {
    {"matrixRoundTripReturnsTheRotation",
     "bug: quaternion(matrix4) takes the trace branch when trace + 1 > 0 (quaternion.h:236-238), also when it is rounding "
     "noise: a half turn reads back as the identity"},
    {"slerpStartsAtTheFirstAndEndsAtTheSecond", slerp_sign},
    {"slerpMatchesTheShortestGeodesic", slerp_sign},
    {"slerpHasConstantAngularSpeed", slerp_sign},
    {"eulerAnglesReproduceTheRotation",
     "bug: toEuler takes Y = asin(2(YW - XZ)) from f32 products (quaternion.h:602, :629): near gimbal lock the pitch loses "
     "accuracy (1/cos(Y) amplification), and within 1e-6 of the lock it is set to +-pi/2 exactly"},
    {"eulerAnglesAreInTheDeclaredRanges",
     "bug: toEuler at gimbal lock returns Z = -+2 atan2(X, W) (quaternion.h:607, :616), in (-2pi, 2pi], outside atan2's [-pi, pi]"}};
const bool registered = rot_peers::add_peer<irr::core::quaternion>("Irrlicht", IRRLICHT_SDK_VERSION, conventions, known);
}  // namespace

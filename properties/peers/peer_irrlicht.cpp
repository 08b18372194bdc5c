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
    "toEuler = intrinsic ZYX (Z, Y, X); lock branch within 1e-6 of +-1 (quaternion.h:596-631)",
    "toAngleAxis: 2 acosf(W) in [0, 2pi], V/|V|; fromAngleAxis with a unit axis; normalize; nlerp = lerp (unnormalised, "
    "signs as given) then normalize (quaternion.h:510-594)"};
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
     "bug: toEuler at gimbal lock returns Z = -+2 atan2(X, W) (quaternion.h:607, :616), in (-2pi, 2pi], outside atan2's [-pi, pi]"},
    // Bug: the same trace branch (quaternion.h:236-238) near the half turn: 1 + trace = 4w^2 is
    // tiny and carries the entries' rounding. Seed 20260001: the rounded matrix of a rotation by
    // pi - 2^-7 about (0, 4, 6) gives w = 0.00391007448 for 0.00390623999: 32.2 eps, bound 6.6.
    {"matrixNearTheHalfTurnGivesTheRotation",
     "bug: quaternion(matrix4) takes the trace branch whenever trace + 1 > 0 (quaternion.h:236-238): near the half turn "
     "w = sqrt(1 + trace)/2 comes from a cancelled sum (32 eps off at pi - 2^-7)"},
    // Bug (inaccuracy): toAngleAxis's angle = 2 acosf(W) (quaternion.h:589) is 0 once W rounds to 1.
    // Seed 20260001: q = (1, 1.22070312e-4, 0, 0) gives 0 for 2.44140625e-4: 2048 eps, bound 5.7.
    {"rotationAngleMatchesTheOracle",
     "bug: toAngleAxis takes angle = 2 acosf(W) (quaternion.h:589): small angles lose sqrt(eps), 0 once W rounds to 1 "
     "(2048 eps at 2.4e-4)"},
    // Bug (inaccuracy): the same acosf. Seed 20260001: q = (1, 7.62939453e-06, 0, 0) comes back
    // as angle 0: the rotation back is 64 eps off, bound 5.9.
    {"axisAngleReproducesTheRotation",
     "bug: toAngleAxis takes angle = 2 acosf(W) (quaternion.h:589): a rotation by 1.5e-5 comes back as angle 0 (64 eps off)"}};
const bool registered = rot_peers::add_peer<irr::core::quaternion>("Irrlicht", IRRLICHT_SDK_VERSION, conventions, known);
}  // namespace

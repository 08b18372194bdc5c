// OpenSceneGraph's osg::Quat under the adapter laws. The known failures are findings about
// OSG, asserted so that a change in OSG is noticed.
#include "osg_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "storage x,y,z,w; constructor Quat(x,y,z,w) (Quat:48)",
    "a*b = Hamilton b.a: a applied first (Quat:202-208); compose(a, b) = b*a; q*v active (Quat:385)",
    "Matrixd _mat[row][col] on row vectors, v*M (Matrixd:626, :798): the transpose of the column-vector matrix",
    "slerp(t, from, to): arc not stated in the header (Quat:367); the KAT shows the shorter",
    "no Euler extraction"};
// Bug (inaccuracy): for close endpoints slerp returns a linear blend it does not normalise.
// slerp is compiled into libosg (Quat.cpp, not installed); the header (Quat:367-369) states
// only the endpoints, so the behaviour is the one measured. Seed 20260001 (close endpoints):
// q0 = 1, q1 = (0.9999999995, 3.05e-5, 0, 0) (|V| = 2^-15), t = 1/1024: 2046 eps off, which is
// the norm defect t(1-t)(1 - cos theta) of an unnormalised lerp.
const std::vector<rot::check::known_failure> known = {
    {"slerpMatchesTheShortestGeodesic",
     "bug: slerp(t, from, to) (Quat:367-369; compiled in libosg's Quat.cpp) returns an unnormalised linear blend for close "
     "endpoints: short of unit norm by t(1-t)(1-cos theta), measured against MPFR"}};
const bool registered = rot_peers::add_peer<osg::Quat>("OpenSceneGraph", rot_peers::osg_version(), conventions, known);
}  // namespace

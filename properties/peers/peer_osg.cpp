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
const std::vector<rot::check::known_failure> known = {};
const bool registered = rot_peers::add_peer<osg::Quat>("OpenSceneGraph", rot_peers::osg_version(), conventions, known);
}  // namespace

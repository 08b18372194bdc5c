// Boost.QVM's quat<double> and quat<float> under the adapter laws. The known failures are
// findings about Boost.QVM, asserted so that a change in Boost is noticed.
#include "qvm_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "quat<T> = T a[4], a[0] the scalar (quat.hpp:20, quat_access.hpp:114)",
    "a*b Hamilton (quat_operations.hpp:579-597); q*v active (quat_vec_operations.hpp:26); inverse = conj/|q|^2 (:440)",
    "mat<T,3,3> a[row][col] (mat.hpp:23); convert_to quat->mat (gen/mat_operations3.hpp:1122), mat->quat Shepperd (quat_operations.hpp:124)",
    "slerp: no sign flip, the arc the signs give; normalised lerp for a.b >= 1 (quat_operations.hpp:712-729)",
    "no Euler extraction"};
// Bug: slerp (quat_operations.hpp:712-729) has no sign flip and no antipodal branch: for
// a.b < 0 it takes the longer arc, and for b = -a (theta = acos(-1) = pi) it divides by
// sin(fl(pi)) ~ 1e-16. Seed 20260001: slerp(1, -1, 1/1024) = (0.0078, 0, 0, 0) (double),
// slerp(1, (-1, -3.7e-9, 0, 0), 1/1024) has x = -93325; an antipodal pair gives (0, 0, 0, 0).
const std::string why =
    "bug: slerp (quat_operations.hpp:712-729) does not flip the sign for a.b < 0 (longer arc; `sc` stays one, :718) and "
    "divides by sin(acos(a.b)) ~ 1e-16 for antipodal endpoints: slerp(q, -q, t) is far from +-q";
const std::vector<rot::check::known_failure> known = {
    {"slerpStartsAtTheFirstAndEndsAtTheSecond", why}, {"slerpMatchesTheShortestGeodesic", why}, {"slerpHasConstantAngularSpeed", why}};
const std::vector<rot::check::known_failure>& known_double = known;
const std::vector<rot::check::known_failure>& known_float = known;
const bool registered_d = rot_peers::add_peer<boost::qvm::quat<double>>("Boost.QVM", rot_peers::boost_version(), conventions, known_double);
const bool registered_f = rot_peers::add_peer<boost::qvm::quat<float>>("Boost.QVM", rot_peers::boost_version(), conventions, known_float);
}  // namespace

// OpenSceneGraph's osg::Quat (value_type double, /usr/include/osg/Quat:38; there is no float
// quaternion) under the adapter laws, with osg::Matrixd for the matrices. slerp and the
// matrix conversions are compiled into libosg (Quat.cpp, Matrix_implementation.cpp, not
// installed): for those the headers' comments are quoted and the behaviour is established by
// osg_known_answers_test.cpp, not assumed.
//
// Conventions, read from /usr/include/osg (checked in osg_known_answers_test.cpp):
// - Storage x, y, z, w: Quat(x, y, z, w) fills _v[0..3] (Quat:48-54).
// - a * b is NOT the Hamilton product a·b: operator* (Quat:202-208) computes
//   x = b.w a.x + b.x a.w + b.y a.z − b.z a.y, i.e. the Hamilton product b·a — a is applied
//   first, as OSG's row vectors (v * M1 * M2) compose. compose(a, b) here is b * a.
// - q * v (Quat:385-395, "nVidia SDK implementation") is v + 2w(q×v) + 2q×(q×v): the active
//   rotation q v q* of a unit q.
// - inverse() = conj() / length2() (Quat:315-319).
// - Matrixd stores _mat[row][col] (Matrixd:53, :407) and acts on row vectors:
//   v * M = M.preMult(v), (v M)_j = Σ_i v_i M(i, j) (Matrixd:626-631, :798-801). Its M is
//   the transpose of the column-vector matrix: rot's m[r][c] = M(c, r). Matrixd(q) is
//   makeRotate(q) (Matrixd:38, :118); getRotate() "assumes a non-scaled matrix" (Matrixd:336-340).
// - slerp(t, from, to): "As t goes from 0 to 1, the Quat object goes from from to to"
//   (Quat:367-369); which arc it takes is not stated in the header (the KAT: the shorter).
// - No Euler-angle extraction in the headers.
#pragma once

#include <osg/Matrixd>
#include <osg/Quat>
#include <osg/Version>

#include <string>

#include "../rot_check/adapter.hpp"

namespace rot_peers {
inline std::string osg_version() {
  return std::to_string(OPENSCENEGRAPH_MAJOR_VERSION) + "." + std::to_string(OPENSCENEGRAPH_MINOR_VERSION) + "." +
         std::to_string(OPENSCENEGRAPH_PATCH_VERSION);
}
}  // namespace rot_peers

template <>
struct rot::check::adapter<osg::Quat> {
  using S = osg::Quat::value_type;
  using scalar = S;
  using Q = osg::Quat;
  static std::string name() { return "osg::Quat"; }
  static Q from_wxyz(S w, S x, S y, S z) { return Q(x, y, z, w); }
  static std::array<S, 4> to_wxyz(const Q& q) { return {q.w(), q.x(), q.y(), q.z()}; }
  static Q compose(const Q& a, const Q& b) { return b * a; }  // OSG's b * a is Hamilton a·b
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const osg::Vec3d r = q * osg::Vec3d(v[0], v[1], v[2]);
    return {r.x(), r.y(), r.z()};
  }
  static Q inverse(const Q& q) { return q.inverse(); }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    const osg::Matrixd m(q);  // row-vector convention: the transpose of rot's
    return {{{m(0, 0), m(1, 0), m(2, 0)}, {m(0, 1), m(1, 1), m(2, 1)}, {m(0, 2), m(1, 2), m(2, 2)}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    osg::Matrixd m;  // identity, then the transpose of a in the upper 3x3
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(c, r) = a[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    return m.getRotate();
  }
  static Q slerp(const Q& a, const Q& b, S t) {
    Q out;
    out.slerp(t, a, b);
    return out;
  }
  // Optional capabilities (/usr/include/osg/Quat; both compiled into libosg, Quat.cpp, not
  // installed: the header states only "Return the angle and vector represented by the
  // quaternion", Quat:364-365; the ranges are therefore not assumed: angle declared [0, 2π]):
  // - getRotate(angle, Vec3d&) (Quat:364-365): to_axis_angle, and its angle for angle().
  // - makeRotate(angle, Vec3d) (Quat:331-334): from_axis_angle.
  // No normalize (only length(), Quat:297-301), no nlerp, angular distance or rotation vector.
  static S angle(const Q& q) {
    S a;
    osg::Vec3d n;
    q.getRotate(a, n);
    return a;
  }
  static constexpr double angle_range_in_pi = 2;
  static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q) {
    S a;
    osg::Vec3d n;
    q.getRotate(a, n);
    return {a, {n.x(), n.y(), n.z()}};
  }
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) {
    Q q;
    q.makeRotate(angle, osg::Vec3d(n[0], n[1], n[2]));
    return q;
  }
};

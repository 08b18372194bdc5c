// The convention hints (hints.hpp) on adapters with one wrong convention each: all the laws
// run (properties<Q>(), a fixed seed, 200 cases, shrunk as in the gate: the shrunk case is
// the one whose diagnosis the laws append), and the hint that names the
// convention must be among those the pattern of failures gives; the right adapter (rot's
// own) gives none. This is what a user who wires a type up wrongly reads (README.md
// "Checking your own quaternion type").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "rot_check/broken_ops.hpp"
#include "rot_check/hints.hpp"
#include "rot_check/rot_adapter.hpp"
#include "rot_check/run_laws.hpp"

namespace wrong {
enum Convention {
  none,
  xyzw_storage,   // the adapter hands (w, x, y, z) to a constructor that takes (x, y, z, w)
  a_first,        // compose(a, b) = the type's a * b, which applies a first (osg::Quat)
  passive,        // rotate(q, v) = q* v q: the type rotates frames
  column_major,   // to_matrix and from_matrix read the type's column-major storage as rows
  sign_dropped,   // the type keeps w >= 0 (a matrix-first type picks one sign)
  no_sign_flip,   // slerp without the shortest-path sign flip
  euler_order,    // to_euler returns (c, b, a): the angles of the reversed sequence
};
}  // namespace wrong

template <int C>
struct WrongQ {
  rot::Quaternion<double> q;
};

template <int C>
struct rot::check::adapter<WrongQ<C>> {
  using scalar = double;
  using Q = WrongQ<C>;
  using R = rot::check::adapter<rot::Quaternion<double>>;
  static std::string name() { return "WrongQ"; }
  static rot::Quaternion<double> canonical(rot::Quaternion<double> q) { return q.w < 0 ? -q : q; }
  static Q from_wxyz(double w, double x, double y, double z) {
    if constexpr (C == wrong::xyzw_storage) return {{x, y, z, w}};  // the type's (x, y, z, w) fed w first
    if constexpr (C == wrong::sign_dropped) return {canonical({w, x, y, z})};
    return {{w, x, y, z}};
  }
  static std::array<double, 4> to_wxyz(const Q& q) {
    if constexpr (C == wrong::xyzw_storage) return {q.q.w, q.q.x, q.q.y, q.q.z};  // read back as stored: x first
    return R::to_wxyz(q.q);
  }
  static Q make(const rot::Quaternion<double>& q) {
    if constexpr (C == wrong::sign_dropped) return {canonical(q)};
    return {q};
  }
  static Q compose(const Q& a, const Q& b) {
    if constexpr (C == wrong::a_first) return make(R::compose(b.q, a.q));
    return make(R::compose(a.q, b.q));
  }
  static std::array<double, 3> rotate(const Q& q, const std::array<double, 3>& v) {
    if constexpr (C == wrong::passive) return R::rotate(rot::conjugate(q.q), v);
    return R::rotate(q.q, v);
  }
  static Q inverse(const Q& q) { return make(R::inverse(q.q)); }
  static std::array<std::array<double, 3>, 3> to_matrix(const Q& q) {
    if constexpr (C == wrong::column_major) return rot::check::broken::transposed(R::to_matrix(q.q));
    return R::to_matrix(q.q);
  }
  static Q from_matrix(const std::array<std::array<double, 3>, 3>& m) {
    if constexpr (C == wrong::column_major) return make(R::from_matrix(rot::check::broken::transposed(m)));
    return make(R::from_matrix(m));
  }
  static Q slerp(const Q& a, const Q& b, double t) {
    if constexpr (C == wrong::no_sign_flip) {
      return {rot::check::broken::slerp_without_sign_flip(a.q, b.q, t)};
    }
    return make(R::slerp(a.q, b.q, t));
  }
  static std::vector<rot::check::euler_convention> euler_conventions() { return R::euler_conventions(); }
  static std::array<double, 3> to_euler(const Q& q, const rot::EulerSequence& seq) {
    auto e = R::to_euler(q.q, seq);
    if constexpr (C == wrong::euler_order) std::swap(e[0], e[2]);
    return e;
  }
};

// Two adapters that declare the optional angle operations wrongly: the quaternion's angle on
// S³ (half the rotation's) for the angle, the rotation vector and the angular distance; and an
// axis-angle pair with the axis negated (the inverse rotation).
template <int C>
struct AngleQ {
  rot::Quaternion<double> q;
};
namespace wrong {
enum Angle { half_angle, negated_axis };
}
template <int C>
struct rot::check::adapter<AngleQ<C>> {
  using scalar = double;
  using Q = AngleQ<C>;
  using R = rot::check::adapter<rot::Quaternion<double>>;
  static std::string name() { return "AngleQ"; }
  static Q from_wxyz(double w, double x, double y, double z) { return {{w, x, y, z}}; }
  static std::array<double, 4> to_wxyz(const Q& q) { return R::to_wxyz(q.q); }
  static Q compose(const Q& a, const Q& b) { return {R::compose(a.q, b.q)}; }
  static std::array<double, 3> rotate(const Q& q, const std::array<double, 3>& v) { return R::rotate(q.q, v); }
  static Q inverse(const Q& q) { return {R::inverse(q.q)}; }
  static std::array<std::array<double, 3>, 3> to_matrix(const Q& q) { return R::to_matrix(q.q); }
  static Q from_matrix(const std::array<std::array<double, 3>, 3>& m) { return {R::from_matrix(m)}; }
  static Q slerp(const Q& a, const Q& b, double t) { return {R::slerp(a.q, b.q, t)}; }
  static double angle(const Q& q) { return C == wrong::half_angle ? R::angle(q.q) / 2 : R::angle(q.q); }
  static constexpr double angle_range_in_pi = 1;
  static std::pair<double, std::array<double, 3>> to_axis_angle(const Q& q) {
    auto a = R::to_axis_angle(q.q);
    if (C == wrong::negated_axis) a.second = {-a.second[0], -a.second[1], -a.second[2]};
    return a;
  }
  static double angular_distance(const Q& a, const Q& b) {
    return C == wrong::half_angle ? R::angular_distance(a.q, b.q) / 2 : R::angular_distance(a.q, b.q);
  }
  static std::array<double, 3> to_rotation_vector(const Q& q) {
    auto r = R::to_rotation_vector(q.q);
    if (C == wrong::half_angle) r = {r[0] / 2, r[1] / 2, r[2] / 2};
    return r;
  }
};

namespace {

template <class Q>
std::vector<std::string> hints_for() {
  const std::vector<std::string> h = rot::check::convention_hints(rot::check::run_laws<Q>("Hints"));
  for (const std::string& s : h) std::cout << "  hint: " << s << "\n";
  return h;
}

void expect_hint(const std::vector<std::string>& hints, const std::string& start) {
  const bool found = std::any_of(hints.begin(), hints.end(), [&](const std::string& h) { return h.rfind(start, 0) == 0; });
  EXPECT_TRUE(found) << "no hint starting with '" << start << "' among the " << hints.size() << " given";
}

TEST(ConventionHints, theRightAdapterGetsNone) { EXPECT_TRUE(hints_for<WrongQ<wrong::none>>().empty()); }
TEST(ConventionHints, storageOrder) {
  const auto h = hints_for<WrongQ<wrong::xyzw_storage>>();
  expect_hint(h, "storage order?");
  EXPECT_EQ(h.size(), 1u) << "a wrong storage order explains every other failure: it is the one hint";
}
TEST(ConventionHints, compositionOrder) { expect_hint(hints_for<WrongQ<wrong::a_first>>(), "composition order?"); }
TEST(ConventionHints, passiveRotation) { expect_hint(hints_for<WrongQ<wrong::passive>>(), "active or passive?"); }
TEST(ConventionHints, columnMajorMatrix) { expect_hint(hints_for<WrongQ<wrong::column_major>>(), "matrix layout?"); }
TEST(ConventionHints, quaternionSignNotKept) {
  const auto h = hints_for<WrongQ<wrong::sign_dropped>>();
  expect_hint(h, "the sign of q?");
  for (const std::string& s : h) EXPECT_NE(s.rfind("storage order?", 0), 0u) << "a sign is not a storage order";
}
TEST(ConventionHints, slerpArc) { expect_hint(hints_for<WrongQ<wrong::no_sign_flip>>(), "which arc?"); }
TEST(ConventionHints, eulerSequence) { expect_hint(hints_for<WrongQ<wrong::euler_order>>(), "Euler sequence?"); }

TEST(ConventionHints, halfAngle) {
  const auto h = hints_for<AngleQ<wrong::half_angle>>();
  expect_hint(h, "half angle?");
  for (const char* law : {"rotationAngleMatchesTheOracle", "angularDistanceMatchesTheOracle", "rotationVectorMatchesTheOracle"})
    EXPECT_TRUE(std::any_of(h.begin(), h.end(), [&](const std::string& s) { return s.rfind("half angle?", 0) == 0 && s.find(law) != std::string::npos; }))
        << "the half-angle hint does not name " << law;
}
TEST(ConventionHints, negatedAxis) { expect_hint(hints_for<AngleQ<wrong::negated_axis>>(), "axis or angle sign?"); }

}  // namespace

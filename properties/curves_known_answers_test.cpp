// Known answers for rotations from vectors, means and curves (align.hpp, mean.hpp,
// spline.hpp), over every scalar type: cases whose answer is known in closed form, the
// issue's 1e-12-rad-from-antiparallel pair measured against the oracle, and the errors the
// functions raise. The measured errors are printed ([ measured ] lines).
#include <rot/align.hpp>
#include <rot/mean.hpp>
#include <rot/spline.hpp>

#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "support/oracle_curves.hpp"
#include "support/scalars.hpp"
#include "support/tolerances.hpp"

namespace {

using rot::Quaternion;
using rot::Vec3;
namespace ref = rot_props::ref;
namespace tol = rot_props::tol;

template <class S>
class CurvesKnownAnswers : public ::testing::Test {};
TYPED_TEST_SUITE(CurvesKnownAnswers, rot_props::ScalarTypes, rot_props::ScalarNames);

template <class S>
double err_u(const Quaternion<S>& q, const ref::Q& want) {
  return ref::in_u<S>(ref::qdiff_up_to_sign(ref::promote(q), want));
}
template <class S>
ref::Q about_z(const ref::O& angle) {
  return ref::Q{cos(angle / 2), ref::O(0), ref::O(0), sin(angle / 2)};
}
template <class S>
Quaternion<S> about_z_s(const ref::O& angle) {
  const ref::Q q = about_z<S>(angle);
  return {static_cast<S>(q.w), S(0), S(0), static_cast<S>(q.z)};
}

// The case: b is 2^-37·0.16 = 1.2e-12 rad (double) from −a — in float, which cannot hold
// that offset, 2^-18 — within a few ε of the oracle, where the textbook form is off by ~u/angle.
TYPED_TEST(CurvesKnownAnswers, rotationBetweenNearlyAntiparallelVectors) {
  using S = TypeParam;
  ROT_PROPERTY_PROFILE_GUARD(S);
  const int e = std::numeric_limits<S>::digits >= 53 ? 37 : 18;
  const Vec3<S> a{S(1), S(2), S(3)};
  const Vec3<S> b{S(-1), S(-2), S(S(-3) + S(ldexp(S(1), -e)))};
  const rot::VectorRotation<S> r = rot::rotation_between(a, b);
  EXPECT_FALSE(r.degenerate());
  const ref::Q want = ref::rotation_between(ref::promote(a), ref::promote(b));
  const double err = err_u(r.q, want);
  // The textbook form (plain cross product, 1 + â·b̂ unguarded) on the same input, for contrast.
  const Vec3<S> ah = a / rot::norm(a), bh = b / rot::norm(b);
  const Vec3<S> v = rot::cross(ah, bh);
  const Quaternion<S> naive = rot::normalize(Quaternion<S>{S(S(1) + rot::dot(ah, bh)), v.x, v.y, v.z});
  std::printf("[ measured ] %s: rotation_between 2^-%d rad from antiparallel: %.3g eps (bound %.3g); textbook form %.3g eps; angle from -a %.3g rad\n",
              rot_props::scalar_name<S>().c_str(), e, err, tol::rotation_between, err_u(naive, want),
              static_cast<double>(ref::pi() - acos(ref::vdot(ref::promote(a), ref::promote(b)) / (ref::vnorm(ref::promote(a)) * ref::vnorm(ref::promote(b))))));
  EXPECT_LE(err, tol::rotation_between);
  EXPECT_TRUE(rot::is_finite(r.q.w));
}

TYPED_TEST(CurvesKnownAnswers, rotationBetweenKnownCases) {
  using S = TypeParam;
  ROT_PROPERTY_PROFILE_GUARD(S);
  // x to y: a quarter turn about z.
  const rot::VectorRotation<S> q = rot::rotation_between(Vec3<S>{S(2), S(0), S(0)}, Vec3<S>{S(0), S(5), S(0)});
  EXPECT_LE(err_u(q.q, about_z<S>(ref::pi() / 2)), tol::rotation_between);
  // Parallel: the identity exactly.
  const rot::VectorRotation<S> id = rot::rotation_between(Vec3<S>{S(1), S(2), S(3)}, Vec3<S>{S(2), S(4), S(6)});
  EXPECT_EQ(id.q, Quaternion<S>::identity());
  // Exactly antiparallel: flagged, a half turn (w = 0) about an axis ⟂ a, never NaN.
  const Vec3<S> a{S(1), S(2), S(3)};
  const rot::VectorRotation<S> h = rot::rotation_between(a, Vec3<S>{S(-2), S(-4), S(-6)});
  EXPECT_EQ(h.degeneracy, rot::AlignDegeneracy::antiparallel);
  EXPECT_EQ(h.q.w, S(0));
  EXPECT_LE(ref::in_u<S>(abs(ref::vdot(ref::promote(h.q.vec()), ref::promote(a)))) / std::sqrt(14.0), tol::antiparallel_axis);
  // Errors: zero and non-finite vectors.
  EXPECT_THROW(rot::rotation_between(Vec3<S>{S(0), S(0), S(0)}, a), rot::invalid_rotation);
  EXPECT_THROW(rot::rotation_between(a, Vec3<S>{S(1), std::numeric_limits<S>::quiet_NaN(), S(0)}), rot::invalid_rotation);
  EXPECT_THROW(rot::rotation_between(a, Vec3<S>{std::numeric_limits<S>::infinity(), S(0), S(0)}), rot::invalid_rotation);
}

TYPED_TEST(CurvesKnownAnswers, alignVectorsKnownCases) {
  using S = TypeParam;
  ROT_PROPERTY_PROFILE_GUARD(S);
  // R = a quarter turn about z: x ↦ y, y ↦ −x.
  const std::vector<Vec3<S>> b{{S(1), S(0), S(0)}, {S(0), S(1), S(0)}}, a{{S(0), S(1), S(0)}, {S(-1), S(0), S(0)}};
  const rot::Alignment<S> al = rot::align_vectors<S>(a, b);
  EXPECT_EQ(al.degeneracy, rot::AlignDegeneracy::none);  // coplanar, not degenerate
  const double err = err_u(al.q, about_z<S>(ref::pi() / 2));
  std::printf("[ measured ] %s: align_vectors quarter turn from two coplanar pairs: %.3g eps, %d sweeps\n", rot_props::scalar_name<S>().c_str(), err, al.iterations);
  EXPECT_LE(err, tol::align_vectors(2, al.iterations, 1.0));
  // One pair: the minimal rotation, flagged.
  const rot::Alignment<S> one = rot::align_vectors<S>(std::vector<Vec3<S>>{a[0]}, std::vector<Vec3<S>>{b[0]});
  EXPECT_EQ(one.degeneracy, rot::AlignDegeneracy::single_pair);
  EXPECT_LE(err_u(one.q, about_z<S>(ref::pi() / 2)), tol::rotation_between);
  // One antiparallel pair: flagged antiparallel.
  const rot::Alignment<S> anti = rot::align_vectors<S>(std::vector<Vec3<S>>{{S(-1), S(0), S(0)}}, std::vector<Vec3<S>>{b[0]});
  EXPECT_EQ(anti.degeneracy, rot::AlignDegeneracy::antiparallel);
  // Collinear pairs: flagged; b's line still goes to a's.
  const std::vector<Vec3<S>> bc{{S(1), S(0), S(0)}, {S(-2), S(0), S(0)}}, ac{{S(0), S(0), S(1)}, {S(0), S(0), S(-2)}};
  const rot::Alignment<S> col = rot::align_vectors<S>(ac, bc);
  EXPECT_EQ(col.degeneracy, rot::AlignDegeneracy::collinear);
  const Vec3<S> img = rot::rotate(col.q, bc[0]);
  EXPECT_LE(ref::in_u<S>(ref::vmax(ref::vsub(ref::promote(img), ref::promote(ac[0])))), 2 * tol::align_vectors(2, col.iterations, 1.0));
  // Weights: a zero weight removes a pair (here leaving one pair: flagged single_pair).
  const rot::Alignment<S> w0 = rot::align_vectors<S>(a, b, std::vector<S>{S(1), S(0)});
  EXPECT_EQ(w0.degeneracy, rot::AlignDegeneracy::single_pair);
  // Errors.
  EXPECT_THROW(rot::align_vectors<S>(std::vector<Vec3<S>>{}, std::vector<Vec3<S>>{}), rot::invalid_rotation);
  EXPECT_THROW(rot::align_vectors<S>(a, std::vector<Vec3<S>>{b[0]}), std::invalid_argument);
  EXPECT_THROW(rot::align_vectors<S>(std::vector<Vec3<S>>{{S(0), S(0), S(0)}}, std::vector<Vec3<S>>{b[0]}), rot::invalid_rotation);
  EXPECT_THROW(rot::align_vectors<S>(a, b, std::vector<S>{S(0), S(0)}), std::invalid_argument);
  EXPECT_THROW(rot::align_vectors<S>(a, b, std::vector<S>{S(1), S(-1)}), std::invalid_argument);
}

TYPED_TEST(CurvesKnownAnswers, meansOfRotationsAboutOneAxis) {
  using S = TypeParam;
  ROT_PROPERTY_PROFILE_GUARD(S);
  // The identity with weight 3 and a quarter turn about z with weight 1 (given as −q): the
  // chordal mean turns about z by atan2(Σw sin α, Σw cos α) = atan2(1, 3); the geodesic mean by
  // the weighted mean angle, π/8.
  const std::vector<Quaternion<S>> q{Quaternion<S>::identity(), Quaternion<S>(-about_z_s<S>(ref::pi() / 2))};
  const std::vector<S> w{S(3), S(1)};
  const rot::RotationMean<S> c = rot::chordal_mean<S>(q, w);
  const rot::RotationMean<S> g = rot::geodesic_mean<S>(q, w);
  const double ec = err_u(c.q, about_z<S>(atan2(ref::O(1), ref::O(3)))), eg = err_u(g.q, about_z<S>(ref::pi() / 8));
  std::printf("[ measured ] %s: chordal mean %.3g eps (%d sweeps), geodesic mean %.3g eps (%d steps)\n", rot_props::scalar_name<S>().c_str(), ec, c.iterations, eg,
              g.iterations);
  // The gap of M = ½Σw[1 + cos α, sin α; sin α, 1 − cos α] (and 0 elsewhere) is its top
  // eigenvalue ½(4 + √10) over W = 4: W/g = 8/(4 + √10) ≈ 1.12.
  EXPECT_LE(ec, tol::chordal_mean(2, c.iterations, 1.12));
  EXPECT_LE(eg, 2 * tol::geodesic_gradient(2) * (1 + 1.2));  // first-order residual over the curvature ≥ 1/2
  EXPECT_TRUE(c.unique);
  EXPECT_TRUE(g.unique);
  // q and −q: the same rotation, not a cancellation.
  const Quaternion<S> r = about_z_s<S>(ref::O(1) / 3);
  const rot::RotationMean<S> same = rot::chordal_mean<S>(std::vector<Quaternion<S>>{r, Quaternion<S>(-r)});
  EXPECT_LE(err_u(same.q, ref::unit(ref::promote(r))), tol::chordal_mean(2, same.iterations, 1.0));
  // Two half turns about perpendicular axes, equal weights: M = ½(e_x e_xᵀ + e_y e_yᵀ), a double
  // eigenvalue: not unique.
  const rot::RotationMean<S> amb = rot::chordal_mean<S>(std::vector<Quaternion<S>>{{S(0), S(1), S(0), S(0)}, {S(0), S(0), S(1), S(0)}});
  EXPECT_FALSE(amb.unique);
  // Errors.
  EXPECT_THROW(rot::chordal_mean<S>(std::vector<Quaternion<S>>{}), rot::invalid_rotation);
  EXPECT_THROW(rot::chordal_mean<S>(std::vector<Quaternion<S>>{{S(0), S(0), S(0), S(0)}}), rot::invalid_rotation);
  EXPECT_THROW(rot::chordal_mean<S>(q, std::vector<S>{S(1)}), std::invalid_argument);
  EXPECT_THROW(rot::geodesic_mean<S>(q, std::vector<S>{S(0), S(0)}), std::invalid_argument);
}

TYPED_TEST(CurvesKnownAnswers, curvesOfTwoKeysAreSlerp) {
  using S = TypeParam;
  ROT_PROPERTY_PROFILE_GUARD(S);
  const std::vector<Quaternion<S>> keys{Quaternion<S>::identity(), about_z_s<S>(ref::pi() / 2)};
  const rot::Squad<S> sq = rot::make_squad<S>(keys);
  const rot::RotationSpline<S> sp = rot::make_rotation_spline<S>(std::vector<S>{S(1), S(3)}, keys);
  const double es = err_u(rot::evaluate(sq, S(S(1) / S(4))), about_z<S>(ref::pi() / 8));
  const rot::SplineSample<S> s = rot::evaluate(sp, S(S(3) / S(2)));
  const double ep = err_u(s.q, about_z<S>(ref::pi() / 8));
  // A quarter turn in 2 units of time: ω = (0, 0, π/4), α = 0.
  const double ew = ref::in_u<S>(ref::vmax(ref::vsub(ref::promote(s.angular_velocity), ref::V{ref::O(0), ref::O(0), ref::pi() / 4})));
  const double ea = ref::in_u<S>(ref::vmax(ref::promote(s.angular_acceleration)));
  std::printf("[ measured ] %s: squad %.3g eps, spline %.3g eps, its omega %.3g eps, alpha %.3g eps\n", rot_props::scalar_name<S>().c_str(), es, ep, ew, ea);
  EXPECT_LE(es, tol::squad_is_slerp);
  EXPECT_LE(ep, tol::spline_is_slerp(1.6));
  EXPECT_LE(ew, tol::spline_c1(0.8, 0.8, 0.8));
  EXPECT_LE(ea, tol::spline_c2(0.4, 0.8, 0, 0));
  EXPECT_EQ(rot::evaluate(sp, S(1)).q, keys[0]);
  EXPECT_EQ(rot::evaluate(sp, S(3)).q, sp.keys[1]);
  // Errors: too few keys, times not increasing, a time outside the span.
  EXPECT_THROW(rot::make_rotation_spline<S>(std::vector<S>{S(0)}, std::vector<Quaternion<S>>{keys[0]}), std::invalid_argument);
  EXPECT_THROW(rot::make_rotation_spline<S>(std::vector<S>{S(1), S(1)}, keys), std::invalid_argument);
  EXPECT_THROW(rot::evaluate(sp, S(4)), std::invalid_argument);
  EXPECT_THROW(rot::make_squad<S>(std::vector<Quaternion<S>>{}), rot::invalid_rotation);
}

}  // namespace

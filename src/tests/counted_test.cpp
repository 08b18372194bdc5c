// Known answers for the counting scalar Counted<double>: it satisfies rot::Scalar, the
// library instantiates with it, the values it computes are bit-for-bit those of double, and
// the counts of the written-out formulas are the ones that can be read off the code
// (matrix product 27 mul + 18 add, Hamilton product 16 + 12, matrix–vector 9 + 6: C24, C25).
#include <lecture/forms.hpp>
#include <rot/counted.hpp>
#include <rot/convert.hpp>
#include <rot/matrix.hpp>
#include <rot/quaternion.hpp>
#include <rot/vec3.hpp>
#include <rot/rot.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace {

using C = rot::Counted<double>;
static_assert(rot::Scalar<C>);

rot::Quaternion<C> counted(const rot::Quaternion<double>& q) { return {q.w, q.x, q.y, q.z}; }
rot::Mat3<C> counted(const rot::Mat3<double>& m) {
  rot::Mat3<C> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
  return r;
}

// A generic unit quaternion (no zero component, no symmetry): (1, 2, 3, 4)/√30 rounded.
const rot::Quaternion<double> kQ = rot::normalize(rot::Quaternion<double>{1, 2, 3, 4});
const rot::Quaternion<double> kP = rot::normalize(rot::Quaternion<double>{-5, 1, 7, 2});

TEST(CountedScalar, eachOperatorCountsOnceAndNegationComparisonsAreFree) {
  const C a = 3.0, b = 2.0;
  rot::CountScope scope;
  const C s = a + b, d = a - b, p = a * b, q = a / b, n = -a;
  const bool lt = a < b;
  rot::OpCounts want;
  want.add = 2;
  want.mul = 1;
  want.div = 1;
  EXPECT_EQ(scope.counts(), want);
  EXPECT_EQ(s.value(), 5.0);
  EXPECT_EQ(d.value(), 1.0);
  EXPECT_EQ(p.value(), 6.0);
  EXPECT_EQ(q.value(), 1.5);
  EXPECT_EQ(n.value(), -3.0);
  EXPECT_FALSE(lt);
}

TEST(CountedScalar, fmaCountsOneMulAndOneAddAndIsFused) {
  // fma(1 + 2⁻³⁰, 1 − 2⁻³⁰, −1) = −2⁻⁶⁰ exactly; unfused, the product rounds to 1 and gives 0.
  const C a = 1.0 + 0x1p-30, b = 1.0 - 0x1p-30, c = -1.0;
  rot::CountScope scope;
  const C r = rot::fused_mul_add(a, b, c);
  rot::OpCounts want;
  want.mul = 1;
  want.add = 1;
  EXPECT_EQ(scope.counts(), want);
  EXPECT_EQ(r.value(), -0x1p-60);
}

TEST(CountedScalar, mathFunctionsCountInTheirClass) {
  const C x = 0.5, y = 2.0;
  rot::CountScope scope;
  using std::sqrt;
  const C r1 = sqrt(y);
  const C r2 = sin(x) + cos(x);  // 2 trig, 1 add
  const C r3 = atan2(x, y);      // 1 trig
  const C r4 = exp(x);           // 1 trig, of which exp_log
  const C r5 = abs(-x);          // free
  const C r6 = copysign(x, -y);  // free
  const rot::OpCounts n = scope.counts();
  EXPECT_EQ(n.sqrt, 1);
  EXPECT_EQ(n.trig, 4);
  EXPECT_EQ(n.exp_log, 1);
  EXPECT_EQ(n.add, 1);
  EXPECT_EQ(n.mul, 0);
  EXPECT_EQ(r1.value(), std::sqrt(2.0));
  EXPECT_EQ(r2.value(), std::sin(0.5) + std::cos(0.5));
  EXPECT_EQ(r3.value(), std::atan2(0.5, 2.0));
  EXPECT_EQ(r4.value(), std::exp(0.5));
  EXPECT_EQ(r5.value(), 0.5);
  EXPECT_EQ(r6.value(), -0.5);
}

TEST(CountedScalar, constantsAndLimitsAreFreeAndEqualDoubles) {
  rot::CountScope scope;
  EXPECT_EQ(rot::pi<C>().value(), std::numbers::pi);
  EXPECT_EQ(rot::epsilon<C>().value(), std::numeric_limits<double>::epsilon());
  EXPECT_EQ(std::numeric_limits<C>::max().value(), std::numeric_limits<double>::max());
  EXPECT_EQ(std::numeric_limits<C>::digits, 53);
  EXPECT_TRUE(std::numeric_limits<C>::is_specialized);
  EXPECT_FALSE(rot::is_finite(std::numeric_limits<C>::infinity()));
  EXPECT_EQ(scope.counts(), rot::OpCounts{});
}

TEST(CountedScalar, literalsAreFoldedAndDataAreCounted) {
  // S(1)/S(2) and S(8)·ε are what the library writes for constants: a compiler folds them
  // for double, so they are free; the same operation with one data operand is counted.
  const C x = 0.75;  // data: constructed from a floating-point value
  rot::CountScope scope;
  const C half = C(1) / C(2);
  const C tiny = C(8) * rot::epsilon<C>();
  const C root_eps = sqrt(rot::epsilon<C>());
  EXPECT_EQ(scope.counts(), rot::OpCounts{});
  EXPECT_TRUE(half.is_literal());
  EXPECT_TRUE(root_eps.is_literal());
  const C y = half * x;
  const C z = C(2) - x;
  EXPECT_FALSE(y.is_literal());
  EXPECT_FALSE(z.is_literal());
  rot::OpCounts want;
  want.mul = 1;
  want.add = 1;
  EXPECT_EQ(scope.counts(), want);
  EXPECT_EQ(half.value(), 0.5);
  EXPECT_EQ(tiny.value(), 8 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(y.value(), 0.375);
  EXPECT_EQ(z.value(), 1.25);
}

TEST(CountedScalar, scopesNest) {
  const C a = 1.0;
  rot::CountScope outer;
  const C b = a + a;
  rot::CountScope inner;
  const C c = b * b;
  EXPECT_EQ(inner.counts().mul, 1);
  EXPECT_EQ(inner.counts().add, 0);
  EXPECT_EQ(outer.counts().mul, 1);
  EXPECT_EQ(outer.counts().add, 1);
  EXPECT_EQ(c.value(), 4.0);
}

TEST(CountedLibrary, matrixCompositionIs27MulAnd18Add) {
  const rot::Mat3<C> a = counted(rot::to_matrix(kQ)), b = counted(rot::to_matrix(kP));
  rot::CountScope scope;
  const rot::Mat3<C> ab = rot::compose(a, b);
  rot::OpCounts want;
  want.mul = 27;
  want.add = 18;
  EXPECT_EQ(scope.counts(), want);
  const rot::Mat3<double> ref = rot::compose(rot::to_matrix(kQ), rot::to_matrix(kP));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(ab.m[i][j].value(), ref.m[i][j]);
}

// The Hamilton product as the lecture counts it (C24): the plain form, lecture::hamilton, the
// peers' p * q; rot::compose evaluates the same product compensated in double (next test).
TEST(CountedLibrary, quaternionCompositionIs16MulAnd12Add) {
  const rot::Quaternion<C> q = counted(kQ), p = counted(kP);
  rot::CountScope scope;
  const rot::Quaternion<C> qp = lecture::hamilton(q, p);
  rot::OpCounts want;
  want.mul = 16;
  want.add = 12;
  EXPECT_EQ(scope.counts(), want);
  const rot::Quaternion<double> ref = rot::detail::hamilton_plain(kQ, kP);
  EXPECT_EQ(qp.w.value(), ref.w);
  EXPECT_EQ(qp.x.value(), ref.x);
  EXPECT_EQ(qp.y.value(), ref.y);
  EXPECT_EQ(qp.z.value(), ref.z);
}

// rot::compose on Counted<double> runs the compensated product (compensated.hpp, hamilton) and
// gives the bits of rot::compose in double. Per component: 4 exact products (a product and an
// FMA each: 8 mul, 4 add), 3 TwoSums (6 add each), the 6 additions of the error terms and the
// final one: 8 mul and 29 add, ×4 = 32 mul and 116 add, against the plain 16 and 12.
TEST(CountedLibrary, compensatedQuaternionCompositionIs32MulAnd116Add) {
  const rot::Quaternion<C> q = counted(kQ), p = counted(kP);
  rot::CountScope scope;
  const rot::Quaternion<C> qp = rot::compose(q, p);
  rot::OpCounts want;
  want.mul = 32;
  want.add = 116;
  EXPECT_EQ(scope.counts(), want);
  const rot::Quaternion<double> ref = rot::compose(kQ, kP);
  EXPECT_EQ(qp.w.value(), ref.w);
  EXPECT_EQ(qp.x.value(), ref.x);
  EXPECT_EQ(qp.y.value(), ref.y);
  EXPECT_EQ(qp.z.value(), ref.z);
}

TEST(CountedLibrary, matrixVectorRotationIs9MulAnd6Add) {
  const rot::Mat3<C> r = counted(rot::to_matrix(kQ));
  const rot::Vec3<C> v{C(0.25), C(-1.5), C(2.0)};
  rot::CountScope scope;
  const rot::Vec3<C> rv = rot::rotate(r, v);
  rot::OpCounts want;
  want.mul = 9;
  want.add = 6;
  EXPECT_EQ(scope.counts(), want);
  const rot::Vec3<double> ref = rot::rotate(rot::to_matrix(kQ), rot::Vec3<double>{0.25, -1.5, 2.0});
  EXPECT_EQ(rv.x.value(), ref.x);
  EXPECT_EQ(rv.y.value(), ref.y);
  EXPECT_EQ(rv.z.value(), ref.z);
}

TEST(CountedLibrary, sandwichIsTwoHamiltonProducts) {
  // q (0, v) q*: two full products (the zero scalar part is multiplied like any other
  // number), the conjugate is free: 32 mul + 24 add.
  const rot::Quaternion<C> q = counted(kQ);
  const rot::Vec3<C> v{C(0.25), C(-1.5), C(2.0)};
  rot::CountScope scope;
  const rot::Vec3<C> rv = lecture::rotate_sandwich(q, v);
  rot::OpCounts want;
  want.mul = 32;
  want.add = 24;
  EXPECT_EQ(scope.counts(), want);
  const rot::Vec3<double> ref = lecture::rotate_sandwich(kQ, rot::Vec3<double>{0.25, -1.5, 2.0});
  EXPECT_EQ(rv.x.value(), ref.x);
  EXPECT_EQ(rv.y.value(), ref.y);
  EXPECT_EQ(rv.z.value(), ref.z);
}

TEST(CountedLibrary, conversionsGiveTheSameBitsAsDouble) {
  const rot::Mat3<C> m = rot::to_matrix(counted(kQ));
  const rot::Mat3<double> md = rot::to_matrix(kQ);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(m.m[i][j].value(), md.m[i][j]);
  const rot::Quaternion<C> q = rot::to_quaternion(m);
  const rot::Quaternion<double> qd = rot::to_quaternion(md);
  EXPECT_EQ(q.w.value(), qd.w);
  EXPECT_EQ(q.x.value(), qd.x);
  EXPECT_EQ(q.y.value(), qd.y);
  EXPECT_EQ(q.z.value(), qd.z);
  const rot::Quaternion<C> n = rot::normalize(counted(rot::Quaternion<double>{1, 2, 3, 4}));
  EXPECT_EQ(n.w.value(), kQ.w);
  EXPECT_EQ(n.z.value(), kQ.z);
}

// Every header of the library instantiates with Counted<double>, and because Counted only
// observes the arithmetic, each result has exactly the bits of the double computation.
void expect_same(const rot::Quaternion<C>& c, const rot::Quaternion<double>& d, const char* what) {
  EXPECT_EQ(c.w.value(), d.w) << what;
  EXPECT_EQ(c.x.value(), d.x) << what;
  EXPECT_EQ(c.y.value(), d.y) << what;
  EXPECT_EQ(c.z.value(), d.z) << what;
}
void expect_same(const rot::Vec3<C>& c, const rot::Vec3<double>& d, const char* what) {
  EXPECT_EQ(c.x.value(), d.x) << what;
  EXPECT_EQ(c.y.value(), d.y) << what;
  EXPECT_EQ(c.z.value(), d.z) << what;
}
void expect_same(const rot::Mat3<C>& c, const rot::Mat3<double>& d, const char* what) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(c.m[i][j].value(), d.m[i][j]) << what << " " << i << j;
}

TEST(CountedLibrary, everyHeaderInstantiatesAndGivesTheBitsOfDouble) {
  const rot::Quaternion<C> q = counted(kQ), p = counted(kP);
  const rot::Vec3<C> v{C(0.25), C(-1.5), C(2.0)};
  const rot::Vec3<double> vd{0.25, -1.5, 2.0};
  const C t = 0.3;
  expect_same(rot::slerp(q, p, t), rot::slerp(kQ, kP, 0.3), "slerp");
  expect_same(lecture::slerp_power(q, p, t), lecture::slerp_power(kQ, kP, 0.3), "slerp_power");
  expect_same(lecture::slerp_sine(q, p, t), lecture::slerp_sine(kQ, kP, 0.3), "slerp_sine");
  expect_same(rot::nlerp(q, p, t), rot::nlerp(kQ, kP, 0.3), "nlerp");
  expect_same(rot::exp(q), rot::exp(kQ), "exp");
  expect_same(rot::log(q), rot::log(kQ), "log");
  expect_same(rot::pow(q, t), rot::pow(kQ, 0.3), "pow");
  EXPECT_EQ(rot::angular_distance(q, p).value(), rot::angular_distance(kQ, kP));
  EXPECT_EQ(rot::angular_distance(rot::to_matrix(q), rot::to_matrix(p)).value(),
            rot::angular_distance(rot::to_matrix(kQ), rot::to_matrix(kP)));
  const rot::AxisAngle<C> a = rot::to_axis_angle(q);
  const rot::AxisAngle<double> ad = rot::to_axis_angle(kQ);
  expect_same(a.axis, ad.axis, "to_axis_angle");
  EXPECT_EQ(a.angle.value(), ad.angle);
  expect_same(rot::rotate(a, v), rot::rotate(ad, vd), "rotate(AxisAngle)");
  expect_same(rot::to_matrix(a), rot::to_matrix(ad), "to_matrix(AxisAngle)");
  expect_same(rot::to_quaternion(rot::to_rotation_vector(q)), rot::to_quaternion(rot::to_rotation_vector(kQ)),
              "rotation vector");
  expect_same(lecture::rotate_fast(q, v), lecture::rotate_fast(kQ, vd), "rotate_fast");
  for (const char* name : {"ZXZ", "zyx", "YXY", "XYZ"}) {
    const rot::EulerSequence seq = rot::parse_euler_sequence(name);
    const rot::EulerAngles<C> e = rot::to_euler(q, seq);
    const rot::EulerAngles<double> ed = rot::to_euler(kQ, seq);
    EXPECT_EQ(e.a.value(), ed.a) << name;
    EXPECT_EQ(e.b.value(), ed.b) << name;
    EXPECT_EQ(e.c.value(), ed.c) << name;
    EXPECT_EQ(e.gimbal_lock, ed.gimbal_lock) << name;
    expect_same(rot::to_quaternion(e), rot::to_quaternion(ed), name);
    expect_same(rot::to_matrix(e), rot::to_matrix(ed), name);
  }
  rot::Mat3<double> md = rot::to_matrix(kQ);
  md.m[0][1] += 1e-3;
  expect_same(rot::nearest_rotation(counted(md)), rot::nearest_rotation(md), "nearest_rotation");
  expect_same(rot::gram_schmidt(counted(md)), rot::gram_schmidt(md), "gram_schmidt");
}

}  // namespace

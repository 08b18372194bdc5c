// Known answers for the conventions qvm_adapter.hpp states, through Boost.QVM's own calls,
// in float and double.
#include "qvm_adapter.hpp"
#include "known_answers.hpp"

namespace {
using rot_kat::near;
namespace qvm = boost::qvm;
template <class T>
class QvmKnownAnswers : public ::testing::Test {
 protected:
  const T h = static_cast<T>(rot_kat::half_sqrt2);
  const qvm::quat<T> Rz90{{h, 0, 0, h}}, Rx90{{h, h, 0, 0}};  // a[0] = w
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(QvmKnownAnswers, Scalars);
}  // namespace

// a[0] is the scalar: S(q) = a[0], Z(q) = a[3] (quat_access.hpp:114-117). Exact.
TYPED_TEST(QvmKnownAnswers, elementZeroIsTheScalar) {
  using T = TypeParam;
  const qvm::quat<T> q{{T(1) / 8, T(2) / 8, T(3) / 8, T(4) / 8}};
  EXPECT_EQ(qvm::S(q), T(1) / 8);
  EXPECT_EQ(qvm::Z(q), T(4) / 8);
}

// Active: R_z(90°) * (1, 0, 0) = (0, 1, 0). 2(...) + v with h² = 1/2 ± ε/2: 4 ε.
TYPED_TEST(QvmKnownAnswers, quatTimesVectorIsActive) {
  using T = TypeParam;
  const qvm::vec<T, 3> r = this->Rz90 * qvm::vec<T, 3>{{1, 0, 0}};
  EXPECT_TRUE(near(r.a[0], 0, 4));
  EXPECT_TRUE(near(r.a[1], 1, 4));
  EXPECT_TRUE(near(r.a[2], 0, 4));
}

// a * b applies b first: (R_z(90°) R_x(90°)) (0, 0, 1) = (1, 0, 0). 8 ε.
TYPED_TEST(QvmKnownAnswers, productAppliesTheRightFactorFirst) {
  using T = TypeParam;
  const qvm::vec<T, 3> r = (this->Rz90 * this->Rx90) * qvm::vec<T, 3>{{0, 0, 1}};
  EXPECT_TRUE(near(r.a[0], 1, 8));
  EXPECT_TRUE(near(r.a[1], 0, 8));
  EXPECT_TRUE(near(r.a[2], 0, 8));
}

// convert_to<mat> is a[row][col], active: R_z(90°) has a[0][1] = −1, a[1][0] = +1; and
// convert_to<quat> reads it back as ±Rz90. 2 ε for the entries, 4 ε back.
TYPED_TEST(QvmKnownAnswers, matrixIsRowColumnActive) {
  using T = TypeParam;
  const qvm::mat<T, 3, 3> m = qvm::convert_to<qvm::mat<T, 3, 3>>(this->Rz90);
  EXPECT_TRUE(near(m.a[0][1], -1, 2));
  EXPECT_TRUE(near(m.a[1][0], 1, 2));
  EXPECT_TRUE(near(m.a[2][2], 1, 2));
  const qvm::quat<T> q = qvm::convert_to<qvm::quat<T>>(m);
  EXPECT_TRUE(near(q.a[0], rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.a[3], rot_kat::half_sqrt2, 4));
}

// inverse = conjugate / |q|²: for q = (1, 2, 3, 4)/8, (1, −2, −3, −4)/8 · 64/30. 2 ε.
TYPED_TEST(QvmKnownAnswers, inverseIsConjugateOverNorm2) {
  using T = TypeParam;
  const qvm::quat<T> i = qvm::inverse(qvm::quat<T>{{T(1) / 8, T(2) / 8, T(3) / 8, T(4) / 8}});
  EXPECT_TRUE(near(i.a[0], 8.0 / 30, 2));
  EXPECT_TRUE(near(i.a[3], -32.0 / 30, 2));
}

// No sign flip: slerp(1, −R_z(90°), 1/2) goes the long way. θ = acos(−h) = 3π/4 and both
// weights are sin(3π/8)/sin(3π/4), so s = (1 − h, 0, 0, −h)·sin(3π/8)/sin(3π/4) =
// (sin(π/8), 0, 0, −cos(π/8)), the rotation R_z(−135°); the short arc gives R_z(45°). 8 ε.
TYPED_TEST(QvmKnownAnswers, slerpFollowsTheSignsNotTheShortArc) {
  using T = TypeParam;
  const qvm::quat<T> s = qvm::slerp(qvm::quat<T>{{1, 0, 0, 0}}, qvm::quat<T>{{-this->h, 0, 0, -this->h}}, T(0.5));
  EXPECT_TRUE(near(s.a[0], rot_kat::sin_pi_8, 8));
  EXPECT_TRUE(near(s.a[3], -rot_kat::cos_pi_8, 8));
}

// Optional capabilities (qvm_adapter.hpp). rot_quat(axis, angle) scales the axis to unit length
// (quat_operations.hpp:918-933): axis (0, 0, 2) and π/2 give R_z(90°); normalized (:635-653)
// of (2, 0, 0, 2) is R_z(90°) too. cos/sin of π/4, one normalization: 4 ε.
TYPED_TEST(QvmKnownAnswers, rotQuatAndNormalized) {
  using T = TypeParam;
  const qvm::quat<T> q = qvm::rot_quat(qvm::vec<T, 3>{{0, 0, 2}}, static_cast<T>(M_PI / 2));
  EXPECT_TRUE(near(q.a[0], rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.a[3], rot_kat::half_sqrt2, 4));
  const qvm::quat<T> p = qvm::normalized(qvm::quat<T>{{2, 0, 0, 2}});
  EXPECT_TRUE(near(p.a[0], rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(p.a[3], rot_kat::half_sqrt2, 4));
}

// Known answers for the conventions ceres_adapter.hpp states, through Ceres' own functions,
// in float and double.
#include "ceres_adapter.hpp"
#include "known_answers.hpp"

namespace {
using rot_kat::near;
template <class T>
class CeresKnownAnswers : public ::testing::Test {
 protected:
  const T h = static_cast<T>(rot_kat::half_sqrt2);
  const T Rz90[4] = {h, 0, 0, h}, Rx90[4] = {h, h, 0, 0};  // w, x, y, z
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CeresKnownAnswers, Scalars);
}  // namespace

// q[0] is w: QuaternionToRotation of (1, 0, 0, 0) is the identity and of (0, 0, 0, 1) (a half
// turn about z) is diag(−1, −1, 1). Exact.
TYPED_TEST(CeresKnownAnswers, scalarIsFirst) {
  using T = TypeParam;
  const T one[4] = {1, 0, 0, 0}, kz[4] = {0, 0, 0, 1};
  T R[9];
  ceres::QuaternionToRotation(one, R);
  EXPECT_EQ(R[0], T(1));
  EXPECT_EQ(R[8], T(1));
  ceres::QuaternionToRotation(kz, R);
  EXPECT_EQ(R[0], T(-1));
  EXPECT_EQ(R[4], T(-1));
  EXPECT_EQ(R[8], T(1));
}

// Active: UnitQuaternionRotatePoint(R_z(90°), (1, 0, 0)) = (0, 1, 0). 4 ε.
TYPED_TEST(CeresKnownAnswers, rotatePointIsActive) {
  using T = TypeParam;
  const T p[3] = {1, 0, 0};
  T r[3];
  ceres::UnitQuaternionRotatePoint(this->Rz90, p, r);
  EXPECT_TRUE(near(r[0], 0, 4));
  EXPECT_TRUE(near(r[1], 1, 4));
  EXPECT_TRUE(near(r[2], 0, 4));
}

// QuaternionProduct(z, w) applies w first: (R_z(90°) R_x(90°)) (0, 0, 1) = (1, 0, 0). 8 ε.
TYPED_TEST(CeresKnownAnswers, productAppliesTheSecondFirst) {
  using T = TypeParam;
  T zw[4], r[3];
  const T p[3] = {0, 0, 1};
  ceres::QuaternionProduct(this->Rz90, this->Rx90, zw);
  ceres::UnitQuaternionRotatePoint(zw, p, r);
  EXPECT_TRUE(near(r[0], 1, 8));
  EXPECT_TRUE(near(r[1], 0, 8));
  EXPECT_TRUE(near(r[2], 0, 8));
}

// QuaternionToRotation writes row major: R_z(90°) has R[1] (row 0, column 1) = −1 and R[3] =
// +1. RotationMatrixToQuaternion(const T*) reads column major: given that same array it
// returns R_z(−90°) = (h, 0, 0, −h), the inverse; through RowMajorAdapter3x3 it returns
// R_z(90°). Normalised by |q|², square roots: 4 ε.
TYPED_TEST(CeresKnownAnswers, toRotationIsRowMajorFromRotationPointerIsColumnMajor) {
  using T = TypeParam;
  T R[9], q[4];
  ceres::QuaternionToRotation(this->Rz90, R);
  EXPECT_TRUE(near(R[1], -1, 4));
  EXPECT_TRUE(near(R[3], 1, 4));
  ceres::RotationMatrixToQuaternion(static_cast<const T*>(R), q);
  EXPECT_TRUE(near(q[0], rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q[3], -rot_kat::half_sqrt2, 4));
  ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3(static_cast<const T*>(R)), q);
  EXPECT_TRUE(near(q[0], rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q[3], rot_kat::half_sqrt2, 4));
}

// The adapter's slerp (Ceres' log/exp, the adapter's sign choice) takes the shorter arc:
// slerp(1, −R_z(90°), 1/2) = R_z(45°) = (cos(π/8), 0, 0, sin(π/8)). atan2, sin, cos: 8 ε.
TYPED_TEST(CeresKnownAnswers, adapterSlerpTakesTheShortArc) {
  using T = TypeParam;
  using A = rot::check::adapter<rot_peers::CeresQuat<T>>;
  const auto s = A::slerp(A::from_wxyz(1, 0, 0, 0), A::from_wxyz(-this->h, 0, 0, -this->h), T(0.5));
  EXPECT_TRUE(near(s.q[0], rot_kat::cos_pi_8, 8));
  EXPECT_TRUE(near(s.q[3], rot_kat::sin_pi_8, 8));
}

// QuaternionToAngleAxis keeps the angle in [−π, π] (rotation.h:300-303): (−h, 0, 0, −h), the
// same rotation as R_z(90°) with w < 0, gives (0, 0, π/2), not (0, 0, −3π/2). atan2: 4 ε.
TYPED_TEST(CeresKnownAnswers, toAngleAxisTakesTheShortAngle) {
  using T = TypeParam;
  const T q[4] = {-this->h, 0, 0, -this->h};
  T aa[3];
  ceres::QuaternionToAngleAxis(q, aa);
  EXPECT_TRUE(near(aa[2], 1.5707963267948966, 4));
  EXPECT_TRUE(near(aa[0], 0, 4));
}

// QuaternionToRotation divides by |q|² (rotation.h:502-515): 2·R_z(90°) gives the matrix of
// R_z(90°), while QuaternionToScaledRotation gives |q|² = 4 times it. (2h)² = 2 ± 2ε: 8 ε.
TYPED_TEST(CeresKnownAnswers, toRotationNormalisesToScaledRotationDoesNot) {
  using T = TypeParam;
  const T q[4] = {2 * this->h, 0, 0, 2 * this->h};
  T R[9], Rs[9];
  ceres::QuaternionToRotation(q, R);
  ceres::QuaternionToScaledRotation(q, Rs);
  EXPECT_TRUE(near(R[1], -1, 8));
  EXPECT_TRUE(near(R[8], 1, 8));
  EXPECT_TRUE(near(Rs[1], -4, 8));
  EXPECT_TRUE(near(Rs[8], 4, 8));
}

// Optional capabilities (ceres_adapter.hpp). QuaternionToAngleAxis (rotation.h:278-321) returns
// the rotation vector with |aa| ≤ π: −R_z(90°) = (−h, 0, 0, −h), the same rotation as R_z(90°),
// gives (0, 0, π/2), not (0, 0, −3π/2); AngleAxisToQuaternion (:249-275) of (0, 0, π/2) is
// (h, 0, 0, h). atan2 and the factor 2atan2/|V|, a few roundings: 4 ε.
TYPED_TEST(CeresKnownAnswers, angleAxisIsTheRotationVectorOfAngleAtMostPi) {
  using T = TypeParam;
  const T q[4] = {-this->h, 0, 0, -this->h};
  T aa[3];
  ceres::QuaternionToAngleAxis(q, aa);
  EXPECT_TRUE(near(aa[2], M_PI / 2, 4));
  EXPECT_TRUE(near(aa[0], 0, 4));
  const T v[3] = {0, 0, static_cast<T>(M_PI / 2)};
  T p[4];
  ceres::AngleAxisToQuaternion(v, p);
  EXPECT_TRUE(near(p[0], rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(p[3], rot_kat::half_sqrt2, 4));
}

// The finding of the laws (peer_ceres.cpp), pinned: where |V|² underflows to 0, QuaternionToAngleAxis
// returns 2V (rotation.h:312-320) without the w < 0 flip of its main branch (:303-305):
// q = (−1, −2^-90 (float) or −2^-600 (double), 0, 0), the rotation by +2^-89 (or 2^-599) about
// +x, gives the rotation vector (−2^-89, 0, 0), i.e. about −x. Exact (powers of two).
TYPED_TEST(CeresKnownAnswers, underflowedBranchIgnoresTheSignOfW) {
  using T = TypeParam;
  const int e = std::is_same_v<T, float> ? -90 : -600;
  const T q[4] = {-1, -std::ldexp(T(1), e), 0, 0};
  T aa[3];
  ceres::QuaternionToAngleAxis(q, aa);
  EXPECT_EQ(aa[0], -std::ldexp(T(1), e + 1));  // the main branch's sign would give +2^(e+1)
}

// Known answers for the conventions bullet_adapter.hpp states, through Bullet's own calls.
#include "bullet_adapter.hpp"
#include "known_answers.hpp"

#ifdef BT_USE_DOUBLE_PRECISION
#define BULLET_KAT BulletKnownAnswersDouble
#else
#define BULLET_KAT BulletKnownAnswersFloat
#endif

namespace {
using rot_kat::near;
using S = btScalar;
const S h = static_cast<S>(rot_kat::half_sqrt2);
const btQuaternion Rz90(0, 0, h, h), Rx90(h, 0, 0, h);  // (x, y, z, w): quarter turns about z, x
}  // namespace

// btQuaternion(x, y, z, w) stores x first, w last (btQuaternion.h:82, :614).
TEST(BULLET_KAT, storageIsXyzw) {
  const btQuaternion q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8);
  EXPECT_EQ(q[0], S(1) / 8);
  EXPECT_EQ(q[3], S(4) / 8);
  EXPECT_EQ(q.getW(), S(4) / 8);
}

// Active: R_z(90°) (1, 0, 0) = (0, 1, 0). Error: q v q⁻¹ with |q|² = 1 ± ε, a few roundings: 4 ε.
TEST(BULLET_KAT, quatRotateIsActive) {
  const btVector3 r = quatRotate(Rz90, btVector3(1, 0, 0));
  EXPECT_TRUE(near(r.x(), 0, 4));
  EXPECT_TRUE(near(r.y(), 1, 4));
  EXPECT_TRUE(near(r.z(), 0, 4));
}

// q1 * q2 applies q2 first: (R_z(90°) R_x(90°)) (0, 0, 1) = R_z(90°) (0, −1, 0) = (1, 0, 0);
// the other order would give (0, −1, 0). Two products and a rotation of unit quaternions: 8 ε.
TEST(BULLET_KAT, productAppliesTheRightFactorFirst) {
  const btVector3 r = quatRotate(Rz90 * Rx90, btVector3(0, 0, 1));
  EXPECT_TRUE(near(r.x(), 1, 8));
  EXPECT_TRUE(near(r.y(), 0, 8));
  EXPECT_TRUE(near(r.z(), 0, 8));
}

// btMatrix3x3 rows: R_z(90°) = [[0, −1, 0], [1, 0, 0], [0, 0, 1]], m[0][1] = −1 (row 0,
// column 1). Entries 1 − 2(y² + z²) etc. from h² = 1/2 ± ε/2: 2 ε.
TEST(BULLET_KAT, matrixIsRowMajorActive) {
  const btMatrix3x3 m(Rz90);
  EXPECT_TRUE(near(m[0][1], -1, 2));
  EXPECT_TRUE(near(m[1][0], 1, 2));
  EXPECT_TRUE(near(m[0][0], 0, 2));
  EXPECT_TRUE(near(m[2][2], 1, 2));
  const btVector3 r = m * btVector3(1, 0, 0);  // acts on columns
  EXPECT_TRUE(near(r.y(), 1, 2));
  // The nine-scalar constructor takes rows: getRotation of R_z(90°) written row by row is ±Rz90
  // (Shepperd, trace = 1 > 0: w = sqrt(2)/2, z = (m10 − m01)/(4w); 4 ε).
  btQuaternion q;
  btMatrix3x3(0, -1, 0, 1, 0, 0, 0, 0, 1).getRotation(q);
  EXPECT_TRUE(near(q.w(), rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.z(), rot_kat::half_sqrt2, 4));
}

// inverse() is the conjugate (btQuaternion.h:504): exact.
TEST(BULLET_KAT, inverseIsTheConjugate) {
  const btQuaternion q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8), i = q.inverse();
  EXPECT_EQ(i.x(), -q.x());
  EXPECT_EQ(i.z(), -q.z());
  EXPECT_EQ(i.w(), q.w());
}

// Shortest arc: slerp(1, −R_z(90°), 1/2) = R_z(45°) = (0, 0, sin(π/8), cos(π/8)), not the
// long way round (R_z(−135°)). sin of acos(h) etc.: 8 ε.
TEST(BULLET_KAT, slerpTakesTheShortArc) {
  const btQuaternion one(0, 0, 0, 1), s = slerp(one, -Rz90, S(0.5));
  EXPECT_TRUE(near(s.w(), rot_kat::cos_pi_8, 8));
  EXPECT_TRUE(near(s.z(), rot_kat::sin_pi_8, 8));
  EXPECT_TRUE(near(s.x(), 0, 8));
}

// For |q1·q2| ≥ 1 − SIMD_EPSILON slerp returns q1 whatever t (btQuaternion.h:603): exact.
// (The laws see it at max_success=3000: slerp(a, b, 1) = a for angles below ~sqrt(eps).)
TEST(BULLET_KAT, slerpOfNearlyEqualEndpointsReturnsTheFirst) {
  const btQuaternion a(0, 0, 0, 1), b(0, 0, std::sqrt(SIMD_EPSILON) / 4, 1);
  const btQuaternion s = slerp(a, b.normalized(), S(1));
  EXPECT_EQ(s.z(), S(0));
  EXPECT_EQ(s.w(), S(1));
}

// getEulerYPR is intrinsic ZYX: R_z(1/4) R_y(1/8) R_x(1/16) gives (1/4, 1/8, 1/16) (the
// comment's "YXZ" would not). The matrix is built by setEulerYPR's own formula and read back
// through atan2/asin: 8 ε.
TEST(BULLET_KAT, getEulerYprIsIntrinsicZyx) {
  btMatrix3x3 m;
  m.setEulerYPR(S(1) / 4, S(1) / 8, S(1) / 16);
  const btMatrix3x3 built = btMatrix3x3(btQuaternion(btVector3(0, 0, 1), S(1) / 4)) * btMatrix3x3(btQuaternion(btVector3(0, 1, 0), S(1) / 8)) *
                            btMatrix3x3(btQuaternion(btVector3(1, 0, 0), S(1) / 16));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(near(m[r][c], static_cast<double>(built[r][c]), 8)) << r << c;
  S yaw, pitch, roll;
  built.getEulerYPR(yaw, pitch, roll);
  EXPECT_TRUE(near(yaw, 0.25, 8));
  EXPECT_TRUE(near(pitch, 0.125, 8));
  EXPECT_TRUE(near(roll, 0.0625, 8));
}

// setRotation scales by 2/|q|² (btMatrix3x3.h:215-218): 2·R_z(90°) gives the matrix of R_z(90°).
// s = 2/4 exact, entries from (2h)² = 2 ± 2ε: 4 ε.
TEST(BULLET_KAT, matrixOfANonUnitQuaternionIsNormalised) {
  const btMatrix3x3 m(btQuaternion(0, 0, 2 * h, 2 * h));
  EXPECT_TRUE(near(m[0][1], -1, 4));
  EXPECT_TRUE(near(m[0][0], 0, 4));
  EXPECT_TRUE(near(m[2][2], 1, 4));
}

// Optional capabilities (bullet_adapter.hpp). getAngle() = 2 acos(w), the angle of q itself in
// [0, 2π] (btQuaternion.h:468-472): R_z(90°) gives π/2, −R_z(90°) 3π/2; getAxis() (:486-493)
// keeps q's own axis, (0, 0, −1) for −R_z(90°). acos of h = √½ ± ε/2, ×2, rounding: 4 ε.
TEST(BULLET_KAT, getAngleIsTheAngleOfQItselfInZeroToTwoPi) {
  EXPECT_TRUE(near(Rz90.getAngle(), M_PI / 2, 4));
  EXPECT_TRUE(near(btQuaternion(0, 0, -h, -h).getAngle(), 3 * M_PI / 2, 4));
  EXPECT_TRUE(near(btQuaternion(0, 0, -h, -h).getAxis().z(), -1, 4));
}
// btQuaternion(axis, angle) divides by |axis| (setRotation, btQuaternion.h:108-115);
// angleShortestPath(R_z(90°), ±R_x(90°)) = 2 acos(1/2) = 2π/3 (:457-466). 4 ε.
TEST(BULLET_KAT, axisAngleConstructorNormalisesAndAngleShortestPathIsTheRelativeAngle) {
  const btQuaternion q(btVector3(0, 0, 2), S(M_PI / 2));
  EXPECT_TRUE(near(q.z(), h, 2));
  EXPECT_TRUE(near(q.w(), h, 2));
  EXPECT_TRUE(near(Rz90.angleShortestPath(Rx90), 2 * M_PI / 3, 4));
  EXPECT_TRUE(near(Rz90.angleShortestPath(btQuaternion(-h, 0, 0, -h)), 2 * M_PI / 3, 4));
}

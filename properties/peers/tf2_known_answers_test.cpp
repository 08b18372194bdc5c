// Known answers for the conventions tf2_adapter.hpp states, through tf2's own calls.
#include "tf2_adapter.hpp"
#include "known_answers.hpp"


namespace {
using rot_kat::near;
using S = tf2Scalar;
const S h = static_cast<S>(rot_kat::half_sqrt2);
const tf2::Quaternion Rz90(0, 0, h, h), Rx90(h, 0, 0, h);  // (x, y, z, w): quarter turns about z, x
}  // namespace

// tf2::Quaternion(x, y, z, w) stores x first, w last (tf2::Quaternion.h:82, :614).
TEST(Tf2KnownAnswers, storageIsXyzw) {
  const tf2::Quaternion q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8);
  EXPECT_EQ(q[0], S(1) / 8);
  EXPECT_EQ(q[3], S(4) / 8);
  EXPECT_EQ(q.getW(), S(4) / 8);
}

// Active: R_z(90°) (1, 0, 0) = (0, 1, 0). Error: q v q⁻¹ with |q|² = 1 ± ε, a few roundings: 4 ε.
TEST(Tf2KnownAnswers, quatRotateIsActive) {
  const tf2::Vector3 r = tf2::quatRotate(Rz90, tf2::Vector3(1, 0, 0));
  EXPECT_TRUE(near(r.x(), 0, 4));
  EXPECT_TRUE(near(r.y(), 1, 4));
  EXPECT_TRUE(near(r.z(), 0, 4));
}

// q1 * q2 applies q2 first: (R_z(90°) R_x(90°)) (0, 0, 1) = R_z(90°) (0, −1, 0) = (1, 0, 0);
// the other order would give (0, −1, 0). Two products and a rotation of unit quaternions: 8 ε.
TEST(Tf2KnownAnswers, productAppliesTheRightFactorFirst) {
  const tf2::Vector3 r = tf2::quatRotate(Rz90 * Rx90, tf2::Vector3(0, 0, 1));
  EXPECT_TRUE(near(r.x(), 1, 8));
  EXPECT_TRUE(near(r.y(), 0, 8));
  EXPECT_TRUE(near(r.z(), 0, 8));
}

// tf2::Matrix3x3 rows: R_z(90°) = [[0, −1, 0], [1, 0, 0], [0, 0, 1]], m[0][1] = −1 (row 0,
// column 1). Entries 1 − 2(y² + z²) etc. from h² = 1/2 ± ε/2: 2 ε.
TEST(Tf2KnownAnswers, matrixIsRowMajorActive) {
  const tf2::Matrix3x3 m(Rz90);
  EXPECT_TRUE(near(m[0][1], -1, 2));
  EXPECT_TRUE(near(m[1][0], 1, 2));
  EXPECT_TRUE(near(m[0][0], 0, 2));
  EXPECT_TRUE(near(m[2][2], 1, 2));
  const tf2::Vector3 r = m * tf2::Vector3(1, 0, 0);  // acts on columns
  EXPECT_TRUE(near(r.y(), 1, 2));
  // The nine-scalar constructor takes rows: getRotation of R_z(90°) written row by row is ±Rz90
  // (Shepperd, trace = 1 > 0: w = sqrt(2)/2, z = (m10 − m01)/(4w); 4 ε).
  tf2::Quaternion q;
  tf2::Matrix3x3(0, -1, 0, 1, 0, 0, 0, 0, 1).getRotation(q);
  EXPECT_TRUE(near(q.w(), rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.z(), rot_kat::half_sqrt2, 4));
}

// inverse() is the conjugate (tf2::Quaternion.h:504): exact.
TEST(Tf2KnownAnswers, inverseIsTheConjugate) {
  const tf2::Quaternion q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8), i = q.inverse();
  EXPECT_EQ(i.x(), -q.x());
  EXPECT_EQ(i.z(), -q.z());
  EXPECT_EQ(i.w(), q.w());
}

// Shortest arc: tf2::slerp(1, −R_z(90°), 1/2) = R_z(45°) = (0, 0, sin(π/8), cos(π/8)), not the
// long way round (R_z(−135°)). sin of acos(h) etc.: 8 ε.
TEST(Tf2KnownAnswers, slerpTakesTheShortArc) {
  // (−Rz90 written out: unary minus is ambiguous between the member operator-() and the free
  // operator-(const Quaternion&), Quaternion.h:356.)
  const tf2::Quaternion one(0, 0, 0, 1), s = tf2::slerp(one, tf2::Quaternion(0, 0, -h, -h), S(0.5));
  EXPECT_TRUE(near(s.w(), rot_kat::cos_pi_8, 8));
  EXPECT_TRUE(near(s.z(), rot_kat::sin_pi_8, 8));
  EXPECT_TRUE(near(s.x(), 0, 8));
}

// slerp returns q1 only when θ == 0 exactly (Quaternion.h:319): nearly equal endpoints are
// still interpolated, slerp(a, b, 1) = b. acos of a dot within ε of 1 (θ to √ε relative), but
// s1/sin θ = sin(tθ)/sin θ = 1 exactly at t = 1: 4 ε.
TEST(Tf2KnownAnswers, slerpOfNearlyEqualEndpointsInterpolates) {
  const tf2::Quaternion a(0, 0, 0, 1), b = tf2::Quaternion(0, 0, S(1) / 1024, 1).normalized();
  const tf2::Quaternion s = tf2::slerp(a, b, S(1));
  EXPECT_TRUE(near(s.z(), static_cast<double>(b.z()), 4));
  EXPECT_TRUE(near(s.w(), static_cast<double>(b.w()), 4));
}

// ... but θ = acos(q1·q2) is exactly 0 once q1·q2 rounds to 1, i.e. for angles below about
// √ε: slerp(1, R_x(2^-30), 1) returns 1, not R_x(2^-30) (Quaternion.h:318-338; cos(2^-31)
// = 1 − 2^-63 rounds to 1). Found by the laws at max_success=3000; exact.
TEST(Tf2KnownAnswers, slerpOfTinyAngleReturnsTheFirst) {
  const tf2::Quaternion a(0, 0, 0, 1), b(std::sin(std::ldexp(S(1), -31)), 0, 0, std::cos(std::ldexp(S(1), -31)));
  const tf2::Quaternion s = tf2::slerp(a, b, S(1));
  EXPECT_EQ(s.x(), S(0));
  EXPECT_EQ(s.w(), S(1));
}

// getRPY(roll, pitch, yaw) is intrinsic ZYX (yaw, pitch, roll): R_z(1/4) R_y(1/8) R_x(1/16)
// gives (1/4, 1/8, 1/16) (the comment "around YXZ", Matrix3x3.h:290, would not). The matrix
// is built by setRPY's own formula and read back through atan2/asin: 8 ε.
TEST(Tf2KnownAnswers, getRpyIsIntrinsicZyx) {
  tf2::Matrix3x3 m;
  m.setRPY(S(1) / 16, S(1) / 8, S(1) / 4);
  const tf2::Matrix3x3 built = tf2::Matrix3x3(tf2::Quaternion(tf2::Vector3(0, 0, 1), S(1) / 4)) * tf2::Matrix3x3(tf2::Quaternion(tf2::Vector3(0, 1, 0), S(1) / 8)) *
                            tf2::Matrix3x3(tf2::Quaternion(tf2::Vector3(1, 0, 0), S(1) / 16));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(near(m[r][c], static_cast<double>(built[r][c]), 8)) << r << c;
  S yaw, pitch, roll;
  built.getRPY(roll, pitch, yaw);
  EXPECT_TRUE(near(yaw, 0.25, 8));
  EXPECT_TRUE(near(pitch, 0.125, 8));
  EXPECT_TRUE(near(roll, 0.0625, 8));
}

// Optional capabilities (tf2_adapter.hpp). getAngle() = 2 acos(w) is the angle of q itself,
// in [0, 2π] (Quaternion.h:229-234): R_z(90°) gives π/2, −R_z(90°) (the same rotation) 3π/2;
// getAxis() = V/sqrt(1 − w²) (:249-256) keeps q's own axis: (0, 0, −1) for −R_z(90°). acos of
// h = √½ ± ε/2 moves by ≤ 0.71ε, ×2, and the rounding of the result: 4 ε.
TEST(Tf2KnownAnswers, getAngleIsTheAngleOfQItselfInZeroToTwoPi) {
  EXPECT_TRUE(near(Rz90.getAngle(), M_PI / 2, 4));
  EXPECT_TRUE(near(tf2::Quaternion(0, 0, -h, -h).getAngle(), 3 * M_PI / 2, 4));
  const tf2::Vector3 n = tf2::Quaternion(0, 0, -h, -h).getAxis();
  EXPECT_TRUE(near(n.z(), -1, 4));
  EXPECT_TRUE(near(n.x(), 0, 4));
}
// Quaternion(axis, angle) divides by |axis| (setRotation, Quaternion.h:63-70): axis (0, 0, 2)
// and π/2 give R_z(90°); angleShortestPath(R_z(90°), R_x(90°)) = 2 acos(1/2) = 2π/3
// (Quaternion.h:220-228): the angle of R_z(90°)⁻¹ R_x(90°), whose w is h·h = 1/2. 4 ε.
TEST(Tf2KnownAnswers, axisAngleConstructorNormalisesAndAngleShortestPathIsTheRelativeAngle) {
  const tf2::Quaternion q(tf2::Vector3(0, 0, 2), M_PI / 2);
  EXPECT_TRUE(near(q.z(), h, 2));
  EXPECT_TRUE(near(q.w(), h, 2));
  EXPECT_TRUE(near(tf2::angleShortestPath(Rz90, Rx90), 2 * M_PI / 3, 4));
  EXPECT_TRUE(near(tf2::angleShortestPath(Rz90, tf2::Quaternion(-h, 0, 0, -h)), 2 * M_PI / 3, 4));  // the sign of q does not matter
}

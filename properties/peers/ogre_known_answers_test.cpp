// Known answers for the conventions ogre_adapter.hpp states, through OGRE's own calls (float).
#include "ogre_adapter.hpp"
#include "known_answers.hpp"

namespace {
using rot_kat::near;
using S = Ogre::Real;
const S h = static_cast<S>(rot_kat::half_sqrt2);
const Ogre::Quaternion Rz90(h, 0, 0, h), Rx90(h, h, 0, 0);  // (w, x, y, z): quarter turns about z, x
}  // namespace

// Quaternion(w, x, y, z) is scalar first (OgreQuaternion.h:69-74): exact.
TEST(OgreKnownAnswers, constructorIsWxyz) {
  const Ogre::Quaternion q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8);
  EXPECT_EQ(q.w, S(1) / 8);
  EXPECT_EQ(q.z, S(4) / 8);
}

// Active: R_z(90°) * (1, 0, 0) = (0, 1, 0). A few roundings of unit q: 4 ε.
TEST(OgreKnownAnswers, quatTimesVectorIsActive) {
  const Ogre::Vector3 r = Rz90 * Ogre::Vector3(1, 0, 0);
  EXPECT_TRUE(near(r.x, 0, 4));
  EXPECT_TRUE(near(r.y, 1, 4));
  EXPECT_TRUE(near(r.z, 0, 4));
}

// q1 * q2 applies q2 first (Hamilton): (R_z(90°) R_x(90°)) (0, 0, 1) = R_z(90°) (0, −1, 0)
// = (1, 0, 0); the other order gives (0, −1, 0). Two products and a rotation: 8 ε.
TEST(OgreKnownAnswers, productAppliesTheRightFactorFirst) {
  const Ogre::Vector3 r = (Rz90 * Rx90) * Ogre::Vector3(0, 0, 1);
  EXPECT_TRUE(near(r.x, 1, 8));
  EXPECT_TRUE(near(r.y, 0, 8));
  EXPECT_TRUE(near(r.z, 0, 8));
}

// ToRotationMatrix of R_z(90°) is the RZ of OgreMatrix3.h:47-49 at t = 90°: m[0][1] = −1,
// m[1][0] = +1 (row, column); Matrix * vector acts on columns. From h² = 1/2 ± ε/2: 2 ε.
TEST(OgreKnownAnswers, matrixIsRowColumnActive) {
  Ogre::Matrix3 m;
  Rz90.ToRotationMatrix(m);
  EXPECT_TRUE(near(m[0][1], -1, 2));
  EXPECT_TRUE(near(m[1][0], 1, 2));
  EXPECT_TRUE(near(m[2][2], 1, 2));
  const Ogre::Vector3 r = m * Ogre::Vector3(1, 0, 0);
  EXPECT_TRUE(near(r.y, 1, 2));
  // FromRotationMatrix reads the same layout back: ±Rz90 (a square root and a division: 4 ε).
  Ogre::Quaternion q;
  q.FromRotationMatrix(Ogre::Matrix3(0, -1, 0, 1, 0, 0, 0, 0, 1));
  EXPECT_TRUE(near(std::abs(q.w), rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.z * (q.w < 0 ? -1.0f : 1.0f), rot_kat::half_sqrt2, 4));
}

// Inverse() of q = (1, 2, 3, 4)/8 is (1, −2, −3, −4)/8 · 64/30 (conjugate over |q|² = 30/64): 2 ε.
TEST(OgreKnownAnswers, inverseIsConjugateOverNorm2) {
  const Ogre::Quaternion i = Ogre::Quaternion(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8).Inverse();
  EXPECT_TRUE(near(i.w, 8.0 / 30, 2));
  EXPECT_TRUE(near(i.x, -16.0 / 30, 2));
}

// Slerp's default (shortestPath = false) follows the given signs: Slerp(1/2, 1, −R_z(90°)) is
// the long way round, R_z(−135°) = (cos(3π/8), 0, 0, −sin(3π/8)) up to sign, i.e. |w| = sin(π/8);
// with shortestPath = true it is R_z(45°) = (cos(π/8), 0, 0, sin(π/8)). acos/sin: 8 ε.
TEST(OgreKnownAnswers, slerpDefaultIsNotTheShortArc) {
  const Ogre::Quaternion one(1, 0, 0, 0), end(-h, 0, 0, -h);
  const Ogre::Quaternion lng = Ogre::Quaternion::Slerp(S(0.5), one, end), sht = Ogre::Quaternion::Slerp(S(0.5), one, end, true);
  EXPECT_TRUE(near(std::abs(lng.w), rot_kat::sin_pi_8, 8));
  EXPECT_TRUE(near(std::abs(lng.z), rot_kat::cos_pi_8, 8));
  EXPECT_TRUE(lng.w * lng.z < 0);  // about −z
  EXPECT_TRUE(near(sht.w, rot_kat::cos_pi_8, 8));
  EXPECT_TRUE(near(sht.z, rot_kat::sin_pi_8, 8));
}

// ToEulerAnglesZYX is yaw*pitch*roll = R_z(yaw) R_y(pitch) R_x(roll): the product of the three
// axis rotations (1/4 about z, 1/8 about y, 1/16 about x) gives (1/4, 1/8, 1/16). 16 ε.
TEST(OgreKnownAnswers, toEulerAnglesZyxIsIntrinsicZyx) {
  const Ogre::Quaternion q = Ogre::Quaternion(Ogre::Radian(S(1) / 4), Ogre::Vector3(0, 0, 1)) *
                             Ogre::Quaternion(Ogre::Radian(S(1) / 8), Ogre::Vector3(0, 1, 0)) *
                             Ogre::Quaternion(Ogre::Radian(S(1) / 16), Ogre::Vector3(1, 0, 0));
  Ogre::Matrix3 m;
  q.ToRotationMatrix(m);
  Ogre::Radian yaw, pitch, roll;
  m.ToEulerAnglesZYX(yaw, pitch, roll);
  EXPECT_TRUE(near(yaw.valueRadians(), 0.25, 16));
  EXPECT_TRUE(near(pitch.valueRadians(), 0.125, 16));
  EXPECT_TRUE(near(roll.valueRadians(), 0.0625, 16));
}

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

// Optional capabilities (ogre_adapter.hpp; ToAngleAxis, FromAngleAxis and nlerp are compiled
// into libOgreMain). FromAngleAxis(π/2, z) is R_z(90°) and ToAngleAxis reads π/2 about +z back
// (OgreQuaternion.h:141-145). cos/sin of π/4 and acos of h, a few roundings: 4 ε.
TEST(OgreKnownAnswers, angleAxisRoundTrip) {
  Ogre::Quaternion q;
  q.FromAngleAxis(Ogre::Radian(S(M_PI / 2)), Ogre::Vector3(0, 0, 1));
  EXPECT_TRUE(near(q.w, rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.z, rot_kat::half_sqrt2, 4));
  Ogre::Radian a;
  Ogre::Vector3 n;
  Rz90.ToAngleAxis(a, n);
  EXPECT_TRUE(near(a.valueRadians(), M_PI / 2, 4));
  EXPECT_TRUE(near(n.z, 1, 4));
}
// nlerp(t, p, q) with the default shortestPath = false (OgreQuaternion.h:320-335) blends the
// signs as given: nlerp(1/2, 1, −R_z(90°)) = unit(1 − h, 0, 0, −h) (about −z, the longer way),
// not unit(1 + h, 0, 0, h). |1 − h| = 0.29, |blend| = 0.765: ≈ 4 ε after normalising.
TEST(OgreKnownAnswers, nlerpFollowsTheGivenSignsByDefault) {
  const Ogre::Quaternion r = Ogre::Quaternion::nlerp(S(0.5), Ogre::Quaternion(1, 0, 0, 0), -Rz90);
  const double w = 1 - rot_kat::half_sqrt2, z = -rot_kat::half_sqrt2, m = std::sqrt(w * w + z * z);
  EXPECT_TRUE(near(std::abs(r.w), w / m, 8));
  EXPECT_TRUE(near(r.z * (r.w < 0 ? -1 : 1), z / m, 8));
}
// ToEulerAngles<ABC>(a, b, c) is intrinsic ABC for each of the six sequences: R_A(1/4) R_B(1/8)
// R_C(1/16) gives (1/4, 1/8, 1/16) (the "yaw*pitch*roll" of OgreMatrix3.h:234-237 with the
// sequence's letters in order). Product of three elementary matrices, atan2/asin: 8 ε.
TEST(OgreKnownAnswers, toEulerAnglesAreIntrinsicInTheLettersOrder) {
  const Ogre::Vector3 e[3] = {Ogre::Vector3(1, 0, 0), Ogre::Vector3(0, 1, 0), Ogre::Vector3(0, 0, 1)};
  const char* names[6] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  for (const char* n : names) {
    Ogre::Matrix3 a, b, c;
    a.FromAngleAxis(e[n[0] - 'X'], Ogre::Radian(0.25f));
    b.FromAngleAxis(e[n[1] - 'X'], Ogre::Radian(0.125f));
    c.FromAngleAxis(e[n[2] - 'X'], Ogre::Radian(0.0625f));
    const Ogre::Matrix3 m = a * b * c;
    Ogre::Radian x, y, z;
    const std::string s(n);
    if (s == "XYZ") m.ToEulerAnglesXYZ(x, y, z);
    else if (s == "XZY") m.ToEulerAnglesXZY(x, y, z);
    else if (s == "YXZ") m.ToEulerAnglesYXZ(x, y, z);
    else if (s == "YZX") m.ToEulerAnglesYZX(x, y, z);
    else if (s == "ZXY") m.ToEulerAnglesZXY(x, y, z);
    else m.ToEulerAnglesZYX(x, y, z);
    EXPECT_TRUE(near(x.valueRadians(), 0.25, 8)) << n;
    EXPECT_TRUE(near(y.valueRadians(), 0.125, 8)) << n;
    EXPECT_TRUE(near(z.valueRadians(), 0.0625, 8)) << n;
  }
}

// Known answers for the conventions osg_adapter.hpp states, through OSG's own calls.
#include "osg_adapter.hpp"
#include "known_answers.hpp"

namespace {
using rot_kat::near;
using S = osg::Quat::value_type;
const S h = rot_kat::half_sqrt2;
const osg::Quat Rz90(0, 0, h, h), Rx90(h, 0, 0, h);  // (x, y, z, w): quarter turns about z, x
}  // namespace

// Quat(x, y, z, w) stores x first, w last (Quat:48-54): exact.
TEST(OsgKnownAnswers, storageIsXyzw) {
  const osg::Quat q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8);
  EXPECT_EQ(q[0], S(1) / 8);
  EXPECT_EQ(q[3], S(4) / 8);
  EXPECT_EQ(q.w(), S(4) / 8);
}

// Active: R_z(90°) * (1, 0, 0) = (0, 1, 0). v + 2w(q×v) + 2q×(q×v) with h² = 1/2 ± ε/2: 4 ε.
TEST(OsgKnownAnswers, quatTimesVectorIsActive) {
  const osg::Vec3d r = Rz90 * osg::Vec3d(1, 0, 0);
  EXPECT_TRUE(near(r.x(), 0, 4));
  EXPECT_TRUE(near(r.y(), 1, 4));
  EXPECT_TRUE(near(r.z(), 0, 4));
}

// a * b applies a first: (R_z(90°) * R_x(90°)) (0, 0, 1) = R_x(90°) (R_z(90°) (0, 0, 1))
// = R_x(90°) (0, 0, 1) = (0, −1, 0); Hamilton's order would give (1, 0, 0). 8 ε.
TEST(OsgKnownAnswers, productAppliesTheLeftFactorFirst) {
  const osg::Vec3d r = (Rz90 * Rx90) * osg::Vec3d(0, 0, 1);
  EXPECT_TRUE(near(r.x(), 0, 8));
  EXPECT_TRUE(near(r.y(), -1, 8));
  EXPECT_TRUE(near(r.z(), 0, 8));
}

// Matrixd(R_z(90°)) on row vectors: (1, 0, 0) * M = (0, 1, 0), so M(0, 1) = +1 and
// M(1, 0) = −1: the transpose of the column-vector matrix [[0, −1, 0], [1, 0, 0], [0, 0, 1]].
// Entries 2(xy ± zw) from h² = 1/2 ± ε/2: 2 ε.
TEST(OsgKnownAnswers, matrixActsOnRowVectors) {
  const osg::Matrixd m(Rz90);
  EXPECT_TRUE(near(m(0, 1), 1, 2));
  EXPECT_TRUE(near(m(1, 0), -1, 2));
  EXPECT_TRUE(near(m(2, 2), 1, 2));
  const osg::Vec3d r = osg::Vec3d(1, 0, 0) * m;
  EXPECT_TRUE(near(r.x(), 0, 2));
  EXPECT_TRUE(near(r.y(), 1, 2));
  // getRotate() reads the same layout back: ±Rz90 (4 ε, a square root and a division).
  const osg::Quat q = m.getRotate();
  EXPECT_TRUE(near(std::abs(q.w()), h, 4));
  EXPECT_TRUE(near(q.z() * (q.w() < 0 ? -1 : 1), h, 4));
}

// inverse() = conj() / length2() (Quat:315-319): for q = (1, 2, 3, 4)/8, |q|² = 30/64, so
// inverse = (−1, −2, −3, 4)/8 · 64/30; a division and a multiply each: 2 ε.
TEST(OsgKnownAnswers, inverseIsConjugateOverNorm2) {
  const osg::Quat q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8), i = q.inverse();
  EXPECT_TRUE(near(i.x(), -8.0 / 30, 2));
  EXPECT_TRUE(near(i.w(), 32.0 / 30, 2));
}

// The arc (not stated in the header): slerp(1/2, 1, −R_z(90°)) = ±R_z(45°) = ±(0, 0,
// sin(π/8), cos(π/8)): the shorter arc; the longer would be R_z(−135°) with |w| = sin(π/8).
// acos/sin of h: 8 ε.
TEST(OsgKnownAnswers, slerpTakesTheShortArc) {
  osg::Quat s;
  s.slerp(S(0.5), osg::Quat(0, 0, 0, 1), osg::Quat(0, 0, -h, -h));
  EXPECT_TRUE(near(std::abs(s.w()), rot_kat::cos_pi_8, 8));
  EXPECT_TRUE(near(std::abs(s.z()), rot_kat::sin_pi_8, 8));
  EXPECT_TRUE(s.w() * s.z() > 0);  // about +z
}

// Optional capabilities (osg_adapter.hpp; makeRotate and getRotate are compiled into libosg).
// makeRotate(π/2, z) is R_z(90°) (Quat:331-334) and getRotate reads π/2 about +z back
// (Quat:364-365). cos/sin of π/4, the angle from the components: 4 ε.
TEST(OsgKnownAnswers, makeRotateAndGetRotate) {
  osg::Quat q;
  q.makeRotate(M_PI / 2, osg::Vec3d(0, 0, 1));
  EXPECT_TRUE(near(q.w(), h, 4));
  EXPECT_TRUE(near(q.z(), h, 4));
  S a;
  osg::Vec3d n;
  Rz90.getRotate(a, n);
  EXPECT_TRUE(near(a, M_PI / 2, 4));
  EXPECT_TRUE(near(n.z(), 1, 4));
}

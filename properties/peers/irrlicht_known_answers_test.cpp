// Known answers for the conventions irrlicht_adapter.hpp states, through Irrlicht's own calls (f32).
#include "irrlicht_adapter.hpp"
#include "known_answers.hpp"

namespace {
using rot_kat::near;
using irr::core::quaternion;
using irr::core::vector3df;
using S = irr::f32;
const S h = static_cast<S>(rot_kat::half_sqrt2);
const quaternion Rz90(0, 0, h, h), Rx90(h, 0, 0, h);  // (x, y, z, w): quarter turns about z, x
}  // namespace

// quaternion(x, y, z, w) is scalar last (quaternion.h:34): exact.
TEST(IrrlichtKnownAnswers, constructorIsXyzw) {
  const quaternion q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8);
  EXPECT_EQ(q.X, S(1) / 8);
  EXPECT_EQ(q.W, S(4) / 8);
}

// Active: R_z(90°) * (1, 0, 0) = (0, 1, 0). v + 2W(q×v) + 2q×(q×v), h² = 1/2 ± ε/2: 4 ε.
TEST(IrrlichtKnownAnswers, quatTimesVectorIsActive) {
  const vector3df r = Rz90 * vector3df(1, 0, 0);
  EXPECT_TRUE(near(r.X, 0, 4));
  EXPECT_TRUE(near(r.Y, 1, 4));
  EXPECT_TRUE(near(r.Z, 0, 4));
}

// a * b applies a first: (R_z(90°) * R_x(90°)) (0, 0, 1) = R_x(90°) (R_z(90°) (0, 0, 1)) =
// (0, −1, 0); Hamilton's order would give (1, 0, 0). 8 ε.
TEST(IrrlichtKnownAnswers, productAppliesTheLeftFactorFirst) {
  const vector3df r = (Rz90 * Rx90) * vector3df(0, 0, 1);
  EXPECT_TRUE(near(r.X, 0, 8));
  EXPECT_TRUE(near(r.Y, -1, 8));
  EXPECT_TRUE(near(r.Z, 0, 8));
}

// getMatrix(R_z(90°)) on row vectors: M(0, 1) = 2XY + 2ZW = +1, M(1, 0) = −1, and
// rotateVect((1, 0, 0)) = (0, 1, 0). From h² = 1/2 ± ε/2: 2 ε.
TEST(IrrlichtKnownAnswers, matrixActsOnRowVectors) {
  irr::core::matrix4 m;
  Rz90.getMatrix(m);
  EXPECT_TRUE(near(m(0, 1), 1, 2));
  EXPECT_TRUE(near(m(1, 0), -1, 2));
  EXPECT_TRUE(near(m(2, 2), 1, 2));
  vector3df v(1, 0, 0);
  m.rotateVect(v);
  EXPECT_TRUE(near(v.X, 0, 2));
  EXPECT_TRUE(near(v.Y, 1, 2));
  // quaternion(matrix4) reads the same layout back: ±Rz90 (a square root, a division: 4 ε).
  const quaternion q(m);
  EXPECT_TRUE(near(std::abs(q.W), rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.Z * (q.W < 0 ? -1.0f : 1.0f), rot_kat::half_sqrt2, 4));
}

// makeInverse() negates the vector part only (quaternion.h:438-442): exact, and not the
// inverse of a non-unit quaternion.
TEST(IrrlichtKnownAnswers, makeInverseIsTheConjugate) {
  quaternion q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8);
  q.makeInverse();
  EXPECT_EQ(q.X, -S(1) / 8);
  EXPECT_EQ(q.W, S(4) / 8);
}

// Shortest arc by negating q1: slerp(1, −R_z(90°), 1/2) = −R_z(45°) = −(0, 0, sin(π/8),
// cos(π/8)) (q1 = 1 became −1). acos/sin: 8 ε.
TEST(IrrlichtKnownAnswers, slerpTakesTheShortArcByNegatingTheFirst) {
  quaternion s;
  s.slerp(quaternion(0, 0, 0, 1), quaternion(0, 0, -h, -h), S(0.5));
  EXPECT_TRUE(near(s.W, -rot_kat::cos_pi_8, 8));
  EXPECT_TRUE(near(s.Z, -rot_kat::sin_pi_8, 8));
  quaternion s0;
  s0.slerp(quaternion(0, 0, 0, 1), quaternion(0, 0, -h, -h), S(0));
  EXPECT_TRUE(near(s0.W, -1, 2));  // at time = 0 it returns −q1 (sin θ / sin θ: 2 ε)
}

// For q1·q2 > 1 − 0.05 slerp is lerp, not renormalised (quaternion.h:550-551): between 1 and
// R_z(1/2) (cos(1/4) = 0.969 > 0.95) at 1/2 it gives ((1 + cos(1/4))/2, 0, 0, sin(1/4)/2), of
// norm cos(1/8) = 0.9922. Two products and a sum: 2 ε.
TEST(IrrlichtKnownAnswers, slerpBelowTheThresholdIsAnUnnormalisedLerp) {
  const S c = std::cos(S(1) / 4), sn = std::sin(S(1) / 4);
  quaternion s;
  s.slerp(quaternion(0, 0, 0, 1), quaternion(0, 0, sn, c), S(0.5));
  EXPECT_TRUE(near(s.W, (1 + static_cast<double>(c)) / 2, 2));
  EXPECT_TRUE(near(s.Z, static_cast<double>(sn) / 2, 2));
  EXPECT_LT(static_cast<double>(s.W) * static_cast<double>(s.W) + static_cast<double>(s.Z) * static_cast<double>(s.Z), 0.99);
}

// quaternion(matrix4) takes the trace branch whenever trace + 1 > 0 (quaternion.h:236-238),
// also when trace + 1 is rounding noise: for the half turn about (1, 1, 0)/sqrt(2) the
// computed trace + 1 is not 0 but tiny, W = scale/4 ~ noise, X = Y = Z = 0 up to noise, and
// normalize() (:289) makes it (0, 0, 0, ±1), the identity. Exact.
TEST(IrrlichtKnownAnswers, matrixOfAHalfTurnReadsBackAsTheIdentity) {
  irr::core::matrix4 m;
  quaternion(h, h, 0, 0).getMatrix(m);
  const quaternion q(m);
  EXPECT_EQ(std::abs(q.W), S(1));
  EXPECT_EQ(q.X, S(0));
}

// toEuler is intrinsic ZYX (Z, Y, X): R_z(1/4) R_y(1/8) R_x(1/16), built by Irrlicht's own
// products (b * a = Hamilton a·b), gives euler = (1/16, 1/8, 1/4). f64 formulas on f32
// components: 8 ε.
TEST(IrrlichtKnownAnswers, toEulerIsIntrinsicZyx) {
  quaternion qz, qy, qx;
  qz.fromAngleAxis(S(1) / 4, vector3df(0, 0, 1));
  qy.fromAngleAxis(S(1) / 8, vector3df(0, 1, 0));
  qx.fromAngleAxis(S(1) / 16, vector3df(1, 0, 0));
  const quaternion q = qx * (qy * qz);  // Hamilton qz·qy·qx
  vector3df e;
  q.toEuler(e);
  EXPECT_TRUE(near(e.X, 0.0625, 8));
  EXPECT_TRUE(near(e.Y, 0.125, 8));
  EXPECT_TRUE(near(e.Z, 0.25, 8));
}

// Optional capabilities (irrlicht_adapter.hpp). toAngleAxis (quaternion.h:575-594): angle =
// 2 acosf(W), the angle of q itself in [0, 2π]: −R_z(90°) = (0, 0, −h, −h) gives 3π/2 about
// −z; fromAngleAxis(π/2, z) (:563-572) is R_z(90°). acos of h, ×2, roundings: 4 ε.
TEST(IrrlichtKnownAnswers, toAngleAxisIsTheAngleOfQItselfInZeroToTwoPi) {
  S a;
  vector3df n;
  quaternion(0, 0, -h, -h).toAngleAxis(a, n);
  EXPECT_TRUE(near(a, 3 * M_PI / 2, 4));
  EXPECT_TRUE(near(n.Z, -1, 4));
  quaternion q;
  q.fromAngleAxis(S(M_PI / 2), vector3df(0, 0, 1));
  EXPECT_TRUE(near(q.W, rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.Z, rot_kat::half_sqrt2, 4));
}
// lerp (quaternion.h:523-527) is (1 − t) q1 + t q2, not normalized: lerp(1, R_z(90°), 1/2) =
// ((1 + h)/2, 0, 0, h/2), of norm 0.92. Exact up to the roundings of h/2: 2 ε.
TEST(IrrlichtKnownAnswers, lerpIsNotNormalised) {
  quaternion r;
  r.lerp(quaternion(0, 0, 0, 1), Rz90, 0.5f);
  EXPECT_TRUE(near(r.W, (1 + rot_kat::half_sqrt2) / 2, 2));
  EXPECT_TRUE(near(r.Z, rot_kat::half_sqrt2 / 2, 2));
}

// Known answers for the conventions kdl_adapter.hpp states, through KDL's own calls.
#include "kdl_adapter.hpp"
#include "known_answers.hpp"

namespace {
using rot_kat::near;
const double h = rot_kat::half_sqrt2;
}  // namespace

// Rotation::Quaternion(x, y, z, w) is x first: (0, 0, h, h) is R_z(90°) = [[0, −1, 0],
// [1, 0, 0], [0, 0, 1]], data[i*3 + j] row i column j: (0, 1) = −1. 1 − 2(z²) etc.: 2 ε.
TEST(KdlKnownAnswers, quaternionConstructorIsXyzwAndStorageRowMajor) {
  const KDL::Rotation r = KDL::Rotation::Quaternion(0, 0, h, h);
  EXPECT_TRUE(near(r(0, 1), -1, 2));
  EXPECT_TRUE(near(r(1, 0), 1, 2));
  EXPECT_TRUE(near(r.data[1], -1, 2));  // row 0, column 1
  EXPECT_TRUE(near(r(2, 2), 1, 2));
}

// The nine-scalar constructor takes rows (frames.inl:498-502): data in the order given, exact.
TEST(KdlKnownAnswers, nineScalarConstructorTakesRows) {
  const KDL::Rotation r(0, -1, 0, 1, 0, 0, 0, 0, 1);
  EXPECT_EQ(r(0, 1), -1);
  EXPECT_EQ(r(1, 0), 1);
}

// R * v is active, on columns: R_z(90°) (1, 0, 0) = (0, 1, 0). Exact matrix, 9M+6A: exact.
TEST(KdlKnownAnswers, rotationTimesVectorIsActive) {
  const KDL::Vector v = KDL::Rotation::RotZ(KDL::PI / 2) * KDL::Vector(1, 0, 0);
  EXPECT_TRUE(near(v.x(), 0, 2));  // cos(fl(π/2)) = 6.1e-17
  EXPECT_TRUE(near(v.y(), 1, 2));
}

// a * b applies b first: (R_z(90°) R_x(90°)) (0, 0, 1) = R_z(90°) (0, −1, 0) = (1, 0, 0). 4 ε.
TEST(KdlKnownAnswers, productAppliesTheRightFactorFirst) {
  const KDL::Vector v = (KDL::Rotation::RotZ(KDL::PI / 2) * KDL::Rotation::RotX(KDL::PI / 2)) * KDL::Vector(0, 0, 1);
  EXPECT_TRUE(near(v.x(), 1, 4));
  EXPECT_TRUE(near(v.y(), 0, 4));
  EXPECT_TRUE(near(v.z(), 0, 4));
}

// GetQuaternion returns a unit (x, y, z, w) of the matrix: for R_z(90°) ±(0, 0, h, h). 4 ε.
TEST(KdlKnownAnswers, getQuaternionIsXyzw) {
  double x, y, z, w;
  KDL::Rotation(0, -1, 0, 1, 0, 0, 0, 0, 1).GetQuaternion(x, y, z, w);
  const double s = w < 0 ? -1 : 1;
  EXPECT_TRUE(near(s * w, h, 4));
  EXPECT_TRUE(near(s * z, h, 4));
  EXPECT_TRUE(near(x, 0, 4));
}

// The slerp built from GetRotAngle takes the shorter arc: between 1 and R_z(270°) = R_z(−90°),
// halfway is R_z(−45°) (GetRotAngle's angle is in [0, π], frames.hpp:385). 16 ε.
TEST(KdlKnownAnswers, slerpFromGetRotAngleTakesTheShortArc) {
  const KDL::Rotation one = KDL::Rotation::Identity(), b = KDL::Rotation::RotZ(3 * KDL::PI / 2);
  const KDL::Rotation s = rot::check::adapter<KDL::Rotation>::slerp(one, b, 0.5);
  EXPECT_TRUE(near(s(0, 0), rot_kat::half_sqrt2, 16));
  EXPECT_TRUE(near(s(1, 0), -rot_kat::half_sqrt2, 16));
}

// GetRPY is intrinsic ZYX (yaw, pitch, roll): RPY(1/16, 1/8, 1/4) = R_z(1/4) R_y(1/8) R_x(1/16)
// (the product of the elementary rotations, checked entry by entry) reads back. 8 ε.
TEST(KdlKnownAnswers, getRpyIsIntrinsicZyx) {
  const KDL::Rotation r = KDL::Rotation::RPY(0.0625, 0.125, 0.25);
  const KDL::Rotation p = KDL::Rotation::RotZ(0.25) * KDL::Rotation::RotY(0.125) * KDL::Rotation::RotX(0.0625);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_TRUE(near(r(i, j), p(i, j), 8)) << i << j;
  double roll, pitch, yaw;
  p.GetRPY(roll, pitch, yaw);
  EXPECT_TRUE(near(roll, 0.0625, 8));
  EXPECT_TRUE(near(pitch, 0.125, 8));
  EXPECT_TRUE(near(yaw, 0.25, 8));
}

// GetEulerZYZ is intrinsic ZYZ: R_z(1/4) R_y(1/8) R_z(1/16) gives (1/4, 1/8, 1/16). 8 ε.
TEST(KdlKnownAnswers, getEulerZyzIsIntrinsicZyz) {
  double a, b, c;
  (KDL::Rotation::RotZ(0.25) * KDL::Rotation::RotY(0.125) * KDL::Rotation::RotZ(0.0625)).GetEulerZYZ(a, b, c);
  EXPECT_TRUE(near(a, 0.25, 8));
  EXPECT_TRUE(near(b, 0.125, 8));
  EXPECT_TRUE(near(c, 0.0625, 8));
}

// Optional capabilities (kdl_adapter.hpp). GetRotAngle (frames.hpp:379-387) of R_z(90°) is π/2
// about +z, GetRot() (:375-377) the rotation vector (0, 0, π/2), and Rot(axis, angle) does not
// need a unit axis (:366-370): Rot((0, 0, 2), π/2) is R_z(90°). A few roundings of entries
// 0, ±1: 4 ε.
TEST(KdlKnownAnswers, axisAngleAndRotationVector) {
  const KDL::Rotation r = KDL::Rotation::RotZ(M_PI / 2);
  KDL::Vector axis;
  EXPECT_TRUE(near(r.GetRotAngle(axis), M_PI / 2, 4));
  EXPECT_TRUE(near(axis.z(), 1, 4));
  const KDL::Vector v = r.GetRot();
  EXPECT_TRUE(near(v.z(), M_PI / 2, 4));
  EXPECT_TRUE(near(v.x(), 0, 4));
  const KDL::Rotation s = KDL::Rotation::Rot(KDL::Vector(0, 0, 2), M_PI / 2);
  EXPECT_TRUE(near(s(0, 1), -1, 4));
  EXPECT_TRUE(near(s(1, 0), 1, 4));
}

// The findings of the laws (peer_kdl.cpp), pinned: with the default eps = KDL::epsilon = 1e-6
// (utility.h:195) GetRotAngle reads a rotation by 1e-7 as angle 0 with axis +Z (the documented
// "angle == 0" case, frames.hpp:380-382), and GetRot() returns the zero vector for it too,
// while a rotation by 1e-3 comes back with full accuracy (relative 4 ε). Exact zeros.
TEST(KdlKnownAnswers, smallRotationsReadAsAngleZeroBelowEpsilon) {
  KDL::Vector axis;
  const KDL::Rotation r = KDL::Rotation::RotX(1e-7);
  EXPECT_EQ(r.GetRotAngle(axis), 0.0);
  EXPECT_EQ(axis.z(), 1.0);
  EXPECT_EQ(r.GetRot().x(), 0.0);
  const KDL::Rotation s = KDL::Rotation::RotX(1e-3);
  EXPECT_TRUE(near(s.GetRotAngle(axis) * 1e3, 1, 4));
  EXPECT_TRUE(near(s.GetRot().x() * 1e3, 1, 4));
}

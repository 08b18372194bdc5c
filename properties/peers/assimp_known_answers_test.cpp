// Known answers for the conventions assimp_adapter.hpp states, through Assimp's own calls,
// in float and double.
#include "assimp_adapter.hpp"
#include "known_answers.hpp"

namespace {
using rot_kat::near;
template <class S>
class AssimpKnownAnswers : public ::testing::Test {
 protected:
  const S h = static_cast<S>(rot_kat::half_sqrt2);
  const aiQuaterniont<S> Rz90{h, 0, 0, h}, Rx90{h, h, 0, 0};  // (w, x, y, z): quarter turns about z, x
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AssimpKnownAnswers, Scalars);
}  // namespace

// aiQuaterniont(w, x, y, z) is scalar first (quaternion.h:68-69): exact.
TYPED_TEST(AssimpKnownAnswers, constructorIsWxyz) {
  using S = TypeParam;
  const aiQuaterniont<S> q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8);
  EXPECT_EQ(q.w, S(1) / 8);
  EXPECT_EQ(q.z, S(4) / 8);
}

// Active: R_z(90°) (1, 0, 0) = (0, 1, 0). q v q* of unit q, a few roundings: 4 ε.
TYPED_TEST(AssimpKnownAnswers, rotateIsActive) {
  const auto r = this->Rz90.Rotate(aiVector3t<TypeParam>(1, 0, 0));
  EXPECT_TRUE(near(r.x, 0, 4));
  EXPECT_TRUE(near(r.y, 1, 4));
  EXPECT_TRUE(near(r.z, 0, 4));
}

// q1 * q2 applies q2 first: (R_z(90°) R_x(90°)) (0, 0, 1) = R_z(90°) (0, −1, 0) = (1, 0, 0);
// the other order gives (0, −1, 0). Two products and a rotation: 8 ε.
TYPED_TEST(AssimpKnownAnswers, productAppliesTheRightFactorFirst) {
  const auto r = (this->Rz90 * this->Rx90).Rotate(aiVector3t<TypeParam>(0, 0, 1));
  EXPECT_TRUE(near(r.x, 1, 8));
  EXPECT_TRUE(near(r.y, 0, 8));
  EXPECT_TRUE(near(r.z, 0, 8));
}

// Row-major: GetMatrix() of R_z(90°) has a2 (row 0, column 1) = −1 and b1 = +1, and
// matrix * vector acts on columns. 1 − 2(h² + h²) and 2(xy ∓ zw) from h² = 1/2 ± ε/2: 2 ε.
TYPED_TEST(AssimpKnownAnswers, matrixIsRowMajorActive) {
  using S = TypeParam;
  const aiMatrix3x3t<S> m = this->Rz90.GetMatrix();
  EXPECT_TRUE(near(m.a2, -1, 2));
  EXPECT_TRUE(near(m.b1, 1, 2));
  EXPECT_TRUE(near(m[0][1], -1, 2));  // operator[] is the row
  EXPECT_TRUE(near(m.c3, 1, 2));
  const aiVector3t<S> r = m * aiVector3t<S>(1, 0, 0);
  EXPECT_TRUE(near(r.y, 1, 2));
  // The matrix constructor reads it the same way: the row-major R_z(90°) gives ±Rz90
  // (trace = 1 > 0: w = sqrt(2)/2, z = (b1 − a2)/(4w)): 4 ε.
  const aiQuaterniont<S> q(aiMatrix3x3t<S>(0, -1, 0, 1, 0, 0, 0, 0, 1));
  EXPECT_TRUE(near(q.w, rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.z, rot_kat::half_sqrt2, 4));
}

// Conjugate() negates the vector part (quaternion.inl:290-296): exact.
TYPED_TEST(AssimpKnownAnswers, conjugateNegatesTheVectorPart) {
  using S = TypeParam;
  aiQuaterniont<S> q(S(1) / 8, S(2) / 8, S(3) / 8, S(4) / 8);
  q.Conjugate();
  EXPECT_EQ(q.w, S(1) / 8);
  EXPECT_EQ(q.x, -S(2) / 8);
  EXPECT_EQ(q.z, -S(4) / 8);
}

// Shortest arc: Interpolate(1, −R_z(90°), 1/2) = R_z(45°) = (cos(π/8), 0, 0, sin(π/8)), not
// R_z(−135°). acos/sin of h: 8 ε.
TYPED_TEST(AssimpKnownAnswers, interpolateTakesTheShortArc) {
  using S = TypeParam;
  const aiQuaterniont<S> one(1, 0, 0, 0), end(-this->h, 0, 0, -this->h);
  aiQuaterniont<S> s;
  aiQuaterniont<S>::Interpolate(s, one, end, S(0.5));
  EXPECT_TRUE(near(s.w, rot_kat::cos_pi_8, 8));
  EXPECT_TRUE(near(s.z, rot_kat::sin_pi_8, 8));
  EXPECT_TRUE(near(s.x, 0, 8));
}

// For 1 − cos θ ≤ 1e-4 Interpolate blends linearly without renormalising
// (quaternion.inl:240, :248-253): between 1 and R_z(1/64) (1 − cos(1/128) = 3.05e-5) at t = 1/2 the
// result is ((1 + cos(1/128))/2, 0, 0, sin(1/128)/2), of norm cos(1/256) = 1 − 7.63e-6, not 1.
// Each component: one multiply-add of exact halves: 2 ε.
TYPED_TEST(AssimpKnownAnswers, interpolateOfCloseEndpointsIsNotRenormalised) {
  using S = TypeParam;
  const S c = std::cos(S(1) / 128), sn = std::sin(S(1) / 128);
  const aiQuaterniont<S> one(1, 0, 0, 0), end(c, 0, 0, sn);
  aiQuaterniont<S> s;
  aiQuaterniont<S>::Interpolate(s, one, end, S(0.5));
  EXPECT_TRUE(near(s.w, (1 + static_cast<double>(c)) / 2, 2));
  EXPECT_TRUE(near(s.z, static_cast<double>(sn) / 2, 2));
  const double norm = std::sqrt(static_cast<double>(s.w) * static_cast<double>(s.w) + static_cast<double>(s.z) * static_cast<double>(s.z));
  EXPECT_LT(norm, 1 - 7e-6);
}

// Decompose's Euler angles are intrinsic ZYX: M = R_z(1/4) R_y(1/8) R_x(1/16) gives
// rotation = (x, y, z) = (1/16, 1/8, 1/4). Matrix from three axis-angle quaternions, read back
// by asin/atan2 after column normalisation: 16 ε.
TYPED_TEST(AssimpKnownAnswers, decomposeIsIntrinsicZyx) {
  using S = TypeParam;
  const aiQuaterniont<S> q = aiQuaterniont<S>(aiVector3t<S>(0, 0, 1), S(1) / 4) * aiQuaterniont<S>(aiVector3t<S>(0, 1, 0), S(1) / 8) *
                             aiQuaterniont<S>(aiVector3t<S>(1, 0, 0), S(1) / 16);
  aiVector3t<S> scaling, angles, position;
  aiMatrix4x4t<S>(q.GetMatrix()).Decompose(scaling, angles, position);
  EXPECT_TRUE(near(angles.x, 0.0625, 16));
  EXPECT_TRUE(near(angles.y, 0.125, 16));
  EXPECT_TRUE(near(angles.z, 0.25, 16));
}

// GetMatrix assumes |q| = 1 (quaternion.inl:170-183: 1 − 2(y² + z²), no division by |q|²):
// for 2·R_z(90°) = (2h, 0, 0, 2h) a1 = 1 − 2·(2h)² = −3, not 0. From (2h)² = 2 ± 2ε: 8 ε.
TYPED_TEST(AssimpKnownAnswers, matrixAssumesAUnitQuaternion) {
  using S = TypeParam;
  const aiQuaterniont<S> q(2 * this->h, 0, 0, 2 * this->h);
  const aiMatrix3x3t<S> m = q.GetMatrix();
  EXPECT_TRUE(near(m.a1, -3, 8));
  EXPECT_TRUE(near(m.c3, 1, 8));
}

// Optional capabilities (assimp_adapter.hpp). aiQuaterniont(axis, angle) normalizes the axis
// (quaternion.inl:189-199): axis (0, 0, 2) and π/2 give R_z(90°); Normalize() (:263-276)
// of (2, 0, 0, 2) is R_z(90°) too. cos/sin of π/4, one normalization: 4 ε.
TYPED_TEST(AssimpKnownAnswers, axisAngleConstructorAndNormalize) {
  using S = TypeParam;
  const aiQuaterniont<S> q(aiVector3t<S>(0, 0, 2), static_cast<S>(M_PI / 2));
  EXPECT_TRUE(near(q.w, rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(q.z, rot_kat::half_sqrt2, 4));
  aiQuaterniont<S> p(2, 0, 0, 2);
  p.Normalize();
  EXPECT_TRUE(near(p.w, rot_kat::half_sqrt2, 4));
  EXPECT_TRUE(near(p.z, rot_kat::half_sqrt2, 4));
}

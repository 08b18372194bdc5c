// Known answers for Euler angles (euler.hpp): sequence parsing, the ZXZ decomposition of
// chosen rotations (C1), gimbal lock for all 24 sequences (C3), round trips against a
// higher-precision oracle, the 1e-8-from-lock case that SciPy's 1e-7 threshold loses, and
// linear interpolation of the angles (C2).
//
// Units: u = epsilon<S>()/2, the unit roundoff of the scalar under test. The oracle is MPFR
// at 512 bits (more precise than every type under test, MPFR-256 included) with its own
// textbook formulas (elementary rotations multiplied out, the closed-form angle extraction,
// Shoemake's quaternion -> matrix; below), never the library's functions evaluated there;
// errors are measured in the oracle and divided by u.
#include <rot/euler.hpp>

#include <boost/multiprecision/mpfr.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "scalar_types.hpp"

namespace {

using Oracle = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<155>,
                                             boost::multiprecision::et_off>;
using rot::EulerAngles;
using rot::EulerSequence;
using rot::Quaternion;

template <class S>
Oracle up(const S& s) {
  return Oracle(s);
}
template <class S>
Quaternion<Oracle> up(const Quaternion<S>& q) {
  return {up(q.w), up(q.x), up(q.y), up(q.z)};
}
template <class S>
EulerAngles<Oracle> up(const EulerAngles<S>& e) {
  return {up(e.a), up(e.b), up(e.c), e.seq, e.gimbal_lock};
}

template <class S>
S down(const Oracle& x) {
  if constexpr (std::is_floating_point_v<S>) {
    return x.convert_to<S>();
  } else {
    return S(x);
  }
}
template <class S>
EulerAngles<S> down(const EulerAngles<Oracle>& e) {
  return {down<S>(e.a), down<S>(e.b), down<S>(e.c), e.seq, e.gimbal_lock};
}

template <class S>
double unit_roundoff() {
  return static_cast<double>(rot::epsilon<S>()) / 2.0;
}


// ---- the oracle: textbook formulas in Oracle, written without src/rot ----------------------
// (The library's functions are only run on the type under test; evaluating them in Oracle
// would compare the library with itself.)
using OQ = Quaternion<Oracle>;
using OM = rot::Mat3<Oracle>;
Oracle o_pi() { return Oracle(Oracle(4) * atan(Oracle(1))); }
Oracle o_dot(const OQ& a, const OQ& b) { return Oracle(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z); }
OQ o_scale(const Oracle& s, const OQ& q) { return {Oracle(s * q.w), Oracle(s * q.x), Oracle(s * q.y), Oracle(s * q.z)}; }
OQ o_unit(const OQ& q) { return o_scale(Oracle(1 / sqrt(o_dot(q, q))), q); }
OQ o_add(const OQ& a, const OQ& b) { return {Oracle(a.w + b.w), Oracle(a.x + b.x), Oracle(a.y + b.y), Oracle(a.z + b.z)}; }
// Hamilton's product, component by component.
OQ o_mul(const OQ& a, const OQ& b) {
  return {Oracle(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z), Oracle(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y),
          Oracle(a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x), Oracle(a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w)};
}
OM o_mmul(const OM& a, const OM& b) {
  OM r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = Oracle(a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j]);
  return r;
}
// The elementary rotations about axis 0 = x, 1 = y, 2 = z (active, right-handed).
OM o_axis_matrix(int axis, const Oracle& t) {
  OM r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = Oracle(i == j ? 1 : 0);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const Oracle c = cos(t), s = sin(t);
  r.m[i][i] = c; r.m[i][j] = Oracle(-s); r.m[j][i] = s; r.m[j][j] = c;
  return r;
}
OQ o_axis_quaternion(int axis, const Oracle& t) {
  OQ q{Oracle(cos(Oracle(t / 2))), Oracle(0), Oracle(0), Oracle(0)};
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = Oracle(sin(Oracle(t / 2)));
  return q;
}
// Euler angles (conventions.hpp): intrinsic ABC is R_A(a) R_B(b) R_C(c), extrinsic abc is
// R_C(c) R_B(b) R_A(a) — as a product of the three elementary matrices / quaternions.
OM o_to_matrix(const EulerAngles<Oracle>& e) {
  const OM a = o_axis_matrix(e.seq.axes[0], e.a), b = o_axis_matrix(e.seq.axes[1], e.b), c = o_axis_matrix(e.seq.axes[2], e.c);
  return e.seq.intrinsic ? o_mmul(o_mmul(a, b), c) : o_mmul(o_mmul(c, b), a);
}
OQ o_to_quaternion(const EulerAngles<Oracle>& e) {
  const OQ a = o_axis_quaternion(e.seq.axes[0], e.a), b = o_axis_quaternion(e.seq.axes[1], e.b), c = o_axis_quaternion(e.seq.axes[2], e.c);
  return e.seq.intrinsic ? o_mul(o_mul(a, b), c) : o_mul(o_mul(c, b), a);
}
// The matrix of q/|q| (Shoemake 1985).
OM o_matrix(const OQ& q0) {
  const OQ q = o_unit(q0);
  const Oracle w = q.w, x = q.x, y = q.y, z = q.z;
  OM r;
  r.m[0][0] = Oracle(1 - 2 * (y * y + z * z)); r.m[0][1] = Oracle(2 * (x * y - w * z)); r.m[0][2] = Oracle(2 * (x * z + w * y));
  r.m[1][0] = Oracle(2 * (x * y + w * z)); r.m[1][1] = Oracle(1 - 2 * (x * x + z * z)); r.m[1][2] = Oracle(2 * (y * z - w * x));
  r.m[2][0] = Oracle(2 * (x * z - w * y)); r.m[2][1] = Oracle(2 * (y * z + w * x)); r.m[2][2] = Oracle(1 - 2 * (x * x + y * y));
  return r;
}
// The singular middle angles: {0, π} (proper), {−π/2, π/2} (Tait–Bryan).
std::array<Oracle, 2> o_middle_singular(const EulerSequence& seq) {
  if (rot::is_proper(seq)) return {Oracle(0), o_pi()};
  return {Oracle(-o_pi() / 2), Oracle(o_pi() / 2)};
}
// Euler angles of a rotation matrix by the closed forms read off the product of the three
// elementary rotations (e.g. Diebel, "Representing attitude", 2006, for each sequence): for
// the intrinsic product R_i(α) R_j(β) R_k(γ) with σ = +1 if (i, j, k) is cyclic, else −1,
//   Tait–Bryan (k ≠ i): β = atan2(σ R_ik, hypot(R_ii, R_ij)), α = atan2(−σ R_jk, R_kk),
//                       γ = atan2(−σ R_ij, R_ii);
//   proper (k = i, the third axis m = 3 − i − j): β = atan2(hypot(R_ij, R_im), R_ii),
//                       α = atan2(R_ji, −σ R_mi), γ = atan2(R_ij, σ R_im), σ of (i, j, m);
// an extrinsic abc is the intrinsic CBA with the angles reversed. The middle angle is in
// [−π/2, π/2] resp. [0, π], the outer ones in [−π, π]; flagged as locked only where the
// middle angle's partner norm vanishes to the oracle's precision (below 2^-480).
EulerAngles<Oracle> o_to_euler(const OM& r, const EulerSequence& seq) {
  const std::array<int, 3> ax = seq.intrinsic ? seq.axes : std::array<int, 3>{seq.axes[2], seq.axes[1], seq.axes[0]};
  const int i = ax[0], j = ax[1];
  const bool proper = ax[0] == ax[2];
  const int k = proper ? 3 - i - j : ax[2];
  const Oracle sg = Oracle(j == (i + 1) % 3 ? 1 : -1);
  const auto R = [&](int x, int y) { return r.m[x][y]; };
  Oracle alpha, beta, gamma, pair;
  if (!proper) {
    pair = sqrt(Oracle(R(i, i) * R(i, i) + R(i, j) * R(i, j)));
    beta = atan2(Oracle(sg * R(i, k)), pair);
    alpha = atan2(Oracle(-sg * R(j, k)), R(k, k));
    gamma = atan2(Oracle(-sg * R(i, j)), R(i, i));
  } else {
    pair = sqrt(Oracle(R(i, j) * R(i, j) + R(i, k) * R(i, k)));
    beta = atan2(pair, R(i, i));
    alpha = atan2(R(j, i), Oracle(-sg * R(k, i)));
    gamma = atan2(R(i, j), Oracle(sg * R(i, k)));
  }
  const bool lock = pair <= ldexp(Oracle(1), -480);
  EulerAngles<Oracle> e{alpha, beta, gamma, seq, lock};
  if (!seq.intrinsic) std::swap(e.a, e.c);
  return e;
}
EulerAngles<Oracle> o_to_euler(const OQ& q, const EulerSequence& seq) { return o_to_euler(o_matrix(q), seq); }

// Geodesic angle between the rotations of two non-zero quaternions (q ≡ −q), in the oracle:
// 4 atan2(|p − q|, |p + q|) on the unit, sign-aligned quaternions (no acos).
Oracle rotation_distance(Quaternion<Oracle> p, Quaternion<Oracle> q) {
  using std::atan2;
  p = o_unit(p);
  q = o_unit(q);
  if (o_dot(p, q) < Oracle(0)) q = o_scale(Oracle(-1), q);
  const OQ d = o_add(p, o_scale(Oracle(-1), q)), s = o_add(p, q);
  return Oracle(Oracle(4) * atan2(sqrt(o_dot(d, d)), sqrt(o_dot(s, s))));
}

// Backward error of Euler angles e (type S) for the input q (type S): the angle between the
// input rotation and the rotation the angles denote, both evaluated in the oracle, in u of S.
template <class S>
double backward_error_u(const Quaternion<S>& q, const EulerAngles<S>& e) {
  const Oracle d = rotation_distance(up(q), o_to_quaternion(up(e)));
  return static_cast<double>(d) / unit_roundoff<S>();
}

// |x − y| for angles, modulo 2π (an angle at +π and one at −π + tiny are close).
Oracle angle_gap(const Oracle& x, const Oracle& y) {
  const Oracle two_pi = Oracle(2) * o_pi();
  Oracle d = abs(Oracle(x - y));
  d = Oracle(d - two_pi * floor(Oracle(d / two_pi)));
  return std::min(d, Oracle(two_pi - d));
}

// Sample counts are kept small so that the suite runs in seconds; ROT_EULER_SAMPLE_SCALE=k
// multiplies them for a measurement run (the numbers in the report used k = 10).
int sample_scale() {
  const char* env = std::getenv("ROT_EULER_SAMPLE_SCALE");
  const int k = env ? std::atoi(env) : 1;
  return k > 0 ? k : 1;
}

// Deterministic reals from bits: (bits >> 11) · 2⁻⁵³ in [0, 1), our own mapping.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

// The scalar type's readable name, for the measurement lines.
template <class S = double>
std::string type_name() {
  return rot_test::ScalarNames::GetName<S>(0);
}

template <class S>
class EulerAnglesTest : public ::testing::Test {};
TYPED_TEST_SUITE(EulerAnglesTest, rot_test::ScalarTypes, rot_test::ScalarNames);

// ---- sequences -----------------------------------------------------------------------

TEST(EulerSequence, parsesAndPrintsAllTwentyFour) {
  const auto all = rot::all_euler_sequences();
  ASSERT_EQ(all.size(), 24u);
  int proper = 0, intrinsic = 0;
  for (const auto& seq : all) {
    const std::string text = rot::to_string(seq);
    EXPECT_EQ(rot::parse_euler_sequence(text), seq) << text;
    proper += rot::is_proper(seq) ? 1 : 0;
    intrinsic += seq.intrinsic ? 1 : 0;
    for (const auto& other : all)
      if (&other != &seq) {
        EXPECT_FALSE(other == seq) << text;  // all distinct
      }
  }
  EXPECT_EQ(proper, 12);
  EXPECT_EQ(intrinsic, 12);
  const EulerSequence zxz = rot::parse_euler_sequence("ZXZ");
  EXPECT_EQ(zxz.axes, (std::array<int, 3>{2, 0, 2}));
  EXPECT_TRUE(zxz.intrinsic);
  const EulerSequence zyx = rot::parse_euler_sequence("zyx");
  EXPECT_EQ(zyx.axes, (std::array<int, 3>{2, 1, 0}));
  EXPECT_FALSE(zyx.intrinsic);
  EXPECT_FALSE(rot::is_proper(zyx));
}

TEST(EulerSequence, unknownSequencesThrowNamingTheText) {
  for (const char* text : {"ZZX", "ABC", "xyzx", "", "ZxZ", "xxy", "XYY", "Z Z"}) {
    try {
      rot::parse_euler_sequence(text);
      ADD_FAILURE() << "no exception for \"" << text << "\"";
    } catch (const rot::invalid_rotation& e) {
      EXPECT_NE(std::string(e.what()).find("\"" + std::string(text) + "\""), std::string::npos)
          << e.what();
    }
  }
}

TEST(EulerSequence, invalidSequenceStructsAreRejected) {
  const EulerSequence repeated{{2, 2, 0}, true}, out_of_range{{0, 3, 0}, false};
  const Quaternion<double> q = Quaternion<double>::identity();
  EXPECT_THROW(rot::to_euler(q, repeated), rot::invalid_rotation);
  EXPECT_THROW(rot::to_euler(q, out_of_range), rot::invalid_rotation);
  EXPECT_THROW(rot::to_quaternion(EulerAngles<double>{0.1, 0.2, 0.3, repeated}), rot::invalid_rotation);
  EXPECT_THROW(rot::to_matrix(EulerAngles<double>{0.1, 0.2, 0.3, out_of_range}), rot::invalid_rotation);
  EXPECT_THROW(rot::to_euler(Quaternion<double>{0, 0, 0, 0}, EulerSequence{}), rot::invalid_rotation);
  EXPECT_THROW(rot::to_quaternion(EulerAngles<double>{0.1, std::nan(""), 0.3, EulerSequence{}}),
               rot::invalid_rotation);
}

TYPED_TEST(EulerAnglesTest, singularMiddleAnglesAreTheLockValues) {
  using S = TypeParam;
  const auto p = rot::euler_middle_singular<S>(rot::parse_euler_sequence("ZXZ"));
  EXPECT_EQ(p[0], S(0));
  EXPECT_EQ(p[1], rot::pi<S>());
  const auto t = rot::euler_middle_singular<S>(rot::parse_euler_sequence("zyx"));
  EXPECT_EQ(t[0], S(-rot::pi<S>() / S(2)));
  EXPECT_EQ(t[1], S(rot::pi<S>() / S(2)));
}

// ---- ZXZ known answers (C1) ------------------------------------------------------------

// Tolerance for angles that are exact multiples of π/2 computed from exact or √½ inputs: the
// atan2 of two equal or one zero argument (each with ≤ 2u relative error from one product or
// a Kahan difference) is within (2u + 2u)/2 of the exact value, plus half an ulp of an angle
// ≤ π, i.e. ≤ 2u: 6u in all; we allow 8u = 4 eps.
template <class S>
void expect_angle(const S& got, const S& want, const char* what) {
  const double tol = 8.0 * unit_roundoff<S>();
  EXPECT_LE(static_cast<double>(angle_gap(up(got), up(want))), tol)
      << what << ": got " << static_cast<double>(got) << ", want " << static_cast<double>(want);
}

TYPED_TEST(EulerAnglesTest, zxzDecompositionOfChosenRotations) {
  using S = TypeParam;
  using Q = Quaternion<S>;
  const S pi = rot::pi<S>(), h = S(pi / S(2)), r = S(sqrt(S(1) / S(2)));
  const S half = S(1) / S(2);
  const EulerSequence zxz = rot::parse_euler_sequence("ZXZ");
  struct Case {
    Q q;
    S psi, theta, phi;
    bool lock;
    const char* name;
  };
  const Case cases[] = {
      // Quarter turn about x: R_x(π/2) = R_z(0) R_x(π/2) R_z(0); nutation alone.
      {Q{r, r, S(0), S(0)}, S(0), h, S(0), false, "quarter turn about x"},
      // 120° about (1,1,1)/√3, q = ½(1 + i + j + k), maps x→y→z→x. R_z(π/2) R_x(π/2): R_x
      // first sends x→x, y→z, z→−y; then R_z sends x→y, z→z, −y→x: so x→y, y→z, z→x. ✓
      // In quaternions: √½(1 + k) · √½(1 + i) = ½(1 + i + k + ki) = ½(1 + i + j + k).
      {Q{half, half, half, half}, h, h, S(0), false, "120 deg about (1,1,1)"},
      // Half turn about (1,0,1)/√2, q = √½(i + k) = ½(1 + i + j + k) · √½(1 + k)
      // = (√½/2)(1 + i + j + k + k + ik + jk + k²) = (√½/2)(2i + 2k): ZXZ(π/2, π/2, π/2).
      {Q{S(0), r, S(0), r}, h, h, h, false, "half turn about (1,0,1)"},
      // Half turn about x: nutation π, in lock; ψ carries everything: (0, π, 0).
      {Q{S(0), S(1), S(0), S(0)}, S(0), pi, S(0), true, "half turn about x"},
      // Half turn about y = k·i: R_z(π) R_x(π): lock at θ = π with ψ = π, φ = 0.
      {Q{S(0), S(0), S(1), S(0)}, pi, pi, S(0), true, "half turn about y"},
      // Quarter turn about z: nutation 0, in lock; precession π/2, spin 0.
      {Q{r, S(0), S(0), r}, h, S(0), S(0), true, "quarter turn about z"},
      // Identity: lock at θ = 0 with everything 0.
      {Q{S(1), S(0), S(0), S(0)}, S(0), S(0), S(0), true, "identity"},
      // Half turn about z: θ = 0, ψ = π (the range (−π, π] keeps +π).
      {Q{S(0), S(0), S(0), S(1)}, pi, S(0), S(0), true, "half turn about z"},
  };
  for (const Case& c : cases) {
    const EulerAngles<S> e = rot::to_euler(c.q, zxz);
    SCOPED_TRACE(c.name);
    expect_angle(e.precession(), c.psi, "precession");
    expect_angle(e.nutation(), c.theta, "nutation");
    expect_angle(e.spin(), c.phi, "spin");
    EXPECT_EQ(e.gimbal_lock, c.lock);
    if (c.lock) {
      EXPECT_EQ(e.spin(), S(0));
    }
    // And back: the written angles give the quaternion (up to sign), exactly for these
    // quarter-turn multiples up to the rounding of √½ products: ≤ 8u.
    EXPECT_LE(backward_error_u(c.q, e), 8.0);
  }
  // Exact quaternions from quarter-turn angles (the snap in half_angle_cos_sin, with the two
  // factors √½ collected into an exact ½).
  EXPECT_EQ(rot::to_quaternion(EulerAngles<S>{h, h, S(0), zxz}), (Q{half, half, half, half}));
  EXPECT_EQ(rot::to_quaternion(EulerAngles<S>{h, S(0), S(0), zxz}), (Q{r, S(0), S(0), r}));
  EXPECT_EQ(rot::to_quaternion(EulerAngles<S>{h, h, h, zxz}), (Q{S(0), r, S(0), r}));
  const Q half_turn = rot::to_quaternion(EulerAngles<S>{S(0), pi, S(0), zxz});
  EXPECT_EQ(half_turn, (Q{S(0), S(1), S(0), S(0)}));
}

TYPED_TEST(EulerAnglesTest, extrinsicIsIntrinsicReversed) {
  using S = TypeParam;
  using Q = Quaternion<S>;
  const S h = S(rot::pi<S>() / S(2)), half = S(1) / S(2);
  // Extrinsic xyz (π/2, π/2, 0): R_x(π/2) first, then R_y(π/2) about the fixed y:
  // q = q_y(π/2) q_x(π/2) = √½(1 + j) √½(1 + i) = ½(1 + i + j + ji) = ½(1 + i + j − k).
  const Q q = rot::to_quaternion(EulerAngles<S>{h, h, S(0), rot::parse_euler_sequence("xyz")});
  EXPECT_EQ(q, (Q{half, half, half, S(-half)}));
  // extrinsic abc (a, b, c) = intrinsic CBA (c, b, a): the same three products in the same
  // order, so bitwise equal; and to_euler agrees after swapping the outer angles.
  const S a = S(S(3) / S(10)), b = S(S(-12) / S(10)), c = S(S(25) / S(10));
  for (const auto& seq : rot::all_euler_sequences()) {
    if (seq.intrinsic) continue;
    const EulerSequence rev{{seq.axes[2], seq.axes[1], seq.axes[0]}, true};
    const Q qe = rot::to_quaternion(EulerAngles<S>{a, b, c, seq});
    const Q qi = rot::to_quaternion(EulerAngles<S>{c, b, a, rev});
    EXPECT_EQ(qe, qi) << rot::to_string(seq);
    const EulerAngles<S> ee = rot::to_euler(qe, seq), ei = rot::to_euler(qe, rev);
    EXPECT_EQ(ee.a, ei.c) << rot::to_string(seq);
    EXPECT_EQ(ee.b, ei.b) << rot::to_string(seq);
    EXPECT_EQ(ee.c, ei.a) << rot::to_string(seq);
  }
}

// ---- gimbal lock, all 24 sequences ---------------------------------------------------

// Exactly locked quaternions, built with exact zero patterns (so the lock is exact whatever
// the rounding of the remaining components). In the applied order i, j, k (ε the parity):
//  proper, β = 0:   q = q_i(φ)                      → (C, S e_i)
//  proper, β = π:   q = e_j q_i(φ) = C e_j − ε S e_k  (w = q_i = 0)
//  TB,    β = −π/2: q = q_j(−π/2) q_i(φ) ∝ C + S e_i − C e_j + ε S e_k  (w + q_j = 0, ε q_k − q_i = 0)
//  TB,    β = +π/2: q = q_j(−π/2) e_j q_i(φ) ∝ C + S e_i + C e_j − ε S e_k  (w − q_j = 0, q_i + ε q_k = 0)
// with C = cos(φ/2), S = sin(φ/2).
template <class S>
Quaternion<S> locked_quaternion(const EulerSequence& seq, bool upper, const S& phi) {
  const std::array<int, 3> ax = seq.intrinsic ? std::array<int, 3>{seq.axes[2], seq.axes[1], seq.axes[0]}
                                              : seq.axes;
  const int i = ax[0], j = ax[1];
  const bool proper = ax[0] == ax[2];
  const int k = proper ? 3 - i - j : ax[2];
  const S eps = S((j == (i + 1) % 3) ? 1 : -1);
  const S c = S(cos(S(phi / S(2)))), s = S(sin(S(phi / S(2))));
  S w = S(0), v[3] = {S(0), S(0), S(0)};
  if (proper && !upper) {
    w = c;
    v[i] = s;
  } else if (proper) {
    v[j] = c;
    v[k] = S(-eps * s);
  } else if (!upper) {
    w = c;
    v[i] = s;
    v[j] = S(-c);
    v[k] = S(eps * s);
  } else {
    w = c;
    v[i] = s;
    v[j] = c;
    v[k] = S(-eps * s);
  }
  return {w, v[0], v[1], v[2]};
}

TYPED_TEST(EulerAnglesTest, gimbalLockIsFlaggedAndReproducedForAllSequences) {
  using S = TypeParam;
  // Bound: at exact lock the middle angle is the singular value rounded (≤ half an ulp of π,
  // 2u), the third is exactly 0, the first is atan2(2ab, a² − b²) with ≤ 2u relative error in
  // each argument (one product / a Kahan difference, plus for Tait–Bryan one rounding in
  // forming a and b, u each: ≤ 4u on the squares) — an angle error ≤ (4u + 4u)/2 + 2u (half
  // ulp) = 6u. Each angle error is a rotation error of the same size: ≤ 8u in all; we allow
  // 10u (5 eps) for the input quaternion's own non-unit rounding that the oracle normalizes.
  const double tol_u = 10.0;
  double worst = 0;
  const S phis[] = {S(0), S(S(7) / S(10)), S(S(-23) / S(10)), S(3), rot::pi<S>()};
  for (const auto& seq : rot::all_euler_sequences()) {
    const auto singular = rot::euler_middle_singular<S>(seq);
    for (const bool upper : {false, true}) {
      for (const S& phi : phis) {
        const Quaternion<S> q = locked_quaternion(seq, upper, phi);
        const EulerAngles<S> e = rot::to_euler(q, seq);
        SCOPED_TRACE(rot::to_string(seq) + (upper ? " upper" : " lower") + " phi " +
                     std::to_string(static_cast<double>(phi)));
        EXPECT_TRUE(e.gimbal_lock);
        EXPECT_EQ(e.c, S(0));
        EXPECT_EQ(e.b, singular[upper ? 1 : 0]);
        const double err = backward_error_u(q, e);
        worst = std::max(worst, err);
        EXPECT_LE(err, tol_u);
        // Range (−π, π]: −fl(π) is allowed, it is > −π (fl(π) < π) and is the correctly
        // rounded value of angles in (−π, −π + ulp/2); mapping it to +fl(π) would move the
        // rotation by 2π − 2 fl(π) ≈ 2.4e-16 rad in double.
        EXPECT_TRUE(e.a >= S(-rot::pi<S>()) && e.a <= rot::pi<S>());
      }
    }
  }
  std::cout << "[ measured ] " << type_name<S>() << ": exact lock, 24 sequences x 2 x 5: max backward error " << worst
            << " u\n";
}

// ---- round trip away from lock, all 24 sequences, against the oracle -------------------

TYPED_TEST(EulerAnglesTest, roundTripAwayFromLockMatchesOracle) {
  using S = TypeParam;
  // Forward-error bound of to_euler(q) against the oracle's to_euler of the same q:
  // first/third: atan2 of two Kahan differences (≤ 2u each) of a, b, c, d (exact for proper
  // sequences, one rounding u each for Tait–Bryan: ≤ 2u more per product) → angle error
  // ≤ (4u + 4u)/2 = 4u, plus atan2's own ≤ 1 ulp and the half ulp of the result (≤ 2u + 2u
  // near π): ≤ 8u. Middle: hypot ≤ 1 ulp each, ratio ≤ 2u (+2u TB inputs), atan2 ≤ 1 ulp,
  // doubled: ≤ 8u; TB subtracts fl(π/2) (≤ u more). We allow 12u = 6 eps.
  // Backward error: the three angle errors add as rotations: ≤ 3 · 8u; we allow 16u (the
  // errors are not aligned) and report the measured maximum.
  const double tol_forward_u = 12.0, tol_backward_u = 16.0;
  std::mt19937_64 rng(20261214);
  // worst_floor: the backward error of the oracle's angles correctly rounded to S — what
  // even a perfect conversion returns (three angles, each rounded by up to half an ulp).
  double worst_forward = 0, worst_backward = 0, worst_floor = 0;
  const int samples = (std::is_floating_point_v<S> ? 40 : 8) * sample_scale();
  for (const auto& seq : rot::all_euler_sequences()) {
    const bool proper = rot::is_proper(seq);
    for (int n = 0; n < samples; ++n) {
      const double pi = 3.141592653589793;
      // Middle angle at least 0.05 rad from lock: away from lock, unique decomposition.
      const double m = proper ? 0.05 + (pi - 0.1) * uniform01(rng)
                              : -pi / 2 + 0.05 + (pi - 0.1) * uniform01(rng);
      const EulerAngles<S> e{S(pi * (2 * uniform01(rng) - 1)), S(m), S(pi * (2 * uniform01(rng) - 1)), seq};
      const Quaternion<S> q = rot::to_quaternion(e);
      const EulerAngles<S> got = rot::to_euler(q, seq);
      const EulerAngles<Oracle> want = o_to_euler(up(q), seq);
      ASSERT_FALSE(got.gimbal_lock);
      ASSERT_FALSE(want.gimbal_lock);
      const double u = unit_roundoff<S>();
      const double fa = static_cast<double>(angle_gap(up(got.a), want.a)) / u;
      const double fb = static_cast<double>(abs(Oracle(up(got.b) - want.b))) / u;
      const double fc = static_cast<double>(angle_gap(up(got.c), want.c)) / u;
      const double f = std::max({fa, fb, fc});
      const double bwd = backward_error_u(q, got);
      worst_floor = std::max(worst_floor, backward_error_u(q, down<S>(want)));
      worst_forward = std::max(worst_forward, f);
      worst_backward = std::max(worst_backward, bwd);
      ASSERT_LE(f, tol_forward_u) << rot::to_string(seq) << " " << static_cast<double>(e.a) << " "
                                  << static_cast<double>(e.b) << " " << static_cast<double>(e.c);
      ASSERT_LE(bwd, tol_backward_u) << rot::to_string(seq);
      // The oracle recovers the generating angles (ranges and sequence order are right):
      // q carries ≤ 3 · 2u of rounding, amplified by ≤ 1/sin(0.05) ≈ 20 in the outer angles.
      const double recover_tol = 200.0 * u;
      EXPECT_LE(static_cast<double>(angle_gap(want.a, up(e.a))), recover_tol) << rot::to_string(seq);
      EXPECT_LE(static_cast<double>(abs(Oracle(want.b - up(e.b)))), recover_tol) << rot::to_string(seq);
      EXPECT_LE(static_cast<double>(angle_gap(want.c, up(e.c))), recover_tol) << rot::to_string(seq);
    }
  }
  std::cout << "[ measured ] " << type_name<S>() << ": round trip away from lock, 24 sequences: max angle error "
            << worst_forward << " u, max backward error " << worst_backward
            << " u (correctly rounded angles: " << worst_floor << " u)\n";
}

// ---- near lock: 1e-8 is not a lock, exact lock is (double) ----------------------------

// The rotation with middle angle `delta` inside the range from each singular value, first
// and third angles 0.7 and −1.9, built in the oracle and rounded to double.
Quaternion<double> near_lock_quaternion(const EulerSequence& seq, bool upper, const Oracle& delta) {
  const auto singular = o_middle_singular(seq);
  const Oracle middle = upper ? Oracle(singular[1] - delta) : Oracle(singular[0] + delta);
  const Quaternion<Oracle> q =
      o_to_quaternion(EulerAngles<Oracle>{Oracle(7) / 10, middle, Oracle(-19) / 10, seq});
  return {static_cast<double>(q.w), static_cast<double>(q.x), static_cast<double>(q.y),
          static_cast<double>(q.z)};
}

TEST(EulerNearLock, middleAngleOneEMinus8FromLockIsNotFlaggedAndReproduces) {
  // SciPy 1.10 declares lock within 1e-7 rad and thereby loses this rotation (error ~1e-8
  // rad = 9e7 u). Here the threshold is hypot(c, d) ≤ u·hypot(a, b), i.e. a middle angle
  // within 2 atan(u) ≈ 2.2e-16 of lock; 1e-8 (and 1e-15) are real middle angles.
  // Bound on the backward error: as in roundTripAwayFromLockMatchesOracle (16u); the
  // middle angle's distance to lock must be recovered to a few u absolute: the oracle's
  // distance is that of the rounded q, and to_euler's middle angle error is ≤ 8u (+u TB).
  double worst_bwd = 0, worst_mid = 0;
  for (const double delta : {1e-8, 1e-15}) {
    for (const auto& seq : rot::all_euler_sequences()) {
      for (const bool upper : {false, true}) {
        const Quaternion<double> q = near_lock_quaternion(seq, upper, Oracle(delta));
        const EulerAngles<double> e = rot::to_euler(q, seq);
        const EulerAngles<Oracle> want = o_to_euler(up(q), seq);
        SCOPED_TRACE(rot::to_string(seq) + (upper ? " upper" : " lower") + " delta " +
                     std::to_string(delta));
        EXPECT_FALSE(e.gimbal_lock);
        const double bwd = backward_error_u(q, e);
        const double mid = static_cast<double>(abs(Oracle(up(e.b) - want.b))) / unit_roundoff<double>();
        worst_bwd = std::max(worst_bwd, bwd);
        worst_mid = std::max(worst_mid, mid);
        EXPECT_LE(bwd, 16.0);
        EXPECT_LE(mid, 9.0);
        // The lock answer (third angle 0) would be off by about delta: far above 16u.
        const auto singular = rot::euler_middle_singular<double>(seq);
        const double dist = std::abs(e.b - singular[upper ? 1 : 0]);
        EXPECT_NEAR(dist, delta, 9.0 * unit_roundoff<double>());
        // What a 1e-7 rad threshold (SciPy 1.10) returns for a proper sequence near 0:
        // (a + c, 0, 0) — off by about delta = 1e-8 rad ≈ 9e7 u, against ≤ 16u here.
        if (rot::is_proper(seq) && !upper && delta == 1e-8) {
          const EulerAngles<double> lock_answer{e.a + e.c, 0.0, 0.0, seq};
          EXPECT_GT(backward_error_u(q, lock_answer), 1e7);
        }
      }
    }
  }
  std::cout << "[ measured ] " << type_name() << ": 1e-8 and 1e-15 from lock (double): max backward error " << worst_bwd
            << " u, max middle-angle error " << worst_mid << " u\n";
}

TEST(EulerNearLock, exactLockIsFlaggedAndReproducesInDouble) {
  // The rotation q_i(0.7 − 1.9) at the exact singular value, rounded to double: flagged
  // (hypot(c, d) ≤ u·hypot(a, b) holds since c, d carry only the rounding of q, exact
  // cancellation by Sterbenz for Tait–Bryan, or are exactly 0 for proper sequences); the
  // reproduction bound is that of gimbalLockIsFlaggedAndReproducedForAllSequences (10u).
  for (const auto& seq : rot::all_euler_sequences()) {
    for (const bool upper : {false, true}) {
      const Quaternion<double> q = locked_quaternion(seq, upper, -1.2);
      const EulerAngles<double> e = rot::to_euler(q, seq);
      SCOPED_TRACE(rot::to_string(seq) + (upper ? " upper" : " lower"));
      EXPECT_TRUE(e.gimbal_lock);
      EXPECT_EQ(e.c, 0.0);
      EXPECT_LE(backward_error_u(q, e), 10.0);
    }
  }
}

TEST(EulerNearLock, accuracyAcrossTheLockNeighbourhoodInDouble) {
  // Measures, for middle angles 10^-1 … 10^-17 and 0 from each singular value, with random
  // outer angles, the backward error (u) and the error of every angle against the oracle's
  // decomposition of the same double quaternion. Where the oracle is not in lock but double
  // is (distance < 2u), only the backward error is meaningful (the outer angles are not
  // determined to working precision): the angle comparison is then skipped.
  std::mt19937_64 rng(314159);
  double worst_bwd = 0, worst_bwd_locked = 0, worst_angle = 0, worst_floor = 0;
  int flagged = 0, total = 0;
  for (int p = 1; p <= 18; ++p) {
    const Oracle delta = p == 18 ? Oracle(0) : Oracle(pow(Oracle(10), -p));
    for (const auto& seq : rot::all_euler_sequences()) {
      for (const bool upper : {false, true}) {
        for (int n = 0; n < 2 * sample_scale(); ++n) {
          const auto singular = o_middle_singular(seq);
          const Oracle middle = upper ? Oracle(singular[1] - delta) : Oracle(singular[0] + delta);
          const Oracle pi = o_pi();
          const Oracle a = Oracle(pi * Oracle(2 * uniform01(rng) - 1));
          const Oracle c = Oracle(pi * Oracle(2 * uniform01(rng) - 1));
          const Quaternion<Oracle> qo = o_to_quaternion(EulerAngles<Oracle>{a, middle, c, seq});
          const Quaternion<double> q{static_cast<double>(qo.w), static_cast<double>(qo.x),
                                     static_cast<double>(qo.y), static_cast<double>(qo.z)};
          const EulerAngles<double> e = rot::to_euler(q, seq);
          const EulerAngles<Oracle> want = o_to_euler(up(q), seq);
          ++total;
          flagged += e.gimbal_lock ? 1 : 0;
          if (p <= 15) {
            EXPECT_FALSE(e.gimbal_lock) << rot::to_string(seq) << " 1e-" << p;
          }
          const double bwd = backward_error_u(q, e);
          worst_bwd = std::max(worst_bwd, bwd);
          if (e.gimbal_lock) worst_bwd_locked = std::max(worst_bwd_locked, bwd);
          if (!want.gimbal_lock) worst_floor = std::max(worst_floor, backward_error_u(q, down<double>(want)));
          EXPECT_LE(bwd, 16.0) << rot::to_string(seq) << " 1e-" << p;
          if (!e.gimbal_lock && !want.gimbal_lock) {
            const double u = unit_roundoff<double>();
            const double err = std::max({static_cast<double>(angle_gap(up(e.a), want.a)),
                                         static_cast<double>(abs(Oracle(up(e.b) - want.b))),
                                         static_cast<double>(angle_gap(up(e.c), want.c))}) / u;
            worst_angle = std::max(worst_angle, err);
            EXPECT_LE(err, 12.0) << rot::to_string(seq) << " 1e-" << p;
          }
        }
      }
    }
  }
  std::cout << "[ measured ] " << type_name() << ": near lock (1e-1 .. 1e-17, 0), double, " << total
            << " rotations: max backward error " << worst_bwd << " u (flagged ones: " << worst_bwd_locked
            << " u), max angle error (non-lock) "
            << worst_angle << " u, flagged " << flagged
            << " (correctly rounded angles: backward error " << worst_floor << " u)\n";
}

// ---- matrices -------------------------------------------------------------------------

TYPED_TEST(EulerAnglesTest, matrixRoundTripReproducesTheRotation) {
  using S = TypeParam;
  // to_matrix(e) then to_euler(R): the matrix entries carry ≤ ~6u each (two roundings of
  // Kahan differences over products of sin/cos, each ≤ 1 ulp), to_euler(Mat3) ≤ 16u of
  // backward error (matrixRouteAgreesWithTheQuaternionRouteAwayFromLock below): we allow 32u
  // against the oracle's quaternion of the exact angles.
  std::mt19937_64 rng(7);
  double worst = 0;
  for (const auto& seq : rot::all_euler_sequences()) {
    for (int n = 0; n < 5 * sample_scale(); ++n) {
      const double pi = 3.141592653589793;
      const EulerAngles<S> e{S(pi * (2 * uniform01(rng) - 1)), S(0.3 + 2.5 * uniform01(rng) - (rot::is_proper(seq) ? 0.0 : 1.55)),
                             S(pi * (2 * uniform01(rng) - 1)), seq};
      const rot::Mat3<S> m = rot::to_matrix(e);
      const EulerAngles<S> back = rot::to_euler(m, seq);
      const Oracle d = rotation_distance(o_to_quaternion(up(e)), o_to_quaternion(up(back)));
      const double bwd = static_cast<double>(d) / unit_roundoff<S>();
      worst = std::max(worst, bwd);
      EXPECT_LE(bwd, 32.0) << rot::to_string(seq);
      // And the matrix agrees with the quaternion's matrix: entries within 16u.
      const rot::Mat3<S> via_q = rot::to_matrix(rot::to_quaternion(e));
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          EXPECT_LE(static_cast<double>(abs(Oracle(up(m.m[r][c]) - up(via_q.m[r][c])))) / unit_roundoff<S>(), 16.0);
    }
  }
  std::cout << "[ measured ] " << type_name<S>()
            << ": angles -> matrix -> angles, max rotation error " << worst << " u\n";
}

// The rotation the oracle assigns to a matrix in S (orthonormal only to ~u): that of the
// oracle's own decomposition of it, as in the accuracy study (studies/accuracy, matrix_to_euler).
template <class S>
Quaternion<Oracle> oracle_rotation_of(const rot::Mat3<S>& m, const EulerSequence& seq) {
  rot::Mat3<Oracle> mo;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) mo.m[r][c] = up(m.m[r][c]);
  return o_to_quaternion(o_to_euler(mo, seq));
}

TYPED_TEST(EulerAnglesTest, matrixRouteAgreesWithTheQuaternionRouteAwayFromLock) {
  using S = TypeParam;
  // to_euler(Mat3) works on the entries directly; to_euler(Quaternion) on the quaternion. For
  // q and m = to_matrix(q) (entries within ~2u of q's rotation) away from lock both must find
  // the same triple (not the other decomposition, nor another range) and reproduce it.
  // Backward error of the matrix route against the oracle's decomposition of the same m:
  // first angle ≤ 1 ulp of atan2 (≤ 4u near π), compensated by the third up to a factor
  // cβ resp. sβ ≤ 1; middle: the pair norm ≤ 1 ulp relative, atan/atan2 ≤ 1 ulp (≤ 4u);
  // third: two fused arguments ≤ u absolute each (norm ~1) and atan2 ≤ 1 ulp (≤ 4u): ≤ 12u,
  // plus cpp_bin_float_50's atan2/sin/cos excess over 1 ulp (mp_oracle.hpp: 3.2ε, 2.5ε),
  // which the three angles do not all reach at once: we allow 16u, as for the quaternion
  // route (roundTripAwayFromLockMatchesOracle), and report the measured maximum.
  // Agreement of the angles: both rotations are within 16u + 16u + 2u of each other; an outer
  // angle is amplified by ≤ 1/sin(0.05) ≈ 20 (middle angle ≥ 0.05 from lock): ≤ 700u.
  const double tol_backward_u = 16.0, tol_agree_u = 700.0;
  std::mt19937_64 rng(20261215);
  double worst_backward = 0, worst_gap = 0;
  const int samples = (std::is_floating_point_v<S> ? 40 : 8) * sample_scale();
  for (const auto& seq : rot::all_euler_sequences()) {
    const bool proper = rot::is_proper(seq);
    for (int n = 0; n < samples; ++n) {
      const double pi = 3.141592653589793;
      const double m = proper ? 0.05 + (pi - 0.1) * uniform01(rng) : -pi / 2 + 0.05 + (pi - 0.1) * uniform01(rng);
      const EulerAngles<S> e{S(pi * (2 * uniform01(rng) - 1)), S(m), S(pi * (2 * uniform01(rng) - 1)), seq};
      const Quaternion<S> q = rot::to_quaternion(e);
      const rot::Mat3<S> mat = rot::to_matrix(q);
      const EulerAngles<S> from_m = rot::to_euler(mat, seq), from_q = rot::to_euler(q, seq);
      SCOPED_TRACE(rot::to_string(seq));
      ASSERT_FALSE(from_m.gimbal_lock);
      ASSERT_EQ(from_m.seq, seq);
      const double bwd = static_cast<double>(rotation_distance(oracle_rotation_of(mat, seq), o_to_quaternion(up(from_m)))) /
                         unit_roundoff<S>();
      const double gap = std::max({static_cast<double>(angle_gap(up(from_m.a), up(from_q.a))),
                                   static_cast<double>(abs(Oracle(up(from_m.b) - up(from_q.b)))),
                                   static_cast<double>(angle_gap(up(from_m.c), up(from_q.c)))}) /
                         unit_roundoff<S>();
      worst_backward = std::max(worst_backward, bwd);
      worst_gap = std::max(worst_gap, gap);
      EXPECT_LE(bwd, tol_backward_u);
      EXPECT_LE(gap, tol_agree_u);
    }
  }
  std::cout << "[ measured ] " << type_name<S>() << ": to_euler(Mat3) away from lock, 24 sequences: max backward error "
            << worst_backward << " u, max angle gap to to_euler(Quaternion) " << worst_gap << " u\n";
}

TYPED_TEST(EulerAnglesTest, matrixAtExactLockIsFlaggedForAllSequences) {
  using S = TypeParam;
  // Two kinds of locked matrices: to_matrix(EulerAngles) at the singular value (its quarter
  // turns are exact, so the first angle's pair is exactly 0), and the oracle's matrix at the
  // exact lock rounded to S (the pair is ~1e-150, far below 2u). Both must be flagged with the
  // middle angle exactly singular and the third 0. Bound: φ is the atan2 of two sums of two
  // entries (one rounding each, u/2 of a norm ~2) ≤ 1 ulp (≤ 4u near π), the entries carry
  // ≤ ~6u (to_matrix) resp. u/2 (rounded oracle) of the rotation: ≤ 10u; cpp_bin_float_50's
  // atan2 excess (3.2ε) is within that for one call. We allow 10u, as the quaternion lock test.
  const double tol_u = 10.0;
  double worst = 0;
  const double phis[] = {0.0, 0.7, -2.3, 3.0, 3.141592653589793};
  for (const auto& seq : rot::all_euler_sequences()) {
    const auto singular = rot::euler_middle_singular<S>(seq);
    const auto singular_o = o_middle_singular(seq);
    for (const bool upper : {false, true}) {
      for (const double phi : phis) {
        const double other = 1.25 - phi;  // the third angle, not 0: only the combination is kept
        for (int kind = 0; kind < 2; ++kind) {
          // kind 0: to_matrix in S of the angles in S (their rotation, with the singular
          // value fl(π/2) or fl(π) within u/2 of the exact one, is the reference); kind 1:
          // the oracle's matrix of the exact angles, rounded to S.
          const EulerAngles<S> es{S(phi), singular[upper ? 1 : 0], S(other), seq};
          const EulerAngles<Oracle> eo{Oracle(phi), singular_o[upper ? 1 : 0], Oracle(other), seq};
          rot::Mat3<S> mat = rot::to_matrix(es);
          if (kind == 1) {
            const rot::Mat3<Oracle> exact = o_to_matrix(eo);
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) mat.m[r][c] = down<S>(exact.m[r][c]);
          }
          const EulerAngles<S> e = rot::to_euler(mat, seq);
          SCOPED_TRACE(rot::to_string(seq) + (upper ? " upper" : " lower") + " phi " + std::to_string(phi) +
                       (kind == 0 ? " to_matrix" : " rounded oracle"));
          EXPECT_TRUE(e.gimbal_lock);
          EXPECT_EQ(e.b, singular[upper ? 1 : 0]);
          EXPECT_EQ(e.c, S(0));
          EXPECT_TRUE(e.a >= S(-rot::pi<S>()) && e.a <= rot::pi<S>());
          const Oracle d = rotation_distance(o_to_quaternion(kind == 0 ? up(es) : eo), o_to_quaternion(up(e)));
          const double err = static_cast<double>(d) / unit_roundoff<S>();
          worst = std::max(worst, err);
          EXPECT_LE(err, tol_u);
        }
      }
    }
  }
  std::cout << "[ measured ] " << type_name<S>() << ": to_euler(Mat3) at exact lock, 24 sequences x 2 x 5 x 2: max backward error "
            << worst << " u\n";
}

TYPED_TEST(EulerAnglesTest, nonFiniteMatrixEntriesThrowNamingTheEntry) {
  using S = TypeParam;
  const EulerSequence seqs[] = {rot::parse_euler_sequence("XYZ"), rot::parse_euler_sequence("zxz")};
  const S bad[] = {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity(),
                   S(-std::numeric_limits<S>::infinity())};
  for (const auto& seq : seqs) {
    for (const S& value : bad) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          rot::Mat3<S> m = rot::Mat3<S>::identity();
          m.m[r][c] = value;
          const std::string entry = "(" + std::to_string(r) + ", " + std::to_string(c) + ")";
          try {
            (void)rot::to_euler(m, seq);
            ADD_FAILURE() << "no throw for a non-finite entry " << entry;
          } catch (const rot::invalid_rotation& err) {
            const std::string what = err.what();
            EXPECT_NE(what.find("to_euler(Mat3)"), std::string::npos) << what;
            EXPECT_NE(what.find("entry " + entry + " is not finite"), std::string::npos) << what;
          }
        }
      }
    }
  }
  // A huge but finite entry is not rejected by the sum test (x·0 = 0 for finite x).
  rot::Mat3<S> m = rot::Mat3<S>::identity();
  m.m[0][1] = std::numeric_limits<S>::max();
  EXPECT_NO_THROW((void)rot::to_euler(m, seqs[0]));
}

TEST(EulerNearLock, matrixMiddleAngleOneEMinus13FromLockIsNotFlaggedAndReproduces) {
  // The matrix route's lock test is c ≤ 2u·s (tan δ ≤ 2u, euler.hpp): 1e-8 and 1e-13 rad
  // (≈ 900u) from lock are real middle angles. Matrices built in the oracle at first/third
  // angles 0.7, −1.9 and rounded to double. Bounds as in
  // matrixRouteAgreesWithTheQuaternionRouteAwayFromLock (16u, against the oracle's
  // decomposition of the same matrix); the distance to lock recovered within 9u (middle
  // angle ≤ 1 ulp of atan near π/2 or of atan2 plus the entries' u/2 and the pair norm's u).
  double worst_bwd = 0, worst_mid = 0;
  for (const double delta : {1e-8, 1e-13}) {
    for (const auto& seq : rot::all_euler_sequences()) {
      for (const bool upper : {false, true}) {
        const auto singular_o = o_middle_singular(seq);
        const Oracle middle = upper ? Oracle(singular_o[1] - delta) : Oracle(singular_o[0] + delta);
        const rot::Mat3<Oracle> exact = o_to_matrix(EulerAngles<Oracle>{Oracle(7) / 10, middle, Oracle(-19) / 10, seq});
        rot::Mat3<double> m;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) m.m[r][c] = static_cast<double>(exact.m[r][c]);
        const EulerAngles<double> e = rot::to_euler(m, seq);
        SCOPED_TRACE(rot::to_string(seq) + (upper ? " upper" : " lower") + " delta " + std::to_string(delta));
        EXPECT_FALSE(e.gimbal_lock);
        const double bwd = static_cast<double>(rotation_distance(oracle_rotation_of(m, seq), o_to_quaternion(up(e)))) /
                           unit_roundoff<double>();
        worst_bwd = std::max(worst_bwd, bwd);
        EXPECT_LE(bwd, 16.0);
        const auto singular = rot::euler_middle_singular<double>(seq);
        const double dist = std::abs(e.b - singular[upper ? 1 : 0]);
        worst_mid = std::max(worst_mid, std::abs(dist - delta) / unit_roundoff<double>());
        EXPECT_NEAR(dist, delta, 9.0 * unit_roundoff<double>());
      }
    }
  }
  std::cout << "[ measured ] " << type_name() << ": to_euler(Mat3) 1e-8 and 1e-13 from lock: max backward error " << worst_bwd
            << " u, max error of the distance to lock " << worst_mid << " u\n";
}

TEST(EulerMatrix, elementalProductIsMoreAccurateThanViaQuaternion) {
  // The measurement behind to_matrix(EulerAngles)'s choice: max entry error (u) of the two
  // routes against the oracle's matrix of the same double angles.
  std::mt19937_64 rng(11);
  double worst_elemental = 0, worst_via_q = 0;
  for (const auto& seq : rot::all_euler_sequences()) {
    for (int n = 0; n < 40 * sample_scale(); ++n) {
      const double pi = 3.141592653589793;
      const EulerAngles<double> e{pi * (2 * uniform01(rng) - 1), pi * (2 * uniform01(rng) - 1),
                                  pi * (2 * uniform01(rng) - 1), seq};
      const rot::Mat3<Oracle> exact = o_to_matrix(up(e));
      const rot::Mat3<double> m1 = rot::to_matrix(e);
      const rot::Mat3<double> m2 = rot::to_matrix(rot::to_quaternion(e));
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          const double u = unit_roundoff<double>();
          worst_elemental = std::max(worst_elemental, static_cast<double>(abs(Oracle(up(m1.m[r][c]) - exact.m[r][c]))) / u);
          worst_via_q = std::max(worst_via_q, static_cast<double>(abs(Oracle(up(m2.m[r][c]) - exact.m[r][c]))) / u);
        }
      }
    }
  }
  std::cout << "[ measured ] " << type_name() << ": to_matrix(EulerAngles) max entry error: elemental " << worst_elemental
            << " u, via quaternion " << worst_via_q << " u\n";
  EXPECT_LE(worst_elemental, worst_via_q);
}

// ---- linear interpolation of the angles (C2) ------------------------------------------

TYPED_TEST(EulerAnglesTest, lerpEulerIsExactAtTheEndsAndLeavesTheGeodesic) {
  using S = TypeParam;
  const EulerSequence zxz = rot::parse_euler_sequence("ZXZ");
  const S h = S(rot::pi<S>() / S(2));
  const EulerAngles<S> e0{S(0), h, S(0), zxz}, e1{h, h, h, zxz};
  const EulerAngles<S> at0 = rot::lerp_euler(e0, e1, S(0)), at1 = rot::lerp_euler(e0, e1, S(1));
  EXPECT_EQ(at0.a, e0.a);
  EXPECT_EQ(at0.b, e0.b);
  EXPECT_EQ(at0.c, e0.c);
  EXPECT_EQ(at1.a, e1.a);
  EXPECT_EQ(at1.b, e1.b);
  EXPECT_EQ(at1.c, e1.c);
  const EulerAngles<S> mid = rot::lerp_euler(e0, e1, S(1) / S(2));
  EXPECT_EQ(mid.a, S(h / S(2)));
  // C2: the geodesic midpoint is normalize(q0 + q1) (sign-aligned); the Euler midpoint is
  // not on it. q0 = √½(1 + i) (quarter turn about x), q1 = √½(i + k): the rotation distance
  // between the two midpoints, computed in the oracle, is ≈ 0.24 rad — not rounding.
  Quaternion<Oracle> q0 = o_to_quaternion(up(e0)), q1 = o_to_quaternion(up(e1));
  if (o_dot(q0, q1) < Oracle(0)) q1 = o_scale(Oracle(-1), q1);
  const Quaternion<Oracle> geodesic_mid = o_unit(o_add(q0, q1));
  const Oracle gap = rotation_distance(geodesic_mid, o_to_quaternion(up(mid)));
  EXPECT_GT(gap, Oracle(1) / 10);
  EXPECT_THROW(rot::lerp_euler(e0, EulerAngles<S>{S(0), h, S(0), rot::parse_euler_sequence("zxz")}, S(1) / S(2)),
               rot::invalid_rotation);
}

}  // namespace

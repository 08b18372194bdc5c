// Euler angles: all 12 sequences (6 proper Euler, 6 Tait–Bryan), each intrinsic or extrinsic,
// and the conversions to and from quaternions and rotation matrices. The sequence naming and
// the angle ranges are stated in conventions.hpp; in short:
//   intrinsic "ABC", angles (a, b, c):  R = R_A(a) R_B(b) R_C(c)
//   extrinsic "abc", angles (a, b, c):  R = R_C(c) R_B(b) R_A(a)   (a is applied first)
// so extrinsic abc(a, b, c) = intrinsic CBA(c, b, a). The lecture's precession ψ, nutation θ,
// spin φ is intrinsic ZXZ (C1). Ranges: first and third angle in (−π, π]; middle angle in
// [0, π] (proper) or [−π/2, π/2] (Tait–Bryan).
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "compensated.hpp"
#include "convert.hpp"
#include "error.hpp"
#include "matrix.hpp"
#include "double_double.hpp"
#include "quaternion.hpp"
#include "scalar.hpp"

namespace rot {

// A sequence of three rotation axes (0 = x, 1 = y, 2 = z); consecutive axes differ.
struct EulerSequence {
  std::array<int, 3> axes{2, 0, 2};
  bool intrinsic = true;
  friend bool operator==(const EulerSequence&, const EulerSequence&) = default;
};

// Proper Euler sequence: the first axis is also the third (ZXZ); otherwise Tait–Bryan (ZYX).
inline bool is_proper(const EulerSequence& seq) { return seq.axes[0] == seq.axes[2]; }

// "ZXZ" (upper case: intrinsic) or "zxz" (lower case: extrinsic).
inline std::string to_string(const EulerSequence& seq) {
  std::string s(3, ' ');
  for (int n = 0; n < 3; ++n) {
    const int axis = seq.axes[static_cast<std::size_t>(n)];
    const char letter = (axis >= 0 && axis < 3) ? static_cast<char>('x' + axis) : '?';
    s[static_cast<std::size_t>(n)] = seq.intrinsic ? static_cast<char>(letter - 'a' + 'A') : letter;
  }
  return s;
}

// Parses three letters from xyz, all upper case (intrinsic) or all lower case (extrinsic),
// with no two consecutive letters equal. Throws invalid_rotation naming the text otherwise.
inline EulerSequence parse_euler_sequence(std::string_view text) {
  const std::string quoted = "\"" + std::string(text) + "\"";
  if (text.size() != 3)
    throw invalid_rotation("invalid Euler sequence " + quoted +
                           ": expected three axis letters from xyz (upper case intrinsic, lower "
                           "case extrinsic), e.g. \"ZXZ\" or \"zyx\"");
  EulerSequence seq;
  bool upper = false, lower = false;
  for (std::size_t n = 0; n < 3; ++n) {
    const char ch = text[n];
    int axis = -1;
    if (ch >= 'x' && ch <= 'z') {
      axis = ch - 'x';
      lower = true;
    } else if (ch >= 'X' && ch <= 'Z') {
      axis = ch - 'X';
      upper = true;
    } else {
      throw invalid_rotation("invalid Euler sequence " + quoted + ": '" + std::string(1, ch) +
                             "' is not an axis letter (x, y, z or X, Y, Z)");
    }
    seq.axes[n] = axis;
  }
  if (upper && lower)
    throw invalid_rotation("invalid Euler sequence " + quoted +
                           ": mixes upper case (intrinsic) and lower case (extrinsic) letters");
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2])
    throw invalid_rotation("invalid Euler sequence " + quoted +
                           ": two consecutive rotations about the same axis");
  seq.intrinsic = upper;
  return seq;
}

// The 24 sequences: the 6 proper Euler and 6 Tait–Bryan sequences, intrinsic then extrinsic.
inline std::array<EulerSequence, 24> all_euler_sequences() {
  constexpr int table[12][3] = {{0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2},
                                {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::array<EulerSequence, 24> all{};
  for (std::size_t n = 0; n < 24; ++n) {
    const auto& t = table[n % 12];
    all[n] = EulerSequence{{t[0], t[1], t[2]}, n < 12};
  }
  return all;
}

namespace detail {
inline void require_valid_sequence(const EulerSequence& seq, const char* where) {
  for (const int axis : seq.axes)
    if (axis < 0 || axis > 2)
      throw invalid_rotation(std::string(where) + ": invalid Euler sequence " + to_string(seq) +
                             ": axis index " + std::to_string(axis) + " is not 0, 1 or 2");
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2])
    throw invalid_rotation(std::string(where) + ": invalid Euler sequence \"" + to_string(seq) +
                           "\": two consecutive rotations about the same axis");
}
}  // namespace detail

// The middle angles at which the sequence is in gimbal lock (first and third axes aligned,
// C3): {0, π} for proper Euler sequences, {−π/2, π/2} for Tait–Bryan sequences.
template <Scalar S>
inline std::array<S, 2> euler_middle_singular(const EulerSequence& seq) {
  detail::require_valid_sequence(seq, "euler_middle_singular");
  if (is_proper(seq)) return {S(0), pi<S>()};
  const S half_pi = pi<S>() / S(2);
  return {S(-half_pi), half_pi};
}

// Three angles of a sequence. gimbal_lock is set by to_euler when the middle angle is at a
// singular value to working precision; the third angle is then 0 (see to_euler).
template <Scalar S>
struct EulerAngles {
  S a{}, b{}, c{};
  EulerSequence seq{};
  bool gimbal_lock = false;

  // The lecture's names (C1), meaningful for intrinsic ZXZ: precession ψ about Oz, nutation
  // θ about the line of nodes, spin φ about Oz'.
  const S& precession() const { return a; }
  const S& nutation() const { return b; }
  const S& spin() const { return c; }
};

namespace detail {

// cos and sin of angle/2. When the angle is the rounded value of a multiple k·π/2 of a quarter
// turn (|k| ≤ 4), the exact half-angle values are returned (0, ±1, ±√½): the caller means the
// quarter turn, and cos(fl(π)/2) = 6.1e-17 instead of 0 would leave rounding dust in every
// component (the change is within half an ulp of the angle, i.e. ≤ 2u of rotation).
// If root_half is given and the half angle is an odd multiple of π/4, (c, s) are returned as
// (±1, ±1) and *root_half is set: the caller multiplies by √½ once at the end, so that two
// quarter turns give exactly ½ (√½·√½ rounds to 0.5000000000000001 in double).
template <Scalar S>
inline void half_angle_cos_sin(const S& angle, S& c, S& s, bool* root_half = nullptr) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (root_half) *root_half = false;
  const S quarter = pi<S>() / S(2);
  for (int k = -4; k <= 4; ++k) {
    if (angle == S(S(k) * quarter)) {
      // half angle k·π/4: (cos, sin) on the unit circle at multiples of 45°, in units of
      // 1/2 for the axis points (±2 ↔ ±1) and of √½ for the diagonals (±1 ↔ ±√½).
      static constexpr int cs[8][2] = {{2, 0}, {1, 1}, {0, 2}, {-1, 1}, {-2, 0}, {-1, -1}, {0, -2}, {1, -1}};
      const auto& e = cs[((k % 8) + 8) % 8];
      const bool diagonal = (k % 2) != 0;
      const S unit = diagonal ? (root_half ? S(1) : S(sqrt(S(1) / S(2)))) : S(1) / S(2);
      c = S(S(e[0]) * unit);
      s = S(S(e[1]) * unit);
      if (diagonal && root_half) *root_half = true;
      return;
    }
  }
  const S half = angle / S(2);
  c = cos(half);
  s = sin(half);
}

// r · (c + s e_k): the product of a quaternion with an elemental one about axis k. With
// j = k+1, l = k+2 (cyclic) and v the vector part of r,
//   w' = w c − s v_k,  v'_k = v_k c + w s,  v'_j = v_j c + s v_l,  v'_l = v_l c − s v_j;
// each component is a difference of two products, evaluated with Kahan's FMA algorithm
// (relative error ≤ 2u, see diff_of_products) instead of the plain Hamilton product.
template <Scalar S>
inline Quaternion<S> times_elemental(const Quaternion<S>& r, int k, const S& c, const S& s) {
  S v[3] = {r.x, r.y, r.z};
  const int j = (k + 1) % 3, l = (k + 2) % 3;
  const S w = diff_of_products(r.w, c, s, v[k]);
  const S vk = diff_of_products(v[k], c, S(-r.w), s);
  const S vj = diff_of_products(v[j], c, S(-s), v[l]);
  const S vl = diff_of_products(v[l], c, s, v[j]);
  v[k] = vk;
  v[j] = vj;
  v[l] = vl;
  return {w, v[0], v[1], v[2]};
}

// The elemental rotation matrix R_k(angle) (active, right-handed).
template <Scalar S>
inline Mat3<S> elemental_matrix(int k, const S& angle) {
  // cos and sin of the full angle, exact at quarter turns as in half_angle_cos_sin.
  S c, s;
  half_angle_cos_sin(S(angle * S(2)), c, s);
  const int j = (k + 1) % 3, l = (k + 2) % 3;
  Mat3<S> m = Mat3<S>::identity();
  m.m[j][j] = c;
  m.m[j][l] = -s;
  m.m[l][j] = s;
  m.m[l][l] = c;
  return m;
}

// The axes in the order they are applied (extrinsic order) and the angles in that order.
inline std::array<int, 3> applied_axes(const EulerSequence& seq) {
  return seq.intrinsic ? std::array<int, 3>{seq.axes[2], seq.axes[1], seq.axes[0]} : seq.axes;
}

// atan2 with ±0 arguments made +0, so that the result is in (−π, π] as the ranges require
// (atan2(−0, x < 0) would be −π) and atan2(0, 0) = 0.
template <Scalar S>
inline S angle_of(S y, S x) {
  using std::atan2;
  if constexpr (std::is_floating_point_v<S>) {
    // The same bits without the two compares and selects (7% of to_euler(Mat3)): in IEEE
    // round-to-nearest, −0 + 0 = +0 and v + 0 = v for every other v.
    return atan2(y + S(0), x + S(0));
  } else {
    if (y == S(0)) y = S(0);
    if (x == S(0)) x = S(0);
    return S(atan2(y, x));
  }
}

}  // namespace detail

// Euler angles → unit quaternion: the product of the three elemental quaternions
// (cos(θ/2), sin(θ/2) e_k), in the order of conventions.hpp: intrinsic ABC (a, b, c) is
// q_A(a) q_B(b) q_C(c), extrinsic abc (a, b, c) is q_C(c) q_B(b) q_A(a). The first product of
// two elementals has one rounding per component; the second uses Kahan's accurate difference
// of products. Quarter turns give exact components (see detail::half_angle_cos_sin).
template <Scalar S>
inline Quaternion<S> to_quaternion(const EulerAngles<S>& e) {
  detail::require_valid_sequence(e.seq, "to_quaternion(EulerAngles)");
  if (!is_finite(e.a) || !is_finite(e.b) || !is_finite(e.c))
    throw invalid_rotation("to_quaternion(EulerAngles): an angle is not finite");
  // Angles in the written order multiply left to right for intrinsic; extrinsic multiplies
  // right to left, i.e. the written order reversed from the left.
  const S angles[3] = {e.a, e.b, e.c};
  int order[3] = {0, 1, 2};
  if (!e.seq.intrinsic) {
    order[0] = 2;
    order[2] = 0;
  }
  if constexpr (detail::dd::is_binary64_v<S>) {
    // Measured 4.9u (worst of the 12 sequences) against a floor of 1.65u: the second
    // product rounds each component once and the third (Kahan's difference of products)
    // up to 2u more. Here the three elemental products are taken in double-double and the
    // result is rounded once, with libm's error in each half-angle pair corrected (below).
    using DD = detail::dd::DDT<S>;
    DD r[4] = {{S(1), S(0)}, {S(0), S(0)}, {S(0), S(0)}, {S(0), S(0)}};  // w, x, y, z
    int halves = 0;
    for (int n = 0; n < 3; ++n) {
      const int idx = order[n];
      S c, s;
      bool root_half = false;
      detail::half_angle_cos_sin(angles[idx], c, s, &root_half);
      halves += root_half ? 1 : 0;
      DD cc{c, S(0)}, ss{s, S(0)};
      // libm's cos and sin of h = angle/2 are each off by up to ½ ulp: up to 1u of rotation
      // per elemental, most of what is left above the floor. Their angle error is
      // δ = h − atan2(s, c), taken in double-double (double_double.hpp; first order, δ ~ u):
      // (c − s δ, s + c δ) is (cos h, sin h) up to a scale, which no rotation sees. Only for
      // |angle| ≤ π (then c ≥ 0 and s has the sign of h), not at the exact quarter turns
      // of half_angle_cos_sin (c or s 0, |c| = |s|), and not for |s| < 2^-20, whose
      // elemental error is below 2^-20 u.
      using std::abs;
      if (c != S(0) && s != S(0) && abs(c) != abs(s) && abs(s) >= S(0x1p-20) &&
          abs(angles[idx]) <= pi<S>()) {
        const DD phi = detail::dd::atan2(DD{abs(s), S(0)}, c);
        const S h = abs(angles[idx]) / S(2);
        S delta = S(h - phi.hi) - phi.lo;  // h − phi.hi exact (Sterbenz)
        if (s < S(0)) delta = -delta;
        cc = detail::dd::two_sum(c, S(-s * delta));
        ss = detail::dd::two_sum(s, S(c * delta));
      }
      // r · (c + s e_k), as times_elemental: w' = w c − s v_k, v'_k = v_k c + w s,
      // v'_j = v_j c + s v_l, v'_l = v_l c − s v_j.
      const int k = e.seq.axes[static_cast<std::size_t>(idx)], j = (k + 1) % 3, l = (k + 2) % 3;
      const auto lin = [](const DD& a, const DD& ca, const DD& b, const DD& cb) {
        return detail::dd::add(detail::dd::mul(a, ca), detail::dd::mul(b, cb));
      };
      const DD ms{-ss.hi, -ss.lo};
      const DD w = lin(r[0], cc, r[1 + k], ms), vk = lin(r[1 + k], cc, r[0], ss);
      const DD vj = lin(r[1 + j], cc, r[1 + l], ss), vl = lin(r[1 + l], cc, r[1 + j], ms);
      r[0] = w;
      r[1 + k] = vk;
      r[1 + j] = vj;
      r[1 + l] = vl;
    }
    Quaternion<S> out{r[0].hi, r[1].hi, r[2].hi, r[3].hi};
    if (halves > 0) {  // as below: exact powers of ½, and √½ at most once (one rounding)
      using std::sqrt;
      S scale = halves >= 2 ? S(1) / S(2) : S(1);
      if (halves % 2 == 1) {
        scale *= S(sqrt(S(1) / S(2)));
        out = {detail::dd::mul(r[0], scale).hi, detail::dd::mul(r[1], scale).hi,
               detail::dd::mul(r[2], scale).hi, detail::dd::mul(r[3], scale).hi};
      } else {
        out = out * scale;
      }
    }
    return out;
  }
  Quaternion<S> r{S(1), S(0), S(0), S(0)};
  int root_halves = 0;  // quarter-turn factors taken as (±1, ±1); each owes a factor √½
  for (int n = 0; n < 3; ++n) {
    const int idx = order[n];
    S c, s;
    bool root_half = false;
    detail::half_angle_cos_sin(angles[idx], c, s, &root_half);
    root_halves += root_half ? 1 : 0;
    r = detail::times_elemental(r, e.seq.axes[static_cast<std::size_t>(idx)], c, s);
  }
  if (root_halves > 0) {
    // (√½)^m = (½)^(m/2) · (√½ if m is odd): exact powers of ½, one rounding at most.
    using std::sqrt;
    S scale = root_halves >= 2 ? S(1) / S(2) : S(1);
    if (root_halves % 2 == 1) scale = S(scale * S(sqrt(S(1) / S(2))));
    r = r * scale;
  }
  return r;
}

// Euler angles → rotation matrix, as the product of the three elemental matrices (same order
// as to_quaternion). Measured in double against MPFR over 24 sequences × 400 random angle
// triples, the max entry error is 2.2u, against 3.7u for to_matrix(to_quaternion(e)) (test
// EulerMatrix.elementalProductIsMoreAccurateThanViaQuaternion): the first product is one
// rounding per entry, the second a 3-term dot product of which at most 2 terms are non-zero,
// evaluated with Kahan's accurate difference of products.
template <Scalar S>
inline Mat3<S> to_matrix(const EulerAngles<S>& e) {
  detail::require_valid_sequence(e.seq, "to_matrix(EulerAngles)");
  if (!is_finite(e.a) || !is_finite(e.b) || !is_finite(e.c))
    throw invalid_rotation("to_matrix(EulerAngles): an angle is not finite");
  const S angles[3] = {e.a, e.b, e.c};
  int order[3] = {0, 1, 2};
  if (!e.seq.intrinsic) {
    order[0] = 2;
    order[2] = 0;
  }
  Mat3<S> r = detail::elemental_matrix(e.seq.axes[static_cast<std::size_t>(order[0])], angles[order[0]]);
  for (int n = 1; n < 3; ++n) {
    const int idx = order[n];
    const Mat3<S> m = detail::elemental_matrix(e.seq.axes[static_cast<std::size_t>(idx)], angles[idx]);
    const int k = e.seq.axes[static_cast<std::size_t>(idx)];
    const int j = (k + 1) % 3, l = (k + 2) % 3;
    // r · R_k: column k unchanged; columns j and l mix with (c, s): two products each.
    const S c = m.m[j][j], s = m.m[l][j];
    Mat3<S> out = r;
    for (int row = 0; row < 3; ++row) {
      out.m[row][j] = diff_of_products(r.m[row][j], c, S(-r.m[row][l]), s);
      out.m[row][l] = diff_of_products(r.m[row][l], c, r.m[row][j], s);
    }
    r = out;
  }
  return r;
}

// Unit quaternion (any non-zero finite q; only its direction matters) → Euler angles, by the
// direct method of E. Bernardes and S. Viollet, "Quaternion to Euler angles conversion: a
// direct, general and computationally efficient method", PLoS ONE 17(11): e0276302, 2022
// (equations as corrected in SciPy's `_get_angles`, scipy/spatial/transform/_rotation.pyx).
//
// Work in the applied (extrinsic) order i, j, k — an intrinsic sequence is the extrinsic one
// reversed with the first and third angles swapped. For a proper sequence (k = i) let
// l = 3 − i − j be the remaining axis and ε = ±1 the sign of the permutation (i, j, l). Then
// q = q_i(γ) q_j(β) q_i(α) expands to
//   (a, b, c, d) := (w, q_i, q_j, ε q_l)
//                 = (cos(β/2) cos θ₊, cos(β/2) sin θ₊, sin(β/2) cos θ₋, sin(β/2) sin θ₋),
// with θ₊ = (α + γ)/2 and θ₋ = (γ − α)/2. Hence
//   β = 2 atan2(hypot(c, d), hypot(a, b))        (no acos: accurate near 0 and π),
//   α = θ₊ − θ₋ = arg((a + ib)(c − id)) = atan2(bc − ad, ac + bd),
//   γ = θ₊ + θ₋ = arg((a + ib)(c + id)) = atan2(ad + bc, ac − bd).
// (The paper and SciPy form θ₊ ± θ₋ and wrap the result by ±2π. That cancels: θ₊ and θ₋
// near ±π carry half an ulp of π each (2u), and the wrap rounds 2π. The single atan2 of the
// product, its arguments by Kahan's difference of products, lands in (−π, π] directly.
// Measured in double on 2e5 random exact (a, b, c, d) against MPFR: max error 3.1u for the
// product form, 9.8u for atan2(b, a) − atan2(d, c) even with a two-part-π wrap.)
// A Tait–Bryan sequence i, j, k (k ≠ i) is the proper sequence i, j, i seen through the
// fixed quarter turn q_j(π/2): q_j(π/2) q = q_i(ε γ) q_j(β + π/2) q_i(α), with ε the sign of
// (i, j, k). Multiplying out (1 + e_j) q (the factor 1/√2 cancels in every atan2) gives
//   (a, b, c, d) = (w − q_j, q_i + ε q_k, q_j + w, ε q_k − q_i),
// the proper formulas above, then β ← β − π/2 (evaluated as one atan2, see the branch) and
// γ ← ε γ.
// Range note: an outer angle may come out as −fl(π); that is > −π (fl(π) < π) and is the
// correctly rounded value of the angles in (−π, −π + ulp/2). Mapping it to +fl(π) would
// move the rotation by 2π − 2 fl(π) (2.4e-16 rad in double), so it is left alone.
//
// Gimbal lock. (a, b) and (c, d) carry the half-angle sum θ₊ and difference θ₋. The
// components of the input are known to a relative rounding error u = ε_mach/2, so the large
// pair (a, b) is uncertain by u·hypot(a, b). When hypot(c, d) ≤ u·hypot(a, b) — i.e. the
// middle angle is within 2 atan(u) ≈ ε_mach of 0 (or of −π/2 for Tait–Bryan) — a rotation
// indistinguishable from the input at working precision can have (c, d) pointing anywhere:
// θ₋ is no longer separable from noise, only θ₊ is. Symmetrically near π (+π/2) with the
// roles of (a, b) and (c, d) exchanged. Only then is gimbal_lock set; a real middle angle of
// 1e-8 rad (or 1e-15 rad) is not a lock in double (SciPy's fixed 1e-7 rad is too wide, and
// loses such rotations). At lock the convention is: the middle angle is the singular value
// exactly, the third angle (in the written order) is 0, and the first angle carries the
// whole determined combination. The rotation then reproduced differs from the input by the
// neglected middle-angle distance, ≤ 2 atan(u) ≈ 2u: for β ≈ 0 that combination is α + γ,
// for β ≈ π it is α − γ (extrinsic) — see the branches below.
namespace detail {
// Tait–Bryan in double near lock (one of the pairs (a, b), (c, d) below an eighth of the
// other, a cheap test on their norms in to_euler_in): there the written first and third
// angles add up in the rotation, so the rounding of the large pair and the four products' own
// (each ≤ 2u by Kahan's algorithm) counted twice and kept quaternion → Euler above its floor
// + 2u (studies/accuracy, gimbal regime; HISTORY.md). The rounding errors of the sums
// a = w − q_j, b = q_i + ε q_k, c = q_j + w, d = ε q_k − q_i (ek = ε q_k) are recovered by
// TwoSum and the products of (a + ib)(c ∓ id) evaluated as if in twice the precision, rounded
// once. Out of line: the path is taken for a few percent of uniform rotations, and inlined it
// cost the common path's time (studies/bench, euler_from_quat).
template <class W>
[[gnu::noinline]] void tait_bryan_products_compensated(const W& w, const W& qi, const W& qj, const W& ek, const W& a,
                                                       const W& b, const W& c, const W& d, W& first_y, W& first_x,
                                                       W& third_y, W& third_x) {
  namespace cm = detail::compensated;
  const W al = cm::exact_sum(w, W(-qj)).lo, bl = cm::exact_sum(qi, ek).lo;
  const W cl = cm::exact_sum(qj, w).lo, dl = cm::exact_sum(ek, W(-qi)).lo;
  first_y = cm::product_difference_rounded(b, bl, c, cl, a, al, d, dl);  // (a + ib)(c − id)
  first_x = cm::product_difference_rounded(a, al, c, cl, W(-b), W(-bl), d, dl);
  third_y = cm::product_difference_rounded(a, al, d, dl, W(-b), W(-bl), c, cl);  // (a + ib)(c + id)
  third_x = cm::product_difference_rounded(a, al, c, cl, b, bl, d, dl);
}

// The body of to_euler(Quaternion) below, computed in W (W = S, or double for float) with the
// lock test at S's rounding level, the angles rounded to S once at the end.
template <Scalar S, Scalar W>
inline EulerAngles<S> to_euler_in(const Quaternion<W>& q_in, const EulerSequence& seq) {
  using std::atan2;
  using std::frexp;
  using std::hypot;
  using std::ldexp;

  // Scale by a power of two (exact) so that the largest component is in [1/2, 1): the
  // products below can then neither overflow nor lose digits to underflow.
  // For a unit quaternion the largest component is already in [1/2, 1) (exponent 0, the
  // scaling is the identity): skip the five libm calls (frexp, ldexp) — same bits.
  const W m = detail::max_abs(q_in);
  int exponent = 0;
  if (!(m >= W(1) / W(2) && m < W(1))) frexp(m, &exponent);
  const Quaternion<W> q = exponent == 0
                              ? q_in
                              : Quaternion<W>{W(ldexp(q_in.w, -exponent)), W(ldexp(q_in.x, -exponent)),
                                              W(ldexp(q_in.y, -exponent)), W(ldexp(q_in.z, -exponent))};
  const W v[3] = {q.x, q.y, q.z};

  const std::array<int, 3> ax = detail::applied_axes(seq);
  const int i = ax[0], j = ax[1];
  const bool proper = ax[0] == ax[2];
  const int k = proper ? 3 - i - j : ax[2];
  const int sign = (j == (i + 1) % 3) ? 1 : -1;  // parity of (i, j, k)
  const W eps_sign = W(sign);

  W a, b, c, d;
  if (proper) {
    a = q.w;
    b = v[i];
    c = v[j];
    d = W(eps_sign * v[k]);
  } else {
    // Near lock the small pair (c, d) is a difference of nearly opposite numbers, exact by
    // Sterbenz' lemma; the large pair (a, b) has one rounding of relative size ≤ u.
    a = W(q.w - v[j]);
    b = W(v[i] + eps_sign * v[k]);
    c = W(v[j] + q.w);
    d = W(eps_sign * v[k] - v[i]);
  }

  // IEEE types: √(a² + b²) rather than hypot (a libm call, a third of the time of this
  // function at -O2): with the largest component of q in [1/2, 1), |a|, |b| ≤ 2 cannot
  // overflow, and a² + b² underflows only for a pair below ~√(min normal), which is deep
  // inside the lock tests below either way. ≤ 1.5u against hypot's ≤ 1u.
  const auto pair_norm = [](const W& y, const W& x) {
    if constexpr (is_ieee_binary_v<W>) {
      return sqrt_no_errno(W(y * y + x * x));
    } else {
      return W(hypot(y, x));
    }
  };
  const W n_ab = pair_norm(a, b);  // ∝ cos(β/2)
  const W n_cd = pair_norm(c, d);  // ∝ sin(β/2)
  const W u = W(epsilon<S>()) / W(2);  // the lock test at S's rounding level
  const W half_pi = W(pi<S>()) / W(2);

  EulerAngles<S> out;
  out.seq = seq;
  const W zero(0);
  // Angles in the applied (extrinsic) order α, β, γ; α and γ as atan2(y, x) pairs so that the
  // Tait–Bryan sign ε can go into y before the atan2 (keeping the range (−π, π]).
  W middle, first_y = zero, first_x = W(1), third_y = zero, third_x = W(1);
  if (n_cd <= u * n_ab) {
    // Lock at β = 0 (TB: −π/2): q = q_i(α + γ), and α + γ = 2θ₊ = arg((a + ib)²).
    // The written third angle is 0, the written first carries 2θ₊.
    out.gimbal_lock = true;
    middle = proper ? zero : W(-half_pi);
    const W y = W(W(2) * a * b), x = diff_of_products(a, a, b, b);
    if (seq.intrinsic) {
      third_y = y;  // written first = γ (applied last); written third = α = 0
      third_x = x;
    } else {
      first_y = y;  // written first = α; written third = γ = 0
      first_x = x;
    }
  } else if (n_ab <= u * n_cd) {
    // Lock at β = π (TB: +π/2): q = q_i(γ) q_j(π) q_i(α) = q_j(π) q_i(α − γ), and
    // α − γ = −2θ₋ = arg((c − id)²).
    out.gimbal_lock = true;
    middle = proper ? W(pi<S>()) : half_pi;
    const W y = W(W(2) * c * d), x = diff_of_products(c, c, d, d);
    if (seq.intrinsic) {
      third_y = y;  // α = 0, γ = 2θ₋
      third_x = x;
    } else {
      first_y = W(-y);  // γ = 0, α = −2θ₋
      first_x = x;
    }
  } else {
    // Regular case: both pairs carry information above the rounding level.
    if (proper) {
      middle = W(W(2) * W(atan2(n_cd, n_ab)));
    } else {
      // Tait–Bryan: rather than 2 atan2(n_cd, n_ab) − π/2 (which rounds an angle near π/2
      // and then subtracts fl(π/2): ≈ 1.5u absolute, and no relative accuracy at β ≈ 0),
      // use sin β = −cos β' = (n_cd² − n_ab²)/(2|q|²) = 2(w q_j − ε q_i q_k)/|q|² and
      // cos β = sin β' = n_cd n_ab/|q|² (expand (a, b, c, d) above): one atan2, the sine's
      // difference of products by Kahan's algorithm. Measured in double against MPFR: max
      // middle-angle error 4.3u with the subtraction, 2.1u with this form.
      middle = W(atan2(diff_of_products(W(W(2) * q.w), v[j], W(W(2) * eps_sign * v[i]), v[k]),
                       W(n_cd * n_ab)));
    }
    if (dd::is_binary64_v<W> && !proper && (n_cd < n_ab / W(8) || n_ab < n_cd / W(8))) {
      detail::tait_bryan_products_compensated(q.w, v[i], v[j], W(eps_sign * v[k]), a, b, c, d, first_y, first_x,
                                              third_y, third_x);
    } else {
      first_y = diff_of_products(b, c, a, d);  // (a + ib)(c − id)
      first_x = diff_of_products(a, c, W(-b), d);
      third_y = diff_of_products(a, d, W(-b), c);  // (a + ib)(c + id)
      third_x = diff_of_products(a, c, b, d);
    }
  }
  // Tait–Bryan: γ = ε γ_proper (see above).
  if (!proper) third_y = W(eps_sign * third_y);
  const S first = S(detail::angle_of(first_y, first_x));
  const S third = S(detail::angle_of(third_y, third_x));
  const S middle_s = S(middle);
  if (seq.intrinsic) {
    out.a = third;
    out.b = middle_s;
    out.c = first;
  } else {
    out.a = first;
    out.b = middle_s;
    out.c = third;
  }
  return out;
}
}  // namespace detail

// float is computed in double (its products and differences exact there, the angles
// rounded once): glibc's atan2f made the float path 1.4× glm's time, slower than double's
// (studies/bench, euler_from_quat), and the roundings in float cost up to 7.8u.
template <Scalar S>
inline EulerAngles<S> to_euler(const Quaternion<S>& q_in, const EulerSequence& seq) {
  detail::require_valid_sequence(seq, "to_euler");
  detail::require_finite_nonzero(q_in, "to_euler");
  if constexpr (std::is_same_v<S, float>) {
    return detail::to_euler_in<float, double>(Quaternion<double>{q_in.w, q_in.x, q_in.y, q_in.z}, seq);
  } else {
    return detail::to_euler_in<S, S>(q_in, seq);
  }
}

namespace detail {

// √(a² + b²) for a pair of rotation-matrix entries (|a|, |b| ≤ 1). IEEE types: the plain
// form (≤ 1 ulp), as accurate as hypot here and several times cheaper; a² + b² underflows
// only for a norm below ~√(min normal), deep inside the lock test, which it then still passes.
template <Scalar W>
inline W pair_norm(const W& a, const W& b) {
  if constexpr (is_ieee_binary_v<W>) {
    return sqrt_no_errno(W(a * a + b * b));
  } else {
    using std::hypot;
    return W(hypot(a, b));
  }
}

// to_euler(Mat3) (below) for angles in S, computed in W (W = S, or double for float): the
// lock test at S's rounding level, the first angle rounded to S before the third is derived.
template <Scalar S, Scalar W>
inline EulerAngles<S> euler_from_matrix(const Mat3<W>& r, const EulerSequence& seq) {
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::sin;
  const std::array<int, 3> ax = applied_axes(seq);
  const int i = ax[0], j = ax[1];
  const bool proper = ax[0] == ax[2];
  const int k = proper ? 3 - i - j : ax[2];
  const W eps = W((j == (i + 1) % 3) ? 1 : -1);  // sign of the permutation p = (i, j, k)
  // A[a][b] = R[p_a][p_b]; the formulas are derived in the comment of to_euler(Mat3) below.
  const W a00 = r.m[i][i], a01 = r.m[i][j], a02 = r.m[i][k], a10 = r.m[j][i], a11 = r.m[j][j],
          a12 = r.m[j][k], a20 = r.m[k][i], a21 = r.m[k][j], a22 = r.m[k][k];

  EulerAngles<S> out;
  out.seq = seq;
  const W zero(0);
  // The written first angle: γ for intrinsic, α for extrinsic sequences; (y, x) ∝ its sine
  // and cosine, c ≥ 0 the norm of its pair (sβ proper, cβ Tait–Bryan), s_mid the other factor
  // of the middle angle (cβ, sβ).
  const bool gamma_first = seq.intrinsic;
  W y, x, c;
  if (proper) {
    y = gamma_first ? a10 : a01;
    x = gamma_first ? W(-eps * a20) : W(eps * a02);
    c = gamma_first ? pair_norm(a10, a20) : pair_norm(a01, a02);
  } else {
    y = gamma_first ? W(eps * a10) : W(eps * a21);
    x = gamma_first ? a00 : a22;
    c = gamma_first ? pair_norm(a00, a10) : pair_norm(a21, a22);
  }
  const W a_lock = proper ? a00 : a20;
  const W s_mid = proper ? a00 : W(-eps * a20);
  if (c <= W(W(epsilon<S>()) * abs(s_mid))) {
    // Lock: the first angle's pair is at the rounding level of the entries, δ ≤ ~2u.
    out.gimbal_lock = true;
    // upper: β = π (proper) or εβ = +π/2 (Tait–Bryan), i.e. A00 < 0 resp. A20 < 0; there
    // φ = γ − α, otherwise φ = γ + α. (ly, lx) ∝ (sin φ', cos φ').
    const bool upper = a_lock < zero;
    W ly, lx;
    if (proper) {
      ly = upper ? W(a21 + a12) : W(a21 - a12);
      lx = upper ? W(a11 - a22) : W(a11 + a22);
      out.b = upper ? pi<S>() : S(0);
    } else {
      ly = upper ? W(a12 - a01) : W(W(-a12) - a01);
      lx = upper ? W(a11 + a02) : W(a11 - a02);
      const S half_pi = pi<S>() / S(2);
      out.b = (upper == (eps > zero)) ? half_pi : S(-half_pi);
    }
    // Written first angle: γ = φ (intrinsic, α = 0) or α = ±φ (extrinsic, γ = 0).
    const W flip = (!seq.intrinsic && upper) ? W(-1) : W(1);
    out.a = S(angle_of(W(flip * eps * ly), lx));
    out.c = S(0);
    return out;
  }
  // Regular case.
  out.a = S(angle_of(y, x));
  if (proper) {
    out.b = S(atan2(c, a00));
  } else if constexpr (is_ieee_binary_v<W>) {
    // c > 0 here, so β = atan(sβ/cβ) in (−π/2, π/2) needs no quadrant: glibc's atan is half
    // the cost of its atan2 (10 vs 20 ns in double), and the quotient's rounding (≤ u/2
    // relative) moves β by ≤ u/4 (d atan x = dx/(1 + x²) ≤ |x|/(1 + x²) · u/2).
    using std::atan;
    out.b = S(atan(W(s_mid / c)));
  } else {
    out.b = S(atan2(s_mid, c));
  }
  const W first = W(out.a);
  const W sf = sin(first), cf = cos(first);
  // p·q − r·t as fma(p, q, −fl(r·t)): error ≤ u/2 (|r·t| + |result|), absolute ≤ u for
  // these arguments of norm ~1 (what atan2 sees), and as accurate in measurement as Kahan's
  // difference of products (max backward error equal to 0.01u over 20 000 XYZ matrices) at
  // half its cost: without -mfma every fma is a libm call, and the two calls it saves were
  // ~5% of the conversion. Plain where W is wider than S (float in double: ~2^-53 relative,
  // invisible at float's 2^-24).
  const auto dop = [](const W& p, const W& q, const W& r2, const W& t) -> W {
    if constexpr (std::numeric_limits<W>::digits > std::numeric_limits<S>::digits) {
      return W(p * q - r2 * t);
    } else {
      return fused_mul_add(p, q, W(-(r2 * t)));
    }
  };
  W third_y, third_x;
  if (proper) {
    if (gamma_first) {  // α from R_i(−γ̂) R = R_j(β) R_i(α)
      third_y = dop(W(-eps * a12), cf, a22, sf);
      third_x = dop(a11, cf, W(-eps * a21), sf);
    } else {  // γ from R R_i(−α̂) = R_i(γ) R_j(β)
      third_y = dop(W(eps * a21), cf, a22, sf);
      third_x = dop(a11, cf, W(eps * a12), sf);
    }
  } else {
    if (gamma_first) {  // α from R_k(−γ̂) R = R_j(β) R_i(α)
      third_y = dop(a02, sf, W(eps * a12), cf);
      third_x = dop(a11, cf, W(eps * a01), sf);
    } else {  // γ from R R_i(−α̂) = R_k(γ) R_j(β)
      third_y = dop(a02, sf, W(eps * a01), cf);
      third_x = dop(a11, cf, W(eps * a12), sf);
    }
  }
  out.c = S(angle_of(third_y, third_x));
  return out;
}

}  // namespace detail

// Rotation matrix → Euler angles, directly from the entries (no quaternion in between: the
// route through Shepperd's quaternion was 1.5–2× slower than glm's extractEulerAngleXYZ and
// less accurate, its ≤ 4u quaternion error adding to the extraction's).
//
// Work in the applied (extrinsic) order i, j, k as to_euler(Quaternion) does. Let p = (i, j, k)
// for Tait–Bryan (k ≠ i), p = (i, j, l) with l = 3 − i − j for proper sequences, ε = ±1 the
// sign of the permutation p, and A the matrix R seen in those axes, A[a][b] = R[p_a][p_b].
// Relabelling the axes by p turns R_{p_a}(θ) into R_a(εθ) (a permutation of sign −1 is a
// reflection, which reverses every rotation), so A is the canonical sequence at the angles
// ε(α, β, γ): A = Rz(εγ) Ry(εβ) Rx(εα) (Tait–Bryan xyz) or Rx(εγ) Ry(εβ) Rx(εα) (proper xyx).
// (K. Shoemake, "Euler angle conversion", Graphics Gems IV, 1994, relabels the same way;
// Eigen's eulerAngles and glm's extractEulerAngleXYZ use these formulas for one sequence
// each.) Expanding the canonical products:
//   Tait–Bryan: A20 = −ε sβ, A21 = ε cβ sα, A22 = cβ cα, A10 = ε cβ sγ, A00 = cβ cγ
//     (cβ ≥ 0 on [−π/2, π/2]):  α = atan2(ε A21, A22),  γ = atan2(ε A10, A00),
//     β = atan2(−ε A20, cβ) with cβ = |(A21, A22)| = |(A00, A10)|;
//   proper: A00 = cβ, A01 = sβ sα, A02 = ε sβ cα, A10 = sβ sγ, A20 = −ε sβ cγ
//     (sβ ≥ 0 on [0, π]):  α = atan2(A01, ε A02),  γ = atan2(A10, −ε A20),
//     β = atan2(sβ, A00) with sβ = |(A01, A02)| = |(A10, A20)|.
// Only the written first angle (γ for intrinsic, α for extrinsic sequences) is taken from its
// own pair, and its pair's norm is the one used for β. Near lock both pairs are small (~cβ
// resp. sβ), each direction known only to ~u/cβ, and two independent errors of that size in
// α and γ do not cancel in the rotation. So, as glm does, the other angle comes from the
// computed one, f̂ (rounded to S), through R R_i(−α̂) = R_k(γ) R_j(β) (α first) or
// R_k(−γ̂) R = R_j(β) R_i(α) (γ first; R_i for proper sequences), whose column resp. row j
// holds its sine and cosine; with sf, cf the sine and cosine of f̂:
//   Tait–Bryan, α first: γ = atan2(A02 sf − ε A01 cf,  A11 cf − ε A12 sf)
//               γ first: α = atan2(A02 sf − ε A12 cf,  A11 cf − ε A01 sf)
//   proper,     α first: γ = atan2(ε A21 cf − A22 sf,  A11 cf − ε A12 sf)
//               γ first: α = atan2(−ε A12 cf − A22 sf, A11 cf + ε A21 sf)
// each argument one fused multiply-add (see the branch). The third angle thereby
// absorbs the first's error in the direction the rotation cannot tell apart (near lock R
// depends only on α ± γ): the backward error stays a few u at every distance from lock, and
// the rounding of f̂ to S is compensated rather than added. Computing the first angle first
// also puts one atan2 of two entries, not three calls, before the first output.
// float is computed in double (the entries are exact in double; f̂ is still rounded to float
// before its sine and cosine, so that the compensation covers that rounding too): in float
// the error is then that of rounding two angles, not of the arithmetic.
// Measured against MPFR, 20 000 intrinsic XYZ matrices (to_matrix of a quaternion rounded in
// S; half uniform, half within 10^-p, p ≤ 18, of lock), max backward error: the distance to
// the MPFR decomposition of the same matrix (the accuracy study's metric) / to the matrix's
// nearest rotation (its polar factor): double 3.2u / 3.6u, against 6.9u / 6.6u through
// Shepperd's quaternion and 3.4u / 3.7u for glm; float 3.2u / 3.2u (6.9 / 7.8, glm 4.6 / 4.4);
// long double 3.2u / 3.5u (6.7 / 6.5, glm 3.6 / 3.6).
//
// Gimbal lock. The entries of a rotation matrix in S are known to ~u absolute (|R_ab| ≤ 1;
// rounding, and the error of whatever computed R). The lock is where the first angle's pair
// is itself at that level, so that a rotation within ~u of R can have it point anywhere:
// only α ± γ is then determined. With c the pair's norm (cβ Tait–Bryan, sβ proper) and
// s = |A20| resp. |A00| (|sβ| resp. |cβ|), c/s is the tangent of the middle angle's distance
// δ to lock; the test is c ≤ ε_mach·s = 2u·s, i.e. tan δ ≤ 2u, δ ≤ ~2u: the neighbourhood of
// the quaternion route (δ ≤ 2 atan(u)). A real middle angle of 1e-13 rad (~900u in double)
// off lock is not a lock (SciPy's 1e-7 rad is far too wide). Just outside the threshold the
// first angle carries ~u/δ of error, but the third compensates it (above): no loss there.
// At lock the convention is that of to_euler(Quaternion): the middle angle is the singular
// value exactly, the third angle (written order) is 0, and the first carries the combination
// φ. In the canonical axes A = Rz(φ') Ry(±π/2) (Tait–Bryan; columns 1 and 2 are
// (−sφ', cφ', 0) and ±(cφ', sφ', 0)) or A = Rx(φ') Ry(0 or π) (proper; the lower right 2×2
// block is [[cφ', ∓sφ'], [sφ', ±cφ']]); φ' is the atan2 of the sums of the two estimates of
// its sine and cosine in those four entries, and φ = εφ' is γ + α at β = 0 (Tait–Bryan
// εβ = −π/2) and γ − α at β = π (εβ = +π/2). The rotation returned then differs from R by
// the neglected δ ≤ ~2u.
//
// Inputs: the entries must be finite (invalid_rotation naming the entry otherwise). R is
// taken as a rotation: a matrix orthonormal only to ~u (rounded, or a product of rotations)
// gives the angles of a rotation within a few u of it (seven of the nine entries enter).
template <Scalar S>
inline EulerAngles<S> to_euler(const Mat3<S>& r, const EulerSequence& seq) {
  // The checks' common path inline, the messages out of line.
  const auto& ax = seq.axes;
  if (!(unsigned(ax[0]) < 3 && unsigned(ax[1]) < 3 && unsigned(ax[2]) < 3 && ax[0] != ax[1] && ax[1] != ax[2]))
    detail::require_valid_sequence(seq, "to_euler");
  if constexpr (is_ieee_binary_v<S>) {
    // x·0 is ±0 for every finite x and NaN for ±∞ and NaN: one test of a sum (a tree, for a
    // short dependency chain) instead of nine classifications; the entry is named on the rare
    // path.
    const auto& m = r.m;
    const S z(0);
    const S any_non_finite = S(S(S(S(m[0][0] * z) + S(m[0][1] * z)) + S(S(m[0][2] * z) + S(m[1][0] * z))) +
                               S(S(S(m[1][1] * z) + S(m[1][2] * z)) + S(S(m[2][0] * z) + S(m[2][1] * z)))) +
                             S(m[2][2] * z);
    if (!(any_non_finite == z)) detail::require_finite(r, "to_euler(Mat3)");
  } else {
    detail::require_finite(r, "to_euler(Mat3)");
  }
  if constexpr (std::is_same_v<S, float>) {
    Mat3<double> wide;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) wide.m[a][b] = r.m[a][b];
    return detail::euler_from_matrix<float>(wide, seq);
  } else {
    return detail::euler_from_matrix<S>(r, seq);
  }
}

// Linear interpolation of the three angles, (1 − t)·e0 + t·e1 component-wise: the lecture's
// counter-example (C2) — the path is not the geodesic and its speed is not constant. Exact
// at t = 0 and t = 1. Both ends must use the same sequence (invalid_rotation otherwise).
template <Scalar S>
inline EulerAngles<S> lerp_euler(const EulerAngles<S>& e0, const EulerAngles<S>& e1, const S& t) {
  if (!(e0.seq == e1.seq))
    throw invalid_rotation("lerp_euler: the two ends use different Euler sequences (\"" +
                           to_string(e0.seq) + "\" and \"" + to_string(e1.seq) + "\")");
  detail::require_valid_sequence(e0.seq, "lerp_euler");
  const S s = S(1) - t;
  EulerAngles<S> out;
  out.seq = e0.seq;
  out.a = S(s * e0.a + t * e1.a);
  out.b = S(s * e0.b + t * e1.b);
  out.c = S(s * e0.c + t * e1.c);
  return out;
}

}  // namespace rot

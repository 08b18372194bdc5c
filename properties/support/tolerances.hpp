// Every tolerance of the property suite, in units of the tested scalar's machine epsilon ε
// (ε = 2u, u the unit roundoff), each with the derivation of its bound.
//
// Notation: γ_n = n·u/(1 − n·u) < n·u·(1 + 1e-6) = (n/2)·ε·(1 + 1e-6) for every type under
// test (Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed., §3.1). A sum of n
// products has absolute error ≤ γ_n Σ|products| (Higham (3.4)); Σ over a Hamilton product
// component of |p_i||q_j| is ≤ |p||q| (Cauchy–Schwarz, the q_j being a signed permutation).
// sqrt and atan2 are budgeted 1ε relative each; sin and cos have their own budget, trig<S>
// below.
// Inputs are exact in the oracle (promoted), so only the library's own roundings count.
// Each bound carries a +1% (or +0.01ε) slack for the second-order terms (n·u)² dropped.
// To see how tight each bound is, run a suite with ROT_PROPERTY_STATS=1: it prints the
// largest error seen per quantity and type (quick profile, double: typically 30–60% of the
// bound, e.g. Hamilton product 0.64ε of 2.01ε, rotate_fast 2.9ε of 9ε, Shepperd round trip
// 0.87ε of 6.6ε).
#pragma once

#include <type_traits>

#include "scalars.hpp"

namespace rot_props::tol {

// ---- quaternion algebra (quaternion.hpp) ------------------------------------------------------
// Hamilton product, each component a signed sum of 4 products: γ_4|p||q| = 2ε|p||q|.
inline constexpr double product = 2.01;
// (pq)r against the exact product: γ_4|pq||r| for the second product, plus the first
// product's error ‖Δ‖₂ ≤ √4·γ_4|p||q| carried through |·r|: (2 + 4)ε|p||q||r|.
inline constexpr double triple_product = 6.05;
// norm(q), relative: q/m (u per component), 4 squares and 3 sums (γ_4 on |q/m|², half of it
// after the square root), the square root (u) and ·m (u): u + 2u + u + u = 5u = 2.5ε.
inline constexpr double norm = 2.55;
// norm(pq) against |p||q|: the product's ‖Δ‖₂ ≤ 2·γ_4|p||q| = 4ε, plus norm's 2.5ε.
inline constexpr double norm_of_product = 6.55;
// normalize(q), each component (≤ 1 in size): q/m (u, multiprecision types; float and double
// scale by a power of two, exactly, or not at all), √|q/m|² (γ_4/2 + u = 3u), ÷ (u): 5u.
// (float works in double: 0.5u plus 2^-29 u.)
inline constexpr double normalize = 2.55;
// rescale_first_order(q) = q·2/(1 + n), n = |q|² ≤ 1.14 here: n (γ_4 = 2ε relative, i.e.
// ≤ 2ε·n/(1 + n) ≤ 1.07ε relative to 1 + n), 1 + n (0.5ε), 2/(1 + n) (0.5ε), ·q (0.5ε): a
// factor common to all components, 2.57ε relative; absolute with |q_i| ≤ 1.07: 2.75ε.
inline constexpr double rescale_first_order = 2.8;
// | |r|² − 1 | beyond its exact value: r_i = R_i(1 + η), |η| ≤ 2.57ε, so |r|² = |R|²(1 + 2η + η²)
// with |R|² ≤ 1: 5.14ε, and the final rounding of each r_i (inside η): 5.2ε.
inline constexpr double rescale_first_order_norm2 = 5.2;
// inverse(q), each component relative to |q|⁻¹: q/m (u), |q/m|² (γ_4), ·m (u), ÷ (u): 7u.
inline constexpr double inverse = 3.55;
// inverse(pq) against (pq)⁻¹: the input perturbation δ = ‖Δ‖/|pq| ≤ 4ε passes through the
// inverse with condition 1 (|(q+Δ)⁻¹ − q⁻¹| ≤ δ/(1−δ)|q⁻¹|), plus the inverse's 3.5ε.
inline constexpr double inverse_of_product = 7.6;
// inverse(q')·inverse(q): two inverses (‖·‖₂ ≤ 2·3.5ε relative each) and the product (2ε).
inline constexpr double product_of_inverses = 16.2;
// q·inverse(q) against 1: the inverse's ‖Δ‖₂ ≤ 7ε relative, and the product's 2ε.
inline constexpr double times_inverse = 9.1;

// ---- rotation (quaternion.hpp, matrix.hpp, convert.hpp) ---------------------------------------
// to_matrix(q), each entry: the squares/products (u), n = |q|² (γ_4 relative), the diagonal's
// signed 4-term sum (γ_4 n absolute) and ÷n (u): 9u = 4.5ε; off-diagonal: s = 2/n (5u),
// xy ± wz (γ_2(|xy| + |wz|), and 2(|xy| + |wz|) ≤ n), ·s (u): 8u.
inline constexpr double to_matrix = 4.55;
// to_matrix_unit(q), each entry, for |q|² = 1 + δ: against the oracle's matrix of q/|q|, the
// rounding — the diagonal (w² − z²) ± (x² − y²): u per square, u per difference relative to
// the sum of its squares, u for the last sum: ≤ 3u·|q|²; the off-diagonal 2xy ± 2wz: u per
// product, u for the sum, and 2(|xy| + |wz|) ≤ |q|²: ≤ 2u·|q|² — is ≤ 1.5ε(1 + δ), plus |δ|
// from not dividing by |q|² (each entry ≤ 1 in size). The law adds |δ| in ε to this bound.
inline constexpr double to_matrix_unit = 1.55;
// ‖RᵀR − I‖_F ≤ 2‖E‖_F + ‖E‖²_F with ‖E‖_F ≤ 3·4.5ε (E the to_matrix error above).
inline constexpr double orthogonality = 27.3;
// |det R − 1| ≤ |tr(adj(R) E)| + O(ε²) ≤ ‖R‖_F‖E‖_F = √3·13.5ε.
inline constexpr double determinant = 23.6;
// R·v, each component relative to |v|: 3 products and 2 sums (γ_3·|row||v| = 1.5ε) plus
// the entries' error (√3·4.5ε).
inline constexpr double matrix_rotate = 9.4;
// rotate_fast (Giesen): t = 2 u×v (γ_2|u||v| per component), w·t, u×t (γ_2|u||t| plus
// √3·|u|·|Δt|), two sums (γ_2 of the three terms' sizes). With |u|, |w| ≤ 1 the sum of the
// terms, maximised over |u|² + w² = 1, is ≤ 17u = 8.5ε; we state 9ε.
inline constexpr double rotate_fast = 9.0;
// rotate_sandwich: q·(0,v) (3-term sums: γ_3|q||v|) and ·q* (γ_4 plus the first product's
// ‖Δ‖₂ ≤ √3·γ_3): (2 + 1.5·√3 + 1.5)ε ≤ 6.2ε.
inline constexpr double rotate_sandwich = 6.2;
// rotate(q, v) in double: rotate_fast's formula with every product's and sum's rounding error
// carried to first order (src/rot/compensated.hpp), then one rounding per component: ≤ u|r_i|,
// so ≤ u|r| = ½ε|v| in 2-norm, plus the second-order terms (the error terms' own roundings,
// below 20u² of the terms' sizes): ½ε + 0.01. In float, the plain formula in double (its 9ε
// of double is 2^-28ε of float) and one rounding to float: the same ½ε + 0.01. The other
// scalars take rotate_fast itself. The value is the fast formula's, so the unit defect term
// below is unit_defect_fast's.
template <class S>
constexpr double rotate_compensated() {
  return std::is_same_v<S, double> || std::is_same_v<S, float> ? 0.51 : rotate_fast;
}
// A non-unit input quaternion (|q|² = 1 + δ, δ from the generator's rounding) rotates with
// rotate_fast to |q|²R v − δ v: an extra ≤ 2|δ||v|; with the sandwich to |q|²R v: ≤ |δ||v|.
// The properties add these with the δ of each case measured in the oracle.
inline constexpr double unit_defect_fast = 2.0;
inline constexpr double unit_defect_sandwich = 1.0;
// from_axis_angle_unit(n, θ): θ/2 exact, cos and sin (trig budget of θ/2), ·n (u): the
// budget plus 0.5ε per component (properties add trig<S>(θ/2)).
inline constexpr double from_axis_angle = 0.55;

// ---- conversions (convert.hpp, axis_angle.hpp) ----------------------------------------------
// to_quaternion(to_matrix(q)) against ±q/|q| (Shepperd): the pivot t_k = 1 ± R_00 ± R_11 ± R_22
// has error ≤ 3·4.5ε + γ_3·4 = 19.5ε, t_k ≥ 1, and |q_k| = √t_k/2 has error Δt/(4√t_k) ≤
// 4.9ε; the other components (R_ij ± R_ji)/(4|q_k|), |q_k| ≥ 1/2: (2·4.5ε + ε)/2 + rounding
// of 1/(4|q_k|) (1.5ε) ≤ 6.5ε.
inline constexpr double quaternion_round_trip = 6.6;
// to_matrix(to_quaternion(R)) against R (R the rounded oracle matrix, |ΔR| ≤ ε/2): the
// quaternion's error (6.5ε, now from an input with 0.5ε entries: ≤ 6.5ε/4.5·0.5 + rounding
// ≤ 3ε) through to_matrix (∂R/∂q ≤ 4 per unit, 2‖Δq‖₂·2 = 4·2·3ε) plus to_matrix's 4.5ε.
inline constexpr double matrix_round_trip = 30.0;

}  // namespace rot_props::tol

namespace rot_props::tol {
// ---- 2D rotations by unit complex numbers (complex2d.hpp) --------------------------------------
// rotation2d(θ) = (cos θ, sin θ): one elementary function each, trig(θ) below.
// The elementary functions: glibc's and x87's sin/cos are faithful (< 1 ulp = 1ε relative,
// ≤ 1ε absolute for results ≤ 1). Boost's cpp_bin_float sin/cos are not: measured up to
// 2.1ε at |x| < 1 (cos(−0.6848) in cpp_bin_float_50), and their argument reduction uses π to
// a few guard digits only, leaving an absolute error growing with |x| (1.62ε for sin(−2π)).
// MPFR's are correctly rounded. The budget for sin(x), cos(x), absolute, is therefore
// 1ε + ε|x|/2 for the built-in types and MPFR, and 2.5ε + ε|x|/2 for cpp_bin_float.
template <class S>
double trig(double x) {
  const double base = std::is_same_v<S, rot_props::bin_float_50> ? 2.5 : 1.0;
  return base + 0.5 * (x < 0 ? -x : x);
}
// rotate2d(e^{iθ}, z) relative to |z|: the product's γ_2|z| (1ε) plus the entries' 1ε
// through |x| + |y| ≤ √2|z|: (1 + √2)ε.
inline constexpr double rotate2d = 2.45;
// e^{ia}·e^{ib} against e^{i(a+b)}: the two factors' errors (√2·1ε each through a unit
// factor) plus the product's 1ε: (1 + 2√2)ε.
inline constexpr double compose2d = 3.9;
// angle2d(rotation2d(θ)) against θ, relative to max(|θ|, ε-floor): cos, sin (1ε·|θ| each for
// |θ| ≤ π, from d atan2 = (x dy − y dx)) and the atan2 (1ε): 3ε|θ|.
inline constexpr double angle2d = 3.05;
// The same for a type whose elementary functions are not faithful: cpp_bin_float_50's sin
// and cos reach 2.5ε (trig above) and its atan2 5.1ε relative (below), so each of the three
// terms above grows by its excess over 1ε: 3.05 + 2·1.5 + 4.1. (With the faithful budget,
// seeds that draw θ ≈ 0.09 failed at 3.48ε.)
// What a relative angle bound built on a faithful atan2 (1ε) must add for cpp_bin_float_50's.
// Its atan2 is not faithful: 3.2ε absolute (6.3u, src/tests/mp_oracle.hpp, 2000 arguments),
// and relative to the result, which is what the angle bounds are, up to 5.09ε over 2·10⁵
// first-quadrant arguments (y, x uniform in [0, 1), against MPFR at 532 bits; the worst at
// atan2(0.1366, 0.4724)); 5.1ε − 1ε = 4.1ε. (The 3.2ε figure, 2.2ε excess, made
// angularDistanceIsAccurateRelativeToTheAngle fail at 4.62ε > 4.55ε in a 10 000-case run for
// two half turns about (1, −2, −4) and (5, −4, −8): atan2 alone contributed 4.21ε there.)
template <class S>
double atan2_excess() {
  return std::is_same_v<S, rot_props::bin_float_50> ? 4.1 : 0.0;
}
template <class S>
double angle2d_for() {
  return std::is_same_v<S, rot_props::bin_float_50> ? angle2d + 2 * 1.5 + atan2_excess<S>() : angle2d;
}
// Polar form |z|·e^{i arg z} against z, relative to |z|: |z| (2.5ε, as norm), arg z (1ε·π
// absolute at most... it is an angle error, |Δθ| ≤ 1.6ε) and e^{iθ} (1ε each): 2.5 + 1.6 + 1 + 1.
inline constexpr double polar_form = 6.15;
}  // namespace rot_props::tol

namespace rot_props::tol {
// ---- axis-angle and rotation vectors (convert.hpp) ---------------------------------------------
// to_axis_angle(q): θ = 2 atan2(|V|, |w|) relative to θ: |V| (2.5ε relative, as norm), the
// atan2 (1ε; d atan2(n, w)/atan2 ≤ dn/n), ×2 exact: 3.5ε relative. Axis V/|V|: 2.5ε + u.
inline constexpr double axis_angle_angle = 3.55;
// The same with cpp_bin_float_50's atan2 (5.1ε relative, atan2_excess): 7.65ε. (With 3.55ε,
// 10 000-case runs found rotation_angle(q) at 3.90ε for q = unit(8, 1, 3, 1).)
template <class S>
double axis_angle_angle_for() {
  return axis_angle_angle + atan2_excess<S>();
}
inline constexpr double axis_angle_axis = 3.05;
// to_rotation_vector(q) relative to |θ|: the angle's 3.5ε, ÷|V| (2.5ε + u), ·V (u): 7.5ε.
inline constexpr double rotation_vector = 7.55;
// Rodrigues R = I + sin θ K + 2 sin²(θ/2) K²: sin θ and sin(θ/2) (trig budget each), the
// square and ×2 (u, exact), the products with the axis (u each, the axis itself 1.5ε off
// unit after normalization), the sums of the K² term (γ_3): 6ε on top of the trig budgets;
// off-diagonals scale with min(θ, 1) (every term carries a factor sin θ or sin²(θ/2)).
inline constexpr double rodrigues = 6.0;
// rotate(AxisAngle, v) in double: v' = cos θ v + (1 − cos θ)(n̂·v) n̂ + sin θ (n̂ × v) with every
// product's and sum's rounding error carried and |n|² − 1 taken to first order
// (src/rot/compensated.hpp, rodrigues); what remains is libm's rounding of cos θ and sin θ,
// which move v' by Δc·v⊥ + Δs·(n̂ × v) — two orthogonal vectors of size |v⊥| ≤ |v| — and the
// final rounding, ½ε. glibc's double sin and cos are faithful (< 1 ulp, see trig<S> above), and
// a result of size ≤ 1 has an ulp ≤ ε/2 (the ulp of [½, 1) is ε/2), so |Δc|, |Δs| < ε/2
// (trig<S> budgets more, 1ε + ε|x|/2, to cover every scalar and libm; the compensated path
// runs on double only): ½ε + √2·½ε + 0.01 = 1.22ε. In float, the plain form in double (rodrigues
// + matrix_rotate above, ~20ε of double: 2^-25 of float's ε), then one rounding: ½ε + 0.01. The other scalars take the plain
// form: -1, the caller keeps the plain bound (rodrigues above, plus matrix_rotate).
template <class S>
double rodrigues_compensated() {
  if constexpr (std::is_same_v<S, double>) return 0.51 + 1.4143 * 0.5;
  if constexpr (std::is_same_v<S, float>) return 0.51;
  return -1;
}
}  // namespace rot_props::tol

namespace rot_props::tol {
// ---- SLERP (slerp.hpp) ------------------------------------------------------------------------
// slerp(q0, q1, t) against the oracle (q0 (q0* q1')^t). Ω relative to itself ≤ 6ε on
// either path of slerp.hpp: the chords (|q0 ∓ r|², differences exact by Sterbenz for close
// inputs, else γ_1, four squares summed γ_4 = 2ε; x = √(ρ²/σ²) ≈ 3ε, atan 1ε: ≤ 4.5ε), or
// for float and double with |q0·q1| < 0.7 acos(|q0·q1|) (the dot γ_4 = 2ε absolute, times
// 1/sin Ω ≤ 1.43, plus acos 1ε: ≤ 4ε absolute with Ω ≥ 0.79, ≤ 5ε relative). The weights
// sin(·)·k: the sine 1ε, its argument's product 0.5ε, the product with k 0.5ε, and k = 1/sin Ω
// itself ≤ 5ε (a factor common to both weights: it scales the result, it does not rotate
// it) — 7ε relative in a and b; Ω's error moves them by ≤ Ω·|∂a/∂Ω|·6ε ≤ 6ε; the blend
// a q0 + b q1 (γ_2 with |a|, |b| ≥ 0 and |a| + |b| ≤ √2): ≈ (7 + 6 + 1)·√2 ≈ 20ε.
inline constexpr double slerp = 20.0;
// |slerp| − 1: implied by the above (≤ the component bound times 2).
inline constexpr double slerp_norm = 40.0;
// The lecture's forms (C18 power form, C19 sine form) against the oracle, per component,
// with r = ±q1 exact, θ ∈ [0, π/2] the S³ angle between q0 and r, t = k/1024 ∈ [0, 1].
// Neither bound grows like 1/sin θ: an error Δθ in the angle moves the sine form's output
// by |∂s/∂θ|·Δθ, and |∂s/∂θ| = |((1 − t) sin tθ, t cos tθ − sin tθ cot θ)| (in the basis
// q0, n of the arc) ≤ 0.41·θ for θ ≤ π/2 (the first ≤ t(1 − t)θ ≤ θ/4; the second is
// ∫₀^θ (1 − t²) sin φ sin tφ dφ / sin θ ≤ (1 − t²)t·θ²·π/6 ≤ 0.32θ), which cancels the
// 1/sin θ of acos; likewise the power form's axis error ε/sin θ is multiplied by
// sin tθ ≤ sin θ.
//
// slerp_sine: c = q·r (γ_4 = 2ε absolute), θ = acos c (|Δθ| ≤ 2ε/sin θ + acos's 1ε·θ),
// through |∂s/∂θ| ≤ 0.41θ: 0.41·(π/2)·2ε + 0.41·(π/2)²·1ε ≤ 2.3ε; the weights
// sin((1−t)θ)/sin θ, sin(tθ)/sin θ from θ: the products (1−t)θ, tθ (0.5ε), sin (1ε
// relative, faithful), sin θ (1ε) and the quotient (0.5ε): 3ε relative; the blend
// a q + b r (γ_2 = 1ε of |a| + |b| ≤ cos((1/2 − t)θ)/cos(θ/2) ≤ √2): (3 + 1)·√2 = 5.66ε.
// Total 7.96ε → 8.0ε. Below the acos floor (q·r rounds to 1: θ ≤ √(2(D + 2.5)ε), D below)
// θ is 0 and the form returns q0 (its documented limitation, C19): the law requires q0
// exactly there, or the bound.
// For cpp_bin_float_50 (sin, cos up to 2.5ε, acos budgeted like its atan2 at 3.2ε): the
// weights 6ε relative, acos 0.41·(π/2)²·3.2ε = 3.3ε: 1.3 + 3.3 + (6 + 1)·√2 = 14.5ε.
inline constexpr double slerp_sine = 8.0;
inline constexpr double slerp_sine_bin_float = 14.5;
// slerp_power: (r q⁻¹)^t q. inverse(q) is q*/|q|² with a factor common to all components
// (3.55ε, tol::inverse) and 0.5ε per component; a common factor σ scales r q⁻¹ by 1 + σ,
// which pow turns into 1 + tσ: a scale, ≤ 3.55ε. The product r·q⁻¹: γ_4·|r||q⁻¹| = 2ε per
// component (‖·‖₂ ≤ 4ε) plus the per-component 0.5ε: ‖Δ‖₂ ≤ 4.5ε, which the map
// x ↦ x^t (t ∈ [0, 1], angle ≤ π/2) does not amplify: ≤ 4.5ε. pow's own rounding: φ =
// atan2(|V|, w) (|V| 2.5ε relative: ≤ 1.25ε in φ; atan2 1ε·φ ≤ 1.6ε), tφ (0.8ε): ≤ 3.6ε
// along the arc; cos 1ε; sin(tφ)/|V|·V (sin 1ε, |V| 2.5ε, ÷ 0.5ε, ·r 0.5ε, ·v 0.5ε): 5ε;
// r = |x|^t (norm 2.5ε·t, pow 1ε): 3.5ε relative. The product with q (γ_4: 2ε):
// 3.55 + 4.5 + 3.6 + 1 + 5 + 3.5 + 2 = 23.2ε (observed ≈ 3ε in double: most terms are
// scalings, which the bound adds as if they rotated).
// For cpp_bin_float_50 (sin, cos 2.5ε, atan2 3.2ε): + 1.5 + 1.5 + 2.2·(π/2) = 29.7ε.
inline constexpr double slerp_power = 23.2;
inline constexpr double slerp_power_bin_float = 29.7;
// Both forms work on the generated endpoints as given, |q|² = 1 + d·ε (the oracle normalizes
// them); with D = (d0 + d1)/2: the dot q·r is off by ≤ Dε, moving θ's contribution above by
// 0.65·D, and the output scales by ≤ (1 + d/2·ε) through |a| + |b| ≤ √2: 0.71·D.
inline constexpr double slerp_form_defect = 1.4;
template <class S>
double slerp_sine_for() {
  return std::is_same_v<S, rot_props::bin_float_50> ? slerp_sine_bin_float : slerp_sine;
}
template <class S>
double slerp_power_for() {
  return std::is_same_v<S, rot_props::bin_float_50> ? slerp_power_bin_float : slerp_power;
}
// nlerp(q0, q1, t) = normalize((1 − t) q0 + t r) against unit((1 − t) Q0 + t R) of the unit
// endpoints: each blended component (two products and a sum) ≤ 1ε of (1 − t)|q0_i| + t|r_i|
// ≤ 1, ‖Δ‖₂ ≤ 2ε, turned into a direction error ≤ ‖Δ‖₂/m by the normalization, m = |blend|
// ≥ cos(θ/2) ≥ cos(π/4) (θ ≤ π/2 on the shorter arc): 2.83ε; normalize's own 2.55ε: 5.4ε.
// The endpoints' defect D (as above) moves the blend by ≤ Dε (2-norm): /m = 1.42·D.
inline constexpr double nlerp = 5.4;
inline constexpr double nlerp_defect = 1.42;
// |nlerp| − 1: four components, each within normalize's 2.55ε of the unit vector: ≤ 2·2.55ε.
inline constexpr double nlerp_norm = 5.1;
}  // namespace rot_props::tol

namespace rot_props::tol {
// ---- Euler angles (euler.hpp) -----------------------------------------------------------------
// to_matrix(EulerAngles) and to_quaternion(EulerAngles) against the oracle product of the
// three elementary rotations: three cos/sin pairs (the trig budget of each angle, ×2 for the
// entries that carry two of them), two products of elementals, each entry a sum of ≤ 2
// non-zero products (γ_2 = 1ε each): 4ε on top of the trig budgets.
inline constexpr double euler_forward = 4.0;
// to_matrix(to_euler(R)) against R (backward error, valid at and near lock too): Shepperd's
// quaternion (≤ 6.6ε from an accurate R), the half-angle pairs (a ± c, b) recovered by
// atan2/hypot (1ε each, the combination passes to the rotation with gain ≤ 2), the forward
// map back (4ε + trig budgets), and at lock the neglected middle-angle offset ≤ 2 atan(u) ≈ 1ε:
// 6.6 + 4 + 4 + 1 ≈ 16ε on top of the trig budgets.
inline constexpr double euler_backward = 16.0;
// Euler → matrix → Euler angles against the input, at distance δ from lock: the backward
// error above divided by the conditioning sin δ of the first and third angles (the middle
// angle is well-conditioned).
inline constexpr double euler_angles = 16.0;
}  // namespace rot_props::tol

namespace rot_props::tol {
// accurate_cross: each component a 2×2 determinant by Kahan's FMA algorithm, relative error
// ≤ 2u = 1ε (Jeannerod, Louvet & Muller 2013).
inline constexpr double accurate_cross = 1.01;
// angular_distance(a, b) relative to the angle θ: the compensated components of a* b (dot2:
// relative error u plus u²·Σ|terms|, i.e. ≤ 1ε + 2ε·(ε/θ) for unit inputs with the vector
// part ≈ sin(θ/2)), |V| (2.5ε), atan2 (1ε), the input's norm defect (their |a|, |b| ≠ 1 moves
// only w and V together: angle-invariant to first order): 4.5ε + 4ε·(ε/θ).
inline constexpr double angular_distance = 4.55;
inline constexpr double angular_distance_floor = 4.0;
// The same with cpp_bin_float_50's atan2 (atan2_excess, 5.1ε relative): 8.65ε.
template <class S>
double angular_distance_for() {
  return angular_distance + atan2_excess<S>();
}
// rotation_angle(R) absolute: |a| = |skew| from entries with ≤ 4.5ε error each (√3·2·4.5ε
// on a vector of size 2 sin θ, halved by the atan2's factor 2), c = tr R − 1 (3·4.5ε + γ_3·3,
// again halved): ≤ 8ε + 9ε, and atan2 1ε·θ: 17ε + π·1ε.
inline constexpr double matrix_rotation_angle = 20.2;
}  // namespace rot_props::tol

namespace rot_props::tol {
// ---- re-orthonormalization (orthonormalize.hpp) -------------------------------------------------
// The inputs are near-rotations M = 2^j (R + E), ‖E‖_F ≤ 3/8 (properties: σ_min ≥ 5/8·2^j).
// Observed over 5000 cases (double): nearest_rotation 1.05ε against the oracle, 2.7ε / 2.2ε
// orthogonality / det; gram_schmidt ≤ 1.5ε per column, 3.7ε / 2.7ε.
//
// nearest_rotation (Higham's scaled Newton iteration, stopped at a step ≤ 4ε): at the fixed
// point X = Q(I + S) the step ½(X + X^{−T}) damps the symmetric part S and leaves only its own
// rounding: X^{−T} = cof(X)/det X (cross products γ_2 = 1ε, det ≈ 3ε, ÷ 0.5ε: 4.5ε per
// entry), the sum and ½ (0.5ε): ≤ ½·4.5ε + 0.5ε = 2.75ε per entry of S. ‖XᵀX − I‖_F ≤ 2‖S‖_F
// ≤ 2·3·2.75ε = 16.5ε; det X − 1 ≈ tr S ≤ 3·2.75ε = 8.25ε.
inline constexpr double nearest_rotation_orthogonality = 16.5;
inline constexpr double nearest_rotation_determinant = 8.3;
// Against the oracle's polar factor: a rounding error ΔX of an iterate moves the polar factor
// by ≤ 2‖ΔX‖_F/(σ_min + σ_mid) of that iterate (Higham, "Functions of Matrices", 2008, Thm
// 8.9); only rounding that rotates counts — the factors γ, 1/γ and 1/det are common to all
// entries and scale X — so per step the cross products (1ε) and the sum (0.5ε): ≤ 1.5ε per
// entry, ‖·‖_F ≤ 4.5ε relative to ‖X‖_F/√3, through the conditioning 2(‖X‖_F/√3)/(σ_min +
// σ_mid) ≤ that of M (the law's factor, ≥ 1; the scaling only improves it); ≤ 7 steps from
// ‖E‖_F ≤ 3/8 (the scaled iteration reaches the 1/100 step in ≤ 3 and then converges
// quadratically); the max-entry error is ≤ ‖·‖_F: 7·4.5ε = 31.5ε · conditioning.
inline constexpr double nearest_rotation = 31.5;
// gram_schmidt: each column r/|r| with |r| (2.5ε relative, as norm) and the division (0.5ε):
// |e|² − 1 ≤ 6ε; after the second pass ("twice is enough") e_i·e_j is the last pass's
// rounding, the dot (γ_3 = 1.5ε) and the subtraction (1ε): ≤ 2.5ε, +0.5ε for the pass
// against the other column: 3ε. ‖GᵀG − I‖_F ≤ √(3·6² + 6·3²) = 12.7ε; det G − 1 ≈ tr(GᵀG − I)/2
// ≤ 9ε.
inline constexpr double gram_schmidt_orthogonality = 12.8;
inline constexpr double gram_schmidt_determinant = 9.05;
// Column 0, c0/|c0|: 3ε per component (norm 2.5ε, ÷ 0.5ε).
inline constexpr double gram_schmidt_column0 = 3.05;
// Column k against the exact Gram–Schmidt column: the rejection r_k is orthogonal to the
// computed previous columns, whose errors tilt it by |Δe|₂·|c_k|/|r_k|, and carries the
// first pass's rounding (the dot γ_3 = 1.5ε|c_k|, the subtraction 1ε|c_k|) through the same
// ratio κ_k = |c_k|/|r_k|; then the normalization (3ε). Column 1: |Δe0|₂ ≤ √3·3ε = 5.2ε:
// 3 + (5.2 + 2.5)κ_1 = 3 + 7.7κ_1. Column 2: |Δe0|₂ + |Δe1|₂ ≤ 5.2 + √3(3 + 7.7κ_1):
// 3 + (7.7 + √3(3 + 7.7κ_1))κ_2 (the properties compute κ_k in the oracle).
inline constexpr double gram_schmidt_rejection = 7.7;
// lerp_euler, each angle against (1 − t)a0 + t·a1 (t = k/1024, so 1 − t is exact): the two
// products (0.5ε relative each) and the sum (0.5ε of the result): ≤ 1ε of |(1 − t)a0| + |t a1|.
inline constexpr double lerp_euler = 1.01;
}  // namespace rot_props::tol

namespace rot_props::tol {
// ---- rotations from vectors, means, curves (align.hpp, mean.hpp, spline.hpp) -------------------
// rotation_between(a, b) against unit(|a||b| + a·b, a × b) of the exact inputs, per component.
// The scaling by powers of two is exact. |a|, |b| relative 2.55ε each (tol::norm), their
// product 5.6ε; a·b absolute γ_3|a||b| = 1.5ε|a||b|; a × b each component 1.5ε (Kahan's
// algorithm: 2u where it cancels, 3u elsewhere, align.hpp cross_component).
// a·b ≥ 0: w = |a||b| + a·b ≥ |a||b|, relative ≤ 5.6 + 1.5 + 0.5 = 7.6ε. a·b < 0:
// w = |v|²/(|a||b| − a·b): |v|² relative 2·1.5ε + 0.5ε (squares) + γ_2 = 4.5ε, the
// denominator ≥ |a||b| relative 5.6 + 1.5 + 0.5 = 7.6ε, the quotient 0.5ε: 12.6ε. A vector
// whose components carry relative errors ≤ δ has its direction off by ≤ δ (the chord between
// the unit vectors is ≤ the angle ≤ δ), then normalize's 2.55ε: ≤ 12.6 + 2.55 = 15.2ε.
inline constexpr double rotation_between = 15.2;
// Exactly antiparallel: the returned half turn's axis n = a × e_k/|a × e_k| (a scaled
// exactly): the cross product has one exact zero and two negations, the norm 2.55ε and the
// division 0.5ε; n·â is then ≤ 3.05ε·|â|·√3 and its rotation of â differs from −â by
// ≤ 2|n·â| + 2|Δn| ≤ 2·5.3 + 2·3.05 = 16.7ε (per component of the unit vectors).
inline constexpr double antiparallel_axis = 5.3;
inline constexpr double antiparallel_image = 16.7;

// The Jacobi solver (symmetric_eigen.hpp): one plane rotation applied to A in floating point
// is an exact orthogonal similarity of A + F with ‖F‖_F ≤ 4ε‖A‖_F (t, c, s, τ to 3u between
// them, the updates a − s(b + τa) with 3 roundings each relative to the entries, and the
// non-orthogonality c² + s² − 1 ≤ 3u of the computed pair); the accumulated V inherits the
// same. At most 6 rotations per sweep of a 4×4 matrix: backward error ≤ 24ε·sweeps·‖A‖_F.
inline constexpr double jacobi_per_sweep = 24.0;
// An eigenvector whose eigenvalue is separated from the rest by g moves by ≤ ‖E‖₂/g under a
// perturbation E (Davis–Kahan sin θ); the unit vector's components move by ≤ sin θ (2-norm).

// align_vectors against the known rotation R of noiseless data aᵢ = R bᵢ rounded to S,
// W = Σ wᵢ|aᵢ||bᵢ|, N pairs. K is linear in B = Σ wᵢaᵢbᵢᵀ and each pair's share Kᵢ = −L(aᵢ)R(bᵢ)
// (L, R the matrices of left and right multiplication) has ‖Kᵢ‖_F = 2|aᵢ||bᵢ| (L(âᵢ) is
// orthogonal, ‖R(b)‖_F = 2|b|), so an error of size δ|aᵢ||bᵢ| in a rank-one share costs 2δ.
// The rounding of aᵢ (u|aᵢ| in 2-norm): ‖ΔK‖_F ≤ 2u·W = 1εW. Forming B: each product (wᵢaᵣ)b_c
// 2u, the N-term sums γ_{N−1}: ≤ (N + 1)u·W in ‖·‖_F, ×2 through K: (N + 1)εW; K's own sums of
// ≤ 3 entries of B: 2u of ‖K‖_F ≤ 2W: 2εW. Jacobi: 24ε·sweeps·‖K‖_F ≤ 48ε·sweeps·W. The
// eigenvector then moves by ≤ (all that)/g, g the gap of K's top eigenvalue (for noiseless
// data 2(μ₂ + μ₃), μ the eigenvalues of Σ wᵢbᵢbᵢᵀ, computed in the oracle), plus normalize's
// 2.55ε (the formula below rounds N + 3 up to N + 6):
//   ((1 + N + 5 + 48·sweeps)·W/g + 2.55)ε.
inline double align_vectors(int pairs, int sweeps, double w_over_gap) {
  return (1.0 + pairs + 5.0 + 2 * jacobi_per_sweep * sweeps) * w_over_gap + 2.55;
}
// The cost Σ wᵢ|aᵢ − R bᵢ|² returned for noiseless data, relative to W: Σ wᵢ(|aᵢ|² + |bᵢ|²)
// (the squares γ_3 and the N-term sum γ_N relative to 2W: ≤ (N + 3)εW), minus 2λ (λ within
// the Jacobi backward error 48ε·sweeps·W, doubled: 96ε·sweeps·W, and its rounding 1εW); the
// true cost of the rounded data is ≤ Σ wᵢ(u|aᵢ|)² ≪ εW. With 6εW of room for K's formation
// error entering λ (‖ΔK‖₂ ≤ (N + 3)εW from above, through 2λ: that is in the N term twice):
//   (N + 10 + 96·sweeps)εW.
inline double align_cost(int pairs, int sweeps) { return pairs + 10.0 + 4 * jacobi_per_sweep * sweeps; }

// chordal_mean against the oracle's top eigenvector of M = Σ wᵢq̂ᵢq̂ᵢᵀ (q̂ᵢ exact unit), Σw = W.
// normalize(qᵢ) ≤ 2.55ε per component, 5.1ε in 2-norm, moves q̂q̂ᵀ by ≤ 10.2ε in ‖·‖_F; the
// products (wᵢc_r)c_k 2u and the N-term sums γ_{N−1}: (N + 1)u·W; Jacobi 24ε·sweeps·‖M‖_F,
// ‖M‖_F ≤ W. Through the gap g (bounded below in the oracle by 2λ₁ − tr M: λ₂ ≤ tr M − λ₁),
// plus the final normalize 2.55ε:
//   ((10.2 + (N + 1)/2 + 24·sweeps)·W/g + 2.55)ε.
// An input set rotated on the left by g in S (g·qᵢ rounded: 2ε per component, 4ε in 2-norm)
// adds 8ε·W/g.
inline double chordal_mean(int n, int sweeps, double w_over_gap) {
  return (10.2 + (n + 1) / 2.0 + jacobi_per_sweep * sweeps) * w_over_gap + 2.55;
}
inline constexpr double mean_left_product = 8.0;
// The chordal cost of the result against that of every input, Σ wᵢ(1 − (qᵢ·m)²) in the
// oracle: it exceeds the optimum by ≤ λ₁·|Δm|², second order; allowed 1ε·W (the cost of an
// input can equal the optimum's, e.g. for identical inputs).
inline constexpr double chordal_cost = 1.0;
// geodesic_mean: the first-order condition |Σ wᵢ log(m⁻¹qᵢ)|/W (rotation vectors, oracle) at
// the returned m, relative to 1 + the largest input angle from m (Θ). The computed step δ
// carries the rounding e of the logs: the product m*qᵢ (γ_4 = 2ε per component, 4ε in 2-norm)
// through log (rotation vector: ×2, and φ/sin φ ≤ 1.1 for φ ≤ 1/2): 8.8ε, the log's own
// rounding (atan2, norm, ÷: 4.5ε relative to the angle ≤ Θ, ×2): 9εΘ, the weighted sum
// γ_N·Θ: (N/2)εΘ — |e| ≤ (8.8 + (9 + N/2)Θ)ε. The iteration stops at |δ| ≤ 256ε not halving,
// or ≤ ε: there the residual gradient is ≤ 2|e| (the step is noise-dominated, at most as
// large again as the rounding, and the contraction of the step for clustered data ≤ 1/2),
// or ≤ ε + |e|; the last step's own rounding (exp, product, normalize: ≤ 7ε in angle,
// ×2 as a rotation vector) adds 14ε. Total ≤ (2·8.8 + 14 + (18 + N)Θ)ε ≤ (32 + N)(1 + Θ)ε.
inline double geodesic_gradient(int n) { return 32.0 + n; }

// squad's control points sᵢ = qᵢ exp(−(Lᵢ₊ + Lᵢ₋)/4), keys ≤ 1 rad apart (half-angles ≤ 1/2):
// each L = log(qᵢ* qᵢ±₁): the product 4ε in 2-norm, through log (φ/sin φ ≤ 1.05) 4.2ε, the
// log's own rounding ≤ 4.5ε·φ ≤ 2.3ε: 6.5ε; the sum/4: 3.25ε + 0.5ε; exp ≤ 2ε; the product
// with qᵢ 4ε (2-norm); normalize 5.1ε (2-norm): ≤ 14.9ε in 2-norm.
inline constexpr double squad_control = 14.9;
// The velocity jump of squad at a key, in the oracle on the rounded keys and control points:
// from the right ω = 2(Lᵢ₊ + 2 log(qᵢ*sᵢ)), from the left ω = 2(−Lᵢ₋ − 2 log(qᵢ*sᵢ)) (Dam et
// al. 1998 §6.2), equal for the exact sᵢ. An error Δ of sᵢ (2-norm) moves log(qᵢ*sᵢ) by ≤ Δ
// (near the identity), each side's ω by 4Δ, the jump by 8Δ ≤ 8·14.9 = 120ε (rad per unit
// parameter).
inline constexpr double squad_velocity_jump = 8 * squad_control;
// squad of two keys or of keys on one geodesic at equal steps against the oracle's slerp
// along it: the inner slerps 20ε each (tol::slerp), the control points within 14.9ε of the
// keys (they equal them exactly in exact arithmetic) — the outer slerp between two points
// ≤ 20 + 14.9ε apart moves its result by no more than that — and its own 20ε; the keys are
// the geodesic points rounded (0.5ε per component, ≤ 1ε in 2-norm, ×1 through slerp):
// 20 + 14.9 + 20 + 1 + 20 = 76ε.
inline constexpr double squad_is_slerp = 76.0;

// The cubic spline, segment of length h from angle vector θ (|θ| ≤ 2) with end rates ωa, ωb,
// v = J(θ)⁻¹ωb (|v| ≤ 1.1|ωb|): each coefficient a = (−2θ + h(ωa + v))/h³, b = (3θ −
// h(2ωa + v))/h² is formed with ≤ 6u = 3ε relative to M_a = (2|θ| + h|ωa| + h|v|)/h³, resp.
// M_b = (3|θ| + 2h|ωa| + h|v|)/h² (the numerator's 3 roundings, h³ 2, the quotient 1); c = ωa
// exactly. θ itself: log of the product qᵢ*qᵢ₊₁ (4ε 2-norm, ×1.1, ×2) and its own rounding
// (4.5ε relative, ×2): ≤ 8.8 + 9|θ| ≤ 27ε in angle for |θ| ≤ 2.
// C⁰: the end of the segment q exp(p(h)/2) against the next key: |Δp(h)| ≤ h³ΔA + h²ΔB =
// 3ε(5|θ| + 3h|ωa| + 2h|v|), with θ's error, halved (quaternion of the rotation vector):
//   ≤ (7.5|θ| + 4.5h|ωa| + 3.3h|ωb| + 13.5)ε.
inline double spline_key(double theta, double h_wa, double h_wb) { return 7.5 * theta + 4.5 * h_wa + 3.3 * h_wb + 13.5; }
// C¹: ω from the left J(p(h))ṗ(h) against ωb: ṗ(h) = 3ah² + 2bh + c carries 3h²·3εM_a + 2h·3εM_b
// = ε(36|θ|/h + 21|ωa| + 15|v|); v itself (J⁻¹ applied in S: cross products γ_2, k to a few u,
// sums: ≤ 5ε|ωb| for |θ| ≤ 2); ‖J‖ ≤ 1; J(p(h)) vs J(θ) moves it by ½|Δp||v|, second order:
//   ≤ (36|θ|/h + 21|ωa| + 22|ωb|)ε.
inline double spline_c1(double theta_over_h, double wa, double wb) { return 36 * theta_over_h + 21 * wa + 22 * wb + 1; }
// C²: α from the left J p̈(h) + N against 2b of the next segment (equal for the exact
// solution: the spline's equations are this equality). p̈(h) = 6ah + 2b: 18hεM_a + 6εM_b =
// ε(54|θ| + 30h|ωa| + 24h|v|)/h²; v's error through 4v/h: 20ε|ωb|/h; on the right 2b's 6εM_b =
// ε(18|θ'| + 12h'|ωb| + 7h'|ωc|)/h'² and its v: 10ε|ωc|/h'; the solve's rounding (the rhs
// 6θ/h² terms and N, 3 roundings: 9ε of each; the block elimination's backward error a few ε
// of |M||ω| ≤ 12W(1/h + 1/h'), W = max|ω|: ≤ 48εW(1/h + 1/h')); the stop at a change ≤ 256εW
// moves the residual by N's Lipschitz constant ≤ |θ||v|/3 per unit ω: 94ε|θ|W²; the FD and N
// at the perturbed ṗ: second order. With Θ₂ = |θ|/h² + |θ'|/h'², W₁ = W(1/h + 1/h'):
//   ≤ (63Θ₂ + 130W₁ + 94|θ|W² + 9|N|)ε.
inline double spline_c2(double theta_h2, double w_h, double theta_w2, double n_term) {
  return 63 * theta_h2 + 130 * w_h + 94 * theta_w2 + 9 * n_term + 1;
}
// The library's evaluation at an inner point against the oracle's evaluation of the same
// coefficients: p(τ) by Horner (3 products and 2 sums per component relative to the sum of
// the terms' sizes: 2.5ε·(|a|τ³ + |b|τ² + |c|τ)), halved, exp (2ε), the product with the key
// (2ε per component) and normalize (2.55ε): ≤ (1.25P + 6.6)ε, P = |a|τ³ + |b|τ² + |c|τ.
inline double spline_evaluate(double p_size) { return 1.25 * p_size + 6.6; }
// The spline of two keys, or of keys on one geodesic at angle steps proportional to the time
// steps (θᵢ/hᵢ = ω for all i), against the oracle's slerp: in exact arithmetic every rate is ω
// and a = b = 0. The keys are the geodesic's points rounded (0.5ε per component), so each θᵢ
// is off by ≤ 27ε (θ's error above, in angle); the solve reproduces ω to its rounding and stop
// (≤ 256ε·|ω| relative, at most 48ε|ω| for the block elimination in practice); then on each
// segment a, b are ≤ 3εM + (those differences)/h², and p(τ) deviates from the geodesic's
// rotation vector by ≤ 3ε(5|θ| + 5h|ω|) + 2·27ε + 2·48ε|θ| = (54 + 126|θ|)ε with h|ω| = |θ|.
// Halved in the quaternion, plus evaluate's 6.6ε and the keys' 1ε (the oracle starts at the
// rounded first key): ≤ (35 + 63Θ)ε, Θ the largest segment angle. (Measured: ≤ 1.5ε.)
inline double spline_is_slerp(double theta) { return 35 + 63 * theta; }
}  // namespace rot_props::tol

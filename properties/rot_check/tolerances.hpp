// The tolerances of the adapter laws (laws.hpp), in units of the scalar's ε. Every bound is
// one of the suite's own (../support/tolerances.hpp, where the derivations and the notation
// γ_n are) or a sum of them, derived here; none is widened for a peer. The bounds are those
// a straightforward, backward-stable implementation of each operation meets in IEEE
// arithmetic (the textbook formulas Eigen and glm use: Giesen's rotate, the 1 − 2(y² + z²)
// matrix, Shepperd's matrix → quaternion); an implementation that exceeds one is less
// accurate than it could be, and the failing case says by how much.
//
// δ below is the measured unit defect |q|² − 1 of an input (computed in the oracle): a
// type that assumes unit input may turn it into an error of size ~|δ|, which is not its
// fault; the laws add k·|δ| with k derived here.
#pragma once

#include "../support/tolerances.hpp"

namespace rot::check::tol {

using namespace rot_props::tol;

// compose(a, b) against the oracle's |a||b|-scaled Hamilton product: rot_props::tol::product
// (2ε per component). Its Euclidean norm: ‖Δ‖₂ ≤ √4·2ε = 4ε (the unit-norm law).
inline constexpr double product_norm2 = 4.02;
// rotate(compose(a, b), v) against R(a) R(b) v, relative to |v|: the product's ‖Δ‖₂ ≤ 4ε
// moves q v q* by ≤ 2·4ε (∂(q v q*)/∂q has norm ≤ 2|q||v|), then the rotation itself
// (rotate_fast, 9ε, the larger of the two textbook algorithms); the product's unit defect is
// added as unit_defect_fast·|δ|.
inline constexpr double homomorphism = 8.0 + rot_props::tol::rotate_fast;
// A to_matrix that assumes |q| = 1 (1 − 2(y² + z²), 2(xy − wz), ...) computes R(q/|q|)
// scaled on its 2(...) parts by |q|² = 1 + δ: an extra error ≤ 2(y² + z²)|δ| ≤ 2|δ| per entry.
inline constexpr double unit_defect_matrix = 2.0;
// from_matrix(to_matrix(q)): Shepperd's bound (quaternion_round_trip, 6.6ε) from entries
// with rot's 4.5ε; entries that carry the extra 2|δ| above move the pivot 1 ± R00 ± R11 ± R22
// by ≤ 6|δ| (|q_k| by 6|δ|/4) and the other components (R_ij ± R_ji)/(4|q_k|) by ≤ 2|δ|:
// add 3|δ| in all.
inline constexpr double unit_defect_round_trip = 3.0;
// Euler extraction, backward error: to_euler(q) turned back into a rotation by the oracle
// (exactly, so none of the forward map's rounding counts) against R(q): the suite's
// euler_backward (16ε) plus the trig budget of each angle (../support/tolerances.hpp trig<S>).
// An extraction through asin of the middle angle's sine loses √ε near gimbal lock (the
// derivative of asin is unbounded at ±1): that is what this law is there to show.
inline constexpr double euler_backward_total = rot_props::tol::euler_backward;


// ---- optional capabilities ---------------------------------------------------------------
// from_matrix of the correctly rounded oracle matrix of a rotation by π − 2^-k or exactly π
// (the half-turn law), against ±q of the exact rotation: Shepperd's bound
// (quaternion_round_trip, 6.6ε), derived for entries carrying to_matrix's 4.5ε; the rounded
// oracle matrix's entries carry ≤ 0.5ε, so the bound holds a fortiori. A trace-based
// conversion (w = √(1 + tr R)/2, V = skew/(4w)) has w = √(2^-2k·...)/2 from a sum that
// cancels to ~ε near the half turn: it loses all digits of w and divides the skew part's
// rounding by it — the regime the law exists for.
inline constexpr double half_turn_matrix = rot_props::tol::quaternion_round_trip;

// angle(q) against 2 atan2(|V|, |w|) (absolute, the result folded to [0, π] in the oracle
// for a type that declares [0, 2π]): |V| has 2.5ε relative error (norm), which moves
// atan2(|V|, |w|) by ≤ 2.5ε·|V||w|/(|V|² + w²) ≤ 1.25ε; the atan2 itself 1ε relative of a
// value ≤ π/2: ≤ 1.57ε; ×2 (exact): 2·(1.25 + 1.57) = 5.64ε → 5.7ε. The formula is
// invariant under |q| ≠ 1, so no unit-defect term. 2 acos(w) loses √ε where w → ±1 (the
// derivative of acos is unbounded there): tiny angles fail, by design of the law.
inline constexpr double angle = 5.7;
// to_axis_angle(q) = (θ, n), backward: the oracle's (cos(θ/2), sin(θ/2) n) — n as returned,
// not normalized, so an axis off unit length counts — against ±q/|q|, per component: the
// angle's 5.7ε absolute halves to 2.85ε in cos(θ/2) and sin(θ/2); the axis V/|V| carries
// axis_angle_axis (3.05ε per component, norm and division) times sin(θ/2) ≤ 1: 5.9ε.
inline constexpr double axis_angle_backward = 5.9;
// from_axis_angle(n, θ) against (cos(θ/2), sin(θ/2) N), N = n/|n| exactly (n is the
// support's rounded unit axis): a type that normalizes n again makes normalize's 2.55ε per
// component; one that uses n as given is off by |n| − 1 (measured in the oracle, added by
// the law); θ/2 (exact), cos and sin (the trig budget of θ/2, added by the law), the product
// with n (0.5ε, from_axis_angle): 2.55 + 0.55.
inline constexpr double axis_angle_construction = rot_props::tol::normalize + rot_props::tol::from_axis_angle;
// angular_distance(a, b) against the oracle's angle of a⁻¹b (absolute): a*·b per component
// within 2ε (product), so ‖ΔV‖₂ ≤ √3·2ε and |V| within 3.46ε + 2.5ε|V| ≤ 5.96ε, w within
// 2ε; atan2(|V|, |w|) moves by ≤ √(5.96² + 2²)ε = 6.29ε (its gradient has norm
// 1/√(|V|² + w²) ≈ 1), its own rounding ≤ 1.57ε (1ε relative of ≤ π/2); ×2: 15.72ε → 15.8ε.
// Scale-invariant again (no unit-defect term). 2 acos(|a·b|) loses √ε for close rotations.
inline constexpr double angular_distance_absolute = 15.8;
// nlerp(a, b, t) against unit((1 − t) A + t B') of the given (promoted) endpoints, B' = ±B as
// the type declares, up to sign, per component: the blend's rounding ‖Δ‖₂ ≤ 2ε (as
// rot_props::tol::nlerp) turned into a direction error ≤ 2ε/m by the normalization, m the
// blend's norm (computed by the law in the oracle: ≥ cos(π/4) on the shorter arc, anything on
// the longer), and normalize's own 2.55ε. The law's bound: nlerp_blend/m + nlerp_normalize.
inline constexpr double nlerp_blend = 2.0;
inline constexpr double nlerp_normalize = rot_props::tol::normalize;
// normalize(q) against q/|q| per component, for |q| ∈ [2^-20, 2^24] (small integers times
// 2^e, |e| ≤ 20: no square overflows or underflows in float): rot_props::tol::normalize, 2.55ε.
inline constexpr double normalize = rot_props::tol::normalize;
// to_rotation_vector(q) against θ V/|V| (w ≥ 0, |θ| ≤ π; either sign at w = 0) relative to θ:
// rot_props::tol::rotation_vector (the angle's 3.5ε relative, ÷|V| 3ε, ·V 0.5ε: 7.55ε).
inline constexpr double rotation_vector = rot_props::tol::rotation_vector;
// from_rotation_vector(v) against exp(v/2) = (cos(θ/2), sin(θ/2) v/θ), θ = |v| exactly, up to
// sign. θ computed with 2.5ε relative error (norm). The vector part relative to |sin(θ/2)|:
// sin(θ/2)/θ (sin faithful 1ε, ÷ 0.5ε) and θ's 2.5ε (through the quotient: ≤ 2.5ε·|d log sinc|
// ≤ 2.5ε), ·v (0.5ε): 4.5ε → rotation_vector_vpart·|sin(θ/2)|; and, where sin(θ/2) is small
// because θ/2 is near π, θ's absolute error 2.5ε·θ halved through cos: + 1.25ε·θ·|cos(θ/2)|.
// w = cos(θ/2): θ's error through sin: 1.25ε·θ·|sin(θ/2)|, plus the trig budget of θ/2.
inline constexpr double rotation_vector_vpart = 4.55;
inline constexpr double rotation_vector_half_angle = 1.25;

}  // namespace rot::check::tol

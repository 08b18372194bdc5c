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

}  // namespace rot::check::tol

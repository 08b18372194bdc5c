// rot — a reference library for 3D rotations.
//
// Conventions, stated once for the whole library (every other header refers here):
//
//  * Quaternions are scalar-first: Quaternion{w, x, y, z} is w + x i + y j + z k, the
//    lecture's a + b i + c j + d k. The product is Hamilton's: i² = j² = k² = ijk = −1,
//    ij = k, jk = i, ki = j (C10, C11).
//  * Rotations are active: they move vectors, the frame stays put. A unit quaternion q
//    rotates v by the sandwich q (0, v) q* (C16); q and −q are the same rotation.
//    q = (cos Φ, sin Φ N) rotates by the angle 2Φ about N, counter-clockwise when N
//    points at the viewer (right-hand rule).
//  * Frames are right-handed. Rotation matrices act on column vectors, v' = R v, and are
//    stored row-major: m[row][col].
//  * Composition: compose(a, b) applies b first, then a — the product a·b for
//    quaternions and matrices alike (C17: applying Q1 then Q2 is Q2·Q1). Names that carry
//    frames read as compositions: R_world_body = compose(R_world_arm, R_arm_body).
//  * Euler angles (euler.hpp): a sequence is three axis letters. Upper case (e.g. "ZXZ")
//    is intrinsic — each rotation about the axis of the frame moved by the previous ones;
//    lower case ("zxz") is extrinsic — every rotation about the fixed axes. The intrinsic
//    sequence ABC with angles (a, b, c) is the rotation R_A(a) R_B(b) R_C(c); the extrinsic
//    sequence abc with angles (a, b, c) is R_C(c) R_B(b) R_A(a) (first angle applied first).
//    The lecture's precession ψ, nutation θ, spin φ is intrinsic ZXZ (C1).
//    Ranges: first and third angles in (−π, π]; middle angle in [0, π] for proper Euler
//    sequences (first axis = third axis) and [−π/2, π/2] for Tait–Bryan sequences.
//  * Angles are in radians.
//
// Scalars: every type is generic over a Scalar (scalar.hpp) so that the same code runs in
// float, double, long double, Boost.Multiprecision types and the counting scalar
// Counted<S>. Math is called unqualified after `using std::sqrt;` so that ADL finds the
// overloads of multiprecision types; every threshold derives from
// std::numeric_limits<S>::epsilon().
#pragma once

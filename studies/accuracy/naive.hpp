// The naive algorithms that the library's accurate ones replace, kept here — never in
// src/rot — so that the accuracy study can show, side by side, why each accurate algorithm
// was chosen. Each is the textbook formula, written as it is usually written; where the
// textbook form would return NaN for a rounding just past its domain (acos of 1 + u) it is
// clamped, as practical code does, so that its error is measurable rather than NaN.
// Conventions: src/rot/conventions.hpp (Hamilton product, active rotations, intrinsic Euler
// ABC = R_A(a) R_B(b) R_C(c)).
#pragma once

#include <cmath>

#include "rot/axis_angle.hpp"
#include "rot/euler.hpp"
#include "rot/matrix.hpp"
#include "rot/quaternion.hpp"
#include "rot/scalar.hpp"
#include "rot/vec3.hpp"

namespace rot_study::naive {

template <class S>
S clamp_unit(const S& x) {
  if (x > S(1)) return S(1);
  if (x < S(-1)) return S(-1);
  return x;
}

// Geodesic distance as 2·acos(|q0·q1|): cannot resolve angles below √(2u) (acos near 1),
// and for non-unit inputs its exact value is off by ~δ/sin θ.
template <class S>
S angular_distance_acos(const rot::Quaternion<S>& q0, const rot::Quaternion<S>& q1) {
  using std::abs;
  using std::acos;
  return S(S(2) * S(acos(clamp_unit(S(abs(dot(q0, q1)))))));
}

// Rotation angle as 2·acos(|w|).
template <class S>
S rotation_angle_acos(const rot::Quaternion<S>& q) {
  using std::abs;
  using std::acos;
  return S(S(2) * S(acos(clamp_unit(S(abs(q.w))))));
}

// Rotation angle of a matrix as acos((tr R − 1)/2): loses half the digits near 0 and π.
template <class S>
S rotation_angle_trace(const rot::Mat3<S>& r) {
  using std::acos;
  return S(acos(clamp_unit(S(S(trace(r) - S(1)) / S(2)))));
}

// Distance between matrices as acos((tr(R0ᵀ R1) − 1)/2).
template <class S>
S angular_distance_trace(const rot::Mat3<S>& r0, const rot::Mat3<S>& r1) {
  return rotation_angle_trace(rot::Mat3<S>(transpose(r0) * r1));
}

// Matrix → quaternion by the plain trace formula w = √(1 + tr R)/2, V = axial(R)/(4w): no
// pivoting, so all digits are lost as w → 0 (the half turn), and w = 0 divides by zero.
template <class S>
rot::Quaternion<S> to_quaternion_trace(const rot::Mat3<S>& r) {
  using std::sqrt;
  S t = S(S(1) + trace(r));
  if (t < S(0)) t = S(0);  // rounding below the domain; the textbook formula would be NaN
  const S w = S(sqrt(t) / S(2));
  const S k = S(S(1) / S(S(4) * w));
  return {w, S((r.m[2][1] - r.m[1][2]) * k), S((r.m[0][2] - r.m[2][0]) * k),
          S((r.m[1][0] - r.m[0][1]) * k)};
}

// Quaternion → axis-angle with angle = 2·acos(w) (w ≥ 0 after the sign choice) and axis
// V / sin(angle/2).
template <class S>
rot::AxisAngle<S> to_axis_angle_acos(const rot::Quaternion<S>& q_in) {
  using std::acos;
  using std::sin;
  const rot::Quaternion<S> q = q_in.w < S(0) ? rot::Quaternion<S>(-q_in) : q_in;
  const S angle = S(S(2) * S(acos(clamp_unit(q.w))));
  const S s = sin(S(angle / S(2)));
  if (s == S(0)) return {{S(1), S(0), S(0)}, S(0)};
  return {q.vec() / s, angle};
}

// Matrix → axis-angle with angle = acos((tr R − 1)/2) and axis = axial(R)/(2 sin angle):
// the axis is 0/0 at the half turn and inaccurate near it.
template <class S>
rot::AxisAngle<S> to_axis_angle_trace(const rot::Mat3<S>& r) {
  using std::sin;
  const S angle = rotation_angle_trace(r);
  const S s = S(S(2) * S(sin(angle)));
  if (s == S(0)) return {{S(1), S(0), S(0)}, angle};
  const rot::Vec3<S> a{S(r.m[2][1] - r.m[1][2]), S(r.m[0][2] - r.m[2][0]), S(r.m[1][0] - r.m[0][1])};
  return {a / s, angle};
}

// Rodrigues' matrix with 1 − cos θ computed as written (cancellation near θ = 0).
template <class S>
rot::Mat3<S> to_matrix_1mcos(const rot::AxisAngle<S>& aa) {
  using std::cos;
  using std::sin;
  const rot::Vec3<S> n = aa.axis / norm(aa.axis);
  const S st = sin(aa.angle);
  const S omc = S(S(1) - S(cos(aa.angle)));
  const S xx = n.x * n.x, yy = n.y * n.y, zz = n.z * n.z;
  const S xy = n.x * n.y, xz = n.x * n.z, yz = n.y * n.z;
  return {{{S(S(1) - omc * S(yy + zz)), S(omc * xy - st * n.z), S(omc * xz + st * n.y)},
           {S(omc * xy + st * n.z), S(S(1) - omc * S(xx + zz)), S(omc * yz - st * n.x)},
           {S(omc * xz - st * n.y), S(omc * yz + st * n.x), S(S(1) - omc * S(xx + yy))}}};
}

// Rodrigues' vector formula v cos θ + (n × v) sin θ + n (n·v)(1 − cos θ), as written.
template <class S>
rot::Vec3<S> rotate_1mcos(const rot::AxisAngle<S>& aa, const rot::Vec3<S>& v) {
  using std::cos;
  using std::sin;
  const rot::Vec3<S> n = aa.axis / norm(aa.axis);
  const S c = cos(aa.angle);
  const S omc = S(S(1) - c);
  return rot::Vec3<S>(v * c + cross(n, v) * S(sin(aa.angle))) + n * S(dot(n, v) * omc);
}

// Matrix → intrinsic Euler angles by the textbook formulas: the middle angle by asin of one
// entry (Tait–Bryan) or acos of one entry (proper Euler), the other two by atan2 of entries
// that all vanish at gimbal lock — no lock detection. For intrinsic ABC, R = R_A(a) R_B(b)
// R_C(c); with i, j the first two axes and s = ±1 the parity of (i, j, k):
//   Tait–Bryan (k the third axis): b = asin(s R_ik), a = atan2(−s R_jk, R_kk),
//                                   c = atan2(−s R_ij, R_ii);
//   proper (k the remaining axis):  b = acos(R_ii),  a = atan2(R_ji, −s R_ki),
//                                   c = atan2(R_ij, s R_ik).
// Extrinsic sequences are not handled (the study uses the 12 intrinsic ones).
template <class S>
rot::EulerAngles<S> to_euler_asin(const rot::Mat3<S>& r, const rot::EulerSequence& seq) {
  using std::acos;
  using std::asin;
  using std::atan2;
  const int i = seq.axes[0], j = seq.axes[1];
  const bool proper = seq.axes[0] == seq.axes[2];
  const int k = proper ? 3 - i - j : seq.axes[2];
  const S s = (j == (i + 1) % 3) ? S(1) : S(-1);
  rot::EulerAngles<S> e;
  e.seq = seq;
  if (proper) {
    e.b = acos(clamp_unit(r.m[i][i]));
    e.a = atan2(r.m[j][i], S(-s * r.m[k][i]));
    e.c = atan2(r.m[i][j], S(s * r.m[i][k]));
  } else {
    e.b = asin(clamp_unit(S(s * r.m[i][k])));
    e.a = atan2(S(-s * r.m[j][k]), r.m[k][k]);
    e.c = atan2(S(-s * r.m[i][j]), r.m[i][i]);
  }
  return e;
}

}  // namespace rot_study::naive

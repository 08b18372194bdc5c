// Conversions between representations, all in one place (as in Ceres' rotation.h) so that
// no header includes its peers in a cycle. See conventions.hpp for the conventions.
#pragma once

#include <cmath>

#include "matrix.hpp"
#include "quaternion.hpp"
#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

// Quaternion → rotation matrix, for any non-zero q (q need not be unit: dividing by |q|²
// makes the result the rotation of q/|q|, Reynolds, "On quaternion/rotation matrix
// conversions and errors", 2017). The diagonal keeps the full form (w² + x² − y² − z²)/|q|²
// rather than 1 − 2(y² + z²): Reynolds measured it 3–4× more accurate and more conformal.
template <Scalar S>
Mat3<S> to_matrix(const Quaternion<S>& q) {
  const S ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const S n = ww + xx + yy + zz;
  const S s = S(2) / n;
  const S xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const S wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return {{{S((ww + xx - yy - zz) / n), S(s * (xy - wz)), S(s * (xz + wy))},
           {S(s * (xy + wz)), S((ww - xx + yy - zz) / n), S(s * (yz - wx))},
           {S(s * (xz - wy)), S(s * (yz + wx)), S((ww - xx - yy + zz) / n)}}};
}

// Rotation matrix → unit quaternion with w ≥ 0, by Shepperd's largest-pivot method
// (S. W. Shepperd, "Quaternion from rotation matrix", J. Guidance and Control 1(3), 1978):
// of 4w², 4x², 4y², 4z² (each 1 ± the diagonal entries) take the largest, whose square root
// is ≥ 1, and divide only by it. The plain trace formula w = √(1 + tr R)/2 loses every digit
// near the half turn (tr R → −1), where w → 0.
template <Scalar S>
Quaternion<S> to_quaternion(const Mat3<S>& r) {
  using std::sqrt;
  const S m00 = r.m[0][0], m11 = r.m[1][1], m22 = r.m[2][2];
  const S t[4] = {S(S(1) + m00 + m11 + m22), S(S(1) + m00 - m11 - m22), S(S(1) - m00 + m11 - m22),
                  S(S(1) - m00 - m11 + m22)};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (t[i] > t[k]) k = i;
  const S root = sqrt(t[k]);    // 2|q_k|, ≥ 1 for a rotation
  const S half = S(1) / S(2);
  const S inv = half / root;  // 1 / (4|q_k|)
  Quaternion<S> q;
  switch (k) {
    case 0:
      q = {S(half * root), S((r.m[2][1] - r.m[1][2]) * inv), S((r.m[0][2] - r.m[2][0]) * inv),
           S((r.m[1][0] - r.m[0][1]) * inv)};
      break;
    case 1:
      q = {S((r.m[2][1] - r.m[1][2]) * inv), S(half * root), S((r.m[0][1] + r.m[1][0]) * inv),
           S((r.m[0][2] + r.m[2][0]) * inv)};
      break;
    case 2:
      q = {S((r.m[0][2] - r.m[2][0]) * inv), S((r.m[0][1] + r.m[1][0]) * inv), S(half * root),
           S((r.m[1][2] + r.m[2][1]) * inv)};
      break;
    default:
      q = {S((r.m[1][0] - r.m[0][1]) * inv), S((r.m[0][2] + r.m[2][0]) * inv),
           S((r.m[1][2] + r.m[2][1]) * inv), S(half * root)};
      break;
  }
  // Canonical sign: w ≥ 0 (q and −q are the same rotation).
  if (q.w < S(0)) q = -q;
  return q;
}

}  // namespace rot

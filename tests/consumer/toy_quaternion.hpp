// A user's own quaternion type, written without rot, with ONE deliberate bug in the
// variant Quat<true>: compose(a, b) returns b·a instead of a·b when a.w < 0 (the kind of
// slip a sign-canonicalising shortcut makes). Quat<false> is the fixed type.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace toy {

template <bool WithBug>
struct Quat {
  double w, x, y, z;
};

template <bool B>
Quat<B> mul(const Quat<B>& p, const Quat<B>& q) {
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x, p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}
template <bool B>
Quat<B> compose(const Quat<B>& a, const Quat<B>& b) {
  if constexpr (B) {
    if (a.w < 0) return mul(b, a);  // THE BUG
  }
  return mul(a, b);
}
template <bool B>
Quat<B> inverse(const Quat<B>& q) {
  const double n = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return {q.w / n, -q.x / n, -q.y / n, -q.z / n};
}
// Giesen's form: t = 2 u×v, v' = v + w t + u×t.
template <bool B>
std::array<double, 3> rotate(const Quat<B>& q, const std::array<double, 3>& v) {
  const double tx = 2 * (q.y * v[2] - q.z * v[1]), ty = 2 * (q.z * v[0] - q.x * v[2]), tz = 2 * (q.x * v[1] - q.y * v[0]);
  return {v[0] + q.w * tx + (q.y * tz - q.z * ty), v[1] + q.w * ty + (q.z * tx - q.x * tz), v[2] + q.w * tz + (q.x * ty - q.y * tx)};
}
template <bool B>
std::array<std::array<double, 3>, 3> to_matrix(const Quat<B>& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}
// Shepperd (1978): pivot on the largest of 4w², 4x², 4y², 4z².
template <bool B>
Quat<B> from_matrix(const std::array<std::array<double, 3>, 3>& m) {
  const double t[4] = {1 + m[0][0] + m[1][1] + m[2][2], 1 + m[0][0] - m[1][1] - m[2][2], 1 - m[0][0] + m[1][1] - m[2][2],
                       1 - m[0][0] - m[1][1] + m[2][2]};
  const int k = static_cast<int>(std::max_element(t, t + 4) - t);
  const double r = std::sqrt(t[k]) / 2, f = 1 / (4 * r);
  if (k == 0) return {r, (m[2][1] - m[1][2]) * f, (m[0][2] - m[2][0]) * f, (m[1][0] - m[0][1]) * f};
  if (k == 1) return {(m[2][1] - m[1][2]) * f, r, (m[0][1] + m[1][0]) * f, (m[0][2] + m[2][0]) * f};
  if (k == 2) return {(m[0][2] - m[2][0]) * f, (m[0][1] + m[1][0]) * f, r, (m[1][2] + m[2][1]) * f};
  return {(m[1][0] - m[0][1]) * f, (m[0][2] + m[2][0]) * f, (m[1][2] + m[2][1]) * f, r};
}
// Shortest-path SLERP with the angle by atan2 (accurate for tiny and large angles alike).
template <bool B>
Quat<B> slerp(const Quat<B>& a, Quat<B> b, double t) {
  if (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0) b = {-b.w, -b.x, -b.y, -b.z};
  const double d = std::sqrt((a.w - b.w) * (a.w - b.w) + (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
  const double s = std::sqrt((a.w + b.w) * (a.w + b.w) + (a.x + b.x) * (a.x + b.x) + (a.y + b.y) * (a.y + b.y) + (a.z + b.z) * (a.z + b.z));
  const double omega = 2 * std::atan2(d, s);
  if (omega == 0) return a;
  const double sa = std::sin((1 - t) * omega) / std::sin(omega), sb = std::sin(t * omega) / std::sin(omega);
  return {sa * a.w + sb * b.w, sa * a.x + sb * b.x, sa * a.y + sb * b.y, sa * a.z + sb * b.z};
}

}  // namespace toy

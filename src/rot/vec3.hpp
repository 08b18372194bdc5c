// Vec3<S>: a 3-vector, plain aggregate. See conventions.hpp for the library's conventions.
#pragma once

#include <cmath>

#include "scalar.hpp"

namespace rot {

template <Scalar S>
struct Vec3 {
  S x{}, y{}, z{};

  friend bool operator==(const Vec3&, const Vec3&) = default;
};

template <Scalar S> inline Vec3<S> operator+(const Vec3<S>& a, const Vec3<S>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <Scalar S> inline Vec3<S> operator-(const Vec3<S>& a, const Vec3<S>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <Scalar S> inline Vec3<S> operator-(const Vec3<S>& a) { return {-a.x, -a.y, -a.z}; }
template <Scalar S> inline Vec3<S> operator*(const S& s, const Vec3<S>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <Scalar S> inline Vec3<S> operator*(const Vec3<S>& a, const S& s) { return {a.x * s, a.y * s, a.z * s}; }
template <Scalar S> inline Vec3<S> operator/(const Vec3<S>& a, const S& s) { return {a.x / s, a.y / s, a.z / s}; }

template <Scalar S>
inline S dot(const Vec3<S>& a, const Vec3<S>& b) {
  return S(a.x * b.x + a.y * b.y + a.z * b.z);
}

template <Scalar S>
inline Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Cross product with every component accurate to 2u relative, even for nearly parallel
// vectors (each component is a 2×2 determinant computed by Kahan's FMA algorithm,
// scalar.hpp). Used where the cancellation matters: distances between close rotations.
template <Scalar S>
inline Vec3<S> accurate_cross(const Vec3<S>& a, const Vec3<S>& b) {
  return {diff_of_products(a.y, b.z, a.z, b.y), diff_of_products(a.z, b.x, a.x, b.z),
          diff_of_products(a.x, b.y, a.y, b.x)};
}

template <Scalar S>
inline S squared_norm(const Vec3<S>& a) {
  return dot(a, a);
}

// Euclidean norm, scaled by the largest component so that it neither overflows nor
// underflows for any finite input (a plain sqrt(x²+y²+z²) overflows above ~1e154 in double).
template <Scalar S>
inline S norm(const Vec3<S>& a) {
  using std::abs;
  using std::sqrt;
  S m = abs(a.x);
  if (abs(a.y) > m) m = abs(a.y);
  if (abs(a.z) > m) m = abs(a.z);
  if (m == S(0) || !is_finite(m)) return m;
  const Vec3<S> s = a / m;
  return S(m * S(sqrt(squared_norm(s))));
}

namespace detail {
// The largest of |x|, |y|, |z|.
template <Scalar S>
inline S max_abs(const Vec3<S>& v) {
  using std::abs;
  S m = abs(v.x);
  if (abs(v.y) > m) m = abs(v.y);
  if (abs(v.z) > m) m = abs(v.z);
  return m;
}
}  // namespace detail

}  // namespace rot

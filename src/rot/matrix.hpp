// Mat3<S>: a 3×3 matrix, row-major, acting on column vectors (v' = R v). A rotation matrix
// is a Mat3 that is orthonormal with determinant +1; RotationMatrix<S> names that use.
// See conventions.hpp for the library's conventions.
#pragma once

#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

template <Scalar S>
struct Mat3 {
  S m[3][3] = {{S(1), S(0), S(0)}, {S(0), S(1), S(0)}, {S(0), S(0), S(1)}};

  static Mat3 identity() { return Mat3{}; }
  static Mat3 zero() { return {{{S(0), S(0), S(0)}, {S(0), S(0), S(0)}, {S(0), S(0), S(0)}}}; }
  static Mat3 from_rows(const Vec3<S>& r0, const Vec3<S>& r1, const Vec3<S>& r2) {
    return {{{r0.x, r0.y, r0.z}, {r1.x, r1.y, r1.z}, {r2.x, r2.y, r2.z}}};
  }
  static Mat3 from_columns(const Vec3<S>& c0, const Vec3<S>& c1, const Vec3<S>& c2) {
    return {{{c0.x, c1.x, c2.x}, {c0.y, c1.y, c2.y}, {c0.z, c1.z, c2.z}}};
  }

  S& operator()(int r, int c) { return m[r][c]; }
  const S& operator()(int r, int c) const { return m[r][c]; }
  Vec3<S> row(int r) const { return {m[r][0], m[r][1], m[r][2]}; }
  Vec3<S> col(int c) const { return {m[0][c], m[1][c], m[2][c]}; }

  friend bool operator==(const Mat3& a, const Mat3& b) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (!(a.m[i][j] == b.m[i][j])) return false;
    return true;
  }
};

template <Scalar S>
using RotationMatrix = Mat3<S>;

template <Scalar S>
inline Mat3<S> operator+(const Mat3<S>& a, const Mat3<S>& b) {
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] + b.m[i][j];
  return r;
}

template <Scalar S>
inline Mat3<S> operator-(const Mat3<S>& a, const Mat3<S>& b) {
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] - b.m[i][j];
  return r;
}

template <Scalar S>
inline Mat3<S> operator*(const S& s, const Mat3<S>& a) {
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = s * a.m[i][j];
  return r;
}

// Matrix product, written out: each of the 9 entries is a 3-term dot product, 27
// multiplications and 18 additions in all (C24). Unrolled by hand, not as a loop: at -O2 GCC
// does not fully unroll the double loop, and the loop form measured 2× slower than glm
// (studies/bench, mat_mul). Each entry is summed left to right, as in the loop form.
template <Scalar S>
inline Mat3<S> operator*(const Mat3<S>& a, const Mat3<S>& b) {
  const auto& A = a.m;
  const auto& B = b.m;
  return {{{S(A[0][0] * B[0][0] + A[0][1] * B[1][0] + A[0][2] * B[2][0]),
            S(A[0][0] * B[0][1] + A[0][1] * B[1][1] + A[0][2] * B[2][1]),
            S(A[0][0] * B[0][2] + A[0][1] * B[1][2] + A[0][2] * B[2][2])},
           {S(A[1][0] * B[0][0] + A[1][1] * B[1][0] + A[1][2] * B[2][0]),
            S(A[1][0] * B[0][1] + A[1][1] * B[1][1] + A[1][2] * B[2][1]),
            S(A[1][0] * B[0][2] + A[1][1] * B[1][2] + A[1][2] * B[2][2])},
           {S(A[2][0] * B[0][0] + A[2][1] * B[1][0] + A[2][2] * B[2][0]),
            S(A[2][0] * B[0][1] + A[2][1] * B[1][1] + A[2][2] * B[2][1]),
            S(A[2][0] * B[0][2] + A[2][1] * B[1][2] + A[2][2] * B[2][2])}}};
}

// R v: 9 multiplications and 6 additions (C25).
template <Scalar S>
inline Vec3<S> operator*(const Mat3<S>& a, const Vec3<S>& v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
          a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

// compose(a, b): b first, then a (C17) — the product a·b.
template <Scalar S>
inline Mat3<S> compose(const Mat3<S>& a, const Mat3<S>& b) {
  return a * b;
}

template <Scalar S>
inline Vec3<S> rotate(const Mat3<S>& r, const Vec3<S>& v) {
  return r * v;
}

template <Scalar S>
inline Mat3<S> transpose(const Mat3<S>& a) {
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
  return r;
}

// The inverse of a rotation matrix is its transpose (exact, no rounding).
template <Scalar S>
inline Mat3<S> inverse(const Mat3<S>& r) {
  return transpose(r);
}

template <Scalar S>
inline S determinant(const Mat3<S>& a) {
  return S(dot(a.row(0), cross(a.row(1), a.row(2))));
}

template <Scalar S>
inline S trace(const Mat3<S>& a) {
  return S(a.m[0][0] + a.m[1][1] + a.m[2][2]);
}

// ‖A‖_F.
template <Scalar S>
inline S frobenius_norm(const Mat3<S>& a) {
  using std::sqrt;
  S s(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += a.m[i][j] * a.m[i][j];
  return S(sqrt(s));
}

// ‖AᵀA − I‖_F: how far A is from orthonormal.
template <Scalar S>
inline S orthogonality_defect(const Mat3<S>& a) {
  return frobenius_norm(Mat3<S>(transpose(a) * a - Mat3<S>::identity()));
}

}  // namespace rot

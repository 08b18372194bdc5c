// Re-orthonormalization of a matrix that has drifted from a rotation, and the check that a
// matrix is a rotation. See conventions.hpp for the library's conventions.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "error.hpp"
#include "matrix.hpp"
#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

namespace detail {

template <class S>
concept Streamable = requires(std::ostream& os, const S& s) { os << s; };

// A number for an error message: 3 significant digits where the type can be printed.
template <Scalar S>
std::string short_number(const S& s) {
  if constexpr (Streamable<S>) {
    std::ostringstream os;
    os.precision(3);
    os << s;
    return os.str();
  } else {
    return "(unprintable)";
  }
}

template <Scalar S>
void require_finite_entries(const Mat3<S>& m, const char* where) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!is_finite(m.m[i][j]))
        throw invalid_rotation(std::string(where) + ": matrix entry (" + std::to_string(i) +
                               ", " + std::to_string(j) + ") is not finite");
}

// c − (e·c) e for a unit e.
template <Scalar S>
Vec3<S> reject(const Vec3<S>& c, const Vec3<S>& e) {
  return c - S(dot(e, c)) * e;
}

}  // namespace detail

// Gram–Schmidt orthonormalization of the COLUMNS, in the order 0, 1, 2: column 0 is
// normalized; column 1 has its component along column 0 removed and is normalized; column 2
// has its components along the first two removed and is normalized. The result keeps the
// direction of column 0 and the plane of columns 0 and 1 — it favours column 0, unlike the
// polar method. Each projection is done twice ("twice is enough": Giraud, Langou & Rozložník,
// "The loss of orthogonality in the Gram–Schmidt orthogonalization process", 2005), which
// makes the result orthonormal to a few u even when the columns are far from orthogonal.
// Throws invalid_rotation for non-finite entries, for columns that are linearly dependent to
// working precision, and for a left-handed result (det < 0: a reflection, not a rotation).
template <Scalar S>
RotationMatrix<S> gram_schmidt(const Mat3<S>& m) {
  detail::require_finite_entries(m, "gram_schmidt");
  const char* dependent = "gram_schmidt: columns are linearly dependent (no rotation)";
  // A residual below 8u·|c| is what rounding alone leaves of a column lying in the span of
  // the previous ones (the projection's dot product of length 3 and the subtraction carry an
  // error of at most ~(3+1)u|c|, doubled for the second pass): it carries no direction.
  const S tiny = S(S(8) * epsilon<S>());
  const Vec3<S> c0 = m.col(0), c1 = m.col(1), c2 = m.col(2);
  const S n0 = norm(c0);
  if (n0 == S(0)) throw invalid_rotation("gram_schmidt: column 0 is zero (no rotation)");
  const Vec3<S> e0 = c0 / n0;
  const Vec3<S> r1 = detail::reject(detail::reject(c1, e0), e0);
  const S n1 = norm(r1);
  if (!(n1 > S(tiny * norm(c1)))) throw invalid_rotation(dependent);  // c1 ∥ c0
  const Vec3<S> e1 = r1 / n1;
  const Vec3<S> r2 = detail::reject(detail::reject(detail::reject(detail::reject(c2, e0), e1), e0), e1);
  const S n2 = norm(r2);
  if (!(n2 > S(tiny * norm(c2)))) throw invalid_rotation(dependent);  // c2 in span(c0, c1)
  const Vec3<S> e2 = r2 / n2;
  if (dot(e2, cross(e0, e1)) < S(0))  // orthonormal but left-handed
    throw invalid_rotation("gram_schmidt: columns are left-handed (det < 0, a reflection)");
  return Mat3<S>::from_columns(e0, e1, e2);
}

// The nearest rotation to M in the Frobenius norm: the orthogonal polar factor Q of M = QH,
// by Higham's scaled Newton iteration (N. J. Higham, "Computing the polar decomposition —
// with applications", SIAM J. Sci. Stat. Comput. 7(4), 1986):
//   X₀ = M,  X_{k+1} = ½ (γ_k X_k + γ_k⁻¹ X_k^{−T}),  γ_k = (‖X_k^{−1}‖_F / ‖X_k‖_F)^{1/2},
// quadratically convergent; the scaling makes it converge in a handful of steps from far
// away, and is switched off (γ = 1) once the step is small (Higham's practice, since the
// scaling then only adds rounding). X^{−T} = cof(X)/det X, whose columns are
// (c1 × c2, c2 × c0, c0 × c1)/det for the columns c_i of X.
// For det M > 0 the polar factor is the nearest rotation; for det M ≤ 0 it is a reflection
// (or not unique), and there is no nearest rotation in this sense.
// Throws invalid_rotation for non-finite entries, det M ≤ 0, or M singular to working
// precision.
template <Scalar S>
RotationMatrix<S> nearest_rotation(const Mat3<S>& m) {
  using std::abs;
  using std::sqrt;
  detail::require_finite_entries(m, "nearest_rotation");
  const S fro = frobenius_norm(m);
  if (fro == S(0)) throw invalid_rotation("nearest_rotation: matrix is zero (no rotation)");
  Mat3<S> x = (S(1) / fro) * m;  // scale to ‖X‖_F = 1: the iteration is scale-invariant
  const S d0 = determinant(x);
  // Singular to working precision: the cofactor expansion of det for ‖X‖_F = 1 has a
  // rounding error of at most ~6u (6 products of 3 entries, each ≤ 1 in magnitude, summed),
  // so a determinant within 16u of 0 has no reliable sign (and X⁻¹ no accuracy).
  if (!(abs(d0) > S(S(16) * epsilon<S>())))
    throw invalid_rotation("nearest_rotation: matrix is singular (det = " + detail::short_number(S(d0 * fro * fro * fro)) + "), no nearest rotation");
  if (d0 < S(0))
    throw invalid_rotation("nearest_rotation: determinant is negative (det = " + detail::short_number(S(d0 * fro * fro * fro)) + ", a reflection), no nearest rotation");
  // Stop when the Newton step is below 4u (in ‖·‖_F, with ‖X‖_F ≈ √3 at convergence, the
  // rounding noise of one iteration is ~3u·√3); quadratic convergence means the step before
  // it was ~√u, so the result is converged to rounding level. The stagnation check (the step
  // no longer decreases) catches types whose rounding noise exceeds that, and 100 iterations
  // bounds the loop (the scaled iteration needs ≤ 10 even for cond 1e16; Higham 1986).
  const S tol = S(S(4) * epsilon<S>());
  const S scaling_off = S(1) / S(100);  // step size below which γ = 1 (Higham 1986, §3)
  S prev_step = S(-1);
  for (int k = 0; k < 100; ++k) {
    const Vec3<S> c0 = x.col(0), c1 = x.col(1), c2 = x.col(2);
    const S det = determinant(x);
    const Mat3<S> inv_t = Mat3<S>::from_columns(cross(c1, c2) / det, cross(c2, c0) / det, cross(c0, c1) / det);
    S gamma(1);
    if (prev_step < S(0) || prev_step > scaling_off)  // far from converged: scale
      gamma = sqrt(S(frobenius_norm(inv_t) / frobenius_norm(x)));
    const Mat3<S> next = S(1) / S(2) * Mat3<S>(gamma * x + S(S(1) / gamma) * inv_t);
    const S step = frobenius_norm(Mat3<S>(next - x));
    x = next;
    if (step <= tol) break;                                       // converged
    if (prev_step >= S(0) && prev_step < scaling_off && step >= prev_step) break;  // stagnated at rounding level
    prev_step = step;
  }
  return x;
}

// How far M is from a rotation: max(‖MᵀM − I‖_F, |det M − 1|). Zero for an exact rotation;
// a few u for a rounded one.
template <Scalar S>
S rotation_defect(const Mat3<S>& m) {
  using std::abs;
  const S orth = orthogonality_defect(m);
  const S det = abs(S(determinant(m) - S(1)));
  return orth > det ? orth : det;
}

// Throws invalid_rotation naming the defect if M is not a rotation within `tolerance`:
// an entry is not finite, or ‖MᵀM − I‖_F > tolerance, or |det M − 1| > tolerance.
// The message starts with `where`.
template <Scalar S>
void require_rotation(const Mat3<S>& m, const S& tolerance, const char* where) {
  using std::abs;
  detail::require_finite_entries(m, where);
  const S orth = orthogonality_defect(m);
  if (orth > tolerance)
    throw invalid_rotation(std::string(where) + ": matrix is not orthonormal (|R^T R - I|_F = " +
                           detail::short_number(orth) + " exceeds the tolerance " +
                           detail::short_number(tolerance) + ")");
  const S det = determinant(m);
  if (abs(S(det - S(1))) > tolerance)
    throw invalid_rotation(std::string(where) + ": matrix determinant is " + detail::short_number(det) +
                           ", not 1 (tolerance " + detail::short_number(tolerance) +
                           (det < S(0) ? "); it is a reflection" : ")"));
}

}  // namespace rot

// Eigenvalues and eigenvectors of a small real symmetric matrix by the cyclic Jacobi method,
// for any scalar: the solver behind the rotation mean (mean.hpp, the largest eigenvector of
// Σ wᵢ qᵢqᵢᵀ) and the q-method of align_vectors (align.hpp). See conventions.hpp for the
// library's conventions.
//
// Cyclic Jacobi (Jacobi 1846; Rutishauser, "The Jacobi method for real symmetric matrices",
// Numer. Math. 1966; Golub & Van Loan, "Matrix Computations", 4th ed., §8.5): each rotation
// in the (p, q) plane zeroes a_pq, with t = tan φ the smaller root of t² + 2ζt − 1 = 0,
// ζ = (a_qq − a_pp)/(2 a_pq), and the updates written as a − s(b + τa), τ = s/(1 + c), which
// keep the rounding of each update relative to the entries it changes. The method is
// backward stable: the computed eigenpairs are exact for A + E with ‖E‖_F of a few ε‖A‖_F per
// sweep (Demmel & Veselić, "Jacobi's method is more accurate than QR", SIAM J. Matrix Anal.
// Appl. 1992), so an eigenvector whose eigenvalue is separated from the others by a gap g is
// accurate to ~‖E‖₂/g (Davis–Kahan). Convergence is quadratic once the off-diagonal part is
// below the gaps: 4×4 matrices take 4–6 sweeps in double, ~8 in 166-bit arithmetic.
#pragma once

#include <array>
#include <cstddef>
#include <cmath>
#include <limits>

#include "scalar.hpp"

namespace rot {

template <Scalar S, std::size_t N>
struct SymmetricEigen {
  std::array<S, N> values{};                   // eigenvalues, in no particular order
  std::array<std::array<S, N>, N> vectors{};   // vectors[i][k]: component i of eigenvector k
  int sweeps = 0;                              // Jacobi sweeps performed
  bool converged = false;                      // the off-diagonal part fell below u‖A‖_F
};

// The eigen-decomposition of the symmetric matrix a (only its upper triangle is read).
// Stops when the off-diagonal Frobenius norm is ≤ u‖A‖_F (u = ε/2: below that a rotation
// changes no eigenvector by more than the rounding of the entries themselves), or after
// max_sweeps (then converged is false).
template <Scalar S, std::size_t N>
SymmetricEigen<S, N> symmetric_eigen(const std::array<std::array<S, N>, N>& a_in, int max_sweeps = 40) {
  using std::abs;
  using std::sqrt;
  std::array<std::array<S, N>, N> a{};
  for (int i = 0; i < static_cast<int>(N); ++i)
    for (int j = 0; j < static_cast<int>(N); ++j) a[i][j] = i <= j ? a_in[i][j] : a_in[j][i];
  SymmetricEigen<S, N> r;
  for (int i = 0; i < static_cast<int>(N); ++i)
    for (int j = 0; j < static_cast<int>(N); ++j) r.vectors[i][j] = i == j ? S(1) : S(0);
  S total = S(0);
  for (int i = 0; i < static_cast<int>(N); ++i)
    for (int j = 0; j < static_cast<int>(N); ++j) total = S(total + a[i][j] * a[i][j]);
  const S threshold = S(S(std::numeric_limits<S>::epsilon() / S(2)) * S(sqrt(total)));
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    S off = S(0);
    for (int p = 0; p < static_cast<int>(N); ++p)
      for (int q = p + 1; q < static_cast<int>(N); ++q) off = S(off + S(2) * a[p][q] * a[p][q]);
    if (S(sqrt(off)) <= threshold) {  // also the zero matrix (0 ≤ 0)
      r.converged = true;
      break;
    }
    ++r.sweeps;
    for (int p = 0; p < static_cast<int>(N); ++p) {
      for (int q = p + 1; q < static_cast<int>(N); ++q) {
        const S apq = a[p][q];
        if (apq == S(0)) continue;  // nothing to rotate away
        const S zeta = S(S(a[q][q] - a[p][p]) / S(S(2) * apq));
        // t = sign(ζ)/(|ζ| + √(1 + ζ²)); for |ζ| above 1/ε, ζ² would overflow long before
        // t differs from its limit 1/(2ζ) (the root's expansion 1/(2ζ) − 1/(8ζ³) + …).
        S t;
        if (abs(zeta) > S(S(1) / std::numeric_limits<S>::epsilon())) {
          t = S(S(1) / S(S(2) * zeta));
        } else {
          const S root = S(abs(zeta) + S(sqrt(S(S(1) + zeta * zeta))));
          t = zeta < S(0) ? S(S(-1) / root) : S(S(1) / root);
        }
        const S c = S(S(1) / S(sqrt(S(S(1) + t * t))));
        const S s = S(t * c);
        const S tau = S(s / S(S(1) + c));
        a[p][p] = S(a[p][p] - t * apq);
        a[q][q] = S(a[q][q] + t * apq);
        a[p][q] = S(0);
        for (int k = 0; k < static_cast<int>(N); ++k) {
          if (k == p || k == q) continue;
          // the upper-triangle entries (k, p) and (k, q), wherever k sits
          S& akp = k < p ? a[k][p] : a[p][k];
          S& akq = k < q ? a[k][q] : a[q][k];
          const S g = akp, h = akq;
          akp = S(g - s * S(h + g * tau));
          akq = S(h + s * S(g - h * tau));
        }
        for (int k = 0; k < static_cast<int>(N); ++k) {
          const S g = r.vectors[k][p], h = r.vectors[k][q];
          r.vectors[k][p] = S(g - s * S(h + g * tau));
          r.vectors[k][q] = S(h + s * S(g - h * tau));
        }
      }
    }
  }
  for (int i = 0; i < static_cast<int>(N); ++i) r.values[i] = a[i][i];
  return r;
}

// The index of the largest eigenvalue, and the gap to the next one (0 for a double root).
template <Scalar S, std::size_t N>
int largest_eigenvalue_index(const SymmetricEigen<S, N>& e, S* gap = nullptr) {
  int k = 0;
  for (int i = 1; i < static_cast<int>(N); ++i)
    if (e.values[i] > e.values[k]) k = i;
  if (gap) {
    bool first = true;
    S second = S(0);
    for (int i = 0; i < static_cast<int>(N); ++i) {
      if (i == k) continue;
      if (first || e.values[i] > second) second = e.values[i];
      first = false;
    }
    *gap = S(e.values[k] - second);
  }
  return k;
}

}  // namespace rot

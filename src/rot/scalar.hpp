// The Scalar concept, constants and error-free transformations shared by every header.
// See conventions.hpp for the library's conventions.
#pragma once

#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <type_traits>

namespace rot {

// A real number type: field operations, ordering, numeric_limits, and the math functions
// found by ADL or in std (sqrt, sin, cos, atan2, abs, ...).
template <class S>
concept Scalar = requires(S a, S b) {
  { a + b } -> std::convertible_to<S>;
  { a - b } -> std::convertible_to<S>;
  { a * b } -> std::convertible_to<S>;
  { a / b } -> std::convertible_to<S>;
  { -a } -> std::convertible_to<S>;
  { a < b } -> std::convertible_to<bool>;
  S(1);
  requires std::numeric_limits<S>::is_specialized;
};

// Constants at the full precision of S. The primary template derives π from atan so that a
// multiprecision type gets all its digits; built-in types use <numbers>. A scalar type
// (such as Counted<S>) may specialise this to avoid counting the derivation.
template <class S>
struct constants {
  static S pi() {
    if constexpr (std::is_floating_point_v<S>) {
      return std::numbers::pi_v<S>;
    } else {
      using std::atan;
      return S(4) * S(atan(S(1)));
    }
  }
};

template <class S>
inline S pi() {
  return constants<S>::pi();
}

template <class S>
inline S epsilon() {
  return std::numeric_limits<S>::epsilon();
}

namespace detail {

template <class S>
concept HasAdlFma = requires(S a) {
  { fma(a, a, a) } -> std::convertible_to<S>;
};

}  // namespace detail

// Fused multiply-add a·b + c with one rounding where the type has it (IEEE built-ins,
// MPFR, cpp_bin_float); otherwise two roundings (only types that are not under test).
template <class S>
inline S fused_mul_add(const S& a, const S& b, const S& c) {
  if constexpr (std::is_floating_point_v<S>) {
    return std::fma(a, b, c);
  } else if constexpr (detail::HasAdlFma<S>) {
    return S(fma(a, b, c));
  } else {
    return S(a * b + c);
  }
}

// a·b − c·d with a relative error of at most 2u (Kahan's algorithm with FMA; Jeannerod,
// Louvet & Muller, "Further analysis of Kahan's algorithm for the accurate computation of
// 2×2 determinants", Math. Comp. 2013). The plain form cancels catastrophically when
// a·b ≈ c·d, which is exactly the cross product of nearly parallel vectors.
template <class S>
inline S diff_of_products(const S& a, const S& b, const S& c, const S& d) {
  const S cd = c * d;
  const S err = fused_mul_add(-c, d, cd);  // exact: cd − c·d
  const S dop = fused_mul_add(a, b, -cd);
  return S(dop + err);
}

template <class S>
inline bool is_finite(const S& s) {
  using std::isfinite;
  if constexpr (std::is_floating_point_v<S>) {
    return std::isfinite(s);
  } else {
    return static_cast<bool>(isfinite(s));
  }
}

}  // namespace rot

// The Scalar concept, constants and error-free transformations shared by every header.
// See conventions.hpp for the library's conventions.
#pragma once

#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <numbers>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// Binary floating-point types with IEEE arithmetic: the built-ins, and wrappers that only
// observe it (Counted<double>, counted.hpp, specializes this). Such types take the library's
// fast paths, which rely on a fixed exponent range; wrappers take the same paths as the type
// they wrap, so that they give its bits.
template <class S>
struct is_ieee_binary : std::is_floating_point<S> {};
template <class S>
inline constexpr bool is_ieee_binary_v = is_ieee_binary<S>::value;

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

namespace detail {
// c ? a : b without a jump for float and double (GCC turns ?: on doubles into a jump when
// it cannot prove both sides cheap; here c is data-dependent and unpredictable).
template <Scalar S>
inline S select(bool c, const S& a, const S& b) {
  if constexpr (std::is_same_v<S, double> || std::is_same_v<S, float>) {
    using U = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
    const U m = U(0) - U(c);
    return std::bit_cast<S>(U((std::bit_cast<U>(a) & m) | (std::bit_cast<U>(b) & ~m)));
  } else {
    return c ? a : b;
  }
}
}  // namespace detail

// √x, correctly rounded as std::sqrt, but for float and double on x86-64 without the errno
// check that GCC puts around std::sqrt by default (-fmath-errno): the possible call to the
// library made GCC spill the live registers around every square root, and it cost normalize
// twice the time of Eigen's (studies/bench, normalize). A negative x gives NaN either way.
template <class S>
inline S sqrt_no_errno(const S& x) {
#if defined(__SSE2__)
  if constexpr (std::is_same_v<S, double>) {
    const __m128d v = _mm_set_sd(x);
    return _mm_cvtsd_f64(_mm_sqrt_sd(v, v));
  } else if constexpr (std::is_same_v<S, float>) {
    return _mm_cvtss_f32(_mm_sqrt_ss(_mm_set_ss(x)));
  }
#endif
  using std::sqrt;
  return S(sqrt(x));
}

namespace detail {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__FMA__)
// Whether this CPU has the FMA3 instructions, asked once at start-up (GCC's cpu model; the
// init call is needed because this runs among the constructors).
inline const bool cpu_has_fma = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("fma") != 0;
}();
#endif

// a·b + c with one rounding by the instruction; only where the CPU has it (else std::fma).
template <class S>
inline S fma_hw(S a, S b, S c) {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__FMA__)
  if constexpr (std::is_same_v<S, double>) {
    __asm__("vfmadd231sd %[b], %[a], %[c]" : [c] "+x"(c) : [a] "x"(a), [b] "x"(b));
    return c;
  } else if constexpr (std::is_same_v<S, float>) {
    __asm__("vfmadd231ss %[b], %[a], %[c]" : [c] "+x"(c) : [a] "x"(a), [b] "x"(b));
    return c;
  }
#endif
  return std::fma(a, b, c);
}

// a·b + c with one rounding for float and double. Without -mfma (the default x86-64
// target, -O2), std::fma is a call into libm, and a call per fma cost to_euler(Quaternion)
// 1.6× glm's time (studies/bench, euler_from_quat: ten fma per call). The instruction is
// used when the CPU has it (a predicted branch on a flag read once), libm's fma otherwise:
// both are correctly rounded, so the result has the same bits on every machine.
template <class S>
inline S fma_ieee(S a, S b, S c) {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__FMA__)
  if (__builtin_expect(cpu_has_fma, 1)) return fma_hw(a, b, c);
#endif
  return std::fma(a, b, c);
}
}  // namespace detail

// Fused multiply-add a·b + c with one rounding where the type has it (IEEE built-ins,
// MPFR, cpp_bin_float); otherwise two roundings (only types that are not under test).
template <class S>
inline S fused_mul_add(const S& a, const S& b, const S& c) {
  if constexpr (std::is_same_v<S, double> || std::is_same_v<S, float>) {
    return detail::fma_ieee<S>(a, b, c);
  } else if constexpr (std::is_floating_point_v<S>) {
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

// Counted<S>: a scalar that counts the arithmetic done on it, so that the cost of every
// operation of the library is measured by running the library's own code, not asserted
// (the lecture's tables C24, C25). See conventions.hpp for the library's conventions.
//
// What is counted (per thread, in a thread_local OpCounts):
//   mul   multiplications (a * b, a *= b); a fused multiply-add fma(a, b, c) counts one mul
//         and one add; ldexp(a, n) (scaling by 2^n) counts one mul.
//   add   additions and subtractions alike (a + b, a − b, +=, −=).
//   div   divisions (a / b, a /= b); fmod and remainder count one div.
//   sqrt  square roots; hypot(a, b) counts what its textbook form √(a² + b²) costs
//         (2 mul + 1 add + 1 sqrt), hypot(a, b, c) likewise (3 mul + 2 add + 1 sqrt);
//         cbrt counts as one sqrt.
//   trig  calls of transcendental functions: sin, cos, tan, asin, acos, atan, atan2,
//         sinh, cosh, tanh, exp, expm1, log, log1p, pow. OpCounts::exp_log additionally
//         records how many of these trig calls were exp, expm1, log, log1p or pow, so a
//         reader can tell the lecture's "sin/cos" from the exponential family; `trig` is
//         the total of all transcendental calls.
// Literals are folded, not counted: a value constructed from an integer (S(2), S(1)/S(48) as
// the library writes its exact ratios), the constants of numeric_limits and rot::constants
// (pi()) are literals, and an operation whose operands are all literals gives a literal and
// is not counted — for double the compiler folds it (S(1)/S(2), S(8)·ε, √ε are no work at
// run time). Any operation touching data is counted. Data are values constructed from a
// floating-point number or from S: build measured inputs as Counted<double>(0.25) or from
// double values, never from integers (Counted<double>(1) is a literal, and 1·1 is free).
// Free (not counted): construction and copies, negation and unary +, comparisons, abs/fabs,
// copysign, signbit, isfinite/isnan/isinf, floor/ceil/trunc/round, min/max, frexp,
// nextafter, and the constants of numeric_limits and rot::constants (pi() is exact data,
// not a computation the library performs).
//
// Usage:
//   rot::CountScope scope;                 // remembers the counts so far
//   const Mat3<Counted<double>> c = a * b; // run the library code
//   const rot::OpCounts n = scope.counts();// what was done since the scope began
// Scopes nest (each reports the difference since its own construction); nothing is reset.
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <type_traits>

#include "scalar.hpp"

namespace rot {

struct OpCounts {
  std::int64_t mul = 0, add = 0, div = 0, sqrt = 0, trig = 0;
  std::int64_t exp_log = 0;  // how many of `trig` were exp, expm1, log, log1p or pow

  friend bool operator==(const OpCounts&, const OpCounts&) = default;
  friend OpCounts operator-(const OpCounts& a, const OpCounts& b) {
    return {a.mul - b.mul, a.add - b.add, a.div - b.div, a.sqrt - b.sqrt, a.trig - b.trig,
            a.exp_log - b.exp_log};
  }
  friend OpCounts operator+(const OpCounts& a, const OpCounts& b) {
    return {a.mul + b.mul, a.add + b.add, a.div + b.div, a.sqrt + b.sqrt, a.trig + b.trig,
            a.exp_log + b.exp_log};
  }
};

namespace counting {
// The running totals of this thread since it started (never reset: read differences).
inline thread_local OpCounts totals{};
}  // namespace counting

// The counts of this thread so far.
inline OpCounts op_counts() { return counting::totals; }
// Set this thread's counts back to zero.
inline void reset_op_counts() { counting::totals = OpCounts{}; }

// RAII: counts() is what this thread did since the scope was constructed.
class CountScope {
 public:
  CountScope() : start_(counting::totals) {}
  OpCounts counts() const { return counting::totals - start_; }

 private:
  OpCounts start_;
};

template <class S>
class Counted {
 public:
  using value_type = S;

  // Default construction gives the literal 0 (known at compile time, as S{} is for double).
  constexpr Counted() = default;
  // Implicit from any arithmetic value or from S (so that S(2), 0.5 and mixed expressions
  // such as c < 0 work as they do for the built-in types); construction is free. From an
  // integer it is a literal (see above), from a floating-point value or S it is data.
  template <class T>
    requires(std::is_arithmetic_v<T> || std::is_same_v<T, S>)
  constexpr Counted(const T& v)  // NOLINT(google-explicit-constructor)
      : v_(static_cast<S>(v)), literal_(std::is_integral_v<T>) {}

  // A literal of value v (what numeric_limits and rot::constants return).
  static constexpr Counted literal(const S& v) { return raw(v, true); }

  constexpr const S& value() const { return v_; }
  constexpr bool is_literal() const { return literal_; }
  template <class T>
    requires(std::is_arithmetic_v<T> || std::is_same_v<T, S>)
  constexpr explicit operator T() const {
    return static_cast<T>(v_);
  }

  // ---- arithmetic (counted unless every operand is a literal) -------------------------
  friend Counted operator+(const Counted& a, const Counted& b) { return op(S(a.v_ + b.v_), {1, &OpCounts::add}, a, b); }
  friend Counted operator-(const Counted& a, const Counted& b) { return op(S(a.v_ - b.v_), {1, &OpCounts::add}, a, b); }
  friend Counted operator*(const Counted& a, const Counted& b) { return op(S(a.v_ * b.v_), {1, &OpCounts::mul}, a, b); }
  friend Counted operator/(const Counted& a, const Counted& b) { return op(S(a.v_ / b.v_), {1, &OpCounts::div}, a, b); }
  Counted& operator+=(const Counted& b) { return *this = *this + b; }
  Counted& operator-=(const Counted& b) { return *this = *this - b; }
  Counted& operator*=(const Counted& b) { return *this = *this * b; }
  Counted& operator/=(const Counted& b) { return *this = *this / b; }
  // Negation is free: it flips a sign bit.
  friend constexpr Counted operator-(const Counted& a) { return raw(S(-a.v_), a.literal_); }
  friend constexpr Counted operator+(const Counted& a) { return a; }

  // ---- comparisons (free) -----------------------------------------------------------
  friend constexpr bool operator==(const Counted& a, const Counted& b) { return a.v_ == b.v_; }
  friend constexpr bool operator!=(const Counted& a, const Counted& b) { return a.v_ != b.v_; }
  friend constexpr bool operator<(const Counted& a, const Counted& b) { return a.v_ < b.v_; }
  friend constexpr bool operator<=(const Counted& a, const Counted& b) { return a.v_ <= b.v_; }
  friend constexpr bool operator>(const Counted& a, const Counted& b) { return a.v_ > b.v_; }
  friend constexpr bool operator>=(const Counted& a, const Counted& b) { return a.v_ >= b.v_; }

  // ---- math functions, found by ADL ---------------------------------------------------
  friend Counted sqrt(const Counted& a) {
    using std::sqrt;
    return op(S(sqrt(a.v_)), {1, &OpCounts::sqrt}, a);
  }
  friend Counted cbrt(const Counted& a) {
    using std::cbrt;
    return op(S(cbrt(a.v_)), {1, &OpCounts::sqrt}, a);
  }
  friend Counted hypot(const Counted& a, const Counted& b) {
    using std::hypot;
    return op(S(hypot(a.v_, b.v_)), {2, &OpCounts::mul}, {1, &OpCounts::add}, {1, &OpCounts::sqrt}, a, b);
  }
  friend Counted hypot(const Counted& a, const Counted& b, const Counted& c) {
    using std::hypot;
    return op(S(hypot(a.v_, b.v_, c.v_)), {3, &OpCounts::mul}, {2, &OpCounts::add}, {1, &OpCounts::sqrt}, a, b, c);
  }
  friend Counted fma(const Counted& a, const Counted& b, const Counted& c) {
    using std::fma;
    return op(S(fma(a.v_, b.v_, c.v_)), {1, &OpCounts::mul}, {1, &OpCounts::add}, a, b, c);
  }
  friend Counted ldexp(const Counted& a, int e) {
    using std::ldexp;
    return op(S(ldexp(a.v_, e)), {1, &OpCounts::mul}, a);
  }
  friend Counted fmod(const Counted& a, const Counted& b) {
    using std::fmod;
    return op(S(fmod(a.v_, b.v_)), {1, &OpCounts::div}, a, b);
  }
  friend Counted remainder(const Counted& a, const Counted& b) {
    using std::remainder;
    return op(S(remainder(a.v_, b.v_)), {1, &OpCounts::div}, a, b);
  }

#define ROT_COUNTED_TRIG(fn)                             \
  friend Counted fn(const Counted& a) {                  \
    using std::fn;                                       \
    return op(S(fn(a.v_)), {1, &OpCounts::trig}, a);     \
  }
  ROT_COUNTED_TRIG(sin)
  ROT_COUNTED_TRIG(cos)
  ROT_COUNTED_TRIG(tan)
  ROT_COUNTED_TRIG(asin)
  ROT_COUNTED_TRIG(acos)
  ROT_COUNTED_TRIG(atan)
  ROT_COUNTED_TRIG(sinh)
  ROT_COUNTED_TRIG(cosh)
  ROT_COUNTED_TRIG(tanh)
#undef ROT_COUNTED_TRIG
#define ROT_COUNTED_EXP_LOG(fn)                                                      \
  friend Counted fn(const Counted& a) {                                              \
    using std::fn;                                                                   \
    return op(S(fn(a.v_)), {1, &OpCounts::trig}, {1, &OpCounts::exp_log}, a);        \
  }
  ROT_COUNTED_EXP_LOG(exp)
  ROT_COUNTED_EXP_LOG(expm1)
  ROT_COUNTED_EXP_LOG(log)
  ROT_COUNTED_EXP_LOG(log1p)
#undef ROT_COUNTED_EXP_LOG
  friend Counted atan2(const Counted& y, const Counted& x) {
    using std::atan2;
    return op(S(atan2(y.v_, x.v_)), {1, &OpCounts::trig}, y, x);
  }
  friend Counted pow(const Counted& a, const Counted& b) {
    using std::pow;
    return op(S(pow(a.v_, b.v_)), {1, &OpCounts::trig}, {1, &OpCounts::exp_log}, a, b);
  }

  // Free: sign and classification, rounding to integers, exact decompositions.
  friend Counted abs(const Counted& a) {
    using std::abs;
    return raw(S(abs(a.v_)), a.literal_);
  }
  friend Counted fabs(const Counted& a) { return abs(a); }
  friend Counted copysign(const Counted& a, const Counted& b) {
    using std::copysign;
    return raw(S(copysign(a.v_, b.v_)), a.literal_ && b.literal_);
  }
  friend bool signbit(const Counted& a) {
    using std::signbit;
    return static_cast<bool>(signbit(a.v_));
  }
  friend bool isfinite(const Counted& a) {
    using std::isfinite;
    return static_cast<bool>(isfinite(a.v_));
  }
  friend bool isnan(const Counted& a) {
    using std::isnan;
    return static_cast<bool>(isnan(a.v_));
  }
  friend bool isinf(const Counted& a) {
    using std::isinf;
    return static_cast<bool>(isinf(a.v_));
  }
#define ROT_COUNTED_FREE(fn)                  \
  friend Counted fn(const Counted& a) {       \
    using std::fn;                            \
    return raw(S(fn(a.v_)), a.literal_);      \
  }
  ROT_COUNTED_FREE(floor)
  ROT_COUNTED_FREE(ceil)
  ROT_COUNTED_FREE(trunc)
  ROT_COUNTED_FREE(round)
#undef ROT_COUNTED_FREE
  friend Counted frexp(const Counted& a, int* e) {
    using std::frexp;
    return raw(S(frexp(a.v_, e)), a.literal_);
  }
  friend Counted nextafter(const Counted& a, const Counted& b) {
    using std::nextafter;
    return raw(S(nextafter(a.v_, b.v_)), a.literal_ && b.literal_);
  }
  friend Counted fmin(const Counted& a, const Counted& b) { return b < a ? b : a; }
  friend Counted fmax(const Counted& a, const Counted& b) { return a < b ? b : a; }

 private:
  struct Cost {
    std::int64_t n;
    std::int64_t OpCounts::*field;
  };

  static constexpr Counted raw(const S& v, bool literal) {
    Counted c;
    c.v_ = v;
    c.literal_ = literal;
    return c;
  }
  // The result v of an operation on `operands` costing `costs`: a literal, and free, when
  // every operand is a literal; otherwise data, and counted.
  template <class... Operands>
  static Counted op(const S& v, Cost c0, const Operands&... operands) {
    return op_n(v, {c0}, operands...);
  }
  template <class... Operands>
  static Counted op(const S& v, Cost c0, Cost c1, const Operands&... operands) {
    return op_n(v, {c0, c1}, operands...);
  }
  template <class... Operands>
  static Counted op(const S& v, Cost c0, Cost c1, Cost c2, const Operands&... operands) {
    return op_n(v, {c0, c1, c2}, operands...);
  }
  template <class... Operands>
  static Counted op_n(const S& v, std::initializer_list<Cost> costs, const Operands&... operands) {
    const bool literal = (operands.literal_ && ...);
    if (!literal)
      for (const Cost& c : costs) counting::totals.*(c.field) += c.n;
    return raw(v, literal);
  }

  S v_{};
  bool literal_ = true;
};

// π and the other constants are data, not computation: not counted.
template <class S>
struct constants<Counted<S>> {
  static Counted<S> pi() { return Counted<S>::literal(constants<S>::pi()); }
};

// Counted<double> takes double's code paths (scalar.hpp), so that it gives double's bits and
// counts the operations double performs.
template <class S>
struct is_ieee_binary<Counted<S>> : std::is_floating_point<S> {};

}  // namespace rot

// numeric_limits: every property of S, with the value-returning members as Counted<S>.
template <class S>
class std::numeric_limits<rot::Counted<S>> : public std::numeric_limits<S> {
  using base = std::numeric_limits<S>;
  using C = rot::Counted<S>;

 public:
  static constexpr C min() noexcept { return C::literal(base::min()); }
  static constexpr C max() noexcept { return C::literal(base::max()); }
  static constexpr C lowest() noexcept { return C::literal(base::lowest()); }
  static constexpr C epsilon() noexcept { return C::literal(base::epsilon()); }
  static constexpr C round_error() noexcept { return C::literal(base::round_error()); }
  static constexpr C infinity() noexcept { return C::literal(base::infinity()); }
  static constexpr C quiet_NaN() noexcept { return C::literal(base::quiet_NaN()); }
  static constexpr C signaling_NaN() noexcept { return C::literal(base::signaling_NaN()); }
  static constexpr C denorm_min() noexcept { return C::literal(base::denorm_min()); }
};

// The MPFR-256 oracle of the known-answer tests: exact conversion of a test scalar into the
// 256-bit type, the same rot function evaluated there, and errors in units of u.
// u = ε/2 is the unit roundoff of the type under test (2^-53 for double).
#pragma once

#include <rot/rot.hpp>

#include <cmath>
#include <string>
#include <type_traits>

#include "scalar_types.hpp"

namespace rot_test {

using mp = mpfr_256;

template <class S>
S unit_roundoff() {
  return S(rot::epsilon<S>() / S(2));
}

// The accuracy of the scalar type's own elementary functions, in u: glibc (float, double,
// long double) and MPFR are faithful (≤ 1u). Boost's cpp_bin_float functions are not:
// measured here on 2000 arguments in [−2, 2] against MPFR-256, sin 7.1u, atan2 6.3u,
// exp 4.7u, log 7.1u at log 5 (14u relative near log 1 = 0), sqrt 1u. Tolerances dominated
// by one elementary function take max(their bound, this).
template <class S>
double function_error_u() {
  return std::is_same_v<S, bin_float_50> ? 8.0 : 1.0;
}

// S → 256 bits, exactly (every type under test has ≤ 168 significand bits).
template <class S>
mp to_mp(const S& s) {
  if constexpr (std::is_same_v<S, mp>) return s;
  else return mp(s);
}
// 256 bits → S, rounded to nearest.
template <class S>
S from_mp(const mp& s) {
  if constexpr (std::is_same_v<S, mp>) return s;
  else return static_cast<S>(s);
}

template <class S> rot::Vec3<mp> to_mp(const rot::Vec3<S>& v) { return {to_mp(v.x), to_mp(v.y), to_mp(v.z)}; }
template <class S> rot::Quaternion<mp> to_mp(const rot::Quaternion<S>& q) { return {to_mp(q.w), to_mp(q.x), to_mp(q.y), to_mp(q.z)}; }
template <class S> rot::Mat3<mp> to_mp(const rot::Mat3<S>& m) {
  rot::Mat3<mp> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = to_mp(m.m[i][j]);
  return r;
}
template <class S> rot::Vec3<S> from_mp(const rot::Vec3<mp>& v) { return {from_mp<S>(v.x), from_mp<S>(v.y), from_mp<S>(v.z)}; }
template <class S> rot::Quaternion<S> from_mp(const rot::Quaternion<mp>& q) { return {from_mp<S>(q.w), from_mp<S>(q.x), from_mp<S>(q.y), from_mp<S>(q.z)}; }

// |computed − exact| / |exact| in units of u of S (0 when both are 0; huge when only the
// exact value is 0).
template <class S>
double rel_err_u(const S& computed, const mp& exact) {
  using std::abs;
  const mp diff = abs(mp(to_mp(computed) - exact));
  if (diff == mp(0)) return 0.0;
  if (exact == mp(0)) return 1e300;
  return static_cast<double>(mp(diff / abs(exact) / to_mp(unit_roundoff<S>())));
}

// max_i |computed_i − exact_i| / scale in units of u of S.
template <class S>
double abs_err_u(const S& computed, const mp& exact, const mp& scale = mp(1)) {
  using std::abs;
  return static_cast<double>(mp(abs(mp(to_mp(computed) - exact)) / scale / to_mp(unit_roundoff<S>())));
}
template <class S>
double abs_err_u(const rot::Vec3<S>& c, const rot::Vec3<mp>& e, const mp& scale = mp(1)) {
  return std::max({abs_err_u(c.x, e.x, scale), abs_err_u(c.y, e.y, scale), abs_err_u(c.z, e.z, scale)});
}
template <class S>
double abs_err_u(const rot::Quaternion<S>& c, const rot::Quaternion<mp>& e, const mp& scale = mp(1)) {
  return std::max({abs_err_u(c.w, e.w, scale), abs_err_u(c.x, e.x, scale), abs_err_u(c.y, e.y, scale),
                   abs_err_u(c.z, e.z, scale)});
}
template <class S>
double abs_err_u(const rot::Mat3<S>& c, const rot::Mat3<mp>& e) {
  double m = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m = std::max(m, abs_err_u(c.m[i][j], e.m[i][j]));
  return m;
}
// Relative error of a vector in the 2-norm: |c − e| / |e| in u.
template <class S>
double vec_rel_err_u(const rot::Vec3<S>& c, const rot::Vec3<mp>& e) {
  const mp n = rot::norm(e);
  const mp d = rot::norm(rot::Vec3<mp>(to_mp(c) - e));
  if (d == mp(0)) return 0.0;
  if (n == mp(0)) return 1e300;
  return static_cast<double>(mp(d / n / to_mp(unit_roundoff<S>())));
}

// The "[measured]" lines the report quotes: printed by the tests, grep-able.
inline void report_measured(const std::string& what, const std::string& scalar, double value) {
  std::printf("[measured] %s %s: %.3g u\n", what.c_str(), scalar.c_str(), value);
}

template <class S>
std::string scalar_name() {
  return ScalarNames::GetName<S>(0);
}

// The message of the rot::invalid_rotation that f throws, or "(no exception)".
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const rot::invalid_rotation& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace rot_test

// Generators for rotation properties, built from integers so that a failing case shrinks to
// a simple one (identity, quarter turns, small integers) and so that the same input is exact
// in every scalar type; the values are then formed (normalized, scaled by 2^e) in the type
// under test with the support's own code, not the library's, so that a bug in the library
// cannot change the inputs. Special regimes are mixed in with gen::weightedOneOf and every
// generated case carries the name of its regime for RC_TAG.
//
// Size. RapidCheck passes every generator a `size` that grows from 0 to max_size over a run,
// and gen::inRange draws from only the first size/100 of its range (gen/Numeric.hpp:
// scaleInteger), so with a plain inRange the first cases of every run would sit at the low end
// of every range — the regime of a quarter turn picked by k ∈ [0, 8) would be "angle 0" at size
// 0, and a wide exponent range would never reach its far end in 100 cases.
// gen::weightedOneOf / weightedElement / element and arbitrary<bool> ignore size. Every integer
// pick below goes through gen_pick, which fixes the size at kNominalSize (the full range), so
// each regime's weight is the same in every case of every run; shrinking is unchanged (towards
// the low end, then 0 for gen_symmetric). Regime labels are given from the value actually
// formed in S (a "near π" angle that rounds to π in S is labelled "angle pi exactly").
#pragma once

#include <rapidcheck.h>
#include <rot/quaternion.hpp>
#include <rot/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>

#include "oracle.hpp"
#include "scalars.hpp"

namespace rot_props {

using rot::Quaternion;
using rot::Vec3;

// ---- exponent ranges, scaled to each type --------------------------------------------------
// Tiny angles go down to 2^-(−min_exponent − 25): 2^-996 ≈ 1e-300 in double, 2^-100 ≈ 8e-31
// in float, 2^-16356 in long double; the multiprecision types (whose exponent range is
// enormous) use long double's range.
template <class S>
int tiny_exponent_max() {
  const long e = -static_cast<long>(std::numeric_limits<S>::min_exponent) - 25;
  return static_cast<int>(std::min(e, 16356L));
}
// Very large / very small norms for single-operand laws: |q| up to 2^±(max_exponent − 8).
template <class S>
int huge_exponent_max() {
  return static_cast<int>(std::min(static_cast<long>(std::numeric_limits<S>::max_exponent) - 8, 16375L));
}
// For laws whose formulas square the components (|q|², to_matrix): 2^±(max_exponent/2 − 8).
template <class S>
int squarable_exponent_max() {
  return static_cast<int>(std::min(static_cast<long>(std::numeric_limits<S>::max_exponent) / 2 - 8, 8180L));
}

// "Angle near π": offsets 2^-e below π (angles) or w = 2^-e (quaternions), from e = 27 (the
// issue's "within 1e-8 of π" in double) — but at least digits/2 + 1 where that is smaller
// (float: 13), since a float offset of 2^-27 is below half an ulp of π (2^-23) and every such
// angle would round to π itself — up to digits + 1 (offsets below an ulp, rounding to π: these
// are labelled by their value).
template <class S>
int near_pi_exponent_min() {
  return std::min(27, std::numeric_limits<S>::digits / 2 + 1);
}

template <class S>
S ldexp_s(const S& s, int e) {
  using std::ldexp;
  return S(ldexp(s, e));
}

// π in S, correctly rounded from the oracle (not the library's pi<S>(), which is under test).
template <class S>
S pi_s() {
  return static_cast<S>(ref::pi());
}

template <class S>
std::string show_scalar(const S& s) {
  std::ostringstream os;
  os << std::setprecision(std::numeric_limits<S>::max_digits10) << s;
  return os.str();
}
template <class S>
std::string show_q(const Quaternion<S>& q) {
  return "(" + show_scalar(q.w) + ", " + show_scalar(q.x) + ", " + show_scalar(q.y) + ", " + show_scalar(q.z) + ")";
}
template <class S>
std::string show_v(const Vec3<S>& v) {
  return "(" + show_scalar(v.x) + ", " + show_scalar(v.y) + ", " + show_scalar(v.z) + ")";
}

// The support's own normalization (scaled by the largest component).
template <class S>
Quaternion<S> unit_of(const Quaternion<S>& q) {
  using std::abs;
  using std::sqrt;
  S m = std::max({S(abs(q.w)), S(abs(q.x)), S(abs(q.y)), S(abs(q.z))});
  const S w = q.w / m, x = q.x / m, y = q.y / m, z = q.z / m;
  const S n = sqrt(S(w * w + x * x + y * y + z * z));
  return {w / n, x / n, y / n, z / n};
}
template <class S>
Vec3<S> unit_of(const Vec3<S>& v) {
  const Quaternion<S> q = unit_of(Quaternion<S>{S(0), v.x, v.y, v.z});
  return {q.x, q.y, q.z};
}

// ---- integer building blocks -----------------------------------------------------------------
struct Ints4 {
  int a, b, c, d;
};
inline std::ostream& operator<<(std::ostream& os, const Ints4& i) {
  return os << "(" << i.a << ", " << i.b << ", " << i.c << ", " << i.d << ")";
}
// An integer in [lo, hi] drawn uniformly whatever RapidCheck's size (see the top of this file),
// shrinking towards lo.
inline rc::Gen<int> gen_pick(int lo, int hi) {
  return rc::gen::resize(rc::kNominalSize, rc::gen::inRange(lo, hi + 1));
}
// An integer in [−bound, bound] as sign × magnitude: RapidCheck shrinks inRange towards its
// lower end, so a symmetric range would shrink to −bound; this shrinks to 0, then to +.
inline rc::Gen<int> gen_symmetric(int bound) {
  return rc::gen::map(rc::gen::tuple(gen_pick(0, bound), rc::gen::arbitrary<bool>()),
                      [](const std::tuple<int, bool>& t) { return std::get<1>(t) ? -std::get<0>(t) : std::get<0>(t); });
}
inline rc::Gen<int> gen_int_in(int lo, int hi) {
  return lo == -hi ? gen_symmetric(hi) : gen_pick(lo, hi);
}
inline rc::Gen<Ints4> gen_ints4(int lo, int hi) {
  return rc::gen::map(rc::gen::tuple(gen_int_in(lo, hi), gen_int_in(lo, hi), gen_int_in(lo, hi), gen_int_in(lo, hi)),
                      [](const std::tuple<int, int, int, int>& t) {
                        return Ints4{std::get<0>(t), std::get<1>(t), std::get<2>(t), std::get<3>(t)};
                      });
}
// A non-zero integer 3-vector (an axis direction), shrinking towards (1, 0, 0).
inline rc::Gen<Ints4> gen_axis_ints(int bound) {
  return rc::gen::map(gen_ints4(-bound, bound), [](Ints4 i) {
    if (i.a == 0 && i.b == 0 && i.c == 0) i.a = 1;
    return i;
  });
}

// ---- rotations (unit quaternions) ---------------------------------------------------------------
template <class S>
struct RotationCase {
  Quaternion<S> q;
  std::string regime;
  std::string recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const RotationCase<S>& c) {
  return os << c.regime << " [" << c.recipe << "] q = " << show_q(c.q);
}

template <class S>
rc::Gen<RotationCase<S>> gen_rotation_generic() {
  return rc::gen::map(gen_ints4(-8, 8), [](Ints4 i) {
    if (i.a == 0 && i.b == 0 && i.c == 0 && i.d == 0) i.a = 1;
    const Quaternion<S> q = unit_of(Quaternion<S>{S(i.a), S(i.b), S(i.c), S(i.d)});
    return RotationCase<S>{q, "generic",
                           "unit(" + std::to_string(i.a) + "," + std::to_string(i.b) + "," + std::to_string(i.c) + "," + std::to_string(i.d) + ")"};
  });
}
template <class S>
rc::Gen<RotationCase<S>> gen_rotation_dyadic() {
  return rc::gen::map(gen_ints4(-(1 << 20), 1 << 20), [](Ints4 i) {
    if (i.a == 0 && i.b == 0 && i.c == 0 && i.d == 0) i.a = 1;
    const Quaternion<S> q = unit_of(Quaternion<S>{S(i.a), S(i.b), S(i.c), S(i.d)});
    return RotationCase<S>{q, "generic", "unit(" + std::to_string(i.a) + "," + std::to_string(i.b) + "," + std::to_string(i.c) + "," + std::to_string(i.d) + ")"};
  });
}
// Angle exactly 0: ±1 with the vector part ±0.
template <class S>
rc::Gen<RotationCase<S>> gen_rotation_identity() {
  return rc::gen::map(gen_pick(0, 3), [](int s) {
    const S w = (s & 1) ? S(-1) : S(1);
    const S z = (s & 2) ? S(-0.0) : S(0);
    return RotationCase<S>{Quaternion<S>{w, z, z, z}, "angle 0", (s & 1) ? "-1" : "+1"};
  });
}
// Quarter and half turns about the coordinate axes: (cos kπ/4, sin kπ/4 e_axis).
template <class S>
rc::Gen<RotationCase<S>> gen_rotation_quarter() {
  return rc::gen::map(rc::gen::tuple(gen_pick(0, 2), gen_pick(0, 7)), [](const std::tuple<int, int>& t) {
    using std::sqrt;
    const int axis = std::get<0>(t), k = std::get<1>(t);
    const S h = S(sqrt(S(2))) / S(2);
    const S cs[8] = {S(1), h, S(0), -h, S(-1), -h, S(0), h};
    const S c = cs[k], s = cs[(k + 6) % 8];
    Quaternion<S> q{c, S(0), S(0), S(0)};
    (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
    return RotationCase<S>{q, k % 4 == 0 ? "angle 0" : (k % 4 == 2 ? "angle pi exactly" : "quarter turn"),
                           "axis " + std::to_string(axis) + ", angle " + std::to_string(k) + "*pi/2"};
  });
}
// Tiny angles: |V| = k/256 · 2^-e, w = ±√(1 − |V|²) (the sign −: q near −1, log near w ≈ −1).
template <class S>
rc::Gen<RotationCase<S>> gen_rotation_tiny() {
  return rc::gen::exec([] {
    const Ints4 a = *gen_axis_ints(4);
    const int e = *gen_pick(20, tiny_exponent_max<S>());
    const int k = *gen_pick(1, 255);
    const bool neg = *rc::gen::arbitrary<bool>();
    using std::sqrt;
    const Vec3<S> n = unit_of(Vec3<S>{S(a.a), S(a.b), S(a.c)});
    const S t = ldexp_s(S(k) / S(256), -e);
    S w = S(sqrt(S(S(1) - t * t)));
    Quaternion<S> q{w, t * n.x, t * n.y, t * n.z};
    if (neg) q = -q;
    return RotationCase<S>{q, "tiny angle", std::string(neg ? "-" : "") + "axis(" + std::to_string(a.a) + "," + std::to_string(a.b) + "," + std::to_string(a.c) + ") |V|=" +
                                                std::to_string(k) + "/256*2^-" + std::to_string(e)};
  });
}
// Near π: w = ±k/256 · 2^-e with e ≥ near_pi_exponent_min (27, float 13; angle π − 2|w|),
// V = √(1 − w²) N.
template <class S>
rc::Gen<RotationCase<S>> gen_rotation_near_pi() {
  return rc::gen::exec([] {
    const Ints4 a = *gen_axis_ints(4);
    const int e = *gen_pick(near_pi_exponent_min<S>(), tiny_exponent_max<S>());
    const int k = *gen_pick(1, 255);
    const bool neg = *rc::gen::arbitrary<bool>();
    using std::sqrt;
    const Vec3<S> n = unit_of(Vec3<S>{S(a.a), S(a.b), S(a.c)});
    const S w = ldexp_s(S(k) / S(256), -e);
    const S r = S(sqrt(S(S(1) - w * w)));
    const Quaternion<S> q{neg ? S(-w) : w, r * n.x, r * n.y, r * n.z};
    return RotationCase<S>{q, "angle near pi", "axis(" + std::to_string(a.a) + "," + std::to_string(a.b) + "," + std::to_string(a.c) + ") w=" + (neg ? "-" : "") +
                                                   std::to_string(k) + "/256*2^-" + std::to_string(e)};
  });
}
// Angle exactly π: w = +0 or −0.
template <class S>
rc::Gen<RotationCase<S>> gen_rotation_half_turn() {
  return rc::gen::map(rc::gen::tuple(gen_axis_ints(8), rc::gen::arbitrary<bool>()), [](const std::tuple<Ints4, bool>& t) {
    const Ints4 a = std::get<0>(t);
    const bool neg = std::get<1>(t);
    const Vec3<S> n = unit_of(Vec3<S>{S(a.a), S(a.b), S(a.c)});
    return RotationCase<S>{Quaternion<S>{neg ? S(-0.0) : S(0), n.x, n.y, n.z}, neg ? "angle pi, w = -0" : "angle pi exactly",
                           "axis(" + std::to_string(a.a) + "," + std::to_string(a.b) + "," + std::to_string(a.c) + ")"};
  });
}

// Every rotation regime, generic ones most often. The weights give each regime at least 10% of
// the cases (generic 27%, angle 0 12%, quarter turn 10%, tiny angle 13%, angle near pi 13%,
// angle pi exactly 15%, angle pi with w = −0 10%), so that 100 cases miss a regime with
// probability ≤ 0.9^100 ≈ 3e-5, and a law that draws gen_rotation in half of its cases with
// ≤ 0.95^100 ≈ 0.6% (the gate of tools/show-regimes.sh; make test's seed is fixed).
template <class S>
rc::Gen<RotationCase<S>> gen_rotation() {
  return rc::gen::weightedOneOf<RotationCase<S>>({{3, gen_rotation_generic<S>()},
                                                  {1, gen_rotation_dyadic<S>()},
                                                  {1, gen_rotation_identity<S>()},
                                                  {3, gen_rotation_quarter<S>()},
                                                  {2, gen_rotation_tiny<S>()},
                                                  {2, gen_rotation_near_pi<S>()},
                                                  {3, gen_rotation_half_turn<S>()}});
}
// Generic rotations only (for laws whose accuracy bound is absolute and regime-free).
template <class S>
rc::Gen<RotationCase<S>> gen_rotation_plain() {
  return rc::gen::weightedOneOf<RotationCase<S>>({{2, gen_rotation_generic<S>()}, {1, gen_rotation_dyadic<S>()}});
}

// ---- general quaternions --------------------------------------------------------------------
template <class S>
struct QuaternionCase {
  Quaternion<S> q;
  std::string regime;
  std::string recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const QuaternionCase<S>& c) {
  return os << c.regime << " [" << c.recipe << "] q = " << show_q(c.q);
}
// Small integers in [−8, 8] times 2^e, |e| ≤ emax (e = 0 half of the time): exact in every
// type. Zero is replaced by 1 when nonzero is true.
template <class S>
rc::Gen<QuaternionCase<S>> gen_quaternion(int emax, bool nonzero = true) {
  return rc::gen::exec([emax, nonzero] {
    Ints4 i = *gen_ints4(-8, 8);
    if (nonzero && i.a == 0 && i.b == 0 && i.c == 0 && i.d == 0) i.a = 1;
    // e = sign·magnitude so that both signs are equally likely and e shrinks towards 0.
    const int e = emax == 0 ? 0 : *rc::gen::weightedOneOf<int>({{2, rc::gen::just(0)}, {1, gen_pick(1, emax)}, {1, rc::gen::map(gen_pick(1, emax), [](int m) { return -m; })}});
    const Quaternion<S> q{ldexp_s(S(i.a), e), ldexp_s(S(i.b), e), ldexp_s(S(i.c), e), ldexp_s(S(i.d), e)};
    const std::string regime = e == 0 ? "small integers" : (e > 0 ? (e > emax / 2 ? "very large norm" : "large norm") : (-e > emax / 2 ? "very small norm" : "small norm"));
    return QuaternionCase<S>{q, regime, "(" + std::to_string(i.a) + "," + std::to_string(i.b) + "," + std::to_string(i.c) + "," + std::to_string(i.d) + ")*2^" + std::to_string(e)};
  });
}

// ---- vectors ---------------------------------------------------------------------------------
template <class S>
struct VectorCase {
  Vec3<S> v;
  std::string recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const VectorCase<S>& c) {
  return os << "[" << c.recipe << "] v = " << show_v(c.v);
}
// Integers in [−16, 16] times 2^e, |e| ≤ 8: exact in every type.
template <class S>
rc::Gen<VectorCase<S>> gen_vector() {
  return rc::gen::exec([] {
    const Ints4 i = *gen_ints4(-16, 16);
    const int e = *gen_symmetric(8);
    return VectorCase<S>{Vec3<S>{ldexp_s(S(i.a), e), ldexp_s(S(i.b), e), ldexp_s(S(i.c), e)},
                         "(" + std::to_string(i.a) + "," + std::to_string(i.b) + "," + std::to_string(i.c) + ")*2^" + std::to_string(e)};
  });
}

// ---- angles -------------------------------------------------------------------------------------
template <class S>
struct AngleCase {
  S angle;
  std::string regime;
  std::string recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const AngleCase<S>& c) {
  return os << c.regime << " [" << c.recipe << "] angle = " << show_scalar(c.angle);
}
// k·π/2^m, |k·π/2^m| ≤ 2π: shrinks to 0, then to multiples of π.
template <class S>
rc::Gen<AngleCase<S>> gen_angle_pi_multiple() {
  return rc::gen::exec([] {
    const int m = *gen_pick(0, 10);
    const int k = *gen_symmetric(2 << m);
    const S a = ldexp_s(S(S(k) * pi_s<S>()), -m);  // exact scaling: k = ±2^m gives ±π in S
    const int pi_k = 1 << m;
    return AngleCase<S>{a, k == 0 ? "angle 0" : (k == pi_k || k == -pi_k) ? "angle pi exactly" : "multiple of pi/2^m",
                        std::to_string(k) + "*pi/2^" + std::to_string(m)};
  });
}
template <class S>
rc::Gen<AngleCase<S>> gen_angle_generic() {
  return rc::gen::map(gen_symmetric(12867), [](int k) {
    return AngleCase<S>{ldexp_s(S(k), -12), "generic", std::to_string(k) + "/4096"};
  });
}
template <class S>
rc::Gen<AngleCase<S>> gen_angle_special() {
  return rc::gen::exec([] {
    const int which = *gen_pick(0, 3);
    const bool neg = *rc::gen::arbitrary<bool>();
    const S sign = neg ? S(-1) : S(1);
    if (which == 0) return AngleCase<S>{neg ? S(-0.0) : S(0), "angle 0", neg ? "-0" : "+0"};
    if (which == 1) {
      const int e = *gen_pick(20, tiny_exponent_max<S>());
      const int k = *gen_pick(1, 255);
      return AngleCase<S>{S(sign * ldexp_s(S(k) / S(256), -e)), "tiny angle", (neg ? "-" : "") + std::to_string(k) + "/256*2^-" + std::to_string(e)};
    }
    if (which == 2) {
      // Offsets from 2^-near_pi_exponent_min down to below half an ulp of π (those round to π).
      const int e = *gen_pick(near_pi_exponent_min<S>(), std::numeric_limits<S>::digits + 1);
      const int k = *gen_pick(1, 255);
      const S a = S(pi_s<S>() - ldexp_s(S(k) / S(256), -e));
      return AngleCase<S>{S(sign * a), a == pi_s<S>() ? "angle pi exactly" : "angle near pi",
                          (neg ? "-(pi - " : "(pi - ") + std::to_string(k) + "/256*2^-" + std::to_string(e) + ")"};
    }
    return AngleCase<S>{S(sign * pi_s<S>()), "angle pi exactly", neg ? "-pi" : "pi"};
  });
}
// Special angles take 40% of the cases, 10% each for angle 0, tiny, near π and π exactly
// (near π loses a quarter to rounding to π in float, a tenth in double: still ≥ 7%).
template <class S>
rc::Gen<AngleCase<S>> gen_angle() {
  return rc::gen::weightedOneOf<AngleCase<S>>({{3, gen_angle_pi_multiple<S>()}, {3, gen_angle_generic<S>()}, {4, gen_angle_special<S>()}});
}

}  // namespace rot_props

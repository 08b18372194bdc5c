// Quaternion algebra laws (C10–C14, and the non-commutativity of C11). Exact laws are
// checked on small-integer quaternions, where every operation is exact in every scalar type
// (|products| ≤ 8⁴·16 < 2^24), so the comparison is ==; accuracy laws are checked on unit
// and on very large / very small quaternions against the oracle.
#pragma once

#include <rot/quaternion.hpp>
#include <rot/vec3.hpp>

#include <stdexcept>

#include "../support/generators.hpp"
#include "../support/impl.hpp"
#include "../support/require.hpp"
#include "../support/tolerances.hpp"

namespace rot_props::algebra {

using rot::Quaternion;
using rot::Vec3;

// C10, C11: i² = j² = k² = ijk = −1, ij = k, jk = i, ki = j, ji = −k, kj = −i, ik = −j —
// every product of two signed basis units equals Hamilton's table, exactly.
template <class S, class Impl = RotImpl>
void hamiltonTableHolds() {
  const int a = *rc::gen::inRange(0, 4), b = *rc::gen::inRange(0, 4);
  const int sa = *rc::gen::element(1, -1), sb = *rc::gen::element(1, -1);
  // table[a][b] = (sign, index) of e_a e_b, basis 0 = 1, 1 = i, 2 = j, 3 = k.
  static constexpr int sign[4][4] = {{1, 1, 1, 1}, {1, -1, 1, -1}, {1, -1, -1, 1}, {1, 1, -1, -1}};
  static constexpr int index[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
  auto unit = [](int i, int s) {
    Quaternion<S> q{S(0), S(0), S(0), S(0)};
    (i == 0 ? q.w : i == 1 ? q.x : i == 2 ? q.y : q.z) = S(s);
    return q;
  };
  RC_TAG(a == b ? "square" : "mixed");
  const Quaternion<S> product = Impl::mul(unit(a, sa), unit(b, sb));
  require(product == unit(index[a][b], sign[a][b] * sa * sb), "e_a e_b differs from Hamilton's table");
  // ijk = −1
  require(Impl::mul(Impl::mul(unit(1, 1), unit(2, 1)), unit(3, 1)) == unit(0, -1), "ijk != -1");
}

// C12: QQ' = aa' − V·V' + aV' + a'V + V×V' — exactly on integers, within γ_4 on rotations.
template <class S, class Impl = RotImpl>
void productMatchesLectureFormula() {
  const auto p = *gen_quaternion<S>(0, false), q = *gen_quaternion<S>(0, false);
  const Quaternion<S> pq = Impl::mul(p.q, q.q);
  require(ref::diff(pq, ref::mul(ref::promote(p.q), ref::promote(q.q))) == 0, "integer product differs from C12");
  const auto r1 = *gen_rotation<S>(), r2 = *gen_rotation<S>();
  RC_TAG(r1.regime);
  const ref::Q exact = ref::mul(ref::promote(r1.q), ref::promote(r2.q));
  const ref::O scale = ref::norm(ref::promote(r1.q)) * ref::norm(ref::promote(r2.q));
  require_within<S>(ref::in_u<S>(ref::diff(Impl::mul(r1.q, r2.q), exact) / scale), tol::product, "Hamilton product");
  require(Impl::compose(r1.q, r2.q) == Impl::mul(r1.q, r2.q), "compose(a, b) != a*b");
}

// C12 consequence: the product is associative, (pq)r = p(qr).
template <class S, class Impl = RotImpl>
void productIsAssociative() {
  const auto p = *gen_quaternion<S>(0, false), q = *gen_quaternion<S>(0, false), r = *gen_quaternion<S>(0, false);
  require(Impl::mul(Impl::mul(p.q, q.q), r.q) == Impl::mul(p.q, Impl::mul(q.q, r.q)), "(pq)r != p(qr) on integers");
  const auto a = *gen_rotation<S>(), b = *gen_rotation<S>(), c = *gen_rotation<S>();
  RC_TAG(a.regime);
  const ref::Q A = ref::promote(a.q), B = ref::promote(b.q), C = ref::promote(c.q);
  const ref::Q exact = ref::mul(ref::mul(A, B), C);
  const ref::O scale = ref::norm(A) * ref::norm(B) * ref::norm(C);
  require_within<S>(ref::in_u<S>(ref::diff(Impl::mul(Impl::mul(a.q, b.q), c.q), exact) / scale), tol::triple_product, "(pq)r");
  require_within<S>(ref::in_u<S>(ref::diff(Impl::mul(a.q, Impl::mul(b.q, c.q)), exact) / scale), tol::triple_product, "p(qr)");
}

// The product distributes over the sum: p(q + r) = pq + pr, (q + r)p = qp + rp.
template <class S, class Impl = RotImpl>
void productDistributesOverSum() {
  const auto p = *gen_quaternion<S>(0, false), q = *gen_quaternion<S>(0, false), r = *gen_quaternion<S>(0, false);
  RC_TAG(p.regime);
  require(Impl::mul(p.q, Quaternion<S>(q.q + r.q)) == Quaternion<S>(Impl::mul(p.q, q.q) + Impl::mul(p.q, r.q)), "p(q+r) != pq+pr");
  require(Impl::mul(Quaternion<S>(q.q + r.q), p.q) == Quaternion<S>(Impl::mul(q.q, p.q) + Impl::mul(r.q, p.q)), "(q+r)p != qp+rp");
  require(Quaternion<S>(p.q - q.q) == Quaternion<S>(p.q + Quaternion<S>(-q.q)), "p-q != p+(-q)");
}

// C13 / C16: |pq| = |p||q| (exactly for |·|² on integers; within bounds at every scale).
template <class S, class Impl = RotImpl>
void normIsMultiplicative() {
  const auto p = *gen_quaternion<S>(0, false), q = *gen_quaternion<S>(0, false);
  require(Impl::squared_norm(Quaternion<S>(p.q * q.q)) == S(Impl::squared_norm(p.q) * Impl::squared_norm(q.q)), "|pq|^2 != |p|^2|q|^2 on integers");
  const int e = squarable_exponent_max<S>() / 2;
  const auto a = *gen_quaternion<S>(e), b = *gen_quaternion<S>(e);
  RC_TAG(a.regime);
  const ref::O exact = ref::norm(ref::promote(a.q)) * ref::norm(ref::promote(b.q));
  if (exact == 0) return;
  require_within<S>(ref::in_u<S>(abs(rot_props::promote(S(Impl::norm(Quaternion<S>(a.q * b.q)))) - exact) / exact), tol::norm_of_product, "norm(pq)");
}

// C13: ‖Q‖ is accurate at every scale — no overflow for |q| near the largest finite value and
// no underflow near the smallest (the plain √(a²+b²+c²+d²) fails both).
template <class S, class Impl = RotImpl>
void normNeitherOverflowsNorUnderflows() {
  const auto a = *gen_quaternion<S>(huge_exponent_max<S>());
  RC_CLASSIFY(a.regime == "very large norm", "very large norm");
  RC_CLASSIFY(a.regime == "very small norm", "very small norm");
  const ref::O exact = ref::norm(ref::promote(a.q));
  require_within<S>(ref::in_u<S>(abs(rot_props::promote(S(Impl::norm(a.q))) - exact) / exact), tol::norm, "norm(q)");
  const rot::Vec3<S> v = a.q.vec();
  const ref::O exact_v = ref::vnorm(ref::promote(v));
  if (exact_v != 0)
    require_within<S>(ref::in_u<S>(abs(rot_props::promote(S(Impl::norm(v))) - exact_v) / exact_v), tol::norm, "norm(v)");
  // ‖Q‖² = QQ* is real (C13), exactly on integers.
  const auto p = *gen_quaternion<S>(0, false);
  const Quaternion<S> qq = p.q * Impl::conjugate(p.q);
  require(qq == Quaternion<S>{Impl::squared_norm(p.q), S(0), S(0), S(0)}, "QQ* != |Q|^2");
}

// C13, C14: Q** = Q, (Q + Q')* = Q* + Q'*, (QQ')* = Q'* Q*, exactly.
template <class S, class Impl = RotImpl>
void conjugateLawsHold() {
  const auto p = *gen_quaternion<S>(0, false), q = *gen_quaternion<S>(0, false);
  RC_TAG(p.regime);
  require(Impl::conjugate(Impl::conjugate(p.q)) == p.q, "Q** != Q");
  require(Impl::conjugate(Quaternion<S>(p.q + q.q)) == Quaternion<S>(Impl::conjugate(p.q) + Impl::conjugate(q.q)), "(Q+Q')* != Q*+Q'*");
  require(Impl::conjugate(Quaternion<S>(p.q * q.q)) == Quaternion<S>(Impl::conjugate(q.q) * Impl::conjugate(p.q)), "(QQ')* != Q'*Q*");
  require(Impl::conjugate(p.q) == Quaternion<S>{p.q.w, S(-p.q.x), S(-p.q.y), S(-p.q.z)}, "Q* != a - V");
}

// C14: Q⁻¹ = Q*/‖Q‖² at every scale, QQ⁻¹ = 1, (QQ')⁻¹ = Q'⁻¹Q⁻¹; zero has no inverse.
template <class S, class Impl = RotImpl>
void inverseLawsHold() {
  const auto a = *gen_quaternion<S>(huge_exponent_max<S>());
  RC_TAG(a.regime);
  const ref::Q A = ref::promote(a.q);
  const ref::O inv_scale = 1 / ref::norm(A);
  require_within<S>(ref::in_u<S>(ref::diff(Impl::inverse(a.q), ref::inv(A)) / inv_scale), tol::inverse, "inverse(q)");
  require_within<S>(ref::in_u<S>(ref::diff(Quaternion<S>(a.q * Impl::inverse(a.q)), ref::Q{1, 0, 0, 0})), tol::times_inverse, "q inverse(q) - 1");
  const int e = squarable_exponent_max<S>() / 2;
  const auto p = *gen_quaternion<S>(e), q = *gen_quaternion<S>(e);
  const ref::Q P = ref::promote(p.q), Qq = ref::promote(q.q);
  const ref::Q exact = ref::inv(ref::mul(P, Qq));
  const ref::O scale = 1 / (ref::norm(P) * ref::norm(Qq));
  require_within<S>(ref::in_u<S>(ref::diff(Impl::inverse(Quaternion<S>(p.q * q.q)), exact) / scale), tol::inverse_of_product, "inverse(QQ')");
  require_within<S>(ref::in_u<S>(ref::diff(Quaternion<S>(Impl::inverse(q.q) * Impl::inverse(p.q)), exact) / scale), tol::product_of_inverses, "inverse(Q') inverse(Q)");
  bool threw = false;
  try {
    (void)Impl::inverse(Quaternion<S>{S(0), S(0), S(0), S(0)});
  } catch (const rot::invalid_rotation&) {
    threw = true;
  }
  require(threw, "inverse(0) did not throw invalid_rotation");
}

// C11: pq − qp = 2 V×V', so pq = qp exactly when the vector parts are parallel.
template <class S, class Impl = RotImpl>
void commutatorIsTwiceTheCrossProduct() {
  const auto p = *gen_quaternion<S>(0, false);
  const bool parallel = *rc::gen::weightedElement<bool>({{1, true}, {2, false}});
  rot::Quaternion<S> q = (*gen_quaternion<S>(0, false)).q;
  if (parallel) {  // V' = k V (and any real part)
    const int k = *rc::gen::inRange(-3, 4);
    q = {q.w, S(S(k) * p.q.x), S(S(k) * p.q.y), S(S(k) * p.q.z)};
  }
  RC_CLASSIFY(parallel, "parallel vector parts");
  const Quaternion<S> commutator = Quaternion<S>(Impl::mul(p.q, q) - Impl::mul(q, p.q));
  const rot::Vec3<S> c = rot::cross(p.q.vec(), q.vec());
  require(commutator == Quaternion<S>{S(0), S(2) * c.x, S(2) * c.y, S(2) * c.z}, "pq - qp != 2 V x V'");
  const bool commute = Impl::mul(p.q, q) == Impl::mul(q, p.q);
  require(commute == (c == rot::Vec3<S>{}), "pq = qp is not equivalent to V x V' = 0");
}

// C13: Q/‖Q‖ is a unit quaternion, accurate at every scale; zero and non-finite are rejected.
template <class S, class Impl = RotImpl>
void normalizeGivesTheUnitQuaternion() {
  const auto a = *gen_quaternion<S>(huge_exponent_max<S>());
  RC_TAG(a.regime);
  require_within<S>(ref::in_u<S>(ref::diff(Impl::normalize(a.q), ref::unit(ref::promote(a.q)))), tol::normalize, "normalize(q)");
  int thrown = 0;
  for (const S& bad : {S(0), std::numeric_limits<S>::infinity(), std::numeric_limits<S>::quiet_NaN()}) {
    try {
      (void)Impl::normalize(Quaternion<S>{bad, S(0), S(0), S(0)});
    } catch (const rot::invalid_rotation&) {
      ++thrown;
    }
  }
  require(thrown == 3, "normalize accepted a zero or non-finite quaternion");
}

// C12's V×V' (and pq − qp = 2V×V', C11) for nearly parallel vectors: accurate_cross keeps
// every component accurate to 2u relative, where the plain formula cancels. Inputs use
// every significand bit (so no product is exact) and b = a + small integers.
template <class S, class Impl = RotImpl>
void accurateCrossIsAccurateForNearlyParallelVectors() {
  const int half = std::numeric_limits<S>::digits / 2 - 1;
  auto big = [half] {
    const int hi = *rc::gen::inRange(-(1 << std::min(half, 30)), 1 << std::min(half, 30));
    const int lo = *rc::gen::inRange(0, 1 << std::min(half, 30));
    return ldexp_s(S(hi), std::min(half, 30)) + S(lo);
  };
  const Vec3<S> a{big(), big(), big()};
  const Ints4 d = *gen_ints4(-4, 4);
  const Vec3<S> b{S(a.x + S(d.a)), S(a.y + S(d.b)), S(a.z + S(d.c))};
  RC_TAG(d.a == 0 && d.b == 0 && d.c == 0 ? "identical vectors" : "nearly parallel vectors");
  const Vec3<S> c = Impl::accurate_cross(a, b);
  const ref::V exact = ref::vcross(ref::promote(a), ref::promote(b));
  const ref::V got = ref::promote(c);
  const ref::O ex[3] = {exact.x, exact.y, exact.z}, gt[3] = {got.x, got.y, got.z};
  for (int i = 0; i < 3; ++i) {
    if (ex[i] == 0) {
      require(gt[i] == 0, "accurate_cross: exact zero component not zero");
    } else {
      require_within<S>(ref::in_u<S>(abs(gt[i] - ex[i]) / abs(ex[i])), tol::accurate_cross, "accurate_cross component, relative");
    }
  }
}

// rescale_first_order(q) = q·2/(1 + |q|²) (the Padé form, quaternion.hpp): a positive
// multiple of q, and for |q|² = n = 1 + δ its norm² is 4n/(1 + n)² = 1 − δ²/(2 + δ)²: unit
// to second order in δ. Checked for q a rounded unit quaternion scaled by 1 + k·2^-e (δ from
// 2^-3 down to below √ε, where δ² is below rounding).
template <class S, class Impl = RotImpl>
void rescaleFirstOrderRestoresTheNormToSecondOrder() {
  const auto r = *gen_rotation_plain<S>();
  const int e = *rc::gen::inRange(4, std::numeric_limits<S>::digits / 2 + 1);
  const int k = *rc::gen::inRange(1, 256) * *rc::gen::element(1, -1);
  RC_TAG(e < std::numeric_limits<S>::digits / 4 ? "norm defect above eps^(1/4)" : "norm defect below eps^(1/4)");
  const S scale = S(S(1) + ldexp_s(S(k), -e - 8));  // 1 + (k/256)·2^-e
  const Quaternion<S> q{S(r.q.w * scale), S(r.q.x * scale), S(r.q.y * scale), S(r.q.z * scale)};
  const ref::Q Q = ref::promote(q);
  const ref::O n = ref::norm2(Q);
  const ref::Q exact = ref::scale(2 / (1 + n), Q);
  const Quaternion<S> got = Impl::rescale_first_order(q);
  require_within<S>(ref::in_u<S>(ref::diff(got, exact)), tol::rescale_first_order, "rescale_first_order(q) against q 2/(1 + |q|^2)");
  // | |r|² − 1 | ≤ the exact (n − 1)²/(1 + n)² plus the rounding of |r|² (tolerances.hpp).
  const ref::O second_order = (n - 1) * (n - 1) / ((1 + n) * (1 + n));
  require_within<S>(ref::in_u<S>(abs(ref::norm2(ref::promote(got)) - 1)), ref::in_u<S>(second_order) + tol::rescale_first_order_norm2,
                    "rescale_first_order(q): | |r|^2 - 1 | above (|q|^2 - 1)^2/(1 + |q|^2)^2");
}

}  // namespace rot_props::algebra

// The laws every adapted quaternion type must obey (adapter.hpp), as RapidCheck property
// bodies: each draws its inputs with the suite's own generators (../support/generators.hpp,
// the SLERP and Euler cases of ../laws/), runs them through the adapter, and measures the
// result against the MPFR oracle (../support/oracle.hpp) with a bound in units of the
// scalar's ε (tolerances.hpp). The same bodies check rot itself (rot_adapter.hpp), Eigen,
// glm and a user's type; properties<Q>() lists them in a fixed order.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "../laws/euler.hpp"
#include "../laws/slerp.hpp"
#include "../support/generators.hpp"
#include "../support/oracle.hpp"
#include "../support/require.hpp"
#include "adapter.hpp"
#include "tolerances.hpp"

namespace rot::check {

namespace detail {

namespace ref = rot_props::ref;
using rot_props::require;

template <class Q>
using S_ = typename adapter<Q>::scalar;
template <class S>
using M3 = std::array<std::array<S, 3>, 3>;

template <class Q>
Q make(const rot::Quaternion<S_<Q>>& q) {
  return adapter<Q>::from_wxyz(q.w, q.x, q.y, q.z);
}
template <class Q>
rot::Quaternion<S_<Q>> wxyz(const Q& q) {
  const std::array<S_<Q>, 4> a = adapter<Q>::to_wxyz(q);
  return {a[0], a[1], a[2], a[3]};
}
template <class S>
bool finite(const rot::Quaternion<S>& q) {
  return rot::is_finite(q.w) && rot::is_finite(q.x) && rot::is_finite(q.y) && rot::is_finite(q.z);
}
template <class S>
ref::M promote(const M3<S>& m) {
  ref::M r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = rot_props::promote(m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
  return r;
}
template <class S>
M3<S> to_array(const rot::Mat3<S>& m) {
  M3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = m.m[i][j];
  return r;
}
inline ref::M transpose(const ref::M& m) {
  ref::M r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[j][i];
  return r;
}
inline ref::O unit_defect(const ref::Q& q) { return abs(ref::norm2(q) - 1); }
template <class S>
std::string show_ref(const ref::Q& q) {
  return rot_props::show_q(rot::Quaternion<S>{static_cast<S>(q.w), static_cast<S>(q.x), static_cast<S>(q.y), static_cast<S>(q.z)});
}
template <class S>
std::string show_ref(const ref::V& v) {
  return rot_props::show_v(rot::Vec3<S>{static_cast<S>(v.x), static_cast<S>(v.y), static_cast<S>(v.z)});
}

// require_within, with a description of the failing values built only when it fails (the
// oracle's values printed in S).
template <class S, class Detail>
void within(double error_u, double bound_u, const std::string& what, Detail&& detail) {
  if (!(error_u <= bound_u)) rot_props::require_within<S>(error_u, bound_u, what + " (" + detail() + ")");
  rot_props::require_within<S>(error_u, bound_u, what);
}

}  // namespace detail

namespace laws {

using namespace detail;
using rot_props::gen_rotation;
using rot_props::gen_vector;

// The adapter reads back what it was given (storage order, constructor argument order).
template <adapted Q>
void componentsRoundTripExactly() {
  using S = S_<Q>;
  const auto c = *gen_rotation<S>();
  RC_TAG(c.regime);
  const rot::Quaternion<S> b = wxyz<Q>(make<Q>(c.q));
  require(b.w == c.q.w && b.x == c.q.x && b.y == c.q.y && b.z == c.q.z,
          "to_wxyz(from_wxyz(q)) = " + rot_props::show_q(b) + " is not q");
}

// compose(a, b) is the Hamilton product a·b (b applied first): the order matters (C11).
template <adapted Q>
void compositionMatchesTheHamiltonProduct() {
  using S = S_<Q>;
  const auto a = *gen_rotation<S>(), b = *gen_rotation<S>();
  RC_TAG(a.regime);
  const ref::Q A = ref::promote(a.q), B = ref::promote(b.q), P = ref::mul(A, B);
  const rot::Quaternion<S> c = wxyz<Q>(adapter<Q>::compose(make<Q>(a.q), make<Q>(b.q)));
  require(finite(c), "compose returned NaN/inf");
  const ref::O scale = ref::norm(A) * ref::norm(B);
  within<S>(ref::in_u<S>(ref::diff(c, P) / scale), tol::product, "compose(a, b) against the Hamilton product a*b", [&] {
    const bool swapped = ref::in_u<S>(ref::diff(c, ref::mul(B, A)) / scale) <= tol::product;
    return "got " + rot_props::show_q(c) + ", a*b = " + show_ref<S>(P) + (swapped ? "; it is b*a: the order is swapped" : "");
  });
}

// (ab)c = a(bc), both against the exact product.
template <adapted Q>
void compositionIsAssociative() {
  using S = S_<Q>;
  const auto a = *gen_rotation<S>(), b = *gen_rotation<S>(), c = *gen_rotation<S>();
  const Q qa = make<Q>(a.q), qb = make<Q>(b.q), qc = make<Q>(c.q);
  const ref::Q A = ref::promote(a.q), B = ref::promote(b.q), C = ref::promote(c.q);
  const ref::Q exact = ref::mul(ref::mul(A, B), C);
  const ref::O scale = ref::norm(A) * ref::norm(B) * ref::norm(C);
  const rot::Quaternion<S> left = wxyz<Q>(adapter<Q>::compose(adapter<Q>::compose(qa, qb), qc));
  const rot::Quaternion<S> right = wxyz<Q>(adapter<Q>::compose(qa, adapter<Q>::compose(qb, qc)));
  within<S>(ref::in_u<S>(ref::diff(left, exact) / scale), tol::triple_product, "(ab)c against abc",
            [&] { return "got " + rot_props::show_q(left) + ", abc = " + show_ref<S>(exact); });
  within<S>(ref::in_u<S>(ref::diff(right, exact) / scale), tol::triple_product, "a(bc) against abc",
            [&] { return "got " + rot_props::show_q(right) + ", abc = " + show_ref<S>(exact); });
}

// rotate(compose(a, b), v) = R(a) R(b) v: composition is the homomorphism to rotations,
// b applied first.
template <adapted Q>
void composedRotationAppliesTheSecondFirst() {
  using S = S_<Q>;
  const auto a = *gen_rotation<S>(), b = *gen_rotation<S>();
  const auto v = *gen_vector<S>();
  RC_TAG(a.regime);
  const Q c = adapter<Q>::compose(make<Q>(a.q), make<Q>(b.q));
  const std::array<S, 3> r = adapter<Q>::rotate(c, {v.v.x, v.v.y, v.v.z});
  const ref::V V = ref::promote(v.v);
  const ref::V exact = ref::rotate(ref::promote(a.q), ref::rotate(ref::promote(b.q), V));
  const ref::O nv = ref::vnorm(V);
  if (nv == 0) return;
  const rot::Vec3<S> got{r[0], r[1], r[2]};
  const double defect = ref::in_u<S>(unit_defect(ref::promote(wxyz<Q>(c))));
  within<S>(ref::in_u<S>(ref::diff(got, exact) / nv), tol::homomorphism + tol::unit_defect_fast * defect,
            "rotate(compose(a, b), v) against R(a) R(b) v", [&] {
              const ref::V other = ref::rotate(ref::promote(b.q), ref::rotate(ref::promote(a.q), V));
              const bool swapped = ref::in_u<S>(ref::diff(got, other) / nv) <= tol::homomorphism + tol::unit_defect_fast * defect;
              return "got " + rot_props::show_v(got) + ", R(a)R(b)v = " + show_ref<S>(exact) + (swapped ? "; it is R(b)R(a)v: a is applied first" : "");
            });
}

// rotate(q, v) = q v q* against the oracle (the matrix of q/|q| times v), relative to |v|.
template <adapted Q>
void rotationMatchesTheOracle() {
  using S = S_<Q>;
  const auto q = *gen_rotation<S>();
  const auto v = *gen_vector<S>();
  RC_TAG(q.regime);
  const std::array<S, 3> r = adapter<Q>::rotate(make<Q>(q.q), {v.v.x, v.v.y, v.v.z});
  const ref::V V = ref::promote(v.v);
  const ref::Q A = ref::promote(q.q);
  const ref::V exact = ref::rotate(A, V);
  const ref::O nv = ref::vnorm(V);
  if (nv == 0) return;
  const rot::Vec3<S> got{r[0], r[1], r[2]};
  const double bound = tol::rotate_fast + tol::unit_defect_fast * ref::in_u<S>(unit_defect(A));
  within<S>(ref::in_u<S>(ref::diff(got, exact) / nv), bound, "rotate(q, v) against the oracle", [&] {
    const bool inverse = ref::in_u<S>(ref::diff(got, ref::rotate(ref::conj(A), V)) / nv) <= bound;
    return "got " + rot_props::show_v(got) + ", q v q* = " + show_ref<S>(exact) + (inverse ? "; it is q* v q: a passive rotation" : "");
  });
}

// inverse(q) = q*/|q|², each component relative to 1/|q|.
template <adapted Q>
void inverseMatchesTheOracle() {
  using S = S_<Q>;
  const auto q = *gen_rotation<S>();
  RC_TAG(q.regime);
  const ref::Q A = ref::promote(q.q), exact = ref::inv(A);
  const rot::Quaternion<S> got = wxyz<Q>(adapter<Q>::inverse(make<Q>(q.q)));
  require(finite(got), "inverse returned NaN/inf");
  within<S>(ref::in_u<S>(ref::diff(got, exact) * ref::norm(A)), tol::inverse, "inverse(q) against q*/|q|^2",
            [&] { return "got " + rot_props::show_q(got) + ", q^-1 = " + show_ref<S>(exact); });
}

// q·q⁻¹ = q⁻¹·q = 1 (exactly +1, not −1: this is the algebra).
template <adapted Q>
void composingWithTheInverseGivesTheIdentity() {
  using S = S_<Q>;
  const auto q = *gen_rotation<S>();
  RC_TAG(q.regime);
  const Q x = make<Q>(q.q), xi = adapter<Q>::inverse(x);
  const ref::Q one{ref::O(1), ref::O(0), ref::O(0), ref::O(0)};
  const rot::Quaternion<S> r = wxyz<Q>(adapter<Q>::compose(x, xi)), l = wxyz<Q>(adapter<Q>::compose(xi, x));
  within<S>(ref::in_u<S>(ref::diff(r, one)), tol::times_inverse, "q * inverse(q) against 1", [&] { return "got " + rot_props::show_q(r); });
  within<S>(ref::in_u<S>(ref::diff(l, one)), tol::times_inverse, "inverse(q) * q against 1", [&] { return "got " + rot_props::show_q(l); });
}

// to_matrix(q) is the matrix of the active rotation, m[row][col], acting on column vectors.
template <adapted Q>
void matrixMatchesTheOracle() {
  using S = S_<Q>;
  const auto q = *gen_rotation<S>();
  RC_TAG(q.regime);
  const ref::Q A = ref::promote(q.q);
  const ref::M exact = ref::matrix(A), got = promote<S>(adapter<Q>::to_matrix(make<Q>(q.q)));
  const double bound = tol::to_matrix + tol::unit_defect_matrix * ref::in_u<S>(unit_defect(A));
  within<S>(ref::in_u<S>(ref::mdiff(got, exact)), bound, "to_matrix(q) against the oracle, largest entry error", [&] {
    const bool transposed = ref::in_u<S>(ref::mdiff(transpose(got), exact)) <= bound;
    return std::string(transposed ? "it is the transpose: column-major storage or a passive rotation" : "not the transpose either");
  });
}

// from_matrix(to_matrix(q)) = ±q/|q|.
template <adapted Q>
void matrixRoundTripReturnsTheRotation() {
  using S = S_<Q>;
  const auto q = *gen_rotation<S>();
  RC_TAG(q.regime);
  const Q x = make<Q>(q.q);
  const ref::Q A = ref::promote(q.q);
  const rot::Quaternion<S> got = wxyz<Q>(adapter<Q>::from_matrix(adapter<Q>::to_matrix(x)));
  require(finite(got), "from_matrix returned NaN/inf");
  const double bound = tol::quaternion_round_trip + tol::unit_defect_round_trip * ref::in_u<S>(unit_defect(A));
  within<S>(ref::in_u<S>(ref::diff_up_to_sign(got, ref::unit(A))), bound, "from_matrix(to_matrix(q)) against +-q/|q|",
            [&] { return "got " + rot_props::show_q(got); });
}

// |compose(a, b)| = |a||b| (unit in, unit out, up to the product's rounding).
template <adapted Q>
void compositionKeepsTheUnitNorm() {
  using S = S_<Q>;
  const auto a = *gen_rotation<S>(), b = *gen_rotation<S>();
  RC_TAG(a.regime);
  const ref::Q A = ref::promote(a.q), B = ref::promote(b.q);
  const rot::Quaternion<S> c = wxyz<Q>(adapter<Q>::compose(make<Q>(a.q), make<Q>(b.q)));
  within<S>(ref::in_u<S>(abs(ref::norm(ref::promote(c)) - ref::norm(A) * ref::norm(B))), tol::product_norm2, "|compose(a, b)| - |a||b|",
            [&] { return "got " + rot_props::show_q(c); });
}

// slerp(a, b, 0) = a, slerp(a, b, 1) = ±b, slerp(q, q, t) = q and slerp(q, −q, t) = ±q
// (the same rotation: the shortest path is to stay), all within the SLERP bound, no NaN.
template <adapted Q>
void slerpStartsAtTheFirstAndEndsAtTheSecond() {
  using S = S_<Q>;
  const auto c = *rot_props::slerp::gen_slerp_case<S>();
  RC_TAG(c.regime);
  const Q a = make<Q>(c.q0), b = make<Q>(c.q1);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  const rot::Quaternion<S> s0 = wxyz<Q>(adapter<Q>::slerp(a, b, S(0))), s1 = wxyz<Q>(adapter<Q>::slerp(a, b, S(1)));
  const rot::Quaternion<S> same = wxyz<Q>(adapter<Q>::slerp(a, a, c.t)), anti = wxyz<Q>(adapter<Q>::slerp(a, make<Q>(-c.q0), c.t));
  require(finite(s0) && finite(s1) && finite(same) && finite(anti), "slerp returned NaN/inf");
  within<S>(ref::in_u<S>(ref::diff(s0, A)), tol::slerp, "slerp(a, b, 0) against a", [&] { return "got " + rot_props::show_q(s0); });
  within<S>(ref::in_u<S>(ref::diff_up_to_sign(s1, B)), tol::slerp, "slerp(a, b, 1) against +-b", [&] { return "got " + rot_props::show_q(s1); });
  within<S>(ref::in_u<S>(ref::diff(same, A)), tol::slerp, "slerp(q, q, t) against q", [&] { return "got " + rot_props::show_q(same); });
  within<S>(ref::in_u<S>(ref::diff_up_to_sign(anti, A)), tol::slerp, "slerp(q, -q, t) against +-q", [&] { return "got " + rot_props::show_q(anti); });
}

// slerp follows the shorter great arc: q0 (q0* q1')^t with q1' = ±q1, q0·q1' ≥ 0 (either arc
// when q0·q1 is within rounding of 0), unit norm, for every regime incl. antipodal endpoints.
template <adapted Q>
void slerpMatchesTheShortestGeodesic() {
  using S = S_<Q>;
  const auto c = *rot_props::slerp::gen_slerp_case<S>();
  RC_TAG(c.regime);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  const ref::O T = rot_props::promote(c.t);
  const rot::Quaternion<S> s = wxyz<Q>(adapter<Q>::slerp(make<Q>(c.q0), make<Q>(c.q1), c.t));
  require(finite(s), "slerp returned NaN/inf");
  const ref::Q exact = ref::slerp(A, B, T);
  ref::O err = ref::diff(s, exact);
  if (rot_props::slerp::arc_is_ambiguous<S>(A, B))
    err = std::min(ref::diff(s, ref::slerp(A, B, T, false)), ref::diff(s, ref::slerp(A, ref::scale(ref::O(-1), B), T, false)));
  within<S>(ref::in_u<S>(err), tol::slerp, "slerp against the shortest geodesic", [&] {
    const bool longer = ref::in_u<S>(ref::diff(s, ref::slerp(A, B, T, false))) <= tol::slerp;
    return "got " + rot_props::show_q(s) + ", expected " + show_ref<S>(exact) + (longer ? "; it took the longer arc" : "");
  });
  within<S>(ref::in_u<S>(abs(ref::norm(ref::promote(s)) - 1)), tol::slerp_norm, "|slerp| - 1", [&] { return "got " + rot_props::show_q(s); });
}

// Constant angular speed: d(s(t1), s(t2)) = |t2 − t1|·d(q0, q1), and s(t) stays on the
// shorter arc (s(t)·q0 ≥ 0).
template <adapted Q>
void slerpHasConstantAngularSpeed() {
  using S = S_<Q>;
  const auto c = *rot_props::slerp::gen_slerp_case<S>();
  RC_TAG(c.regime);
  const S t2 = rot_props::ldexp_s(S(*rc::gen::inRange(0, 1025)), -10);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  const Q a = make<Q>(c.q0), b = make<Q>(c.q1);
  const rot::Quaternion<S> r1 = wxyz<Q>(adapter<Q>::slerp(a, b, c.t)), r2 = wxyz<Q>(adapter<Q>::slerp(a, b, t2));
  require(finite(r1) && finite(r2), "slerp returned NaN/inf");
  const ref::Q s1 = ref::promote(r1), s2 = ref::promote(r2);
  const ref::O dt = abs(rot_props::promote(t2) - rot_props::promote(c.t));
  // Two outputs within tol::slerp each: the angle between them (twice the S³ arc) ≤ 4·tol::slerp.
  within<S>(ref::in_u<S>(abs(ref::distance(s1, s2) - dt * ref::distance(A, B))), 4 * tol::slerp, "d(s(t1), s(t2)) - |t2 - t1| d(q0, q1)",
            [&] { return "s(t1) = " + rot_props::show_q(r1) + ", s(t2) = " + rot_props::show_q(r2) + ", t2 = " + rot_props::show_scalar(t2); });
  if (!rot_props::slerp::arc_is_ambiguous<S>(A, B))
    require(ref::qdot(s1, A) >= -ref::O(tol::slerp) * rot_props::promote(std::numeric_limits<S>::epsilon()),
            "slerp left the shorter arc: s(t) = " + rot_props::show_q(r1));
}

// ---- Euler angles (declared sequences only) ------------------------------------------------
template <class S>
struct EulerInput {
  rot::Quaternion<S> q;
  std::size_t convention;
  std::string regime;
  std::string recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const EulerInput<S>& c) {
  return os << c.regime << " [" << c.recipe << "] q = " << rot_props::show_q(c.q);
}

// A rotation for the declared sequence number i: any rotation (every regime of gen_rotation),
// or one built from Euler angles of that sequence with the middle angle exactly at, within
// 1e-10 of, or 2^-4..2^-20 from gimbal lock (the oracle's product of the three elemental
// quaternions, rounded to S, with either sign).
template <class S>
rc::Gen<EulerInput<S>> gen_euler_input(const std::vector<euler_convention>& conventions) {
  return rc::gen::exec([conventions] {
    const std::size_t i = static_cast<std::size_t>(*rc::gen::inRange(0, static_cast<int>(conventions.size())));
    const rot::EulerSequence seq = conventions[i].sequence;
    const int kind = *rc::gen::weightedElement<int>({{3, 0}, {1, 1}, {1, 2}, {1, 3}});
    if (kind == 0) {
      const auto r = *gen_rotation<S>();
      return EulerInput<S>{r.q, i, r.regime, rot::to_string(seq) + " " + r.recipe};
    }
    const int ka = *rot_props::gen_symmetric(12867), kc = *rot_props::gen_symmetric(12867);
    const int which = *rc::gen::inRange(0, 2);
    const ref::O lock = rot_props::euler::lock_angle(seq, which), inward = which == 0 ? ref::O(1) : ref::O(-1);
    ref::O b = lock;
    std::string regime = "at gimbal lock", offset = "0";
    if (kind == 2) {
      const int e = *rc::gen::inRange(34, std::numeric_limits<S>::digits + 10), k = *rc::gen::inRange(1, 256);
      b = lock + inward * ldexp(ref::O(k) / 256, -e);
      regime = "within 1e-10 of gimbal lock";
      offset = std::to_string(k) + "/256*2^-" + std::to_string(e);
    } else if (kind == 3) {
      const int e = *rc::gen::inRange(4, 21);
      b = lock + inward * ldexp(ref::O(1), -e);
      regime = "near gimbal lock (2^-4..2^-20)";
      offset = "2^-" + std::to_string(e);
    }
    const ref::O a = ref::O(ka) / 4096, c = ref::O(kc) / 4096;
    const ref::Q qa = ref::axis_quaternion(seq.axes[0], a), qb = ref::axis_quaternion(seq.axes[1], b), qc = ref::axis_quaternion(seq.axes[2], c);
    const ref::Q e = seq.intrinsic ? ref::mul(ref::mul(qa, qb), qc) : ref::mul(ref::mul(qc, qb), qa);
    // Either sign of the quaternion (q and −q are the same rotation; an extraction must not
    // depend on the sign).
    const bool negate = *rc::gen::arbitrary<bool>();
    rot::Quaternion<S> q{static_cast<S>(e.w), static_cast<S>(e.x), static_cast<S>(e.y), static_cast<S>(e.z)};
    if (negate) q = -q;
    return EulerInput<S>{q, i, regime,
                         std::string(negate ? "-" : "") + rot::to_string(seq) + " a=" + std::to_string(ka) + "/4096 b=lock" + std::to_string(which) + (which == 0 ? "+" : "-") + offset +
                             " c=" + std::to_string(kc) + "/4096"};
  });
}

// to_euler(q, seq) reproduces the rotation (backward error: the oracle's exact rotation of
// the returned angles against R(q)), at and near gimbal lock too.
template <adapted_with_euler Q>
void eulerAnglesReproduceTheRotation() {
  using S = S_<Q>;
  const std::vector<euler_convention> conv = adapter<Q>::euler_conventions();
  const auto c = *gen_euler_input<S>(conv);
  RC_TAG(c.regime);
  const rot::EulerSequence seq = conv[c.convention].sequence;
  const std::array<S, 3> e = adapter<Q>::to_euler(make<Q>(c.q), seq);
  require(rot::is_finite(e[0]) && rot::is_finite(e[1]) && rot::is_finite(e[2]), "to_euler returned NaN/inf");
  const ref::M back = rot_props::euler::euler_matrix(seq, rot_props::promote(e[0]), rot_props::promote(e[1]), rot_props::promote(e[2]));
  const ref::Q A = ref::promote(c.q);
  const double bound = tol::euler_backward_total + tol::unit_defect_matrix * ref::in_u<S>(unit_defect(A)) +
                       rot_props::tol::trig<S>(static_cast<double>(e[0])) + rot_props::tol::trig<S>(static_cast<double>(e[1])) +
                       rot_props::tol::trig<S>(static_cast<double>(e[2]));
  within<S>(ref::in_u<S>(ref::mdiff(back, ref::matrix(A))), bound, rot::to_string(seq) + " Euler angles back to a rotation against R(q)", [&] {
    // Where the case is: at or near gimbal lock (the returned middle angle within 2^-4 of it,
    // the generator's widest near-lock offset) or away from it (hints.hpp reads this).
    const ref::O lock = rot_props::euler::lock_distance(seq, rot_props::promote(e[1]));
    const std::string where = lock == 0 ? "at gimbal lock"
                              : lock <= ldexp(ref::O(1), -4)
                                  ? "near gimbal lock: the middle angle is " + rot_props::show_scalar(static_cast<double>(lock)) + " rad from it"
                                  : "away from gimbal lock";
    return "angles (" + rot_props::show_scalar(e[0]) + ", " + rot_props::show_scalar(e[1]) + ", " + rot_props::show_scalar(e[2]) + "); " + where;
  });
}

// The angles lie in the ranges the type declares.
template <adapted_with_euler Q>
void eulerAnglesAreInTheDeclaredRanges() {
  using S = S_<Q>;
  const std::vector<euler_convention> conv = adapter<Q>::euler_conventions();
  const auto c = *gen_euler_input<S>(conv);
  RC_TAG(c.regime);
  const euler_convention& k = conv[c.convention];
  const std::array<S, 3> e = adapter<Q>::to_euler(make<Q>(c.q), k.sequence);
  const S pi = rot_props::pi_s<S>();  // correctly rounded: an angle returned as ±fl(π) is in range
  for (std::size_t i = 0; i < 3; ++i) {
    const S lo = S(S(k.range_in_pi[i][0]) * pi), hi = S(S(k.range_in_pi[i][1]) * pi);
    require(e[i] >= lo && e[i] <= hi, rot::to_string(k.sequence) + " angle " + std::to_string(i + 1) + " = " + rot_props::show_scalar(e[i]) +
                                          " is outside the declared [" + std::to_string(k.range_in_pi[i][0]) + ", " +
                                          std::to_string(k.range_in_pi[i][1]) + "]*pi");
  }
}

}  // namespace laws

// One law: its name (a sentence), and its body (null when the type does not declare the
// operation it needs, e.g. no Euler extraction).
struct property {
  std::string name;
  void (*body)();
};

template <adapted Q>
std::vector<property> properties() {
  std::vector<property> p = {
      {"componentsRoundTripExactly", &laws::componentsRoundTripExactly<Q>},
      {"compositionMatchesTheHamiltonProduct", &laws::compositionMatchesTheHamiltonProduct<Q>},
      {"compositionIsAssociative", &laws::compositionIsAssociative<Q>},
      {"composedRotationAppliesTheSecondFirst", &laws::composedRotationAppliesTheSecondFirst<Q>},
      {"compositionKeepsTheUnitNorm", &laws::compositionKeepsTheUnitNorm<Q>},
      {"rotationMatchesTheOracle", &laws::rotationMatchesTheOracle<Q>},
      {"inverseMatchesTheOracle", &laws::inverseMatchesTheOracle<Q>},
      {"composingWithTheInverseGivesTheIdentity", &laws::composingWithTheInverseGivesTheIdentity<Q>},
      {"matrixMatchesTheOracle", &laws::matrixMatchesTheOracle<Q>},
      {"matrixRoundTripReturnsTheRotation", &laws::matrixRoundTripReturnsTheRotation<Q>},
      {"slerpStartsAtTheFirstAndEndsAtTheSecond", &laws::slerpStartsAtTheFirstAndEndsAtTheSecond<Q>},
      {"slerpMatchesTheShortestGeodesic", &laws::slerpMatchesTheShortestGeodesic<Q>},
      {"slerpHasConstantAngularSpeed", &laws::slerpHasConstantAngularSpeed<Q>},
  };
  if constexpr (adapted_with_euler<Q>) {
    p.push_back({"eulerAnglesReproduceTheRotation", &laws::eulerAnglesReproduceTheRotation<Q>});
    p.push_back({"eulerAnglesAreInTheDeclaredRanges", &laws::eulerAnglesAreInTheDeclaredRanges<Q>});
  } else {
    p.push_back({"eulerAnglesReproduceTheRotation", nullptr});
    p.push_back({"eulerAnglesAreInTheDeclaredRanges", nullptr});
  }
  return p;
}

}  // namespace rot::check

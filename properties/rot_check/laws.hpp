// The laws every adapted quaternion type must obey (adapter.hpp), as RapidCheck property
// bodies: each draws its inputs with the suite's own generators (../support/generators.hpp,
// the SLERP and Euler cases of ../laws/), runs them through the adapter, and measures the
// result against the MPFR oracle (../support/oracle.hpp) with a bound in units of the
// scalar's ε (tolerances.hpp). The same bodies check rot itself (rot_adapter.hpp), Eigen,
// glm and a user's type; properties<Q>() lists them in a fixed order.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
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
// The largest component difference of two oracle quaternions.
inline ref::O qdiff(const ref::Q& a, const ref::Q& b) {
  ref::O m = abs(a.w - b.w);
  for (const ref::O& d : {abs(a.x - b.x), abs(a.y - b.y), abs(a.z - b.z)})
    if (d > m) m = d;
  return m;
}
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

// ---- generators of the optional laws -------------------------------------------------------
// gen_rotation's tiny angles reach 2^-996 (double), where an absolute error is far below ε
// whatever the formula; the laws with an absolute bound on an angle also need the angles
// where a formula through acos(w) loses its digits (√ε near w = 1): |V| = k/256 · 2^-e with
// e = 1 .. digits + 2, w = ±√(1 − |V|²) (formed in S, as gen_rotation_tiny does).
template <class S>
rc::Gen<rot_props::RotationCase<S>> gen_rotation_small() {
  return rc::gen::exec([] {
    const rot_props::Ints4 a = *rot_props::gen_axis_ints(4);
    const int e = *rot_props::gen_pick(1, std::numeric_limits<S>::digits + 2);
    const int k = *rot_props::gen_pick(1, 255);
    const bool neg = *rc::gen::arbitrary<bool>();
    using std::sqrt;
    const rot::Vec3<S> n = rot_props::unit_of(rot::Vec3<S>{S(a.a), S(a.b), S(a.c)});
    const S t = rot_props::ldexp_s(S(k) / S(256), -e);
    rot::Quaternion<S> q{S(sqrt(S(S(1) - t * t))), t * n.x, t * n.y, t * n.z};
    if (neg) q = -q;
    return rot_props::RotationCase<S>{q, "small angle (|V| 2^-1..2^-digits)",
                                      std::string(neg ? "-" : "") + "axis(" + std::to_string(a.a) + "," + std::to_string(a.b) + "," + std::to_string(a.c) +
                                          ") |V|=" + std::to_string(k) + "/256*2^-" + std::to_string(e)};
  });
}
// Every regime of gen_rotation, and the small angles above in a third of the cases.
template <class S>
rc::Gen<rot_props::RotationCase<S>> gen_rotation_with_small() {
  return rc::gen::weightedOneOf<rot_props::RotationCase<S>>({{2, gen_rotation<S>()}, {1, gen_rotation_small<S>()}});
}

// ---- the half turn, through the mandatory from_matrix ---------------------------------------
// A rotation by π − 2^-k (k = 1 .. digits + 2, the last ones rounding to π) or exactly π about
// an integer axis, exact in the oracle: its matrix correctly rounded to S, through from_matrix,
// against ±q. Where the trace is −1 + O(2^-2k) a trace-based conversion loses w.
template <adapted Q>
void matrixNearTheHalfTurnGivesTheRotation() {
  using S = S_<Q>;
  const auto a = *rot_props::gen_axis_ints(8);
  const int digits = std::numeric_limits<S>::digits;
  const int k = *rc::gen::weightedOneOf<int>({{3, rot_props::gen_pick(1, digits + 2)}, {1, rc::gen::just(0)}});
  RC_TAG(k == 0 ? "angle pi exactly" : "angle pi - 2^-k");
  const ref::V ax{ref::O(a.a), ref::O(a.b), ref::O(a.c)};
  const ref::V n = ref::vscale(ref::O(1) / ref::vnorm(ax), ax);
  const ref::O theta = k == 0 ? ref::pi() : ref::pi() - ldexp(ref::O(1), -k);
  const ref::O c = cos(theta / 2), sn = sin(theta / 2);
  const ref::Q exact{c, sn * n.x, sn * n.y, sn * n.z};
  const ref::M m = ref::matrix(exact);
  M3<S> rounded;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rounded[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = static_cast<S>(m.m[i][j]);
  const rot::Quaternion<S> got = wxyz<Q>(adapter<Q>::from_matrix(rounded));
  require(finite(got), "from_matrix returned NaN/inf");
  within<S>(ref::in_u<S>(ref::diff_up_to_sign(got, exact)), tol::half_turn_matrix,
            "from_matrix of the rounded matrix of a rotation by pi - 2^-" + std::to_string(k) + " against +-q", [&] {
              return "axis (" + std::to_string(a.a) + "," + std::to_string(a.b) + "," + std::to_string(a.c) + "), got " + rot_props::show_q(got) +
                     ", q = " + show_ref<S>(exact);
            });
}

// ---- rotation angle --------------------------------------------------------------------------
// angle(q) against the oracle's 2 atan2(|V|, |w|) ∈ [0, π], absolute; a type declaring
// [0, 2π] (the angle of q itself, not of the rotation) is folded to 2π − θ above π, in the
// oracle. Every regime of gen_rotation (tiny angles, near π, ±0 at π) and the small angles of
// gen_rotation_small, where 2 acos(w) loses √ε; and the declared range.
template <adapted_with_angle Q>
void rotationAngleMatchesTheOracle() {
  using S = S_<Q>;
  const auto q = *gen_rotation_with_small<S>();
  RC_TAG(q.regime);
  const S got = adapter<Q>::angle(make<Q>(q.q));
  require(rot::is_finite(got), "angle returned NaN/inf");
  const double range = adapter<Q>::angle_range_in_pi;
  const S hi = S(S(range) * rot_props::pi_s<S>());
  require(got >= S(0) && got <= hi, "angle(q) = " + rot_props::show_scalar(got) + " is outside the declared [0, " + std::to_string(range) + "]*pi");
  ref::O g = rot_props::promote(got);
  if (g > ref::pi()) g = 2 * ref::pi() - g;
  const ref::O exact = ref::angle(ref::promote(q.q));
  within<S>(ref::in_u<S>(abs(g - exact)), tol::angle, "angle(q) against 2 atan2(|V|, |w|)", [&] {
    // The angle on S³ (half the rotation's) is the usual slip: say so when it fits.
    const bool half = ref::in_u<S>(abs(rot_props::promote(got) - exact / 2)) <= tol::angle;
    return "got " + rot_props::show_scalar(got) + ", exact " + rot_props::show_scalar(static_cast<S>(exact)) +
           (half ? "; it is half the rotation angle: the quaternion's angle on S3" : "");
  });
}

// ---- axis-angle --------------------------------------------------------------------------------
// to_axis_angle(q) = (θ, n) reproduces the rotation: the oracle's (cos(θ/2), sin(θ/2) n), with n
// as returned, against ±q/|q| (backward error; an axis off unit length counts).
template <adapted_with_to_axis_angle Q>
void axisAngleReproducesTheRotation() {
  using S = S_<Q>;
  const auto q = *gen_rotation_with_small<S>();
  RC_TAG(q.regime);
  const std::pair<S, std::array<S, 3>> aa = adapter<Q>::to_axis_angle(make<Q>(q.q));
  const S th = aa.first;
  const std::array<S, 3>& n = aa.second;
  require(rot::is_finite(th) && rot::is_finite(n[0]) && rot::is_finite(n[1]) && rot::is_finite(n[2]), "to_axis_angle returned NaN/inf");
  const ref::O h = rot_props::promote(th) / 2, sh = sin(h);
  const ref::Q back{cos(h), sh * rot_props::promote(n[0]), sh * rot_props::promote(n[1]), sh * rot_props::promote(n[2])};
  const rot::Quaternion<S> back_s{static_cast<S>(back.w), static_cast<S>(back.x), static_cast<S>(back.y), static_cast<S>(back.z)};
  const ref::Q U = ref::unit(ref::promote(q.q));
  const ref::O err = std::min(qdiff(back, U), qdiff(back, ref::scale(ref::O(-1), U)));
  within<S>(ref::in_u<S>(err), tol::axis_angle_backward, "to_axis_angle(q) back to a rotation against +-q", [&] {
    // The usual slips: the half angle, or the inverse rotation (the axis or the angle negated).
    const ref::O h2 = rot_props::promote(th), s2 = sin(h2);
    const ref::Q doubled{cos(h2), s2 * rot_props::promote(n[0]), s2 * rot_props::promote(n[1]), s2 * rot_props::promote(n[2])};
    const ref::Q Ui = ref::conj(U);
    const double b = tol::axis_angle_backward;
    const bool half = ref::in_u<S>(std::min(qdiff(doubled, U), qdiff(doubled, ref::scale(ref::O(-1), U)))) <= b;
    const bool inverse = ref::in_u<S>(std::min(qdiff(back, Ui), qdiff(back, ref::scale(ref::O(-1), Ui)))) <= b;
    return "angle " + rot_props::show_scalar(th) + ", axis " + rot_props::show_v(rot::Vec3<S>{n[0], n[1], n[2]}) + ", back " + rot_props::show_q(back_s) +
           (half ? "; it is half the rotation angle: the quaternion's angle on S3" : "") +
           (inverse ? "; it is the inverse rotation: the axis or the angle has the wrong sign" : "");
  });
}

// from_axis_angle(n, θ) against (cos(θ/2), sin(θ/2) n/|n|), up to sign: n the support's rounded
// unit axis, θ every regime of gen_angle (0, tiny, near and at ±π, up to ±2π).
template <adapted_with_from_axis_angle Q>
void axisAngleConstructionMatchesTheOracle() {
  using S = S_<Q>;
  const auto ai = *rot_props::gen_axis_ints(8);
  const auto a = *rot_props::gen_angle<S>();
  RC_TAG(a.regime);
  const rot::Vec3<S> n = rot_props::unit_of(rot::Vec3<S>{S(ai.a), S(ai.b), S(ai.c)});
  const rot::Quaternion<S> got = wxyz<Q>(adapter<Q>::from_axis_angle({n.x, n.y, n.z}, a.angle));
  require(finite(got), "from_axis_angle returned NaN/inf");
  const ref::V N = ref::promote(n);
  const ref::O nn = ref::vnorm(N), h = rot_props::promote(a.angle) / 2, sh = sin(h) / nn;
  const ref::Q exact{cos(h), sh * N.x, sh * N.y, sh * N.z};
  const double bound = tol::axis_angle_construction + ref::in_u<S>(abs(nn - 1)) + rot_props::tol::trig<S>(static_cast<double>(a.angle) / 2);
  within<S>(ref::in_u<S>(ref::diff_up_to_sign(got, exact)), bound, "from_axis_angle(n, angle) against (cos(angle/2), sin(angle/2) n)",
            [&] { return "axis " + rot_props::show_v(n) + ", got " + rot_props::show_q(got) + ", exact " + show_ref<S>(exact); });
}

// ---- angular distance --------------------------------------------------------------------------
// angular_distance(a, b), b = a·d rounded to S with d from every regime of gen_rotation and
// gen_rotation_small (so close pairs and pairs near half a turn apart), against the oracle's angle of a⁻¹b, absolute.
template <adapted_with_angular_distance Q>
void angularDistanceMatchesTheOracle() {
  using S = S_<Q>;
  const auto a = *gen_rotation<S>(), d = *gen_rotation_with_small<S>();
  RC_TAG(d.regime);
  const ref::Q A = ref::promote(a.q), P = ref::mul(A, ref::promote(d.q));
  const rot::Quaternion<S> b{static_cast<S>(P.w), static_cast<S>(P.x), static_cast<S>(P.y), static_cast<S>(P.z)};
  const S got = adapter<Q>::angular_distance(make<Q>(a.q), make<Q>(b));
  require(rot::is_finite(got), "angular_distance returned NaN/inf");
  const ref::O exact = ref::distance(A, ref::promote(b));
  within<S>(ref::in_u<S>(abs(rot_props::promote(got) - exact)), tol::angular_distance_absolute, "angular_distance(a, b) against the angle of a^-1 b",
            [&] {
              const bool half = ref::in_u<S>(abs(rot_props::promote(got) - exact / 2)) <= tol::angular_distance_absolute;
              return "b = " + rot_props::show_q(b) + ", got " + rot_props::show_scalar(got) + ", exact " + rot_props::show_scalar(static_cast<S>(exact)) +
                     (half ? "; it is half the rotation angle: the angle on S3, acos|a.b| without the 2" : "");
            });
}

// ---- nlerp -------------------------------------------------------------------------------------
// nlerp(a, b, t) against unit((1 − t) a + t b') of the given endpoints, up to sign, b' = ±b with
// a·b' ≥ 0 when the type declares the shortest path, else b' = b; the bound grows as the blend's
// norm m shrinks (only possible on the longer arc).
template <adapted_with_nlerp Q>
void nlerpMatchesTheNormalizedBlend() {
  using S = S_<Q>;
  const auto c = *rot_props::slerp::gen_slerp_case<S>();
  RC_TAG(c.regime);
  const ref::Q A = ref::promote(c.q0);
  ref::Q B = ref::promote(c.q1);
  if (adapter<Q>::nlerp_shortest_path && ref::qdot(A, B) < 0) B = ref::scale(ref::O(-1), B);
  const ref::O T = rot_props::promote(c.t);
  const ref::Q blend = ref::add(ref::scale(1 - T, A), ref::scale(T, B));
  const ref::O m = ref::norm(blend);
  if (m < ref::O(1e-3)) return;  // the longer arc through the blend's zero: undefined
  const rot::Quaternion<S> got = wxyz<Q>(adapter<Q>::nlerp(make<Q>(c.q0), make<Q>(c.q1), c.t));
  require(finite(got), "nlerp returned NaN/inf");
  const ref::Q exact = ref::scale(1 / m, blend);
  const double bound = tol::nlerp_blend / static_cast<double>(m) + tol::nlerp_normalize;
  ref::O err = ref::diff_up_to_sign(got, exact);
  // a·b within rounding of 0: either arc is the shorter one (as for slerp).
  if (adapter<Q>::nlerp_shortest_path && rot_props::slerp::arc_is_ambiguous<S>(A, ref::promote(c.q1))) {
    const ref::Q other = ref::add(ref::scale(1 - T, A), ref::scale(-T, B));
    err = std::min(err, ref::diff_up_to_sign(got, ref::unit(other)));
  }
  within<S>(ref::in_u<S>(err), bound, "nlerp(a, b, t) against the normalized blend", [&] {
    ref::Q other = ref::promote(c.q1);
    if (!adapter<Q>::nlerp_shortest_path && ref::qdot(A, other) < 0) other = ref::scale(ref::O(-1), other);
    const ref::Q ob = ref::add(ref::scale(1 - T, A), ref::scale(T, other));
    const bool flip = ref::norm(ob) > 0 && ref::in_u<S>(ref::diff_up_to_sign(got, ref::unit(ob))) <= bound;
    return "got " + rot_props::show_q(got) + ", expected " + show_ref<S>(exact) +
           (flip ? (adapter<Q>::nlerp_shortest_path ? "; it took the longer arc" : "; it took the shorter arc") : "");
  });
}

// ---- normalize -----------------------------------------------------------------------------------
// normalize(q) against q/|q|, per component, for q = small integers times 2^e, |e| ≤ 20 (the
// domain: |q| ∈ [2^-20, 2^24], far from overflow and underflow in float and double).
template <adapted_with_normalize Q>
void normalizeMatchesTheOracle() {
  using S = S_<Q>;
  const auto q = *rot_props::gen_quaternion<S>(20);
  RC_TAG(q.regime);
  const rot::Quaternion<S> got = wxyz<Q>(adapter<Q>::normalize(make<Q>(q.q)));
  require(finite(got), "normalize returned NaN/inf");
  const ref::Q exact = ref::unit(ref::promote(q.q));
  within<S>(ref::in_u<S>(ref::diff(got, exact)), tol::normalize, "normalize(q) against q/|q|",
            [&] { return "got " + rot_props::show_q(got) + ", q/|q| = " + show_ref<S>(exact); });
}

// ---- rotation vector -----------------------------------------------------------------------------
// to_rotation_vector(q) against θ V/|V| (the representative with w ≥ 0, so |θ| ≤ π; either sign
// at w = 0), relative to θ: full relative accuracy for tiny angles, and near π.
template <adapted_with_to_rotation_vector Q>
void rotationVectorMatchesTheOracle() {
  using S = S_<Q>;
  const auto q = *gen_rotation_with_small<S>();
  RC_TAG(q.regime);
  const std::array<S, 3> r = adapter<Q>::to_rotation_vector(make<Q>(q.q));
  const rot::Vec3<S> got{r[0], r[1], r[2]};
  require(rot::is_finite(r[0]) && rot::is_finite(r[1]) && rot::is_finite(r[2]), "to_rotation_vector returned NaN/inf");
  ref::Q P = ref::promote(q.q);
  if (P.w < 0) P = ref::scale(ref::O(-1), P);
  const ref::V vp{P.x, P.y, P.z};
  const ref::O nv = ref::vnorm(vp);
  if (nv == 0) {
    require(got.x == 0 && got.y == 0 && got.z == 0, "to_rotation_vector of the identity is " + rot_props::show_v(got) + ", not 0");
    return;
  }
  const ref::O theta = ref::angle(P);
  const ref::V exact = ref::vscale(theta / nv, vp);
  ref::O err = ref::diff(got, exact);
  if (P.w == 0) err = std::min(err, ref::diff(got, ref::vscale(ref::O(-1), exact)));
  within<S>(ref::in_u<S>(err / theta), tol::rotation_vector, "to_rotation_vector(q) against theta V/|V|, relative to theta", [&] {
    const bool half = ref::in_u<S>(ref::diff(got, ref::vscale(ref::O(1) / 2, exact)) / theta) <= tol::rotation_vector;
    return "got " + rot_props::show_v(got) + ", exact " + show_ref<S>(exact) + (half ? "; it is half the rotation angle: log(q), not 2 log(q)" : "");
  });
}

// from_rotation_vector(v) against exp(v/2) = (cos(θ/2), sin(θ/2) v/θ), up to sign, v = θ n with
// n a rounded unit axis and θ every regime of gen_angle (0, tiny, near and at ±π, up to ±2π):
// the vector part relative to sin(θ/2), w absolute.
template <adapted_with_from_rotation_vector Q>
void rotationVectorConstructionMatchesTheOracle() {
  using S = S_<Q>;
  const auto ai = *rot_props::gen_axis_ints(8);
  const auto a = *rot_props::gen_angle<S>();
  RC_TAG(a.regime);
  const rot::Vec3<S> n = rot_props::unit_of(rot::Vec3<S>{S(ai.a), S(ai.b), S(ai.c)});
  const rot::Vec3<S> v{S(a.angle * n.x), S(a.angle * n.y), S(a.angle * n.z)};
  const rot::Quaternion<S> got = wxyz<Q>(adapter<Q>::from_rotation_vector({v.x, v.y, v.z}));
  require(finite(got), "from_rotation_vector returned NaN/inf");
  const ref::V V = ref::promote(v);
  const ref::O th = ref::vnorm(V);
  ref::Q exact{ref::O(1), ref::O(0), ref::O(0), ref::O(0)};
  if (th > 0) {
    const ref::O k = sin(th / 2) / th;
    exact = ref::Q{cos(th / 2), k * V.x, k * V.y, k * V.z};
  }
  const double t = static_cast<double>(th), s = std::abs(std::sin(t / 2)), c = std::abs(std::cos(t / 2));
  const double vbound = tol::rotation_vector_vpart * s + tol::rotation_vector_half_angle * t * c;
  const double wbound = tol::rotation_vector_half_angle * t * s + rot_props::tol::trig<S>(t / 2);
  const ref::Q neg = ref::scale(ref::O(-1), exact);
  auto excess = [&](const ref::Q& e) {
    const ref::Q p = ref::promote(got);
    const double ew = ref::in_u<S>(abs(p.w - e.w)) / wbound;
    const double ev = ref::in_u<S>(std::max({abs(p.x - e.x), abs(p.y - e.y), abs(p.z - e.z)})) / (vbound > 0 ? vbound : 1e-300);
    return std::max(ew, ev);
  };
  // The worse of the two parts, in units of its bound (≤ 1: within).
  const double worst = std::min(excess(exact), excess(neg));
  within<S>(worst, 1.0, "from_rotation_vector(v) against exp(v/2) (error over its bound: vector part relative to sin(theta/2), w absolute)",
            [&] { return "v = " + rot_props::show_v(v) + ", got " + rot_props::show_q(got) + ", exact " + show_ref<S>(exact); });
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
  p.push_back({"matrixNearTheHalfTurnGivesTheRotation", &laws::matrixNearTheHalfTurnGivesTheRotation<Q>});
  // The optional capabilities (adapter.hpp): null when the type does not declare the operation.
  auto opt = [&p](const char* name, void (*body)()) { p.push_back({name, body}); };
  if constexpr (adapted_with_angle<Q>) opt("rotationAngleMatchesTheOracle", &laws::rotationAngleMatchesTheOracle<Q>);
  else opt("rotationAngleMatchesTheOracle", nullptr);
  if constexpr (adapted_with_to_axis_angle<Q>) opt("axisAngleReproducesTheRotation", &laws::axisAngleReproducesTheRotation<Q>);
  else opt("axisAngleReproducesTheRotation", nullptr);
  if constexpr (adapted_with_from_axis_angle<Q>) opt("axisAngleConstructionMatchesTheOracle", &laws::axisAngleConstructionMatchesTheOracle<Q>);
  else opt("axisAngleConstructionMatchesTheOracle", nullptr);
  if constexpr (adapted_with_angular_distance<Q>) opt("angularDistanceMatchesTheOracle", &laws::angularDistanceMatchesTheOracle<Q>);
  else opt("angularDistanceMatchesTheOracle", nullptr);
  if constexpr (adapted_with_nlerp<Q>) opt("nlerpMatchesTheNormalizedBlend", &laws::nlerpMatchesTheNormalizedBlend<Q>);
  else opt("nlerpMatchesTheNormalizedBlend", nullptr);
  if constexpr (adapted_with_normalize<Q>) opt("normalizeMatchesTheOracle", &laws::normalizeMatchesTheOracle<Q>);
  else opt("normalizeMatchesTheOracle", nullptr);
  if constexpr (adapted_with_to_rotation_vector<Q>) opt("rotationVectorMatchesTheOracle", &laws::rotationVectorMatchesTheOracle<Q>);
  else opt("rotationVectorMatchesTheOracle", nullptr);
  if constexpr (adapted_with_from_rotation_vector<Q>) opt("rotationVectorConstructionMatchesTheOracle", &laws::rotationVectorConstructionMatchesTheOracle<Q>);
  else opt("rotationVectorConstructionMatchesTheOracle", nullptr);
  return p;
}

}  // namespace rot::check

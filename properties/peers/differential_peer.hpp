// The differential comparison's machinery (differential.hpp): the inputs, the tally and
// compare_peer<Q>, which runs one adapted double-precision type against rot on the same
// inputs. A template, so that each peer's own translation unit instantiates it for its
// adapter (add_peer.hpp registers it in differential_peers()); differential.cpp runs them.
#pragma once

#include <rot/rot.hpp>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../rot_check/laws.hpp"
#include "../rot_check/rot_adapter.hpp"
#include "differential.hpp"

namespace rot_peers {

// A peer's differential run: its rows on the inputs given.
struct DifferentialPeer {
  std::string peer;
  std::function<void(std::vector<DiffRow>&, std::uint64_t seed, int n)> run;
};
inline std::vector<DifferentialPeer>& differential_peers() {
  static std::vector<DifferentialPeer> p;
  return p;
}

namespace diff {


namespace ref = rot_props::ref;
namespace tol = rot::check::tol;
using S = double;
using Qd = rot::Quaternion<S>;
using V = rot::Vec3<S>;
using rot::check::adapter;

struct Input {
  Qd a, b;
  V v;
  S t;
  std::string regime;
};

// A rotation by the angle θ about a random axis, θ in the regime's range.
inline Qd rotation_with_angle(std::mt19937_64& rng, S angle) {
  const V n = rot::random_unit_vector<S>(rng);
  return rot::from_axis_angle_unit(n, angle);
}

inline std::vector<Input> make_inputs(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::vector<Input> in;
  const S pi = rot_props::pi_s<S>();
  for (int i = 0; i < n; ++i) {
    Input x;
    const int kind = i % 5;
    x.a = rot::random_rotation<S>(rng);
    x.v = rot::random_unit_vector<S>(rng) * S(std::ldexp(1.0 + rot::uniform_01<S>(rng), static_cast<int>(rng() % 9) - 4));
    x.t = rot::uniform_01<S>(rng);
    if (kind == 0) {
      x.b = rot::random_rotation<S>(rng);
      x.regime = "generic";
    } else if (kind == 1) {  // tiny angle between a and b (and a itself tiny)
      const S d = std::ldexp(rot::uniform_01<S>(rng), -static_cast<int>(10 + rng() % 40));
      x.a = rotation_with_angle(rng, d);
      x.b = rot::compose(x.a, rotation_with_angle(rng, d));
      x.regime = "tiny angles";
    } else if (kind == 2) {  // angle near π
      const S d = std::ldexp(rot::uniform_01<S>(rng), -static_cast<int>(10 + rng() % 40));
      x.a = rotation_with_angle(rng, pi - d);
      x.b = rot::compose(x.a, rotation_with_angle(rng, pi - d));
      x.regime = "angles near pi";
    } else if (kind == 3) {  // nearly antipodal SLERP endpoints: b = −a·(small)
      const S d = std::ldexp(rot::uniform_01<S>(rng), -static_cast<int>(10 + rng() % 40));
      x.b = -rot::compose(x.a, rotation_with_angle(rng, d));
      x.regime = "nearly antipodal endpoints";
    } else {  // Euler ZYX near gimbal lock: middle angle π/2 − 2^-k
      const S yaw = S(pi / 2 - std::ldexp(1.0, -static_cast<int>(4 + rng() % 30)));
      const S roll = S(2 * pi * (rot::uniform_01<S>(rng) - 0.5)), pitch = S(2 * pi * (rot::uniform_01<S>(rng) - 0.5));
      rot::EulerAngles<S> e;
      e.a = roll;
      e.b = (rng() & 1) ? yaw : -yaw;
      e.c = pitch;
      e.seq = rot::parse_euler_sequence("ZYX");
      x.a = rot::to_quaternion(e);
      x.b = rot::random_rotation<S>(rng);
      x.regime = "near gimbal lock (ZYX)";
    }
    in.push_back(x);
  }
  return in;
}

inline std::string describe(const Input& x) {
  return x.regime + ": a = " + rot_props::show_q(x.a) + " b = " + rot_props::show_q(x.b) + " v = " + rot_props::show_v(x.v) +
         " t = " + rot_props::show_scalar(x.t);
}

// One comparison: errors of rot and of the peer against the oracle, the disagreement
// between them (and up to sign), and whether a stated convention explains it.
inline void tally(DiffRow& row, const Input& x, double err_rot, double err_peer, double disagree, double disagree_up_to_sign, double bound,
           bool convention) {
  ++row.inputs;
  row.rot_max_u = std::max(row.rot_max_u, err_rot);
  if (err_peer > row.peer_max_u || row.worst.empty()) {
    if (err_peer >= row.peer_max_u) row.worst = describe(x);
    row.peer_max_u = std::max(row.peer_max_u, err_peer);
  }
  // Both within their bound: their difference is at most 2·bound.
  if (disagree <= 2 * bound) ++row.agree;
  else if (disagree_up_to_sign <= 2 * bound) ++row.double_cover;
  else if (convention) ++row.convention;
  else {
    ++row.inaccuracy;
    (err_peer < err_rot ? row.peer_closer : row.rot_closer) += 1;
  }
}

template <class S_>
double u(const ref::O& e) {
  return ref::in_u<S_>(e);
}

inline Qd as_rot(const std::array<S, 4>& a) { return {a[0], a[1], a[2], a[3]}; }
template <class Q>
Qd R(const Q& q) {
  return as_rot(adapter<Q>::to_wxyz(q));
}
template <class Q>
Q P(const Qd& q) {
  return adapter<Q>::from_wxyz(q.w, q.x, q.y, q.z);
}
inline ref::O qdiff(const Qd& a, const Qd& b) { return ref::diff(a, ref::promote(b)); }
inline ref::O qdiff_sign(const Qd& a, const Qd& b) { return ref::diff_up_to_sign(a, ref::promote(b)); }

template <class Q>
void compare_peer(std::vector<DiffRow>& rows, const std::string& peer, const std::vector<Input>& inputs) {
  using A = adapter<Q>;
  using RA = adapter<Qd>;
  auto row = [&](const char* op) {
    DiffRow r;
    r.operation = op;
    r.peer = peer;
    return r;
  };
  DiffRow compose = row("compose"), rotate = row("rotate"), inverse = row("inverse"), to_matrix = row("to_matrix"),
          from_matrix = row("from_matrix"), slerp = row("slerp"), euler = row("to_euler ZYX");
  const rot::EulerSequence zyx = rot::parse_euler_sequence("ZYX");
  bool peer_has_zyx = false;
  if constexpr (rot::check::adapted_with_euler<Q>)
    for (const auto& c : A::euler_conventions()) peer_has_zyx = peer_has_zyx || c.sequence == zyx;
  for (const Input& x : inputs) {
    const ref::Q Aq = ref::promote(x.a), Bq = ref::promote(x.b);
    {  // compose: the algebra (a·b exactly, so −q is a difference)
      const Qd r = RA::compose(x.a, x.b), p = R(A::compose(P<Q>(x.a), P<Q>(x.b)));
      const ref::Q e = ref::mul(Aq, Bq);
      tally(compose, x, u<S>(ref::diff(r, e)), u<S>(ref::diff(p, e)), u<S>(qdiff(r, p)), u<S>(qdiff_sign(r, p)), tol::product, false);
    }
    {  // rotate
      const std::array<S, 3> r = RA::rotate(x.a, {x.v.x, x.v.y, x.v.z}), p = A::rotate(P<Q>(x.a), {x.v.x, x.v.y, x.v.z});
      const ref::V e = ref::rotate(Aq, ref::promote(x.v));
      const ref::O nv = ref::vnorm(ref::promote(x.v));
      const V rv{r[0], r[1], r[2]}, pv{p[0], p[1], p[2]};
      const double d = u<S>(ref::diff(rv, ref::promote(pv)) / nv);
      tally(rotate, x, u<S>(ref::diff(rv, e) / nv), u<S>(ref::diff(pv, e) / nv), d, d, tol::rotate_fast, false);
    }
    {  // inverse
      const Qd r = RA::inverse(x.a), p = R(A::inverse(P<Q>(x.a)));
      const ref::Q e = ref::inv(Aq);
      tally(inverse, x, u<S>(ref::diff(r, e)), u<S>(ref::diff(p, e)), u<S>(qdiff(r, p)), u<S>(qdiff_sign(r, p)), tol::inverse, false);
    }
    {  // to_matrix
      const auto r = RA::to_matrix(x.a), p = A::to_matrix(P<Q>(x.a));
      const ref::M e = ref::matrix(Aq), rm = rot::check::detail::promote<S>(r), pm = rot::check::detail::promote<S>(p);
      const double d = u<S>(ref::mdiff(rm, pm));
      tally(to_matrix, x, u<S>(ref::mdiff(rm, e)), u<S>(ref::mdiff(pm, e)), d, d, tol::to_matrix, false);
    }
    {  // from_matrix, of the same (rot's) matrix; against the oracle quaternion of that matrix's rotation, ±
      const auto m = RA::to_matrix(x.a);
      const Qd r = RA::from_matrix(m), p = R(A::from_matrix(m));
      const ref::Q e = ref::unit(Aq);
      tally(from_matrix, x, u<S>(ref::diff_up_to_sign(r, e)), u<S>(ref::diff_up_to_sign(p, e)), u<S>(qdiff(r, p)), u<S>(qdiff_sign(r, p)),
            tol::quaternion_round_trip, false);
    }
    {  // slerp: the other arc is a convention only when the shorter one is ambiguous
      const Qd r = RA::slerp(x.a, x.b, x.t), p = R(A::slerp(P<Q>(x.a), P<Q>(x.b), x.t));
      const ref::O T = rot_props::promote(x.t);
      const ref::Q e = ref::slerp(Aq, Bq, T);
      const bool ambiguous = rot_props::slerp::arc_is_ambiguous<S>(Aq, Bq);
      auto err = [&](const Qd& q) {
        ref::O d = ref::diff(q, e);
        if (ambiguous) d = std::min(ref::diff(q, ref::slerp(Aq, Bq, T, false)), ref::diff(q, ref::slerp(Aq, ref::scale(ref::O(-1), Bq), T, false)));
        return u<S>(d);
      };
      tally(slerp, x, err(r), err(p), u<S>(qdiff(r, p)), u<S>(qdiff_sign(r, p)), tol::slerp, ambiguous);
    }
    if (peer_has_zyx) {  // Euler ZYX: another triple of the same rotation is a convention
      if constexpr (rot::check::adapted_with_euler<Q>) {
        const std::array<S, 3> r = RA::to_euler(x.a, zyx), p = A::to_euler(P<Q>(x.a), zyx);
        const ref::M e = ref::matrix(Aq);
        auto back = [&](const std::array<S, 3>& g) {
          return u<S>(ref::mdiff(rot_props::euler::euler_matrix(zyx, rot_props::promote(g[0]), rot_props::promote(g[1]), rot_props::promote(g[2])), e));
        };
        double d = 0;
        for (std::size_t i = 0; i < 3; ++i)
          d = std::max(d, u<S>(abs(rot_props::euler::wrap(rot_props::promote(r[i]) - rot_props::promote(p[i])))));
        const double bound = tol::euler_backward + 3 * rot_props::tol::trig<S>(3.2);
        const double er = back(r), ep = back(p);
        tally(euler, x, er, ep, d, d, bound, ep <= bound && er <= bound);
      }
    }
  }
  for (DiffRow* r : {&compose, &rotate, &inverse, &to_matrix, &from_matrix, &slerp, &euler})
    if (r->inputs) rows.push_back(*r);
}

}  // namespace diff

}  // namespace rot_peers

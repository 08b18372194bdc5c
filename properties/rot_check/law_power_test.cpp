// LawPower for the installable gate (rot_check/laws.hpp, label `law-power`): each adapter law
// is run against an adapter of rot's quaternion with ONE realistic bug (BrokenQ<bug>, below)
// and must be falsified for its own reason — the failing assertion's message contains the
// law's message — so that the laws a user's CI relies on are seen to fail. Double, a fixed
// seed (RC_PARAMS="seed=..." overrides it), up to 2000 cases, no shrinking.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "rot_check/broken_ops.hpp"
#include "rot_check/laws.hpp"
#include "rot_check/rot_adapter.hpp"
#include "support/check.hpp"

namespace bugs {
enum Bug {
  storage_order,      // to_wxyz returns (x, y, z, w)
  swapped_compose,    // compose(a, b) = b a (the JPL/Hamilton order mix-up)
  no_cross_term,      // the product without V x V'
  scaled_compose,     // compose that scales its result by 1 + 2^-20
  rotate_inverse,     // rotate by q* v q (the inverse rotation)
  inverse_is_q,       // inverse returns q
  inverse_w_negated,  // inverse = (-w, x, y, z): a lost sign
  transposed_matrix,  // to_matrix returns R^T
  transposed_from,    // from_matrix reads R^T
  slerp_short_end,    // slerp stops short: t scaled by 0.999
  slerp_long_way,     // slerp without the shortest-path sign flip
  slerp_is_nlerp,     // normalized lerp instead of slerp
  euler_reversed,     // to_euler returns (c, b, a)
  euler_unwrapped,    // to_euler adds 2 pi to the first angle (same rotation, out of range)
  trace_from_matrix,  // from_matrix takes the trace branch whenever 1 + tr > 0 (Irrlicht's)
  angle_acos,         // angle = 2 acos(|w|): loses sqrt(eps) at tiny angles
  axis_half_angle,    // to_axis_angle returns atan2(|V|, w), the half angle
  axis_full_sine,     // from_axis_angle builds (cos angle, sin angle n): the half forgotten
  distance_acos,      // angular_distance = acos(|a.b|): the factor 2 forgotten
  nlerp_unnormalized, // nlerp returns the blend without normalizing it
  normalize_norm2,    // normalize divides by |q|^2
  rotvec_log,         // to_rotation_vector returns log(q) = (theta/2) n
  rotvec_exp_full,    // from_rotation_vector returns exp(v), not exp(v/2)
};
}  // namespace bugs

template <int B>
struct BrokenQ {
  rot::Quaternion<double> q;
};

template <int B>
struct rot::check::adapter<BrokenQ<B>> {
  using scalar = double;
  using Q = BrokenQ<B>;
  using R = rot::check::adapter<rot::Quaternion<double>>;
  static std::string name() { return "BrokenQ"; }
  static Q from_wxyz(double w, double x, double y, double z) { return {R::from_wxyz(w, x, y, z)}; }
  static std::array<double, 4> to_wxyz(const Q& q) {
    if constexpr (B == bugs::storage_order) return {q.q.x, q.q.y, q.q.z, q.q.w};
    return R::to_wxyz(q.q);
  }
  static Q compose(const Q& a, const Q& b) {
    if constexpr (B == bugs::swapped_compose) return {R::compose(b.q, a.q)};
    if constexpr (B == bugs::no_cross_term) {
      const auto& p = a.q;
      const auto& r = b.q;
      return {{p.w * r.w - (p.x * r.x + p.y * r.y + p.z * r.z), p.w * r.x + r.w * p.x, p.w * r.y + r.w * p.y, p.w * r.z + r.w * p.z}};
    }
    if constexpr (B == bugs::scaled_compose) {
      const auto c = R::compose(a.q, b.q);
      const double k = 1 + std::ldexp(1.0, -20);
      return {{c.w * k, c.x * k, c.y * k, c.z * k}};
    }
    return {R::compose(a.q, b.q)};
  }
  static std::array<double, 3> rotate(const Q& q, const std::array<double, 3>& v) {
    if constexpr (B == bugs::rotate_inverse) return R::rotate(rot::conjugate(q.q), v);
    return R::rotate(q.q, v);
  }
  static Q inverse(const Q& q) {
    if constexpr (B == bugs::inverse_is_q) return q;
    if constexpr (B == bugs::inverse_w_negated) return {{-q.q.w, q.q.x, q.q.y, q.q.z}};
    return {R::inverse(q.q)};
  }
  static std::array<std::array<double, 3>, 3> to_matrix(const Q& q) {
    if constexpr (B == bugs::transposed_matrix) return rot::check::broken::transposed(R::to_matrix(q.q));
    return R::to_matrix(q.q);
  }
  static Q from_matrix(std::array<std::array<double, 3>, 3> m) {
    if constexpr (B == bugs::trace_from_matrix) {
      const double t = 1 + m[0][0] + m[1][1] + m[2][2];
      if (t > 0) {
        const double w = std::sqrt(t) / 2, k = 1 / (4 * w);
        return {{w, (m[2][1] - m[1][2]) * k, (m[0][2] - m[2][0]) * k, (m[1][0] - m[0][1]) * k}};
      }
    }
    if constexpr (B == bugs::transposed_from) return {R::from_matrix(rot::check::broken::transposed(m))};
    return {R::from_matrix(m)};
  }
  static Q slerp(const Q& a, const Q& b, double t) {
    if constexpr (B == bugs::slerp_short_end) return {R::slerp(a.q, b.q, t * 0.999)};
    if constexpr (B == bugs::slerp_long_way) {
      return {rot::check::broken::slerp_without_sign_flip(a.q, b.q, t)};
    }
    if constexpr (B == bugs::slerp_is_nlerp) return {rot::nlerp(a.q, b.q, t)};
    return {R::slerp(a.q, b.q, t)};
  }
  static std::vector<rot::check::euler_convention> euler_conventions() { return R::euler_conventions(); }
  static std::array<double, 3> to_euler(const Q& q, const rot::EulerSequence& seq) {
    auto e = R::to_euler(q.q, seq);
    if constexpr (B == bugs::euler_reversed) std::swap(e[0], e[2]);
    if constexpr (B == bugs::euler_unwrapped) e[0] += 2 * std::numbers::pi;
    return e;
  }
  static double angle(const Q& q) {
    if constexpr (B == bugs::angle_acos) return 2 * std::acos(std::min(1.0, std::abs(q.q.w)));
    return R::angle(q.q);
  }
  static constexpr double angle_range_in_pi = R::angle_range_in_pi;
  static std::pair<double, std::array<double, 3>> to_axis_angle(const Q& q) {
    auto a = R::to_axis_angle(q.q);
    if constexpr (B == bugs::axis_half_angle) a.first /= 2;
    return a;
  }
  static Q from_axis_angle(const std::array<double, 3>& n, double angle) {
    if constexpr (B == bugs::axis_full_sine) return {{std::cos(angle), std::sin(angle) * n[0], std::sin(angle) * n[1], std::sin(angle) * n[2]}};
    return {R::from_axis_angle(n, angle)};
  }
  static double angular_distance(const Q& a, const Q& b) {
    if constexpr (B == bugs::distance_acos) return std::acos(std::min(1.0, std::abs(rot::dot(a.q, b.q))));
    return R::angular_distance(a.q, b.q);
  }
  static Q nlerp(const Q& a, const Q& b, double t) {
    if constexpr (B == bugs::nlerp_unnormalized) {
      const rot::Quaternion<double> r = rot::dot(a.q, b.q) < 0 ? -b.q : b.q;
      return {{(1 - t) * a.q.w + t * r.w, (1 - t) * a.q.x + t * r.x, (1 - t) * a.q.y + t * r.y, (1 - t) * a.q.z + t * r.z}};
    }
    return {R::nlerp(a.q, b.q, t)};
  }
  static constexpr bool nlerp_shortest_path = R::nlerp_shortest_path;
  static Q normalize(const Q& q) {
    if constexpr (B == bugs::normalize_norm2) {
      const double n2 = rot::squared_norm(q.q);
      return {{q.q.w / n2, q.q.x / n2, q.q.y / n2, q.q.z / n2}};
    }
    return {R::normalize(q.q)};
  }
  static std::array<double, 3> to_rotation_vector(const Q& q) {
    auto v = R::to_rotation_vector(q.q);
    if constexpr (B == bugs::rotvec_log)
      for (double& x : v) x /= 2;
    return v;
  }
  static Q from_rotation_vector(const std::array<double, 3>& v) {
    if constexpr (B == bugs::rotvec_exp_full) return {R::from_rotation_vector({2 * v[0], 2 * v[1], 2 * v[2]})};
    return {R::from_rotation_vector(v)};
  }
};

namespace {

rc::detail::TestParams params() {
  rc::detail::TestParams p = rc::detail::configuration().testParams;
  const char* env = std::getenv("RC_PARAMS");
  if (!(env && std::strstr(env, "seed="))) p.seed = 20261216;
  p.maxSuccess = 2000;
  p.disableShrinking = true;
  return p;
}

template <class Fn>
void expect_caught(Fn law, const std::string& reason) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const rot_props::Outcome out = rot_props::run_property(std::string(info->test_suite_name()) + "." + info->name(), law, params());
  std::cout << (out.falsified ? "caught after " + std::to_string(out.cases) + " passing cases: " + out.failure : "NOT caught:\n" + out.message) << std::endl;
  EXPECT_TRUE(out.falsified) << "the broken adapter passed the law:\n" << out.message;
  EXPECT_TRUE(rot_props::falsified_for(out, reason)) << "falsified, but not for the law's reason \"" << reason << "\":\n" << out.failure;
}

namespace L = rot::check::laws;
using namespace bugs;

TEST(LawPowerGate, componentsRoundTripExactly_storageOrder) {
  expect_caught(&L::componentsRoundTripExactly<BrokenQ<storage_order>>, "is not q");
}
TEST(LawPowerGate, compositionMatchesTheHamiltonProduct_swapped) {
  expect_caught(&L::compositionMatchesTheHamiltonProduct<BrokenQ<swapped_compose>>, "it is b*a: the order is swapped");
}
TEST(LawPowerGate, compositionIsAssociative_noCrossTerm) {
  expect_caught(&L::compositionIsAssociative<BrokenQ<no_cross_term>>, "against abc");
}
TEST(LawPowerGate, composedRotationAppliesTheSecondFirst_swapped) {
  expect_caught(&L::composedRotationAppliesTheSecondFirst<BrokenQ<swapped_compose>>, "it is R(b)R(a)v: a is applied first");
}
TEST(LawPowerGate, compositionKeepsTheUnitNorm_scaled) {
  expect_caught(&L::compositionKeepsTheUnitNorm<BrokenQ<scaled_compose>>, "|compose(a, b)| - |a||b|");
}
TEST(LawPowerGate, rotationMatchesTheOracle_inverseRotation) {
  expect_caught(&L::rotationMatchesTheOracle<BrokenQ<rotate_inverse>>, "rotate(q, v) against the oracle");
}
TEST(LawPowerGate, inverseMatchesTheOracle_inverseIsQ) {
  expect_caught(&L::inverseMatchesTheOracle<BrokenQ<inverse_is_q>>, "inverse(q) against q*/|q|^2");
}
TEST(LawPowerGate, composingWithTheInverseGivesTheIdentity_lostSign) {
  expect_caught(&L::composingWithTheInverseGivesTheIdentity<BrokenQ<inverse_w_negated>>, "against 1");
}
TEST(LawPowerGate, matrixMatchesTheOracle_transposed) {
  expect_caught(&L::matrixMatchesTheOracle<BrokenQ<transposed_matrix>>, "to_matrix(q) against the oracle");
}
TEST(LawPowerGate, matrixRoundTripReturnsTheRotation_transposedRead) {
  expect_caught(&L::matrixRoundTripReturnsTheRotation<BrokenQ<transposed_from>>, "from_matrix(to_matrix(q)) against +-q/|q|");
}
TEST(LawPowerGate, slerpStartsAtTheFirstAndEndsAtTheSecond_stopsShort) {
  expect_caught(&L::slerpStartsAtTheFirstAndEndsAtTheSecond<BrokenQ<slerp_short_end>>, "slerp(a, b, 1) against +-b");
}
TEST(LawPowerGate, slerpMatchesTheShortestGeodesic_longWay) {
  expect_caught(&L::slerpMatchesTheShortestGeodesic<BrokenQ<slerp_long_way>>, "slerp against the shortest geodesic");
}
TEST(LawPowerGate, slerpHasConstantAngularSpeed_nlerp) {
  expect_caught(&L::slerpHasConstantAngularSpeed<BrokenQ<slerp_is_nlerp>>, "d(s(t1), s(t2)) - |t2 - t1| d(q0, q1)");
}
TEST(LawPowerGate, eulerAnglesReproduceTheRotation_reversed) {
  expect_caught(&L::eulerAnglesReproduceTheRotation<BrokenQ<euler_reversed>>, "Euler angles back to a rotation against R(q)");
}
TEST(LawPowerGate, eulerAnglesAreInTheDeclaredRanges_unwrapped) {
  expect_caught(&L::eulerAnglesAreInTheDeclaredRanges<BrokenQ<euler_unwrapped>>, "angle 1 = ");
}

TEST(LawPowerGate, matrixNearTheHalfTurnGivesTheRotation_traceBranch) {
  expect_caught(&L::matrixNearTheHalfTurnGivesTheRotation<BrokenQ<trace_from_matrix>>, "from_matrix of the rounded matrix of a rotation by pi - 2^-");
}
TEST(LawPowerGate, rotationAngleMatchesTheOracle_acos) {
  expect_caught(&L::rotationAngleMatchesTheOracle<BrokenQ<angle_acos>>, "angle(q) against 2 atan2(|V|, |w|)");
}
TEST(LawPowerGate, axisAngleReproducesTheRotation_halfAngle) {
  expect_caught(&L::axisAngleReproducesTheRotation<BrokenQ<axis_half_angle>>, "to_axis_angle(q) back to a rotation against +-q");
}
TEST(LawPowerGate, axisAngleConstructionMatchesTheOracle_fullSine) {
  expect_caught(&L::axisAngleConstructionMatchesTheOracle<BrokenQ<axis_full_sine>>, "from_axis_angle(n, angle) against");
}
TEST(LawPowerGate, angularDistanceMatchesTheOracle_acos) {
  expect_caught(&L::angularDistanceMatchesTheOracle<BrokenQ<distance_acos>>, "angular_distance(a, b) against the angle of a^-1 b");
}
TEST(LawPowerGate, nlerpMatchesTheNormalizedBlend_unnormalized) {
  expect_caught(&L::nlerpMatchesTheNormalizedBlend<BrokenQ<nlerp_unnormalized>>, "nlerp(a, b, t) against the normalized blend");
}
TEST(LawPowerGate, normalizeMatchesTheOracle_norm2) {
  expect_caught(&L::normalizeMatchesTheOracle<BrokenQ<normalize_norm2>>, "normalize(q) against q/|q|");
}
TEST(LawPowerGate, rotationVectorMatchesTheOracle_log) {
  expect_caught(&L::rotationVectorMatchesTheOracle<BrokenQ<rotvec_log>>, "to_rotation_vector(q) against theta V/|V|");
}
TEST(LawPowerGate, rotationVectorConstructionMatchesTheOracle_expFull) {
  expect_caught(&L::rotationVectorConstructionMatchesTheOracle<BrokenQ<rotvec_exp_full>>, "from_rotation_vector(v) against exp(v/2)");
}

}  // namespace

// The lecture's claims C1–C29 (docs: the claim list in the README) as records: the laws behind
// each, the study outputs it reads and the rule that decides its verdict (ledger.hpp). No
// verdict and no study figure is written here: a rule compares measured numbers with the
// lecture's statement, and its text prints the numbers it used.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <rot/rot.hpp>

#include "lecture/forms.hpp"
#include "costs.hpp"
#include "counts_text.hpp"
#include "ledger.hpp"

namespace rotcheck::cli::ledger {
namespace {

using Q = rot::Quaternion<double>;
using V = rot::Vec3<double>;
constexpr double kPi = std::numbers::pi;

std::string g(double x) { return fmt::format("{:.3g}", x); }

int cases_of(const Evidence& e, const std::vector<std::string>& names) {
  int n = 0;
  for (const auto& t : names)
    if (const LawOutcome* l = e.law(t)) n += l->cases;
  return n;
}

// The rule of a claim that only laws can decide: it holds when every law passes (checked by
// the engine before the rule runs); `remark` states the scope, with no number in it.
std::function<Decision(Evidence&)> by_laws(std::vector<std::string> laws, std::string remark) {
  return [laws = std::move(laws), remark = std::move(remark)](Evidence& e) {
    std::string t = fmt::format("Every law behind the claim passed ({} cases over the scalar types).", cases_of(e, laws));
    if (!remark.empty()) t += " " + remark;
    return Decision{Verdict::holds, t};
  };
}

// The largest angle between the rotated axes of two methods of lecture.csv's c2-path figure.
std::optional<std::pair<double, double>> c2_separation(Evidence& e) {
  struct P {
    double x = 0, y = 0, z = 0;
    std::size_t line = 0;
  };
  std::map<double, P> euler, slerp;
  for (const auto& r : e.data().lecture) {
    if (r.figure != "c2-path" || (r.method != "euler-lerp" && r.method != "slerp")) continue;
    auto& p = (r.method == "euler-lerp" ? euler : slerp)[r.t];
    (r.metric == "x" ? p.x : r.metric == "y" ? p.y : p.z) = r.value;
    p.line = std::max(p.line, r.line);
  }
  double best = -1, at = 0;
  std::size_t la = 0, lb = 0;
  for (const auto& [t, a] : euler) {
    const auto it = slerp.find(t);
    if (it == slerp.end()) continue;
    const auto& b = it->second;
    const double d = std::atan2(rot::norm(rot::cross(V{a.x, a.y, a.z}, V{b.x, b.y, b.z})), rot::dot(V{a.x, a.y, a.z}, V{b.x, b.y, b.z}));
    if (d > best) best = d, at = t, la = a.line, lb = b.line;
  }
  if (best < 0) return std::nullopt;
  e.record("largest angle between the Euler-lerp and SLERP rotated axes (c2-path)", best, "lecture.csv", fmt::format("lines near {} and {}", la, lb));
  e.record("t of that largest angle", at, "lecture.csv", fmt::format("line {}", la));
  return std::pair{best, at};
}

// max/min of a method's angular speed in lecture.csv's c20-speed figure.
std::optional<std::pair<double, double>> c20_speed(Evidence& e, const std::string& method) {
  double lo = INFINITY, hi = -INFINITY;
  std::size_t llo = 0, lhi = 0;
  for (const auto& r : e.data().lecture)
    if (r.figure == "c20-speed" && r.method == method && r.metric == "angular_speed") {
      if (r.value < lo) lo = r.value, llo = r.line;
      if (r.value > hi) hi = r.value, lhi = r.line;
    }
  if (!(hi >= lo)) return std::nullopt;
  e.record("smallest angular speed, " + method + " (rad per unit t)", lo, "lecture.csv", fmt::format("line {}", llo));
  e.record("largest angular speed, " + method + " (rad per unit t)", hi, "lecture.csv", fmt::format("line {}", lhi));
  return std::pair{lo, hi};
}

// The lecture's acos sine form (C19, C21) between the identity and a rotation 1e-8 rad away:
// the relative error of its midpoint against rot::slerp's (q.r rounds to 1 in double).
double sine_form_near_identity_error(Evidence& e) {
  const Q r = rot::from_axis_angle_unit(V{1, 0, 0}, 1e-8);
  const Q mid = rot::slerp(Q::identity(), r, 0.5);
  return e.measured("relative error of slerp_sine's midpoint, q = 1, r = 1e-8 rad about x",
                    rot::angular_distance(lecture::slerp_sine(Q::identity(), r, 0.5), mid) / rot::angular_distance(Q::identity(), mid));
}

// ---- C26: stability of composition chains, per measure, matrix against quaternion -------
struct Comparison {
  std::string what;
  int sign = 0;  // +1 quaternion better beyond the seed spread, -1 worse, 0 within it
  std::string text;
};

Comparison compare(const std::string& what, double qv, double qlo, double qhi, double mv, double mlo, double mhi) {
  Comparison c{what, 0, ""};
  if (qhi < mlo) c.sign = +1;
  if (qlo > mhi) c.sign = -1;
  const double ratio = qv / mv;
  c.text = fmt::format("{}: quaternion {} [{}, {}] vs matrix {} [{}, {}] — {}", what, g(qv), g(qlo), g(qhi), g(mv), g(mlo), g(mhi),
                       c.sign > 0   ? fmt::format("quaternion {}x smaller", g(1 / ratio))
                       : c.sign < 0 ? fmt::format("quaternion {}x LARGER", g(ratio))
                                    : "within the seed spread");
  return c;
}

Decision decide_c26(Evidence& e) {
  std::vector<std::pair<std::string, std::string>> configs;  // (scalar, policy) with both representations
  for (const auto& r : e.data().drift_fits)
    if (r.metric == "angle_u" && r.representation == "quaternion")
      for (const auto& m : e.data().drift_fits)
        if (m.metric == "angle_u" && m.representation == "matrix" && m.scalar == r.scalar && m.policy == r.policy &&
            std::find(configs.begin(), configs.end(), std::pair{r.scalar, r.policy}) == configs.end())
          configs.emplace_back(r.scalar, r.policy);
  std::vector<Comparison> all;
  for (const auto& [s, p] : configs) {
    const std::string cfg = s + ", " + (p == "none" ? std::string("unnormalized") : "renormalized " + p);
    // The angle of the composed rotation (after projection onto the group): the fitted c in c·√N·u.
    const auto qc = e.drift_fit(s, "quaternion", p, "angle_u", "c_sqrtN"), qlo = e.drift_fit(s, "quaternion", p, "angle_u", "c_sqrtN_min"),
               qhi = e.drift_fit(s, "quaternion", p, "angle_u", "c_sqrtN_max");
    const auto mc = e.drift_fit(s, "matrix", p, "angle_u", "c_sqrtN"), mlo = e.drift_fit(s, "matrix", p, "angle_u", "c_sqrtN_min"),
               mhi = e.drift_fit(s, "matrix", p, "angle_u", "c_sqrtN_max");
    if (qc && qlo && qhi && mc && mlo && mhi) all.push_back(compare(cfg + ", angle error (c in c·√N·u)", *qc, *qlo, *qhi, *mc, *mlo, *mhi));
    // The error of a rotated vector (the chain applied as it stands, its defect included).
    const auto qv = e.drift_final(s, "quaternion", p, "vector_error"), mv = e.drift_final(s, "matrix", p, "vector_error");
    if (qv && mv) all.push_back(compare(fmt::format("{}, rotated-vector error at N = {:.0f} (RMS [min, max] over {} seeds)", cfg, qv->step, qv->seeds),
                                        qv->rms, qv->min, qv->max, mv->rms, mv->min, mv->max));
    // The distance from the group: ||q| − 1| against ‖RᵀR − I‖_F.
    const auto qn = e.drift_final(s, "quaternion", p, "norm_defect"), mo = e.drift_final(s, "matrix", p, "ortho_defect");
    if (qn && mo) all.push_back(compare(fmt::format("{}, distance from the group at N = {:.0f} (||q|-1| vs ‖RᵀR-I‖_F)", cfg, qn->step), qn->rms,
                                        qn->min, qn->max, mo->rms, mo->min, mo->max));
  }
  if (all.empty()) return {Verdict::not_measured, "drift_fits.csv and drift.csv have no matrix/quaternion pair of one scalar and policy"};
  // The angle of the composed rotation is the claim's measure of stability; the rotated-vector
  // error and the distance from the group qualify it.
  int better = 0, worse = 0, tied = 0, angle_better = 0, angle_worse = 0, angle_n = 0;
  std::string lines;
  for (const auto& c : all) {
    better += c.sign > 0, worse += c.sign < 0, tied += c.sign == 0;
    if (c.what.find("angle error") != std::string::npos) angle_better += c.sign > 0, angle_worse += c.sign < 0, ++angle_n;
    lines += "\n  - " + c.text;
  }
  const int other_better = better - angle_better, other_n = static_cast<int>(all.size()) - angle_n;
  Verdict v = Verdict::mixed;
  if (angle_n > 0 && angle_better == angle_n) v = other_better == other_n ? Verdict::holds : Verdict::qualified;
  else if (angle_better == 0) v = other_better == 0 ? Verdict::fails : Verdict::mixed;
  std::string head = fmt::format(
      "For the angle of the composed rotation the quaternion chain is better beyond the seed spread in {} of {} configurations and worse in {}; "
      "for the rotated-vector error and the distance from the group, better in {} of {} and worse in {} (drift study, matrix and quaternion chains of the same steps):",
      angle_better, angle_n, angle_worse, other_better, other_n, worse - angle_worse);
  return {v, head + lines};
}

// ---- C27: speed, from Google Benchmark's bench.json (rot, double, every input pattern) -------
// "Faster" must hold however the operations are used: in every input pattern bench.json has
// (throughput, latency, window: studies/bench/README.md), as the bench's headline ratio is its
// worst pattern (issue 19). Throughput is required; the other patterns count when present.
Decision decide_c27(Evidence& e) {
  struct Pattern {
    const char* mode;
    std::optional<double> qm, mm, qf, mv, qs;
  };
  std::vector<Pattern> patterns;
  for (const char* mode : {"throughput", "latency", "window"}) {
    // The lecture's formulas, as counted: the plain Hamilton product (quat_mul_plain,
    // lecture::hamilton; rot::compose, quat_mul, is compensated in double) and the fast form of
    // the rotation (quat_rotate_fast, lecture::rotate_fast).
    Pattern p{mode, e.bench_ns("quat_mul_plain", "rot", "double", mode), e.bench_ns("mat_mul", "rot", "double", mode),
              e.bench_ns("quat_rotate_fast", "rot", "double", mode), e.bench_ns("mat_vec", "rot", "double", mode),
              e.bench_ns("quat_rotate_sandwich", "rot", "double", mode)};
    if (p.qm && p.mm && p.qf && p.mv) patterns.push_back(p);
    else if (mode == std::string("throughput"))
      return {Verdict::not_measured, "bench.json lacks quat_mul_plain, mat_mul, mat_vec or quat_rotate_fast (rot, double, throughput): run make bench"};
  }
  const Costs k = measure_costs();
  e.measured("compose, matrix: mul + add on Counted<double>", static_cast<double>(k.compose_m.mul + k.compose_m.add));
  e.measured("compose, quaternion: mul + add on Counted<double>", static_cast<double>(k.compose_q.mul + k.compose_q.add));
  e.measured("rotate, matrix: mul + add", static_cast<double>(k.rotate_m.mul + k.rotate_m.add));
  e.measured("rotate, quaternion fast form: mul + add", static_cast<double>(k.rotate_fast.mul + k.rotate_fast.add));
  bool compose_faster = true, rotate_faster = true;
  std::string t = fmt::format("make bench (rot, double, median ns per operation; the plain Hamilton product, quat_mul_plain; counted: composing {} as quaternions vs {} as matrices, "
                              "rotating a vector {} by a quaternion (fast form) vs {} by a matrix)",
                              counts_text(k.compose_q), counts_text(k.compose_m), counts_text(k.rotate_fast), counts_text(k.rotate_m));
  for (const Pattern& p : patterns) {
    const bool c = *p.qm < *p.mm, r = *p.qf < *p.mv;
    compose_faster = compose_faster && c;
    rotate_faster = rotate_faster && r;
    t += fmt::format("; {}: composing {} ns as quaternions vs {} ns as matrices (quaternions {}x {}), rotating {} ns by a quaternion vs {} ns "
                     "by a matrix ({}x {})",
                     p.mode, g(*p.qm), g(*p.mm), g(std::max(*p.mm / *p.qm, *p.qm / *p.mm)), c ? "faster" : "slower", g(*p.qf), g(*p.mv),
                     g(std::max(*p.mv / *p.qf, *p.qf / *p.mv)), r ? "faster" : "slower");
    if (p.qs) t += fmt::format(", the sandwich q v q* {} ns", g(*p.qs));
  }
  const Verdict v = compose_faster && rotate_faster ? Verdict::holds : compose_faster || rotate_faster ? Verdict::qualified : Verdict::fails;
  t += fmt::format(". Over the {} input pattern(s) measured, composing is faster with quaternions in {}, rotating a vector in {}. "
                   "Times are this machine's; the ratios are the claim.",
                   patterns.size(), compose_faster ? "every one" : "not every one", rotate_faster ? "every one" : "not every one");
  return {v, t};
}

bool counts_are(const rot::OpCounts& n, int mul, int add, int trig = 0) {
  return n.mul == mul && n.add == add && n.div == 0 && n.sqrt == 0 && n.trig == trig;
}

}  // namespace

const std::vector<Claim>& claims() {
  static const std::vector<Claim> table = {
      {"C1", "A rotation is three successive rotations: precession about Oz, nutation about the line of nodes Ou, spin about Oz' (intrinsic z-x-z).",
       {"EulerAngles.eulerAnglesComposeTheThreeRotations", "EulerAngles.eulerMatrixEulerReturnsTheAngles",
        "EulerAngles.eulerAnglesAreInRangeAndReproduceTheRotation"},
       {}, {}, {}, "holds iff R(psi, theta, phi) = Rz(psi) Rx(theta) Rz(phi) and the angles round-trip (the laws)", "",
       by_laws({"EulerAngles.eulerAnglesComposeTheThreeRotations", "EulerAngles.eulerMatrixEulerReturnsTheAngles",
                "EulerAngles.eulerAnglesAreInRangeAndReproduceTheRotation"},
               "Intrinsic ZXZ as in conventions.hpp; the angles are unique only away from theta = 0, pi (C3).")},
      {"C2", "Interpolating the three Euler angles linearly gives a path that is not quite the geodesic.",
       {"EulerAngles.lerpEulerBlendsEachAngle"}, {"CounterExamples.linearEulerInterpolationIsTheGeodesic"}, {}, {"lecture.csv"},
       "holds iff the law 'Euler lerp is the geodesic' is falsified; qualified when the measured path leaves the geodesic by more than 0.1 rad (then 'not quite' understates it)",
       "rotcheck study lecture --out DIR",
       [](Evidence& e) {
         const auto sep = c2_separation(e);
         if (!sep) return Decision{Verdict::not_measured, "lecture.csv has no c2-path rows for euler-lerp and slerp"};
         std::string t = fmt::format("The law is falsified (shrunk counterexample in rotcheck prove C2); between the lecture study's two ZXZ orientations the rotated axis of the Euler lerp is up to {} rad ({} deg) from the SLERP arc's, at t = {}.",
                                     g(sep->first), g(sep->first * 180 / kPi), g(sep->second));
         if (e.has("blend_summary.csv"))
           if (const auto h = e.blend("euler", "Hips", "deviation_max_deg", 0.5))
             t += fmt::format(" On motion capture (blend study, weight 0.5) the Euler blend is up to {} deg from SLERP at the root.", g(*h));
         return Decision{sep->first > 0.1 ? Verdict::qualified : Verdict::holds, t};
       }},
      {"C3", "Gimbal lock: when the nutation brings one rotation axis onto another, one degree of freedom is lost.",
       {"GimbalLock.atGimbalLockOnlyTheCombinationMatters", "GimbalLock.eulerJacobianLosesRankOnlyAtLock",
        "GimbalLock.matrixToEulerAtLockIsFlaggedAndReproducesTheRotation"},
       {}, {"Regressions.taitBryanAtLockReproducesTheRotation"}, {"gimbal.csv"},
       "holds iff the laws pass and, in gimbal.csv, for ZXZ and ZYX the Jacobian's smallest singular value vanishes with the distance d to the lock: sigma_min <= d/sqrt 2 (1 + 1e-6) at the middle angle nearest the lock (d = 0 where the lock is representable), and sigma_min/d is 1/sqrt 2 within 1e-6 at the smallest positive d",
       "rotcheck study lecture --out DIR",
       [](Evidence& e) {
         std::string t;
         bool ok = true;
         const double k = 1 / std::numbers::sqrt2;
         for (const std::string seq : {"ZXZ", "ZYX"}) {
           // gimbal.csv: per (sequence, middle_angle) the metrics sigma_min and lock_distance.
           std::map<double, std::pair<const rot::reports::GimbalRow*, const rot::reports::GimbalRow*>> at;
           for (const auto& r : e.data().gimbal)
             if (r.sequence == seq) {
               if (r.metric == "sigma_min") at[r.middle_angle].first = &r;
               if (r.metric == "lock_distance") at[r.middle_angle].second = &r;
             }
           using Row = const rot::reports::GimbalRow*;
           Row lock_s = nullptr, lock_d = nullptr, pos_s = nullptr, pos_d = nullptr;
           for (const auto& [b, p] : at) {
             if (!p.first || !p.second) continue;
             if (!lock_d || p.second->value < lock_d->value) lock_s = p.first, lock_d = p.second;
             if (p.second->value > 0 && (!pos_d || p.second->value < pos_d->value)) pos_s = p.first, pos_d = p.second;
           }
           if (!lock_d || !pos_d) {
             t += fmt::format(" {}: gimbal.csv has no sigma_min and lock_distance near the lock.", seq);
             ok = false;
             continue;
           }
           const double d0 = e.record(seq + " distance to the lock of the nearest middle angle", lock_d->value, "gimbal.csv", fmt::format("line {}", lock_d->line));
           const double s0 = e.record(seq + " sigma_min there", lock_s->value, "gimbal.csv", fmt::format("line {}", lock_s->line));
           const double d = e.record(seq + " smallest positive distance to the lock", pos_d->value, "gimbal.csv", fmt::format("line {}", pos_d->line));
           const double s = e.record(seq + " sigma_min there", pos_s->value, "gimbal.csv", fmt::format("line {}", pos_s->line));
           const bool good = s0 <= k * d0 * (1 + 1e-6) && std::fabs(s / d - k) <= 1e-6 * k;
           ok = ok && good;
           t += fmt::format(" {}: sigma_min = {} at distance {} from the lock; sigma_min/d = {:.7f} at d = {} (1/sqrt 2 = {:.7f}).", seq, g(s0), g(d0), s / d, g(d), k);
         }
         return Decision{ok ? Verdict::holds : Verdict::fails,
                         "At the singular middle angle R(a, theta*, c) depends only on a +- c (the laws pass); the Jacobian of the angles loses rank there:" + t};
       }},
      {"C4", "A 3x3 rotation matrix has no gimbal lock.",
       {"Conversions.matrixToQuaternionToMatrixIsIdentity", "Conversions.quaternionToMatrixToQuaternionIsIdentity",
        "Rotation.matrixIsOrthonormalWithDeterminantOne", "EulerAngles.eulerAnglesAreInRangeAndReproduceTheRotation"},
       {}, {"Regressions.matrixToQuaternionAtTraceMinusOne"}, {}, "holds iff every rotation, those at Euler lock included, converts to a matrix and back (the laws)", "",
       by_laws({"Conversions.matrixToQuaternionToMatrixIsIdentity", "Conversions.quaternionToMatrixToQuaternionIsIdentity",
                "Rotation.matrixIsOrthonormalWithDeterminantOne", "EulerAngles.eulerAnglesAreInRangeAndReproduceTheRotation"},
               "The matrix is not a 3-parameter chart: 9 numbers with 6 constraints; the price is the redundancy (C5, C26: drift off the group).")},
      {"C5", "Interpolating the 9 entries of two rotation matrices does not give orthonormal matrices, and in some cases also loses a degree of freedom.",
       {}, {"CounterExamples.elementwiseMatrixBlendStaysOrthonormal"}, {"Regressions.counterexampleC5HalfTurnBlendIsSingular"}, {"lecture.csv"},
       "holds iff the law 'the element-wise blend is orthonormal' is falsified and the lecture study's half-turn blend is singular somewhere (|det| <= 1e-12)",
       "rotcheck study lecture --out DIR",
       [](Evidence& e) {
         const rot::reports::LectureRow *dmin = nullptr, *omax = nullptr;
         for (const auto& r : e.data().lecture) {
           if (r.figure != "c5-matrix-lerp") continue;
           if (r.metric == "det" && r.method.find("half") != std::string::npos && (!dmin || std::fabs(r.value) < std::fabs(dmin->value))) dmin = &r;
           if (r.metric == "ortho_defect" && (!omax || r.value > omax->value)) omax = &r;
         }
         if (!dmin || !omax) return Decision{Verdict::not_measured, "lecture.csv has no c5-matrix-lerp det / ortho_defect rows"};
         const double d = e.record("smallest |det| of the half-turn blend", std::fabs(dmin->value), "lecture.csv", fmt::format("line {}", dmin->line));
         const double t = e.record("t of that det", dmin->t, "lecture.csv", fmt::format("line {}", dmin->line));
         const double o = e.record("largest orthogonality defect ‖MᵀM-I‖_F of the blends", omax->value, "lecture.csv", fmt::format("line {}", omax->line));
         return Decision{d <= 1e-12 ? Verdict::holds : Verdict::qualified,
                         fmt::format("The law is falsified (rotcheck prove C5); the half-turn blend has |det| = {} at t = {}{}; the blends' orthogonality defect reaches {}.", g(d), g(t),
                                     d <= 1e-12 ? " (singular: a degree of freedom lost)" : " (never singular in this study)", g(o))};
       }},
      {"C6", "z = x + iy with i^2 = -1; real part, imaginary part, conjugate x - iy.", {"ComplexNumbers.productMatchesTheFormula"}, {}, {}, {},
       "holds iff the law passes", "", by_laws({"ComplexNumbers.productMatchesTheFormula"}, "")},
      {"C7", "Equality, sum, difference, scalar product and product zw = (xu - yv) + i(xv + yu).", {"ComplexNumbers.productMatchesTheFormula"}, {}, {}, {},
       "holds iff the law passes", "", by_laws({"ComplexNumbers.productMatchesTheFormula"}, "")},
      {"C8", "Every z has a polar form r(cos theta + i sin theta) = r e^{i theta}, r >= 0.", {"ComplexNumbers.polarFormReconstructsZ"}, {}, {}, {},
       "holds iff the law passes", "", by_laws({"ComplexNumbers.polarFormReconstructsZ"}, "theta is defined modulo 2 pi, and arbitrary for z = 0.")},
      {"C9", "Multiplying z by e^{i theta} rotates P(z) by theta about the origin.",
       {"ComplexNumbers.multiplicationByUnitComplexRotates", "ComplexNumbers.rotationAnglesAdd"}, {}, {"Regressions.rotation2dOfMinusTwoPiIsWithinTheTrigBudget"}, {},
       "holds iff the laws pass", "", by_laws({"ComplexNumbers.multiplicationByUnitComplexRotates", "ComplexNumbers.rotationAnglesAdd"}, "")},
      {"C10", "A quaternion is a + bi + cj + dk with i^2 = j^2 = k^2 = ijk = -1.", {"QuaternionAlgebra.hamiltonTableHolds"}, {}, {}, {},
       "holds iff the law passes", "", by_laws({"QuaternionAlgebra.hamiltonTableHolds"}, "")},
      {"C11", "ij = k, jk = i, ki = j, ji = -k, kj = -i, ik = -j; the product is not commutative.",
       {"QuaternionAlgebra.hamiltonTableHolds", "QuaternionAlgebra.commutatorIsTwiceTheCrossProduct"}, {"CounterExamples.multiplicationCommutes"},
       {"Regressions.counterexampleC11ijIsNotji"}, {}, "holds iff the table and commutator laws pass and 'the product commutes' is falsified", "",
       by_laws({"QuaternionAlgebra.hamiltonTableHolds", "QuaternionAlgebra.commutatorIsTwiceTheCrossProduct"},
               "pq - qp = 2 V x V': quaternions commute exactly when their vector parts are parallel (rotations about one axis).")},
      {"C12", "Product formula: QQ' = aa' - V.V' + aV' + a'V + V x V'.",
       {"QuaternionAlgebra.productMatchesLectureFormula", "QuaternionAlgebra.productIsAssociative", "QuaternionAlgebra.productDistributesOverSum",
        "QuaternionAlgebra.accurateCrossIsAccurateForNearlyParallelVectors"},
       {}, {}, {}, "holds iff the laws pass", "",
       by_laws({"QuaternionAlgebra.productMatchesLectureFormula", "QuaternionAlgebra.productIsAssociative", "QuaternionAlgebra.productDistributesOverSum",
                "QuaternionAlgebra.accurateCrossIsAccurateForNearlyParallelVectors"},
               "")},
      {"C13", "Conjugate Q* = a - V; |Q|^2 = QQ* = a^2 + V^2; quaternions of norm 1 are unit.",
       {"QuaternionAlgebra.normIsMultiplicative", "QuaternionAlgebra.normNeitherOverflowsNorUnderflows", "QuaternionAlgebra.conjugateLawsHold",
        "QuaternionAlgebra.normalizeGivesTheUnitQuaternion"},
       {}, {}, {}, "holds iff the laws pass; qualified when V^2 read as the quaternion square of V differs from V.V (measured on V = (2, 3, 4))", "",
       [](Evidence& e) {
         const Q vq{0, 2, 3, 4};
         const double sq = e.measured("scalar part of the quaternion square V V, V = (2, 3, 4)", (vq * vq).w);
         const double dot = e.measured("V.V", rot::dot(vq.vec(), vq.vec()));
         const bool differs = sq != dot;
         return Decision{differs ? Verdict::qualified : Verdict::holds,
                         fmt::format("The laws pass; but the quaternion square of the pure quaternion V = (2, 3, 4) is {} while V.V = {}: V^2 in the formula must be read as V.V = |V|^2.", g(sq), g(dot))};
       }},
      {"C14", "Inverse Q^-1 = Q*/|Q|^2, Q** = Q, (Q + Q')* = Q* + Q'*, (QQ')* = Q'*Q*, (QQ')^-1 = Q'^-1 Q^-1.",
       {"QuaternionAlgebra.conjugateLawsHold", "QuaternionAlgebra.inverseLawsHold"}, {}, {}, {}, "holds iff the laws pass", "",
       by_laws({"QuaternionAlgebra.conjugateLawsHold", "QuaternionAlgebra.inverseLawsHold"}, "For Q != 0 (zero has no inverse; rot::inverse throws).")},
      {"C15", "A quaternion of norm q can be written q(cos Phi + sin Phi N) with N a unit vector.",
       {"Rotation.quaternionOfHalfAngleRotatesByTheAngle", "Conversions.axisAngleRoundTripReturnsTheRotation"}, {}, {"Regressions.axisAngleNearZeroAndPiKeepsItsDigits"}, {},
       "holds iff the laws pass", "",
       by_laws({"Rotation.quaternionOfHalfAngleRotatesByTheAngle", "Conversions.axisAngleRoundTripReturnsTheRotation"},
               "N is arbitrary when the vector part is 0 (Phi = 0 or pi).")},
      {"C16", "For a unit quaternion, (cos Phi + sin Phi N)(0 + U)(cos Phi + sin Phi N)* rotates U by 2 Phi about N.",
       {"Rotation.rotationFormsAgreeAndPreserveNorm", "Rotation.negatedQuaternionIsTheSameRotation", "Rotation.quaternionOfHalfAngleRotatesByTheAngle",
        "Rotation.matrixIsOrthonormalWithDeterminantOne", "Conversions.rodriguesMatchesTheRotation"},
       {}, {}, {}, "holds iff the laws pass; qualified when -q rotates vectors as q does (the double cover: law negatedQuaternionIsTheSameRotation, and measured)", "",
       [](Evidence& e) {
         const Q q = rot::from_axis_angle_unit(V{0, 0, 1}, kPi / 2);
         const V a = lecture::rotate_sandwich(q, V{1, 0, 0}), b = lecture::rotate_sandwich(Q{-q.w, -q.x, -q.y, -q.z}, V{1, 0, 0});
         const double d = e.measured("|q x q* - (-q) x (-q)*| for q = 90 deg about z, x = (1, 0, 0)", rot::norm(a - b));
         const bool cover = e.law_ok("Rotation.negatedQuaternionIsTheSameRotation") && d == 0;
         return Decision{cover ? Verdict::qualified : Verdict::holds,
                         fmt::format("The laws pass; (cos Phi, N sin Phi) represents the rotation, but so does its negative: q and -q rotate every vector identically (law negatedQuaternionIsTheSameRotation; on x by 90 deg about z they differ by {}), so unit quaternions cover each rotation twice.", g(d))};
       }},
      {"C17", "Applying R1 (quaternion Q1) then R2 (Q2) gives the rotation Q2 Q1.", {"Rotation.compositionAppliesTheRightFactorFirst"}, {}, {}, {},
       "holds iff the law passes", "",
       by_laws({"Rotation.compositionAppliesTheRightFactorFirst"}, "With the Hamilton product and active rotations (conventions.hpp); under the JPL convention the order is reversed.")},
      {"C18", "s(t) = (r q^-1)^t q interpolates from s(0) = q to s(1) = r, with q^t = [cos t theta, u sin t theta].",
       {"Slerp.slerpMatchesTheGeodesic", "Slerp.slerpHasExactEndpoints", "Slerp.powerAndSineFormsAgree"}, {},
       {"Regressions.expOfLogIsTheQuaternion", "Regressions.logNearMinusOneIsFiniteAndAccurate"}, {"accuracy.csv"},
       "holds iff the laws pass; qualified when the literal formula takes the long arc for q.r < 0 (measured) or the power form's worst error in double exceeds 1.25x rot::slerp's (accuracy.csv)",
       "rotcheck study accuracy --only slerp --out DIR",
       [](Evidence& e) {
         const Q q = Q::identity(), r = rot::from_axis_angle_unit(V{0, 0, 1}, kPi / 2), rn{-r.w, -r.x, -r.y, -r.z};
         const Q literal = rot::pow(Q(rn * rot::inverse(q)), 0.5) * q;
         const double lit = e.measured("rotation angle (deg) of the literal (r q^-1)^t q at t = 1/2, q = 1, r = -(90 deg about z)", rot::rotation_angle(literal) * 180 / kPi);
         const double shortest = e.measured("rotation angle (deg) of slerp(q, r, 1/2) there", rot::rotation_angle(rot::slerp(q, rn, 0.5)) * 180 / kPi);
         const auto pw = e.accuracy_worst("double", "slerp", "power", "max_u"), rt = e.accuracy_worst("double", "slerp", "rot", "max_u");
         if (!pw || !rt) return Decision{Verdict::not_measured, "accuracy.csv has no slerp power / rot max_u rows in double"};
         const bool long_arc = lit > shortest + 1e-9, less_accurate = pw->first > 1.25 * rt->first;
         std::string t = fmt::format("The laws pass. Written literally the formula takes the long arc when q.r < 0: at t = 1/2 it gives a {} deg rotation where the shortest path gives {} deg (r must be replaced by -r, as lecture::slerp_power does). Accuracy in double (worst max over the regimes): power form {}u ({}), rot::slerp {}u ({}).",
                                     g(lit), g(shortest), g(pw->first), pw->second, g(rt->first), rt->second);
         return Decision{long_arc || less_accurate ? Verdict::qualified : Verdict::holds, t};
       }},
      {"C19", "Equivalently s(t) = (sin((1-t) theta) q + sin(t theta) r) / sin theta, cos theta = q.r.",
       {"Slerp.powerAndSineFormsAgree"}, {}, {"Regressions.slerpOfNearlyEqualQuaternionsIsAccurate"}, {"accuracy.csv"},
       "holds iff the laws pass; qualified when the acos sine form's worst error in double exceeds 10x rot::slerp's (accuracy.csv) — equal in exact arithmetic, not in floating point",
       "rotcheck study accuracy --only slerp --out DIR",
       [](Evidence& e) {
         const auto sn = e.accuracy_worst("double", "slerp", "sine-acos", "max_u"), rt = e.accuracy_worst("double", "slerp", "rot", "max_u");
         if (!sn || !rt) return Decision{Verdict::not_measured, "accuracy.csv has no slerp sine-acos / rot max_u rows in double"};
         const double err = sine_form_near_identity_error(e);
         return Decision{sn->first > 10 * rt->first ? Verdict::qualified : Verdict::holds,
                         fmt::format("The laws pass. Equal in exact arithmetic, but theta = acos(q.r) loses the small angles: worst error in double {}u ({}) against {}u for rot::slerp ({}); for rotations 1e-8 rad apart q.r rounds to 1 and the form's midpoint is off by {} of the interpolated angle; and 0/0 at theta = 0 (C21).",
                                     g(sn->first), sn->second, g(rt->first), rt->second, fmt::format("{:.0f}%", 100 * err))};
       }},
      {"C20", "As t goes from 0 to 1, s(t) turns about a fixed axis at constant speed.",
       {"Slerp.slerpTurnsAboutAFixedAxisAtConstantSpeed", "Rotation.angularDistanceIsAccurateRelativeToTheAngle"}, {}, {}, {"lecture.csv"},
       "holds iff the laws pass and SLERP's measured angular speed (lecture study) is constant to 1e-9 relative",
       "rotcheck study lecture --out DIR",
       [](Evidence& e) {
         const auto s = c20_speed(e, "slerp");
         if (!s) return Decision{Verdict::not_measured, "lecture.csv has no c20-speed rows for slerp"};
         const double rel = e.record("SLERP speed max/min - 1", s->second / s->first - 1, "lecture.csv", "the two rows above");
         std::string t = fmt::format("The laws pass; SLERP turns at {} rad per unit t, constant to {} relative (lecture study)", fmt::format("{:.4f}", s->first), g(rel));
         if (const auto u = c20_speed(e, "euler-lerp")) t += fmt::format(", where the Euler lerp between the same ends goes from {} to {} (max/min {})", g(u->first), g(u->second), g(u->second / u->first));
         return Decision{rel <= 1e-9 ? Verdict::holds : Verdict::fails, t + "."};
       }},
      {"C21", "If q0 = q1 then theta = 0 and s(t) = q0 for every t (the formula divides by sin theta = 0).",
       {"Slerp.slerpHasExactEndpoints", "Slerp.slerpMatchesTheGeodesic"}, {},
       {"Regressions.slerpOfNearlyEqualQuaternionsIsAccurate", "Regressions.slerpOfAntipodalQuaternionsStaysPut"}, {},
       "holds iff the laws pass; qualified when the acos sine form already returns q0 for distinct, nearly equal endpoints (measured at 1e-8 rad, an error over 1% of the interpolated angle)", "",
       [](Evidence& e) {
         const double err = sine_form_near_identity_error(e);
         return Decision{err > 0.01 ? Verdict::qualified : Verdict::holds,
                         fmt::format("The limit is q0, and rot::slerp, lecture::slerp_sine and lecture::slerp_power return q0 exactly (also for q1 = -q0: the laws and known answers pass); but nearly equal endpoints need care too: for rotations 1e-8 rad apart the acos sine form's midpoint is off by {} of the interpolated angle (C19).",
                                     fmt::format("{:.0f}%", 100 * err))};
       }},
      {"C22", "In pose blending, interpolating Euler angles makes visible artefacts (the right arm) that quaternion interpolation avoids.",
       {"EulerAngles.lerpEulerBlendsEachAngle"}, {}, {}, {"blend_summary.csv"},
       "holds iff the Euler blend leaves SLERP by more than 5 deg on a right-arm joint (blend study, weight 0.5, largest over the clip pairs); qualified when SLERP itself turns a joint whose sources move smoothly faster than either source ever does",
       "rotcheck study blend --out DIR",
       [](Evidence& e) {
         std::optional<std::pair<double, std::string>> arm;
         for (const char* j : {"RightShoulder", "RightArm", "RightForeArm", "RightHand", "RightElbow", "RightWrist"})
           if (const auto w = e.blend_worst("euler", j, "deviation_max_deg", 0.5); w && (!arm || w->first > arm->first)) arm = w;
         const auto root = e.blend("euler", "Hips", "deviation_max_deg", 0.5);
         const auto jump = e.blend_worst("slerp", "", "angvel_steps_over_source_max", 0.5, true);
         if (!arm) return Decision{Verdict::not_measured, "blend_summary.csv has no right-arm joint at weight 0.5"};
         std::string t = fmt::format("On CMU motion capture at weight 0.5 the Euler blend leaves SLERP by up to {} deg on the right arm ({}){}.", g(arm->first), arm->second,
                                     root ? fmt::format(" and {} deg at the root", g(*root)) : std::string());
         const bool visible = arm->first > 5;
         const bool slerp_jumps = jump && jump->first > 0;
         if (slerp_jumps)
           if (const auto v = e.blend("slerp", jump->second, "angvel_max_deg_s", 0.5))
             t += fmt::format(" But SLERP itself turns {} faster than either source ever does at {} frame step(s) (up to {} deg/s).", jump->second,
                              g(jump->first), g(*v));
         return Decision{!visible ? Verdict::fails : slerp_jumps ? Verdict::qualified : Verdict::holds, t};
       }},
      {"C23", "Memory: rotation matrix 9 numbers, quaternion 4, axis-angle 4, or 3 as axis x angle at the cost of renormalising before use.",
       {"Conversions.rotationVectorRoundTripReturnsTheRotation"}, {}, {}, {},
       "holds iff sizeof of rot's Mat3, Quaternion, AxisAngle and RotationVector in double is 9, 4, 4 and 3 numbers and the rotation vector round-trips (the law)", "rotcheck opcount",
       [](Evidence& e) {
         const double m = e.measured("sizeof(Mat3<double>) / sizeof(double)", sizeof(rot::Mat3<double>) / sizeof(double));
         const double q = e.measured("sizeof(Quaternion<double>) / sizeof(double)", sizeof(rot::Quaternion<double>) / sizeof(double));
         const double a = e.measured("sizeof(AxisAngle<double>) / sizeof(double)", sizeof(rot::AxisAngle<double>) / sizeof(double));
         const double r = e.measured("sizeof(RotationVector<double>) / sizeof(double)", sizeof(rot::RotationVector<double>) / sizeof(double));
         const Costs k = measure_costs();
         const bool same = m == 9 && q == 4 && a == 4 && r == 3;
         return Decision{same ? Verdict::holds : Verdict::fails,
                         fmt::format("Measured with sizeof: matrix {} numbers, quaternion {}, axis-angle {}, rotation vector {} (the lecture: 9, 4, 4, 3). The cost of using the 3-number form, counted on Counted<double> (to_quaternion): {}.",
                                     m, q, a, r, counts_text(k.rotvec_to_q))};
       }},
      {"C24", "Composition cost: matrices 27 mul + 18 add (45); quaternions 16 mul + 12 add (28).", {}, {}, {}, {},
       "holds iff compose counted on Counted<double> is exactly 27 mul + 18 add (matrices) and 16 mul + 12 add (quaternions)", "rotcheck opcount",
       [](Evidence& e) {
         const Costs k = measure_costs();
         e.measured("compose, matrix: mul", static_cast<double>(k.compose_m.mul));
         e.measured("compose, matrix: add", static_cast<double>(k.compose_m.add));
         e.measured("compose, quaternion: mul", static_cast<double>(k.compose_q.mul));
         e.measured("compose, quaternion: add", static_cast<double>(k.compose_q.add));
         const bool same = counts_are(k.compose_m, 27, 18) && counts_are(k.compose_q, 16, 12);
         return Decision{same ? Verdict::holds : Verdict::fails,
                         fmt::format("Counted on Counted<double>: matrix {}, quaternion {} (the lecture: 27 mul + 18 add, 16 mul + 12 add).", counts_text(k.compose_m), counts_text(k.compose_q))};
       }},
      {"C25", "Rotating a vector: matrix 9 mul + 6 add (15); quaternion 21 mul + 18 add (39); axis-angle 23 mul + 16 add + 2 sin/cos (41).", {}, {}, {}, {},
       "holds iff the three counts equal the lecture's; qualified when a count differs but the matrix is still the cheapest; does not hold when it is not", "rotcheck opcount",
       [](Evidence& e) {
         const Costs k = measure_costs();
         const auto total = [](const rot::OpCounts& n) { return static_cast<double>(n.mul + n.add + n.div + n.sqrt + n.trig); };
         const double m = e.measured("rotate, matrix: operations", total(k.rotate_m));
         const double qs = e.measured("rotate, quaternion sandwich q (0, v) q*: operations", total(k.rotate_sandwich));
         const double qf = e.measured("rotate, quaternion fast form: operations", total(k.rotate_fast));
         const double aa = e.measured("rotate, axis-angle (Rodrigues): operations", total(k.rotate_aa));
         const bool m_same = counts_are(k.rotate_m, 9, 6);
         const bool q_same = counts_are(k.rotate_sandwich, 21, 18) || counts_are(k.rotate_fast, 21, 18);
         const bool a_same = counts_are(k.rotate_aa, 23, 16, 2);
         const bool matrix_cheapest = m < qs && m < qf && m < aa;
         const Verdict v = m_same && q_same && a_same ? Verdict::holds : matrix_cheapest ? Verdict::qualified : Verdict::fails;
         return Decision{v, fmt::format("Counted on Counted<double>: matrix {} ({}); quaternion as written q (0, v) q* {} and the fast form t = 2 u x v, v + w t + u x t {} (the lecture: 21 + 18 = 39); axis-angle, Rodrigues with the axis renormalized, {} (the lecture: 23 + 16 + 2 sin/cos). {}",
                                        counts_text(k.rotate_m), m_same ? "as the lecture says" : "the lecture: 9 + 6", counts_text(k.rotate_sandwich), counts_text(k.rotate_fast),
                                        counts_text(k.rotate_aa), matrix_cheapest ? "The matrix is the cheapest, as the lecture says." : "The matrix is NOT the cheapest.")};
       }},
      {"C26", "Operations on quaternions are numerically more stable than on matrices.", {}, {}, {}, {"drift_fits.csv", "drift.csv"},
       "per scalar and normalization policy, per measure (the angle of the composed rotation: the fitted c in c·√N·u; the error of a rotated vector and the distance from the group at the last checkpoint): is the quaternion chain's figure below the matrix chain's beyond the seed spread (min-max over seeds)? holds iff the angle is better in every configuration and so is every other measure; qualified iff the angle is better everywhere but another measure is not; does not hold iff no measure is better anywhere; mixed otherwise",
       "rotcheck study drift --out DIR", decide_c26},
      {"C27", "Quaternions are faster than matrices.", {}, {}, {}, {"bench.json"},
       "from make bench (rot, double, in every input pattern bench.json has: throughput, latency, window): holds iff composing and rotating a vector are both faster with quaternions in every pattern; qualified iff only one of the two is; does not hold iff neither",
       "make bench", decide_c27},
      {"C28", "Quaternions avoid gimbal lock.",
       {"GimbalLock.eulerJacobianLosesRankOnlyAtLock", "GimbalLock.matrixToEulerAtLockIsFlaggedAndReproducesTheRotation",
        "Conversions.quaternionToMatrixToQuaternionIsIdentity"},
       {}, {}, {}, "holds iff every rotation converts to a quaternion and back (the laws); qualified when a 3-angle readout from a quaternion still locks (measured: to_euler at the lock is flagged)", "",
       [](Evidence& e) {
         const auto at_lock = rot::to_euler(rot::from_axis_angle_unit(V{0, 0, 1}, 0.8), rot::parse_euler_sequence("ZXZ"));
         const double flagged = e.measured("to_euler(quaternion at ZXZ lock).gimbal_lock", at_lock.gimbal_lock ? 1 : 0);
         return Decision{flagged ? Verdict::qualified : Verdict::holds,
                         std::string("The unit-quaternion parametrization has no singular point (every rotation, those at Euler lock included, converts to a quaternion and back: the laws pass); ") +
                             (flagged ? "but any 3-angle readout taken from a quaternion still locks: to_euler of a rotation about z alone (ZXZ) is flagged gimbal_lock, and the price is the double cover q = -q."
                                      : "and to_euler of a rotation at the lock is not flagged.")};
       }},
      {"C29", "Quaternions are useful for interpolating between two rotations.",
       {"Slerp.slerpTurnsAboutAFixedAxisAtConstantSpeed", "Slerp.slerpMatchesTheGeodesic", "Slerp.slerpIsSymmetric",
        "Slerp.nlerpIsTheNormalizedChordOnTheShorterArc"},
       {}, {}, {"lecture.csv"},
       "holds iff the laws pass and SLERP's measured speed is constant (1e-9 relative) where the Euler lerp's is not; qualified when SLERP's midpoints for endpoints 0.2 deg apart on either side of the half turn are more than 90 deg apart (measured: the shortest path is ambiguous there)",
       "rotcheck study lecture --out DIR; rotcheck study blend --out DIR",
       [](Evidence& e) {
         const auto s = c20_speed(e, "slerp"), u = c20_speed(e, "euler-lerp");
         if (!s || !u) return Decision{Verdict::not_measured, "lecture.csv has no c20-speed rows"};
         const Q a = rot::from_axis_angle_unit(V{0, 0, 1}, 179.9 * kPi / 180), b = rot::from_axis_angle_unit(V{0, 0, 1}, 180.1 * kPi / 180);
         const double gap = e.measured("angle (deg) between slerp(1, 179.9 deg about z, 1/2) and slerp(1, 180.1 deg about z, 1/2)",
                                       rot::angular_distance(rot::slerp(Q::identity(), a, 0.5), rot::slerp(Q::identity(), b, 0.5)) * 180 / kPi);
         const bool constant = s->second / s->first - 1 <= 1e-9, euler_varies = u->second / u->first - 1 > 1e-9;
         std::string t = fmt::format("SLERP follows the geodesic at constant speed (the laws pass; measured max/min - 1 = {}) where the Euler lerp does not (max/min {}; C2, C5, C20); but the shortest path is ambiguous for nearly antipodal endpoints: for ends 0.2 deg apart on either side of the half turn the SLERP midpoints are {} deg apart.",
                                     g(s->second / s->first - 1), g(u->second / u->first), g(gap));
         if (e.has("blend_summary.csv"))
           if (const auto j = e.blend_worst("slerp", "", "angvel_max_deg_s", 0.5, true))
             t += fmt::format(" In the blend study, among joints whose sources move smoothly, SLERP turns {} at up to {} deg/s.", j->second, g(j->first));
         return Decision{!(constant && euler_varies) ? Verdict::fails : gap > 90 ? Verdict::qualified : Verdict::holds, t};
       }},
  };
  return table;
}

}  // namespace rotcheck::cli::ledger

// The accuracy study's operations other than Euler angles: conversions between quaternion,
// matrix, axis-angle and rotation vector, log/exp, distances and rotation angles, vector
// rotation and SLERP. Each evaluator draws one input in the scalar under test S, runs the
// library's algorithm (and the naive one it replaces, naive.hpp) in S, and measures both
// against the library's algorithm in MPFR on the exactly promoted input.
#include <cmath>
#include <exception>

#include "lecture/forms.hpp"
#include "accuracy/naive.hpp"
#include "accuracy/ops.hpp"

namespace rot_study::accuracy {

namespace {

template <class S>
SampleError scalar_error(const S& x, const Mp& ref) {
  if (!finite(x)) return nan_error();
  return {angle_error(Mp(x), ref), 0};
}

// ---- quaternion ↔ matrix ----------------------------------------------------------------

template <class S>
Errors quaternion_to_matrix(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const rot::Mat3<Mp> ref = rot::to_matrix(promote(q));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_matrix(q), ref); });
  out.e[1] = guarded([&] { return rotation_error(rot::to_matrix_unit(q), ref); });
  out.e[2] = guarded([&] { return rotation_error(down<S>(ref), ref); });
  return out;
}

template <class S>
Errors matrix_to_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Mat3<S> m = rot::to_matrix(rotation_near<S>(rng, kind, d));
  const rot::Quaternion<Mp> ref = rot::to_quaternion(promote(m));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_quaternion(m), ref); });
  out.e[1] = guarded([&] { return rotation_error(naive::to_quaternion_trace(m), ref); });
  out.e[2] = guarded([&] { return rotation_error(down<S>(ref), ref); });
  return out;
}

// ---- axis-angle and rotation vector -----------------------------------------------------

template <class S>
Errors quaternion_to_axis_angle(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const rot::AxisAngle<Mp> ref = rot::to_axis_angle(promote(q));
  const rot::Quaternion<Mp> ref_q = rot::to_quaternion(ref);
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_axis_angle(q), ref, ref_q); });
  out.e[1] = guarded([&] { return rotation_error(naive::to_axis_angle_acos(q), ref, ref_q); });
  out.e[2] = guarded([&] { return rotation_error(down<S>(ref), ref, ref_q); });
  return out;
}

template <class S>
Errors axis_angle_to_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::AxisAngle<S> a = axis_angle_near<S>(rng, kind, d);
  const rot::Quaternion<Mp> ref = rot::to_quaternion(promote(a));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_quaternion(a), ref); });
  out.e[1] = guarded([&] { return rotation_error(down<S>(ref), ref); });
  return out;
}

template <class S>
Errors quaternion_to_rotation_vector(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const rot::RotationVector<Mp> ref_v = rot::to_rotation_vector(promote(q));
  const rot::Quaternion<Mp> ref_q = rot::to_quaternion(ref_v);
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_rotation_vector(q), ref_q); });
  out.e[1] = guarded([&] { return rotation_error(down<S>(ref_v), ref_q); });
  return out;
}

template <class S>
Errors rotation_vector_to_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::AxisAngle<S> a = axis_angle_near<S>(rng, kind, d);
  const rot::RotationVector<S> r{a.axis * a.angle};
  const rot::Quaternion<Mp> ref = rot::to_quaternion(promote(r));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_quaternion(r), ref); });
  out.e[1] = guarded([&] { return rotation_error(down<S>(ref), ref); });
  return out;
}

template <class S>
Errors matrix_to_axis_angle(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Mat3<S> m = rot::to_matrix(rotation_near<S>(rng, kind, d));
  const rot::AxisAngle<Mp> ref = rot::to_axis_angle(promote(m));
  const rot::Quaternion<Mp> ref_q = rot::to_quaternion(ref);
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_axis_angle(m), ref, ref_q); });
  out.e[1] = guarded([&] { return rotation_error(naive::to_axis_angle_trace(m), ref, ref_q); });
  out.e[2] = guarded([&] { return rotation_error(down<S>(ref), ref, ref_q); });
  return out;
}

template <class S>
Errors axis_angle_to_matrix(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::AxisAngle<S> a = axis_angle_near<S>(rng, kind, d);
  const rot::Mat3<Mp> ref = rot::to_matrix(promote(a));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_matrix(a), ref); });
  out.e[1] = guarded([&] { return rotation_error(naive::to_matrix_1mcos(a), ref); });
  out.e[2] = guarded([&] { return rotation_error(down<S>(ref), ref); });
  return out;
}

template <class S>
Errors matrix_to_rotation_vector(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Mat3<S> m = rot::to_matrix(rotation_near<S>(rng, kind, d));
  const rot::RotationVector<Mp> ref_v = rot::to_rotation_vector(promote(m));
  const rot::Quaternion<Mp> ref_q = rot::to_quaternion(ref_v);
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_rotation_vector(m), ref_q); });
  out.e[1] = guarded([&] { return rotation_error(down<S>(ref_v), ref_q); });
  return out;
}

template <class S>
Errors rotation_vector_to_matrix(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::AxisAngle<S> a = axis_angle_near<S>(rng, kind, d);
  const rot::RotationVector<S> r{a.axis * a.angle};
  const rot::Mat3<Mp> ref = rot::to_matrix(promote(r));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_matrix(r), ref); });
  out.e[1] = guarded([&] { return rotation_error(down<S>(ref), ref); });
  return out;
}

// ---- log / exp ----------------------------------------------------------------------------

// log q of a unit q: the vector part (half the rotation vector) by its relative error, the
// scalar part ln|q| (≈ 0) by its absolute error; the larger of the two.
template <class S>
SampleError log_error(const rot::Quaternion<S>& l, const rot::Quaternion<Mp>& ref) {
  if (!finite(l)) return nan_error();
  const rot::Quaternion<Mp> p = promote(l);
  const double vec = relative_error(p.vec(), ref.vec());
  const double scal = angle_error(p.w, ref.w);
  return {vec > scal ? vec : scal, 0};
}

template <class S>
Errors quaternion_log(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const rot::Quaternion<Mp> ref = rot::log(promote(q));
  Errors out;
  out.e[0] = guarded([&] { return log_error(rot::log(q), ref); });
  out.e[1] = guarded([&] { return log_error(down<S>(ref), ref); });
  return out;
}

// exp of the pure quaternion (0, θ/2 n): a unit quaternion, by its relative error.
template <class S>
Errors quaternion_exp(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::AxisAngle<S> a = axis_angle_near<S>(rng, kind, d);
  const S half = S(a.angle / S(2));
  const rot::Quaternion<S> v{S(0), S(half * a.axis.x), S(half * a.axis.y), S(half * a.axis.z)};
  const rot::Quaternion<Mp> ref = rot::exp(promote(v));
  Errors out;
  out.e[0] = guarded([&]() -> SampleError {
    const rot::Quaternion<S> e = rot::exp(v);
    if (!finite(e)) return nan_error();
    return {relative_error(promote(e), ref), 0};
  });
  out.e[1] = guarded([&] { return SampleError{relative_error(promote(down<S>(ref)), ref), 0}; });
  return out;
}

// ---- distances and rotation angles ----------------------------------------------------------

// A pair (q0, q1) at the rotation distance d (kind zero) or π − d (kind pi), q1 = q0 r rounded
// in S; uniform: two independent uniform rotations.
template <class S>
void pair_near(std::mt19937_64& rng, Kind kind, long double d, rot::Quaternion<S>& q0,
               rot::Quaternion<S>& q1) {
  q0 = rot::random_rotation<S>(rng);
  if (kind == Kind::uniform) {
    q1 = rot::random_rotation<S>(rng);
    return;
  }
  // The inputs are drawn with the plain product, not the library's (compensated in double),
  // so that the streams do not depend on the code under test.
  q1 = lecture::hamilton(q0, rotation_near<S>(rng, kind, d));
}

template <class S>
Errors angular_distance_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  rot::Quaternion<S> q0, q1;
  pair_near<S>(rng, kind, d, q0, q1);
  const Mp ref = rot::angular_distance(promote(q0), promote(q1));
  Errors out;
  out.e[0] = guarded([&] { return scalar_error(rot::angular_distance(q0, q1), ref); });
  out.e[1] = guarded([&] { return scalar_error(naive::angular_distance_acos(q0, q1), ref); });
  out.e[2] = guarded([&] { return scalar_error(down<S>(ref), ref); });
  return out;
}

template <class S>
Errors angular_distance_matrix(std::mt19937_64& rng, Kind kind, long double d) {
  rot::Quaternion<S> q0, q1;
  pair_near<S>(rng, kind, d, q0, q1);
  const rot::Mat3<S> m0 = rot::to_matrix(q0), m1 = rot::to_matrix(q1);
  const Mp ref = rot::angular_distance(promote(m0), promote(m1));
  Errors out;
  out.e[0] = guarded([&] { return scalar_error(rot::angular_distance(m0, m1), ref); });
  out.e[1] = guarded([&] { return scalar_error(naive::angular_distance_trace(m0, m1), ref); });
  out.e[2] = guarded([&] { return scalar_error(down<S>(ref), ref); });
  return out;
}

template <class S>
Errors rotation_angle_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const Mp ref = rot::rotation_angle(promote(q));
  Errors out;
  out.e[0] = guarded([&] { return scalar_error(rot::rotation_angle(q), ref); });
  out.e[1] = guarded([&] { return scalar_error(naive::rotation_angle_acos(q), ref); });
  out.e[2] = guarded([&] { return scalar_error(down<S>(ref), ref); });
  return out;
}

template <class S>
Errors rotation_angle_matrix(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Mat3<S> m = rot::to_matrix(rotation_near<S>(rng, kind, d));
  const Mp ref = rot::rotation_angle(promote(m));
  Errors out;
  out.e[0] = guarded([&] { return scalar_error(rot::rotation_angle(m), ref); });
  out.e[1] = guarded([&] { return scalar_error(naive::rotation_angle_trace(m), ref); });
  out.e[2] = guarded([&] { return scalar_error(down<S>(ref), ref); });
  return out;
}

// ---- vector rotation ----------------------------------------------------------------------

template <class S>
Errors rotate_matrix(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Mat3<S> m = rot::to_matrix(rotation_near<S>(rng, kind, d));
  const rot::Vec3<S> v = random_vector<S>(rng);
  const rot::Vec3<Mp> ref = rot::rotate(promote(m), promote(v));
  Errors out;
  out.e[0] = guarded([&] { return vector_error(rot::rotate(m, v), ref); });
  out.e[1] = guarded([&] { return vector_error(down<S>(ref), ref); });
  return out;
}

// ---- composition ---------------------------------------------------------------------------

// compose(p, q) = p·q for two rotations drawn in the regime (both near the identity, both near
// the half turn, ...): the Hamilton product's four 4-term sums, against the product of the same
// rounded inputs in MPFR (the geodesic metric is scale-invariant, so the inputs' and output's
// ~u norm defects do not count).
template <class S>
Errors compose_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> p = rotation_near<S>(rng, kind, d), q = rotation_near<S>(rng, kind, d);
  const rot::Quaternion<Mp> ref = rot::compose(promote(p), promote(q));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::compose(p, q), ref); });
  out.e[1] = guarded([&] { return rotation_error(down<S>(ref), ref); });
  return out;
}

// compose(A, B) = A·B for two rounded rotation matrices drawn in the regime, against their
// product in MPFR.
template <class S>
Errors compose_matrix(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Mat3<S> a = rot::to_matrix(rotation_near<S>(rng, kind, d)), b = rot::to_matrix(rotation_near<S>(rng, kind, d));
  const rot::Mat3<Mp> ref = rot::compose(promote(a), promote(b));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::compose(a, b), ref); });
  out.e[1] = guarded([&] { return rotation_error(down<S>(ref), ref); });
  return out;
}

// ---- vector rotation ---------------------------------------------------------------------

template <class S>
Errors rotate_sandwich(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const rot::Vec3<S> v = random_vector<S>(rng);
  const rot::Vec3<Mp> ref = lecture::rotate_sandwich(promote(q), promote(v));
  Errors out;
  out.e[0] = guarded([&] { return vector_error(lecture::rotate_sandwich(q, v), ref); });
  out.e[1] = guarded([&] { return vector_error(down<S>(ref), ref); });
  return out;
}

template <class S>
Errors rotate_fast(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const rot::Vec3<S> v = random_vector<S>(rng);
  const rot::Vec3<Mp> ref = lecture::rotate_fast(promote(q), promote(v));
  Errors out;
  out.e[0] = guarded([&] { return vector_error(lecture::rotate_fast(q, v), ref); });
  out.e[1] = guarded([&] { return vector_error(down<S>(ref), ref); });
  return out;
}

// rot::rotate(q, v): the value of rotate_fast's formula (compensated in double), so its
// reference is that formula in MPFR; it reads rotate_fast's streams (the same inputs).
template <class S>
Errors rotate_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const rot::Vec3<S> v = random_vector<S>(rng);
  const rot::Vec3<Mp> ref = lecture::rotate_fast(promote(q), promote(v));
  Errors out;
  out.e[0] = guarded([&] { return vector_error(rot::rotate(q, v), ref); });
  out.e[1] = guarded([&] { return vector_error(down<S>(ref), ref); });
  return out;
}

template <class S>
Errors rotate_rodrigues(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::AxisAngle<S> a = axis_angle_near<S>(rng, kind, d);
  const rot::Vec3<S> v = random_vector<S>(rng);
  const rot::Vec3<Mp> ref = rot::rotate(promote(a), promote(v));
  Errors out;
  out.e[0] = guarded([&] { return vector_error(rot::rotate(a, v), ref); });
  out.e[1] = guarded([&] { return vector_error(naive::rotate_1mcos(a, v), ref); });
  out.e[2] = guarded([&] { return vector_error(down<S>(ref), ref); });
  return out;
}

// ---- SLERP ----------------------------------------------------------------------------------

// The inputs of slerp_inputs (ops.hpp). All measured against the library's slerp in MPFR.
template <class S>
Errors slerp_op(std::mt19937_64& rng, Kind kind, long double d) {
  rot::Quaternion<S> q0, q1;
  S t;
  slerp_inputs<S>(rng, kind, d, q0, q1, t);
  const rot::Quaternion<Mp> ref = rot::slerp(promote(q0), promote(q1), Mp(t));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::slerp(q0, q1, t), ref); });
  out.e[1] = guarded([&] { return rotation_error(lecture::slerp_sine(q0, q1, t), ref); });
  out.e[2] = guarded([&] { return rotation_error(lecture::slerp_power(q0, q1, t), ref); });
  out.e[3] = guarded([&] { return rotation_error(down<S>(ref), ref); });
  return out;
}

#define ROT_ACC_EVALS(fn) \
  std::array<EvalFn, 3> { EvalFn(fn<float>), EvalFn(fn<double>), EvalFn(fn<long double>) }

}  // namespace

void add_conversion_ops(std::vector<OpDesc>& ops) {
  using R = Regime::Range;
  const std::vector<Regime> rotation_regimes{{"uniform", Kind::uniform, R::none},
                                             {"near-zero", Kind::zero, R::small},
                                             {"tiny", Kind::zero, R::tiny},
                                             {"near-pi", Kind::pi, R::small}};
  const std::vector<Regime> pair_regimes{{"uniform", Kind::uniform, R::none},
                                         {"near-identical", Kind::zero, R::small},
                                         {"tiny", Kind::zero, R::tiny},
                                         {"near-pi", Kind::pi, R::small}};
  const std::vector<Regime> slerp_regimes{{"uniform", Kind::uniform, R::none},
                                          {"near-identical", Kind::zero, R::small},
                                          {"tiny", Kind::zero, R::tiny},
                                          {"near-antipodal", Kind::antipodal, R::small}};
  const std::vector<Kind> none{};
  const std::vector<Kind> zero_pi{Kind::zero, Kind::pi};
  auto add = [&](std::string name, std::vector<std::string> algs, const std::vector<Regime>& regimes,
                 std::vector<Kind> sweeps, std::array<EvalFn, 3> eval, bool has_angle = false) {
    OpDesc d;
    d.operation = std::move(name);
    d.algorithms = std::move(algs);
    d.regimes = regimes;
    d.sweeps = std::move(sweeps);
    d.has_angle = has_angle;
    d.eval = std::move(eval);
    ops.push_back(std::move(d));
  };
  add("quaternion_to_matrix", {"rot", "unit", "correctly-rounded"}, rotation_regimes, none, ROT_ACC_EVALS(quaternion_to_matrix));
  add("matrix_to_quaternion", {"rot", "naive-trace", "correctly-rounded"}, rotation_regimes, zero_pi,
      ROT_ACC_EVALS(matrix_to_quaternion));
  add("quaternion_to_axis_angle", {"rot", "naive-acos", "correctly-rounded"}, rotation_regimes, zero_pi,
      ROT_ACC_EVALS(quaternion_to_axis_angle), true);
  add("axis_angle_to_quaternion", {"rot", "correctly-rounded"}, rotation_regimes, none, ROT_ACC_EVALS(axis_angle_to_quaternion));
  add("quaternion_to_rotation_vector", {"rot", "correctly-rounded"}, rotation_regimes, none,
      ROT_ACC_EVALS(quaternion_to_rotation_vector));
  add("rotation_vector_to_quaternion", {"rot", "correctly-rounded"}, rotation_regimes, none,
      ROT_ACC_EVALS(rotation_vector_to_quaternion));
  add("matrix_to_axis_angle", {"rot", "naive-trace", "correctly-rounded"}, rotation_regimes, zero_pi,
      ROT_ACC_EVALS(matrix_to_axis_angle), true);
  add("axis_angle_to_matrix", {"rot", "naive-1mcos", "correctly-rounded"}, rotation_regimes, {Kind::zero},
      ROT_ACC_EVALS(axis_angle_to_matrix));
  add("matrix_to_rotation_vector", {"rot", "correctly-rounded"}, rotation_regimes, none,
      ROT_ACC_EVALS(matrix_to_rotation_vector));
  add("rotation_vector_to_matrix", {"rot", "correctly-rounded"}, rotation_regimes, none,
      ROT_ACC_EVALS(rotation_vector_to_matrix));
  add("quaternion_log", {"rot", "correctly-rounded"}, rotation_regimes, none, ROT_ACC_EVALS(quaternion_log));
  add("quaternion_exp", {"rot", "correctly-rounded"}, rotation_regimes, none, ROT_ACC_EVALS(quaternion_exp));
  add("angular_distance_quaternion", {"rot", "naive-acos", "correctly-rounded"}, pair_regimes, zero_pi,
      ROT_ACC_EVALS(angular_distance_quaternion));
  add("angular_distance_matrix", {"rot", "naive-acos", "correctly-rounded"}, pair_regimes, zero_pi,
      ROT_ACC_EVALS(angular_distance_matrix));
  add("rotation_angle_quaternion", {"rot", "naive-acos", "correctly-rounded"}, rotation_regimes, zero_pi,
      ROT_ACC_EVALS(rotation_angle_quaternion));
  add("rotation_angle_matrix", {"rot", "naive-acos", "correctly-rounded"}, rotation_regimes, zero_pi,
      ROT_ACC_EVALS(rotation_angle_matrix));
  add("compose_quaternion", {"rot", "correctly-rounded"}, rotation_regimes, none, ROT_ACC_EVALS(compose_quaternion));
  add("compose_matrix", {"rot", "correctly-rounded"}, rotation_regimes, none, ROT_ACC_EVALS(compose_matrix));
  add("rotate_matrix", {"rot", "correctly-rounded"}, rotation_regimes, none, ROT_ACC_EVALS(rotate_matrix));
  add("rotate_sandwich", {"rot", "correctly-rounded"}, rotation_regimes, none, ROT_ACC_EVALS(rotate_sandwich));
  ops.back().as_written["rot"] =
      "lecture::rotate_sandwich, outside the library: the lecture's sandwich q (0, v) q* (C16), two Hamilton "
      "products as written; the library's rotation by a quaternion is rot::rotate(q, v) (rotate_quaternion)";
  add("rotate_fast", {"rot", "correctly-rounded"}, rotation_regimes, none, ROT_ACC_EVALS(rotate_fast));
  ops.back().as_written["rot"] =
      "lecture::rotate_fast, outside the library: the peers' plain formula t = 2 u x v, v + w t + u x t (Eigen's, "
      "bit for bit), kept for the lecture's counts (C25) and the peers' speed; rot::rotate(q, v) (rotate_quaternion) "
      "is its value within the goal";
  add("rotate_quaternion", {"rot", "correctly-rounded"}, rotation_regimes, none,
      ROT_ACC_EVALS(rotate_quaternion));
  ops.back().stream = "rotate_fast";  // rotate_fast's inputs (and peers_rotate_fast's), exactly
  add("rotate_rodrigues", {"rot", "naive-1mcos", "correctly-rounded"}, rotation_regimes, {Kind::zero},
      ROT_ACC_EVALS(rotate_rodrigues));
  // lecture::slerp_sine is the lecture's acos form (C19) — the naive slerp; lecture::slerp_power is C18.
  add("slerp", {"rot", "sine-acos", "power", "correctly-rounded"}, slerp_regimes, {Kind::zero, Kind::antipodal},
      ROT_ACC_EVALS(slerp_op));
  ops.back().as_written["sine-acos"] =
      "lecture::slerp_sine, outside the library: the lecture's sine form with theta = acos(q0.q1) (C19), kept with "
      "its sqrt(2u) floor as the claim's counter-example";
  ops.back().as_written["power"] =
      "lecture::slerp_power, outside the library: the lecture's power form (q1 q0^-1)^t q0 (C18), written literally";
}

}  // namespace rot_study::accuracy

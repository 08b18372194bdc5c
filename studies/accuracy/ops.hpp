// Internals of the accuracy study: input generators (in the scalar under test), error
// metrics (in MPFR), and the table of operations. Not a public interface.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "accuracy/mp.hpp"
#include "lecture/forms.hpp"
#include "rot/rot.hpp"
#include "rot/euler.hpp"

namespace rot_study::accuracy {

// Where an input sits: anywhere (uniform), or at distance d from a singularity.
enum class Kind { uniform, zero, pi, gimbal, antipodal };
const char* kind_name(Kind k);

// The error of one algorithm on one input. primary is the metric of the 4u goal (see
// README: geodesic angle for rotation outputs, relative error for vectors, absolute error
// for angles; for Euler outputs the backward error); angle is the forward angle error
// (Euler and axis-angle outputs); all in radians or relative units, not yet divided by u.
struct SampleError {
  double primary = 0, angle = 0;
  bool nan = false, threw = false;
};
constexpr int max_algorithms = 4;
struct Errors {
  std::array<SampleError, max_algorithms> e{};
};
using EvalFn = std::function<Errors(std::mt19937_64&, Kind, long double)>;

struct Regime {
  std::string name;
  Kind kind;
  enum class Range { none, small, tiny, gimbal } range;
};

struct OpDesc {
  std::string operation;
  std::vector<std::string> algorithms;  // algorithm names, "rot..." first, naive ones "naive-..."
  std::vector<Regime> regimes;
  std::vector<Kind> sweeps;             // singularities swept
  bool has_angle = false;               // emit angle_max_u / angle_p999_u
  bool euler = false;                   // emit backward_* too (primary is the backward error)
  // A comparison with other libraries (ops_peers.cpp), not a library operation: outside the
  // 4u goal, and its algorithms other than "rot" and "correctly-rounded" are peers.
  bool peers = false;
  // Formulas as written, outside the library (src/lecture/forms.hpp) — the lecture's and the
  // peers' plain rotation, kept for what they show beside the library operation for the same
  // job: algorithm → why. Measured like the others and listed with the goal, but not held to
  // it (the library's operation for the same job is).
  std::map<std::string, std::string> as_written;
  // The name of the input streams, if not the operation's: a peers_ op that draws its inputs
  // exactly as a library op does reads that op's streams, so both see the same inputs.
  std::string stream;
  // For a peers_ op reading a library op's streams: the library op's algorithm that its "rot"
  // side calls, so that their rows are equal bit for bit (test peerOperationsSeeTheLibrary…).
  std::string stream_algorithm = "rot";
  std::array<EvalFn, 3> eval;           // float, double, long double
};

// The operations, in table order (defined in ops_*.cpp).
void add_conversion_ops(std::vector<OpDesc>& ops);
void add_euler_ops(std::vector<OpDesc>& ops, const std::vector<std::string>& sweep_sequences);
// Eigen 3.4 and glm 0.9.9 beside rot on the operations studies/bench times (ops_peers.cpp).
void add_peer_ops(std::vector<OpDesc>& ops);

// ---- helpers shared by the ops files --------------------------------------------------

template <class S>
long double unit_roundoff() {
  return static_cast<long double>(std::numeric_limits<S>::epsilon()) / 2;
}

template <class S>
bool finite(const S& x) {
  return std::isfinite(x);
}
template <class S>
bool finite(const rot::Vec3<S>& v) {
  return finite(v.x) && finite(v.y) && finite(v.z);
}
template <class S>
bool finite(const rot::Quaternion<S>& q) {
  return finite(q.w) && finite(q.x) && finite(q.y) && finite(q.z);
}
template <class S>
bool finite(const rot::Mat3<S>& m) {
  for (const auto& row : m.m)
    for (const S& x : row)
      if (!finite(x)) return false;
  return true;
}

template <class S>
rot::Vec3<Mp> promote(const rot::Vec3<S>& v) {
  return {Mp(v.x), Mp(v.y), Mp(v.z)};
}
template <class S>
rot::Quaternion<Mp> promote(const rot::Quaternion<S>& q) {
  return {Mp(q.w), Mp(q.x), Mp(q.y), Mp(q.z)};
}
template <class S>
rot::Mat3<Mp> promote(const rot::Mat3<S>& a) {
  rot::Mat3<Mp> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = Mp(a.m[i][j]);
  return r;
}
template <class S>
rot::AxisAngle<Mp> promote(const rot::AxisAngle<S>& a) {
  return {promote(a.axis), Mp(a.angle)};
}
template <class S>
rot::RotationVector<Mp> promote(const rot::RotationVector<S>& r) {
  return {promote(r.v)};
}
template <class S>
rot::EulerAngles<Mp> promote(const rot::EulerAngles<S>& e) {
  rot::EulerAngles<Mp> r;
  r.a = Mp(e.a);
  r.b = Mp(e.b);
  r.c = Mp(e.c);
  r.seq = e.seq;
  return r;
}

// The reference rounded to S (round to nearest): what an algorithm that is exact up to the
// final rounding of its output would return. Its error is the floor of the metric in S —
// e.g. an angle near π cannot be stored closer than 2u (its ulp is 4u).
template <class S>
S down(const Mp& x) {
  return static_cast<S>(x);
}
template <class S>
rot::Vec3<S> down(const rot::Vec3<Mp>& v) {
  return {down<S>(v.x), down<S>(v.y), down<S>(v.z)};
}
template <class S>
rot::Quaternion<S> down(const rot::Quaternion<Mp>& q) {
  return {down<S>(q.w), down<S>(q.x), down<S>(q.y), down<S>(q.z)};
}
template <class S>
rot::Mat3<S> down(const rot::Mat3<Mp>& a) {
  rot::Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = down<S>(a.m[i][j]);
  return r;
}
template <class S>
rot::AxisAngle<S> down(const rot::AxisAngle<Mp>& a) {
  return {down<S>(a.axis), down<S>(a.angle)};
}
template <class S>
rot::RotationVector<S> down(const rot::RotationVector<Mp>& r) {
  return {down<S>(r.v)};
}
template <class S>
rot::EulerAngles<S> down(const rot::EulerAngles<Mp>& e) {
  rot::EulerAngles<S> r;
  r.a = down<S>(e.a);
  r.b = down<S>(e.b);
  r.c = down<S>(e.c);
  r.seq = e.seq;
  return r;
}

// ---- metrics (MPFR) -------------------------------------------------------------------

// The geodesic angle between the rotations of two quaternions (scale-invariant, q ≡ −q):
// 2·atan2(|vec p|, |w p|) with p = a* b; the small-angle form 2|vec p|/|w p| when the ratio
// is below 2^-10 (its relative error is below 1e-6, far below what is measured).
double geodesic(const rot::Quaternion<Mp>& a, const rot::Quaternion<Mp>& b);
// The geodesic angle between two (nearly) rotation matrices: the angle of Aᵀ B from its
// skew part (|axial| = 2 sin θ) and its trace (tr − 1 = 2 cos θ). The symmetric part of
// Aᵀ B − I (non-orthogonality, ~u) is not a rotation and is not counted.
double geodesic(const rot::Mat3<Mp>& a, const rot::Mat3<Mp>& b);
// |a − b| / |b|.
double relative_error(const rot::Vec3<Mp>& a, const rot::Vec3<Mp>& b);
double relative_error(const rot::Quaternion<Mp>& a, const rot::Quaternion<Mp>& b);
// |a − b| for angles, with the difference reduced to (−π, π] (angles are circular).
double angle_error(const Mp& a, const Mp& b);

// ---- input generators (in the scalar under test) ---------------------------------------

template <class S>
S uniform(std::mt19937_64& rng) {
  return rot::uniform_01<S>(rng);
}

// A random sign ±1 (one draw).
inline bool coin(std::mt19937_64& rng) { return (rng() >> 63) != 0; }

// The rotation by the angle θ about a random axis, in S, with a random overall sign:
// kind zero: θ = d; kind pi: θ = π − d (w = ±sin(d/2) formed directly, so that the input is
// at distance d from the half turn to the precision of S); uniform: Shoemake's uniform
// rotation (d ignored).
template <class S>
rot::Quaternion<S> rotation_near(std::mt19937_64& rng, Kind kind, long double d,
                                 bool random_sign = true) {
  using std::cos;
  using std::sin;
  if (kind == Kind::uniform) return rot::random_rotation<S>(rng);
  const rot::Vec3<S> n = rot::random_unit_vector<S>(rng);
  const S half = S(S(d) / S(2));
  S w, s;
  if (kind == Kind::pi) {
    w = sin(half);
    s = cos(half);
  } else {
    w = cos(half);
    s = sin(half);
  }
  rot::Quaternion<S> q{w, S(s * n.x), S(s * n.y), S(s * n.z)};
  if (random_sign && coin(rng)) q = -q;
  return q;
}

// The axis-angle (axis random, angle per kind as above; uniform: angle uniform in [0, π]).
template <class S>
rot::AxisAngle<S> axis_angle_near(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Vec3<S> n = rot::random_unit_vector<S>(rng);
  S angle;
  if (kind == Kind::uniform)
    angle = S(rot::pi<S>() * uniform<S>(rng));
  else if (kind == Kind::pi)
    angle = S(rot::pi<S>() - S(d));
  else
    angle = S(d);
  return {n, angle};
}

template <class S>
rot::Vec3<S> random_vector(std::mt19937_64& rng) {
  return rot::random_unit_vector<S>(rng);
}


// ---- evaluation helpers shared by the ops files -----------------------------------------

// Runs one algorithm on one input; an exception (rot::invalid_rotation, ...) is counted as
// thrown, not as an error value.
template <class F>
SampleError guarded(F&& f) {
  try {
    return f();
  } catch (const std::exception&) {
    SampleError e;
    e.threw = true;
    return e;
  }
}

inline SampleError nan_error() {
  SampleError e;
  e.nan = true;
  return e;
}

template <class S>
SampleError rotation_error(const rot::Quaternion<S>& q, const rot::Quaternion<Mp>& ref) {
  if (!finite(q)) return nan_error();
  return {geodesic(promote(q), ref), 0};
}
template <class S>
SampleError rotation_error(const rot::Mat3<S>& m, const rot::Mat3<Mp>& ref) {
  if (!finite(m)) return nan_error();
  return {geodesic(promote(m), ref), 0};
}
// Axis-angle output: the geodesic angle between the rotations rebuilt (in MPFR) from the
// output and from the reference; angle = the error of the angle itself.
template <class S>
SampleError rotation_error(const rot::AxisAngle<S>& a, const rot::AxisAngle<Mp>& ref,
                           const rot::Quaternion<Mp>& ref_q) {
  if (!finite(a.axis) || !finite(a.angle)) return nan_error();
  const rot::AxisAngle<Mp> p = promote(a);
  return {geodesic(rot::to_quaternion(p), ref_q), angle_error(p.angle, ref.angle)};
}
template <class S>
SampleError rotation_error(const rot::RotationVector<S>& r, const rot::Quaternion<Mp>& ref_q) {
  if (!finite(r.v)) return nan_error();
  return {geodesic(rot::to_quaternion(promote(r)), ref_q), 0};
}
template <class S>
SampleError vector_error(const rot::Vec3<S>& v, const rot::Vec3<Mp>& ref) {
  if (!finite(v)) return nan_error();
  return {relative_error(promote(v), ref), 0};
}

// ---- Euler angles -------------------------------------------------------------------------

// Angles of the sequence in S: first and third uniform in [−π, π); the middle one uniform in
// its range (kind uniform) or at distance d from one of the two singular values, chosen at
// random (kind gimbal; d = 0 is the lock itself, to the rounding of the singular value).
template <class S>
rot::EulerAngles<S> euler_near(std::mt19937_64& rng, const rot::EulerSequence& seq, Kind kind,
                               long double d) {
  const S p = rot::pi<S>();
  rot::EulerAngles<S> e;
  e.seq = seq;
  e.a = S(p * S(S(2) * uniform<S>(rng) - S(1)));
  e.c = S(p * S(S(2) * uniform<S>(rng) - S(1)));
  const bool proper = rot::is_proper(seq);
  if (kind == Kind::gimbal) {
    const std::array<S, 2> singular = rot::euler_middle_singular<S>(seq);
    const bool upper = coin(rng);
    e.b = upper ? S(singular[1] - S(d)) : S(singular[0] + S(d));
  } else if (proper) {
    e.b = S(p * uniform<S>(rng));
  } else {
    e.b = S(p * S(uniform<S>(rng) - S(1) / S(2)));
  }
  return e;
}

// The input quaternion of a to_euler case: uniform rotations for kind uniform, otherwise the
// rotation of angles near lock (rounded in S).
template <class S>
rot::Quaternion<S> euler_input(std::mt19937_64& rng, const rot::EulerSequence& seq, Kind kind,
                               long double d) {
  if (kind == Kind::uniform) return rot::random_rotation<S>(rng);
  return rot::to_quaternion(euler_near<S>(rng, seq, kind, d));
}

// The largest circular error of the three angles (the forward error of an Euler output).
inline double euler_angle_error(const rot::EulerAngles<Mp>& p, const rot::EulerAngles<Mp>& ref) {
  double angle = angle_error(p.a, ref.a);
  const double eb = angle_error(p.b, ref.b), ec = angle_error(p.c, ref.c);
  if (eb > angle) angle = eb;
  if (ec > angle) angle = ec;
  return angle;
}

// An Euler output: the backward error (the geodesic distance between the input rotation and
// the rotation rebuilt in MPFR from the returned angles) and the forward angle error.
template <class S>
SampleError euler_error(const rot::EulerAngles<S>& e, const rot::EulerAngles<Mp>& ref,
                        const rot::Quaternion<Mp>& input) {
  if (!finite(e.a) || !finite(e.b) || !finite(e.c)) {
    SampleError r;
    r.nan = true;
    return r;
  }
  const rot::EulerAngles<Mp> p = promote(e);
  return {geodesic(rot::to_quaternion(p), input), euler_angle_error(p, ref)};
}


// The inputs of a SLERP case: q0 uniform; q1 = q0 r with r the rotation by d (kind zero:
// near-identical, q0·q1 ≈ 1) or −q0 r (kind antipodal: the same rotation pair, but
// q0·q1 ≈ −1 on S³); uniform: independent. t uniform in [0, 1).
template <class S>
void slerp_inputs(std::mt19937_64& rng, Kind kind, long double d, rot::Quaternion<S>& q0,
                  rot::Quaternion<S>& q1, S& t) {
  q0 = rot::random_rotation<S>(rng);
  if (kind == Kind::uniform) {
    q1 = rot::random_rotation<S>(rng);
  } else {
    // The inputs are drawn with the plain product, not the library's (compensated in double),
    // so that the streams do not depend on the code under test.
    q1 = lecture::hamilton(q0, rotation_near<S>(rng, Kind::zero, d, false));
    if (kind == Kind::antipodal) q1 = -q1;
  }
  t = uniform<S>(rng);
}

}  // namespace rot_study::accuracy

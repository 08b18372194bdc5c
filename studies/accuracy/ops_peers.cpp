// The accuracy of Eigen 3.4 and glm 0.9.9 beside rot's, on the operations studies/bench times
// (issue 7: "where a peer is faster because it is less accurate, show the accuracy of both").
// Each peers_ operation calls exactly what the benchmark's adapters call
// (studies/bench/bench_ops.cpp), on the inputs, regimes and metrics of the library operation
// it mirrors; where that operation's inputs are drawn the same way it reads the same streams
// (OpDesc::stream), so its "rot" rows equal the library op's. Inputs and outputs pass through
// the bench's layout conversions: Eigen (w, x, y, z) constructor and m(i, j); glm (w, x, y, z)
// constructor, column-major m[col][row]. The reference is rot's algorithm in MPFR, as
// everywhere in the study: each peer computes the same mathematical operation. Algorithms
// "rot", "eigen", "glm"; "correctly-rounded" (the floor) only for peers_normalize, which has
// inputs of its own — the others' floor is their library op's, on the same inputs.
//
// Euler outputs: Eigen's ranges differ from rot's (eulerAngles puts the first angle in
// [0, π]), so the primary metric is the backward error (convention-free), and the angle error
// is taken to the nearer of the two angle triples that give the same rotation.
#include <Eigen/Geometry>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/gtx/rotate_vector.hpp>

#include <algorithm>
#include <limits>
#include <string>

#include "lecture/forms.hpp"
#include "accuracy/ops.hpp"

namespace rot_study::accuracy {

namespace {

// ---- the peers' types and the layout conversions of the bench adapters ---------------------

template <class S>
struct EigenPeer {
  using Q = Eigen::Quaternion<S>;
  using M = Eigen::Matrix<S, 3, 3>;
  using V = Eigen::Matrix<S, 3, 1>;
  static Q in(const rot::Quaternion<S>& q) { return Q(q.w, q.x, q.y, q.z); }
  static M in(const rot::Mat3<S>& a) {
    M r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = a.m[i][j];
    return r;
  }
  static V in(const rot::Vec3<S>& v) { return V(v.x, v.y, v.z); }
  static rot::Quaternion<S> out(const Q& q) { return {q.w(), q.x(), q.y(), q.z()}; }
  static rot::Mat3<S> out(const M& a) {
    rot::Mat3<S> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = a(i, j);
    return r;
  }
  static rot::Vec3<S> out(const V& v) { return {v.x(), v.y(), v.z()}; }

  // The bench adapter's calls.
  static rot::Quaternion<S> normalize(const rot::Quaternion<S>& q) { return out(in(q).normalized()); }
  static rot::Quaternion<S> qmul(const rot::Quaternion<S>& a, const rot::Quaternion<S>& b) { return out(Q(in(a) * in(b))); }
  static rot::Mat3<S> mmul(const rot::Mat3<S>& a, const rot::Mat3<S>& b) { return out(M(in(a) * in(b))); }
  static rot::Mat3<S> q2m(const rot::Quaternion<S>& q) { return out(M(in(q).toRotationMatrix())); }
  static rot::Quaternion<S> m2q(const rot::Mat3<S>& m) { return out(Q(in(m))); }
  static rot::Quaternion<S> slerp(const rot::Quaternion<S>& a, const rot::Quaternion<S>& b, const S& t) {
    return out(Q(in(a).slerp(t, in(b))));
  }
  static rot::Vec3<S> aarot(const rot::AxisAngle<S>& a, const rot::Vec3<S>& v) {
    return out(V(Eigen::AngleAxis<S>(a.angle, in(a.axis)) * in(v)));  // toRotationMatrix() * v
  }
  static rot::Vec3<S> fast(const rot::Quaternion<S>& q, const rot::Vec3<S>& v) {
    return out(V(in(q) * in(v)));  // _transformVector: t = 2 u × v, v + w t + u × t
  }
  // Eigen has no quaternion → Euler: through the matrix, as an Eigen user (and the bench) does.
  // eulerAngles(2, 1, 0) = (a, b, c) with R = Rz(a) Ry(b) Rx(c), a in [0, π].
  static rot::EulerAngles<S> euler_q(const rot::Quaternion<S>& q, const rot::EulerSequence& seq) {
    return angles(M(in(q).toRotationMatrix()).eulerAngles(2, 1, 0), seq);
  }
  // eulerAngles(0, 1, 2) = (a, b, c) with R = Rx(a) Ry(b) Rz(c).
  static rot::EulerAngles<S> euler_m(const rot::Mat3<S>& m, const rot::EulerSequence& seq) {
    return angles(in(m).eulerAngles(0, 1, 2), seq);
  }
  static rot::EulerAngles<S> angles(const V& e, const rot::EulerSequence& seq) {
    rot::EulerAngles<S> r;
    r.a = e[0];
    r.b = e[1];
    r.c = e[2];
    r.seq = seq;
    return r;
  }
};

template <class S>
struct GlmPeer {
  using Q = glm::qua<S, glm::defaultp>;
  using M = glm::mat<3, 3, S, glm::defaultp>;
  using M4 = glm::mat<4, 4, S, glm::defaultp>;
  using V = glm::vec<3, S, glm::defaultp>;
  static Q in(const rot::Quaternion<S>& q) { return Q(q.w, q.x, q.y, q.z); }  // glm: (w, x, y, z)
  static M in(const rot::Mat3<S>& a) {
    M r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[j][i] = a.m[i][j];  // glm: column-major, m[col][row]
    return r;
  }
  static V in(const rot::Vec3<S>& v) { return V(v.x, v.y, v.z); }
  static rot::Quaternion<S> out(const Q& q) { return {q.w, q.x, q.y, q.z}; }
  static rot::Mat3<S> out(const M& a) {
    rot::Mat3<S> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = a[j][i];
    return r;
  }
  static rot::Vec3<S> out(const V& v) { return {v.x, v.y, v.z}; }

  static rot::Quaternion<S> normalize(const rot::Quaternion<S>& q) { return out(glm::normalize(in(q))); }
  static rot::Quaternion<S> qmul(const rot::Quaternion<S>& a, const rot::Quaternion<S>& b) { return out(in(a) * in(b)); }
  static rot::Mat3<S> mmul(const rot::Mat3<S>& a, const rot::Mat3<S>& b) { return out(in(a) * in(b)); }
  static rot::Mat3<S> q2m(const rot::Quaternion<S>& q) { return out(glm::mat3_cast(in(q))); }
  static rot::Quaternion<S> m2q(const rot::Mat3<S>& m) { return out(glm::quat_cast(in(m))); }
  static rot::Quaternion<S> slerp(const rot::Quaternion<S>& a, const rot::Quaternion<S>& b, const S& t) {
    return out(glm::slerp(in(a), in(b), t));
  }
  // glm::rotate(v, angle, axis): mat3(rotate(mat4(1), angle, normalize(axis))) * v, the
  // 1 − cos form.
  static rot::Vec3<S> aarot(const rot::AxisAngle<S>& a, const rot::Vec3<S>& v) {
    return out(glm::rotate(in(v), a.angle, in(a.axis)));
  }
  static rot::Vec3<S> fast(const rot::Quaternion<S>& q, const rot::Vec3<S>& v) {
    return out(in(q) * in(v));  // v + 2 (w (u × v) + u × (u × v))
  }
  // eulerAngles(q) = (pitch, yaw, roll) = (c, b, a) of the intrinsic ZYX R = Rz(a) Ry(b) Rx(c).
  static rot::EulerAngles<S> euler_q(const rot::Quaternion<S>& q, const rot::EulerSequence& seq) {
    const V e = glm::eulerAngles(in(q));
    rot::EulerAngles<S> r;
    r.a = e.z;
    r.b = e.y;
    r.c = e.x;
    r.seq = seq;
    return r;
  }
  // extractEulerAngleXYZ(M, t1, t2, t3): M = Rx(t1) Ry(t2) Rz(t3). It takes a mat4: the
  // widening copy is what a glm user (and the bench) does.
  static rot::EulerAngles<S> euler_m(const rot::Mat3<S>& m, const rot::EulerSequence& seq) {
    rot::EulerAngles<S> r;
    glm::extractEulerAngleXYZ(M4(in(m)), r.a, r.b, r.c);
    r.seq = seq;
    return r;
  }
};

// ---- metrics ---------------------------------------------------------------------------------

// The largest relative error of one component, max_i |a_i − b_i| / |b_i| (a zero reference
// component must come out zero). Normalization computes each output component from its input
// component alone (q_i / |q|), so each one has a relative error of a few roundings; the
// metric bounds both the rotation error (≤ 2× it) and the norm defect (≤ it).
double component_error(const rot::Quaternion<Mp>& a, const rot::Quaternion<Mp>& b) {
  using std::abs;
  const Mp av[4] = {a.w, a.x, a.y, a.z};
  const Mp bv[4] = {b.w, b.x, b.y, b.z};
  double worst = 0;
  for (int i = 0; i < 4; ++i) {
    const Mp diff = Mp(abs(Mp(av[i] - bv[i])));
    double e;
    if (bv[i] == Mp(0))
      e = diff == Mp(0) ? 0.0 : std::numeric_limits<double>::infinity();
    else
      e = to_double(Mp(diff / abs(bv[i])));
    worst = std::max(worst, e);
  }
  return worst;
}

template <class S>
SampleError normalize_error(const rot::Quaternion<S>& q, const rot::Quaternion<Mp>& ref) {
  if (!finite(q)) return nan_error();
  return {component_error(promote(q), ref), 0};
}

// The other triple of the same rotation for a Tait–Bryan sequence, (a + π, π − b, c + π):
// Eigen's eulerAngles returns it whenever rot's first angle is negative.
rot::EulerAngles<Mp> other_triple(const rot::EulerAngles<Mp>& e) {
  rot::EulerAngles<Mp> r = e;
  r.a = Mp(e.a + mp_pi());
  r.b = Mp(mp_pi() - e.b);
  r.c = Mp(e.c + mp_pi());
  return r;
}

// Backward error (ops.hpp euler_error's) and the angle error to the nearer of the two triples.
template <class S>
SampleError peer_euler_error(const rot::EulerAngles<S>& e, const rot::EulerAngles<Mp>& ref,
                             const rot::EulerAngles<Mp>& other, const rot::Quaternion<Mp>& input) {
  if (!finite(e.a) || !finite(e.b) || !finite(e.c)) return nan_error();
  const rot::EulerAngles<Mp> p = promote(e);
  const double angle = std::min(euler_angle_error(p, ref), euler_angle_error(p, other));
  return {geodesic(rot::to_quaternion(p), input), angle};
}

// ---- the operations ------------------------------------------------------------------------

// A non-unit quaternion: a uniform rotation scaled by a norm uniform in [1/2, 2) (kind uniform,
// the bench's input), by 1 ± d (kind zero, d > 0: near unit), or left at the norm it has after
// rounding to S (d = 0: unit to ~u, as after a renormalized chain's step).
template <class S>
rot::Quaternion<S> non_unit_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> r = rot::random_rotation<S>(rng);
  if (kind == Kind::uniform) return S(S(1) / S(2) + S(3) / S(2) * uniform<S>(rng)) * r;
  if (d == 0) return r;
  return (coin(rng) ? S(S(1) + S(d)) : S(S(1) - S(d))) * r;
}

template <class S>
Errors peers_normalize(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = non_unit_quaternion<S>(rng, kind, d);
  const rot::Quaternion<Mp> ref = rot::normalize(promote(q));
  Errors out;
  out.e[0] = guarded([&] { return normalize_error(rot::normalize(q), ref); });
  out.e[1] = guarded([&] { return normalize_error(EigenPeer<S>::normalize(q), ref); });
  out.e[2] = guarded([&] { return normalize_error(GlmPeer<S>::normalize(q), ref); });
  out.e[3] = guarded([&] { return normalize_error(down<S>(ref), ref); });
  return out;
}

// rot::normalize on peers_normalize's inputs: the library operation "normalize".
template <class S>
Errors library_normalize(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = non_unit_quaternion<S>(rng, kind, d);
  const rot::Quaternion<Mp> ref = rot::normalize(promote(q));
  Errors out;
  out.e[0] = guarded([&] { return normalize_error(rot::normalize(q), ref); });
  out.e[1] = guarded([&] { return normalize_error(down<S>(ref), ref); });
  return out;
}

// The inputs of compose_quaternion (ops_conversions.cpp), its streams: rot::compose(p, q)
// (compensated in double) against Eigen's and glm's p * q, the plain 16 products and 12 sums.
template <class S>
Errors peers_compose_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> p = rotation_near<S>(rng, kind, d), q = rotation_near<S>(rng, kind, d);
  const rot::Quaternion<Mp> ref = rot::compose(promote(p), promote(q));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::compose(p, q), ref); });
  out.e[1] = guarded([&] { return rotation_error(EigenPeer<S>::qmul(p, q), ref); });
  out.e[2] = guarded([&] { return rotation_error(GlmPeer<S>::qmul(p, q), ref); });
  return out;
}

// The inputs of compose_matrix: rot::compose(A, B) against Eigen's and glm's A * B.
template <class S>
Errors peers_compose_matrix(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Mat3<S> a = rot::to_matrix(rotation_near<S>(rng, kind, d)), b = rot::to_matrix(rotation_near<S>(rng, kind, d));
  const rot::Mat3<Mp> ref = rot::compose(promote(a), promote(b));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::compose(a, b), ref); });
  out.e[1] = guarded([&] { return rotation_error(EigenPeer<S>::mmul(a, b), ref); });
  out.e[2] = guarded([&] { return rotation_error(GlmPeer<S>::mmul(a, b), ref); });
  return out;
}

// The inputs of quaternion_to_matrix (ops_conversions.cpp), its streams. rot's side is the
// bench's call, to_matrix_unit (the peers' contract: a unit q, no division by |q|²; its errors
// equal quaternion_to_matrix's "unit" rows), not to_matrix, which also divides by |q|² and
// so rounds each entry once more (quaternion_to_matrix's "rot" rows).
template <class S>
Errors peers_quaternion_to_matrix(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const rot::Mat3<Mp> ref = rot::to_matrix(promote(q));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_matrix_unit(q), ref); });
  out.e[1] = guarded([&] { return rotation_error(EigenPeer<S>::q2m(q), ref); });
  out.e[2] = guarded([&] { return rotation_error(GlmPeer<S>::q2m(q), ref); });
  return out;
}

// The inputs of matrix_to_quaternion.
template <class S>
Errors peers_matrix_to_quaternion(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Mat3<S> m = rot::to_matrix(rotation_near<S>(rng, kind, d));
  const rot::Quaternion<Mp> ref = rot::to_quaternion(promote(m));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::to_quaternion(m), ref); });
  out.e[1] = guarded([&] { return rotation_error(EigenPeer<S>::m2q(m), ref); });
  out.e[2] = guarded([&] { return rotation_error(GlmPeer<S>::m2q(m), ref); });
  return out;
}

// The inputs of slerp (slerp_inputs, ops.hpp): near-identical, tiny and near-antipodal pairs
// are where Eigen and glm take acos of the dot product or fall back to an unnormalized lerp.
template <class S>
Errors peers_slerp(std::mt19937_64& rng, Kind kind, long double d) {
  rot::Quaternion<S> q0, q1;
  S t;
  slerp_inputs<S>(rng, kind, d, q0, q1, t);
  const rot::Quaternion<Mp> ref = rot::slerp(promote(q0), promote(q1), Mp(t));
  Errors out;
  out.e[0] = guarded([&] { return rotation_error(rot::slerp(q0, q1, t), ref); });
  out.e[1] = guarded([&] { return rotation_error(EigenPeer<S>::slerp(q0, q1, t), ref); });
  out.e[2] = guarded([&] { return rotation_error(GlmPeer<S>::slerp(q0, q1, t), ref); });
  return out;
}

// The inputs of rotate_rodrigues: rot::rotate(AxisAngle, v) against Eigen's AngleAxis * v and
// glm::rotate(v, angle, axis).
template <class S>
Errors peers_rotate_axis_angle(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::AxisAngle<S> a = axis_angle_near<S>(rng, kind, d);
  const rot::Vec3<S> v = random_vector<S>(rng);
  const rot::Vec3<Mp> ref = rot::rotate(promote(a), promote(v));
  Errors out;
  out.e[0] = guarded([&] { return vector_error(rot::rotate(a, v), ref); });
  out.e[1] = guarded([&] { return vector_error(EigenPeer<S>::aarot(a, v), ref); });
  out.e[2] = guarded([&] { return vector_error(GlmPeer<S>::aarot(a, v), ref); });
  return out;
}

// The inputs of rotate_fast: lecture::rotate_fast against Eigen's and glm's q * v.
template <class S>
Errors peers_rotate_fast(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = rotation_near<S>(rng, kind, d);
  const rot::Vec3<S> v = random_vector<S>(rng);
  const rot::Vec3<Mp> ref = lecture::rotate_fast(promote(q), promote(v));
  Errors out;
  out.e[0] = guarded([&] { return vector_error(lecture::rotate_fast(q, v), ref); });
  out.e[1] = guarded([&] { return vector_error(EigenPeer<S>::fast(q, v), ref); });
  out.e[2] = guarded([&] { return vector_error(GlmPeer<S>::fast(q, v), ref); });
  return out;
}

const rot::EulerSequence kZYX{{2, 1, 0}, true};  // intrinsic ZYX: R = Rz(a) Ry(b) Rx(c)
const rot::EulerSequence kXYZ{{0, 1, 2}, true};  // intrinsic XYZ: R = Rx(a) Ry(b) Rz(c)

// The inputs of quaternion_to_euler_ZYX (uniform rotations, and angles near gimbal lock).
template <class S>
Errors peers_quaternion_to_euler_zyx(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Quaternion<S> q = euler_input<S>(rng, kZYX, kind, d);
  const rot::Quaternion<Mp> qp = promote(q);
  const rot::EulerAngles<Mp> ref = rot::to_euler(qp, kZYX);
  const rot::EulerAngles<Mp> other = other_triple(ref);
  Errors out;
  out.e[0] = guarded([&] { return peer_euler_error(rot::to_euler(q, kZYX), ref, other, qp); });
  out.e[1] = guarded([&] { return peer_euler_error(EigenPeer<S>::euler_q(q, kZYX), ref, other, qp); });
  out.e[2] = guarded([&] { return peer_euler_error(GlmPeer<S>::euler_q(q, kZYX), ref, other, qp); });
  return out;
}

// The inputs of matrix_to_euler_XYZ; the input rotation is the one the exact conversion
// assigns to the (orthogonal to ~u) matrix, as there.
template <class S>
Errors peers_matrix_to_euler_xyz(std::mt19937_64& rng, Kind kind, long double d) {
  const rot::Mat3<S> m = rot::to_matrix(euler_input<S>(rng, kXYZ, kind, d));
  const rot::EulerAngles<Mp> ref = rot::to_euler(promote(m), kXYZ);
  const rot::EulerAngles<Mp> other = other_triple(ref);
  const rot::Quaternion<Mp> input = rot::to_quaternion(ref);
  Errors out;
  out.e[0] = guarded([&] { return peer_euler_error(rot::to_euler(m, kXYZ), ref, other, input); });
  out.e[1] = guarded([&] { return peer_euler_error(EigenPeer<S>::euler_m(m, kXYZ), ref, other, input); });
  out.e[2] = guarded([&] { return peer_euler_error(GlmPeer<S>::euler_m(m, kXYZ), ref, other, input); });
  return out;
}

#define ROT_ACC_PEER_EVALS(fn) \
  std::array<EvalFn, 3> { EvalFn(fn<float>), EvalFn(fn<double>), EvalFn(fn<long double>) }

}  // namespace

void add_peer_ops(std::vector<OpDesc>& ops) {
  using R = Regime::Range;
  // "correctly-rounded" only where the op has streams of its own (normalize): elsewhere the
  // library op it mirrors has the same inputs, so its correctly-rounded rows are the floor.
  const std::vector<std::string> algs{"rot", "eigen", "glm"};
  // The library ops' regimes (ops_conversions.cpp, ops_euler.cpp), by the same names.
  const std::vector<Regime> rotation_regimes{{"uniform", Kind::uniform, R::none},
                                             {"near-zero", Kind::zero, R::small},
                                             {"tiny", Kind::zero, R::tiny},
                                             {"near-pi", Kind::pi, R::small}};
  const std::vector<Regime> slerp_regimes{{"uniform", Kind::uniform, R::none},
                                          {"near-identical", Kind::zero, R::small},
                                          {"tiny", Kind::zero, R::tiny},
                                          {"near-antipodal", Kind::antipodal, R::small}};
  const std::vector<Regime> euler_regimes{{"uniform", Kind::uniform, R::none},
                                          {"gimbal", Kind::gimbal, R::gimbal}};
  // normalize: "uniform" is the bench's input (norm in [1/2, 2)); "near-unit" |q| = 1 ± d with
  // d log-uniform in [u, 0.1]; "unit" a unit quaternion rounded to S (|q| = 1 to ~u).
  const std::vector<Regime> normalize_regimes{{"uniform", Kind::uniform, R::none},
                                              {"near-unit", Kind::zero, R::small},
                                              {"unit", Kind::zero, R::none}};
  auto add = [&](std::string name, std::string stream, const std::vector<Regime>& regimes,
                 std::array<EvalFn, 3> eval, bool euler = false) {
    OpDesc d;
    d.operation = std::move(name);
    d.algorithms = algs;
    if (stream.empty()) d.algorithms.push_back("correctly-rounded");
    d.regimes = regimes;
    d.has_angle = euler;
    d.euler = euler;
    d.peers = true;
    d.stream = std::move(stream);
    d.eval = std::move(eval);
    ops.push_back(std::move(d));
  };
  // normalize, the library operation: rot::normalize alone, held to the goal like every library
  // operation, on peers_normalize's inputs (its streams) with the same metric and floor. Its
  // evaluator is here, beside peers_normalize's, whose input generator and metric it shares.
  {
    OpDesc d;
    d.operation = "normalize";
    d.algorithms = {"rot", "correctly-rounded"};
    d.regimes = normalize_regimes;
    d.stream = "peers_normalize";
    d.eval = ROT_ACC_PEER_EVALS(library_normalize);
    ops.push_back(std::move(d));
  }
  add("peers_normalize", "", normalize_regimes, ROT_ACC_PEER_EVALS(peers_normalize));
  add("peers_compose_quaternion", "compose_quaternion", rotation_regimes, ROT_ACC_PEER_EVALS(peers_compose_quaternion));
  add("peers_compose_matrix", "compose_matrix", rotation_regimes, ROT_ACC_PEER_EVALS(peers_compose_matrix));
  add("peers_quaternion_to_matrix", "quaternion_to_matrix", rotation_regimes,
      ROT_ACC_PEER_EVALS(peers_quaternion_to_matrix));
  ops.back().stream_algorithm = "unit";  // to_matrix_unit, the bench's call
  add("peers_matrix_to_quaternion", "matrix_to_quaternion", rotation_regimes,
      ROT_ACC_PEER_EVALS(peers_matrix_to_quaternion));
  add("peers_slerp", "slerp", slerp_regimes, ROT_ACC_PEER_EVALS(peers_slerp));
  add("peers_rotate_axis_angle", "rotate_rodrigues", rotation_regimes, ROT_ACC_PEER_EVALS(peers_rotate_axis_angle));
  add("peers_rotate_fast", "rotate_fast", rotation_regimes, ROT_ACC_PEER_EVALS(peers_rotate_fast));
  add("peers_quaternion_to_euler_ZYX", "quaternion_to_euler_ZYX", euler_regimes,
      ROT_ACC_PEER_EVALS(peers_quaternion_to_euler_zyx), true);
  add("peers_matrix_to_euler_XYZ", "matrix_to_euler_XYZ", euler_regimes,
      ROT_ACC_PEER_EVALS(peers_matrix_to_euler_xyz), true);
}

}  // namespace rot_study::accuracy

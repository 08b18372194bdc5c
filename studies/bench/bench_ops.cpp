// The everyday operations of rot, Eigen 3.4 and glm side by side, on the same random inputs
// (issues 7 and 19; studies/bench/README.md). Each implementation is wrapped in an adapter with
// the same static functions, and every benchmark is one generic driver over an adapter. Three
// input patterns, every operation in each:
//   throughput  out[j] = op(in[i]) over a pool of pool_size() independent inputs visited in a
//               random order that changes every pass (PassOrder, bench_pattern.hpp), the
//               outputs going to a ring of 64 that is made observable after every block;
//   latency     a dependent chain through the same pool and orders: the output is the next
//               input (x ← x·b[i]; v ← R[i] v; x ← slerp(x, b[i], t[i])), or for a unary
//               operation the next input is pool[i] + 0·output (an opaque zero, one
//               multiply-add on the chain for every implementation alike);
//   window      one call at a time: each result is made observable (a compiler barrier)
//               before the next call, so no two calls share work (a table the kernel builds
//               on the stack is built again, no two calls are vectorized together), the inputs
//               sliding through the whole pool (≥ kMinWindow = 8192) in a random order per pass
//               so that no branch can be learnt.
// Before anything is timed, validate_op_adapters() checks every result of every adapter on
// every input against rot in long double.
// Names: <op>/<impl>/<scalar>/<mode>, counter ns_per_op (median aggregate).
#include <Eigen/Geometry>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/gtx/rotate_vector.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "lecture/forms.hpp"
#include "rot/convert.hpp"
#include "rot/euler.hpp"
#include "rot/random.hpp"
#include "rot/slerp.hpp"

namespace rot::bench {
namespace {

// ---- the shared inputs, generated once in double and rounded to each scalar --------------
struct Inputs {
  std::vector<Quaternion<double>> qa, qb, qn;  // unit, unit, non-unit (norm in [1/2, 2))
  std::vector<Quaternion<double>> qu;          // qa·qb: near unit (norm 1 ± a few u), as in a chain
  std::vector<Mat3<double>> ma, mb;            // to_matrix(qa), to_matrix(qb)
  std::vector<Vec3<double>> v, axis;           // unit vectors
  std::vector<double> angle, t;                // angle in [−π, π), t in [0, 1)
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs r;
    std::mt19937_64 rng(kSeed);
    const std::size_t n = pool_size();
    for (std::size_t i = 0; i < n; ++i) {
      r.qa.push_back(random_rotation<double>(rng));
      r.qb.push_back(random_rotation<double>(rng));
      const double scale = 0.5 + 1.5 * uniform_01<double>(rng);
      r.qn.push_back(scale * random_rotation<double>(rng));
      r.ma.push_back(to_matrix(r.qa.back()));
      r.mb.push_back(to_matrix(r.qb.back()));
      r.v.push_back(random_unit_vector<double>(rng));
      r.axis.push_back(random_unit_vector<double>(rng));
      r.angle.push_back(pi<double>() * (2.0 * uniform_01<double>(rng) - 1.0));
      r.t.push_back(uniform_01<double>(rng));
    }
    for (std::size_t i = 0; i < n; ++i) r.qu.push_back(compose(r.qa[i], r.qb[i]));
    return r;
  }();
  return in;
}

// ---- adapters ----------------------------------------------------------------------------
template <class T>
long double L(const T& x) {
  return static_cast<long double>(x);
}

// The rotation of intrinsic Euler angles (a, b, c) about the axes `axes`, in long double.
template <class T>
Mat3<long double> euler_matrix(const T& a, const T& b, const T& c, std::array<int, 3> axes) {
  EulerAngles<long double> e;
  e.a = L(a);
  e.b = L(b);
  e.c = L(c);
  e.seq = EulerSequence{{axes[0], axes[1], axes[2]}, true};
  return to_matrix(e);
}

// Makes every component of a chain's output observable (in a register, no memory round
// trip): without it only the component that carries the chain would be computed.
template <class... T>
void keep(const T&... x) {
  (benchmark::DoNotOptimize(x), ...);
}

template <class S>
struct RotImpl {
  static constexpr const char* name = "rot";
  using Q = Quaternion<S>;
  using M = Mat3<S>;
  using V = Vec3<S>;
  using AA = AxisAngle<S>;
  static Q q(const Quaternion<double>& d) { return {S(d.w), S(d.x), S(d.y), S(d.z)}; }
  static M m(const Mat3<double>& d) {
    M r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = S(d.m[i][j]);
    return r;
  }
  static V v(const Vec3<double>& d) { return {S(d.x), S(d.y), S(d.z)}; }
  static AA aa(const Vec3<double>& axis, double angle) { return {v(axis), S(angle)}; }

  static Q qmul(const Q& a, const Q& b) { return compose(a, b); }  // compensated in double
  static Q qmul_plain(const Q& a, const Q& b) { return lecture::hamilton(a, b); }  // the peers' product
  static M mmul(const M& a, const M& b) { return compose(a, b); }
  static V mv(const M& a, const V& x) { return rotate(a, x); }
  static V sandwich(const Q& a, const V& x) { return lecture::rotate_sandwich(a, x); }
  static V fast(const Q& a, const V& x) { return lecture::rotate_fast(a, x); }
  static V qrot(const Q& a, const V& x) { return rotate(a, x); }  // compensated in double
  static V aarot(const AA& a, const V& x) { return rotate(a, x); }
  static M q2m(const Q& a) { return to_matrix_unit(a); }  // unit input, as the peers' (to_matrix divides by |q|²)
  static Q m2q(const M& a) { return to_quaternion(a); }
  static Q slerp(const Q& a, const Q& b, S t) { return rot::slerp(a, b, t); }
  static Q normalize(const Q& a) { return rot::normalize(a); }
  // Intrinsic XYZ: R = Rx(a) Ry(b) Rz(c), as Eigen's eulerAngles(0, 1, 2).
  static EulerAngles<S> euler_m(const M& a) { return to_euler(a, EulerSequence{{0, 1, 2}, true}); }
  // Intrinsic ZYX: R = Rz(a) Ry(b) Rx(c), glm's (pitch, yaw, roll) = (c, b, a).
  static EulerAngles<S> euler_q(const Q& a) { return to_euler(a, EulerSequence{{2, 1, 0}, true}); }

  static S first(const Q& a) { return a.w; }
  static S first(const M& a) { return a.m[0][0]; }
  static S first(const V& a) { return a.x; }
  static S first(const EulerAngles<S>& a) { return a.a; }
  static void nudge(Q& a, S s) { a.w += s; }
  static void nudge(M& a, S s) { a.m[0][0] += s; }
  static void consume(const Q& a) { keep(a.w, a.x, a.y, a.z); }
  static void consume(const M& a) {
    for (int i = 0; i < 3; ++i) keep(a.m[i][0], a.m[i][1], a.m[i][2]);
  }
  static void consume(const EulerAngles<S>& a) { keep(a.a, a.b, a.c); }

  // Back to rot in long double, for the validation (Euler angles: the rotation they give).
  static Quaternion<long double> lq(const Q& a) { return {L(a.w), L(a.x), L(a.y), L(a.z)}; }
  static Mat3<long double> lm(const M& a) {
    Mat3<long double> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = L(a.m[i][j]);
    return r;
  }
  static Vec3<long double> lv(const V& a) { return {L(a.x), L(a.y), L(a.z)}; }
  static Mat3<long double> le_m(const EulerAngles<S>& e) { return euler_matrix(e.a, e.b, e.c, {0, 1, 2}); }
  static Mat3<long double> le_q(const EulerAngles<S>& e) { return euler_matrix(e.a, e.b, e.c, {2, 1, 0}); }
};

template <class S>
struct EigenImpl {
  static constexpr const char* name = "eigen";
  using Q = Eigen::Quaternion<S>;
  using M = Eigen::Matrix<S, 3, 3>;
  using V = Eigen::Matrix<S, 3, 1>;
  using AA = Eigen::AngleAxis<S>;
  static Q q(const Quaternion<double>& d) { return Q(S(d.w), S(d.x), S(d.y), S(d.z)); }
  static M m(const Mat3<double>& d) {
    M r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = S(d.m[i][j]);
    return r;
  }
  static V v(const Vec3<double>& d) { return V(S(d.x), S(d.y), S(d.z)); }
  static AA aa(const Vec3<double>& axis, double angle) { return AA(S(angle), v(axis)); }

  static Q qmul(const Q& a, const Q& b) { return a * b; }
  static Q qmul_plain(const Q& a, const Q& b) { return a * b; }  // the same product: timed again beside rot's plain one
  static M mmul(const M& a, const M& b) { return a * b; }
  static V mv(const M& a, const V& x) { return a * x; }
  static V sandwich(const Q& a, const V& x) {
    return (a * Q(S(0), x.x(), x.y(), x.z()) * a.conjugate()).vec();
  }
  static V fast(const Q& a, const V& x) { return a * x; }  // Eigen's _transformVector: t = 2 u × v form
  static V qrot(const Q& a, const V& x) { return a * x; }  // Eigen's only quaternion rotation
  static V aarot(const AA& a, const V& x) { return a * x; }  // toRotationMatrix() * v
  static M q2m(const Q& a) { return a.toRotationMatrix(); }
  static Q m2q(const M& a) { return Q(a); }
  static Q slerp(const Q& a, const Q& b, S t) { return a.slerp(t, b); }
  static Q normalize(const Q& a) { return a.normalized(); }
  static V euler_m(const M& a) { return a.eulerAngles(0, 1, 2); }
  // Eigen has no quaternion → Euler: an Eigen user goes through the matrix.
  static V euler_q(const Q& a) { return a.toRotationMatrix().eulerAngles(2, 1, 0); }

  static S first(const Q& a) { return a.w(); }
  static S first(const M& a) { return a(0, 0); }
  static S first(const V& a) { return a.x(); }
  static void nudge(Q& a, S s) { a.w() += s; }
  static void nudge(M& a, S s) { a(0, 0) += s; }
  static void consume(const Q& a) { keep(a.w(), a.x(), a.y(), a.z()); }
  static void consume(const M& a) {
    for (int i = 0; i < 3; ++i) keep(a(i, 0), a(i, 1), a(i, 2));
  }
  static void consume(const V& a) { keep(a.x(), a.y(), a.z()); }

  static Quaternion<long double> lq(const Q& a) { return {L(a.w()), L(a.x()), L(a.y()), L(a.z())}; }
  static Mat3<long double> lm(const M& a) {
    Mat3<long double> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = L(a(i, j));
    return r;
  }
  static Vec3<long double> lv(const V& a) { return {L(a.x()), L(a.y()), L(a.z())}; }
  // eulerAngles(0, 1, 2): R = Rx(e0) Ry(e1) Rz(e2); eulerAngles(2, 1, 0): R = Rz(e0) Ry(e1) Rx(e2).
  static Mat3<long double> le_m(const V& e) { return euler_matrix(e.x(), e.y(), e.z(), {0, 1, 2}); }
  static Mat3<long double> le_q(const V& e) { return euler_matrix(e.x(), e.y(), e.z(), {2, 1, 0}); }
};

template <class S>
struct GlmAxisAngle {
  glm::vec<3, S, glm::defaultp> axis;
  S angle;
};

template <class S>
struct GlmImpl {
  static constexpr const char* name = "glm";
  using Q = glm::qua<S, glm::defaultp>;
  using M = glm::mat<3, 3, S, glm::defaultp>;
  using M4 = glm::mat<4, 4, S, glm::defaultp>;
  using V = glm::vec<3, S, glm::defaultp>;
  using AA = GlmAxisAngle<S>;
  static Q q(const Quaternion<double>& d) { return Q(S(d.w), S(d.x), S(d.y), S(d.z)); }
  static M m(const Mat3<double>& d) {
    M r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[j][i] = S(d.m[i][j]);  // glm: column-major, m[col][row]
    return r;
  }
  static V v(const Vec3<double>& d) { return V(S(d.x), S(d.y), S(d.z)); }
  static AA aa(const Vec3<double>& axis, double angle) { return {v(axis), S(angle)}; }

  static Q qmul(const Q& a, const Q& b) { return a * b; }
  static Q qmul_plain(const Q& a, const Q& b) { return a * b; }  // the same product: timed again beside rot's plain one
  static M mmul(const M& a, const M& b) { return a * b; }
  static V mv(const M& a, const V& x) { return a * x; }
  static V sandwich(const Q& a, const V& x) {
    const Q r = a * Q(S(0), x.x, x.y, x.z) * glm::conjugate(a);
    return V(r.x, r.y, r.z);
  }
  static V fast(const Q& a, const V& x) { return a * x; }  // glm: v + 2(w (u × v) + u × (u × v))
  static V qrot(const Q& a, const V& x) { return a * x; }  // glm's only quaternion rotation
  static V aarot(const AA& a, const V& x) { return glm::rotate(x, a.angle, a.axis); }
  static M q2m(const Q& a) { return glm::mat3_cast(a); }
  static Q m2q(const M& a) { return glm::quat_cast(a); }
  static Q slerp(const Q& a, const Q& b, S t) { return glm::slerp(a, b, t); }
  static Q normalize(const Q& a) { return glm::normalize(a); }
  // extractEulerAngleXYZ takes a mat4; the widening copy is part of what a glm user pays.
  static V euler_m(const M& a) {
    V e;
    glm::extractEulerAngleXYZ(M4(a), e.x, e.y, e.z);
    return e;
  }
  static V euler_q(const Q& a) { return glm::eulerAngles(a); }  // (pitch, yaw, roll)

  static S first(const Q& a) { return a.w; }
  static S first(const M& a) { return a[0][0]; }
  static S first(const V& a) { return a.x; }
  static void nudge(Q& a, S s) { a.w += s; }
  static void nudge(M& a, S s) { a[0][0] += s; }
  static void consume(const Q& a) { keep(a.w, a.x, a.y, a.z); }
  static void consume(const M& a) {
    for (int i = 0; i < 3; ++i) keep(a[i][0], a[i][1], a[i][2]);
  }
  static void consume(const V& a) { keep(a.x, a.y, a.z); }

  static Quaternion<long double> lq(const Q& a) { return {L(a.w), L(a.x), L(a.y), L(a.z)}; }
  static Mat3<long double> lm(const M& a) {
    Mat3<long double> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = L(a[j][i]);
    return r;
  }
  static Vec3<long double> lv(const V& a) { return {L(a.x), L(a.y), L(a.z)}; }
  // extractEulerAngleXYZ: R = Rx(e.x) Ry(e.y) Rz(e.z); eulerAngles(q) = (pitch, yaw, roll) of
  // R = Rz(roll) Ry(yaw) Rx(pitch).
  static Mat3<long double> le_m(const V& e) { return euler_matrix(e.x, e.y, e.z, {0, 1, 2}); }
  static Mat3<long double> le_q(const V& e) { return euler_matrix(e.z, e.y, e.x, {2, 1, 0}); }
};

// ---- the pools of one adapter --------------------------------------------------------------
template <class I, class S>
struct Pools {
  std::vector<typename I::Q> qa, qb, qn, qu;
  std::vector<typename I::M> ma, mb;
  std::vector<typename I::V> v;
  std::vector<typename I::AA> aa;
  std::vector<S> t;
  Pools() {
    const Inputs& in = inputs();
    for (std::size_t i = 0; i < pool_size(); ++i) {
      qa.push_back(I::q(in.qa[i]));
      qb.push_back(I::q(in.qb[i]));
      qn.push_back(I::q(in.qn[i]));
      qu.push_back(I::q(in.qu[i]));
      ma.push_back(I::m(in.ma[i]));
      mb.push_back(I::m(in.mb[i]));
      v.push_back(I::v(in.v[i]));
      aa.push_back(I::aa(in.axis[i], in.angle[i]));
      t.push_back(S(in.t[i]));
    }
  }
};

template <class I, class S>
const Pools<I, S>& pools() {
  static const Pools<I, S> p;
  return p;
}

// ---- drivers -------------------------------------------------------------------------------
// The three patterns draw their orders from three seeds: the same orders for every
// implementation of a pattern, different orders across patterns.
inline constexpr std::uint64_t kThroughputSeed = kSeed + 1, kLatencySeed = kSeed + 2, kWindowSeed = kSeed + 3;

template <class F>
void throughput(benchmark::State& state, F op_at) {
  using Out = decltype(op_at(std::size_t{0}));
  const std::size_t n = pool_size();
  std::vector<Out> out(kBlock);
  PassOrder order = pass_order(kThroughputSeed);
  for (auto _ : state) {
    order.next();
    for (std::size_t i = 0; i < n; i += kBlock) {
      for (std::size_t j = 0; j < kBlock; ++j) out[j] = op_at(order(i + j));
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  }
  set_per_op_counters(state, n);
}

// One call at a time: DoNotOptimize(out) is an asm statement that takes the result and
// clobbers memory, so the compiler can neither merge nor vectorize two calls, nor keep between
// calls anything a kernel writes to memory; the processor still overlaps independent calls.
template <class F>
void window(benchmark::State& state, F op_at) {
  const std::size_t n = pool_size();
  PassOrder order = pass_order(kWindowSeed);
  for (auto _ : state) {
    order.next();
    for (std::size_t j = 0; j < n; ++j) {
      auto out = op_at(order(j));
      benchmark::DoNotOptimize(out);
    }
  }
  set_per_op_counters(state, n);
}

// x ← step(x, i) along the pool, restarted from x0 at every iteration.
template <class X, class F>
void chain(benchmark::State& state, const X& x0, F step) {
  const std::size_t n = pool_size();
  PassOrder order = pass_order(kLatencySeed);
  for (auto _ : state) {
    order.next();
    X x = x0;
    for (std::size_t i = 0; i < n; ++i) x = step(x, order(i));
    benchmark::DoNotOptimize(x);
  }
  set_per_op_counters(state, n);
}

// The chain of a unary operation: in = pool[i] + 0·first(previous output).
template <class I, class S, class In, class F>
void unary_chain(benchmark::State& state, const std::vector<In>& pool, F op) {
  const S zero = S(opaque_zero());
  const std::size_t n = pool_size();
  using Out = decltype(op(pool[0]));
  PassOrder order = pass_order(kLatencySeed);
  for (auto _ : state) {
    order.next();
    Out out = op(pool[order(0)]);
    for (std::size_t i = 1; i < n; ++i) {
      In in = pool[order(i)];
      I::nudge(in, S(I::first(out) * zero));
      out = op(in);
      I::consume(out);
    }
    benchmark::DoNotOptimize(out);
  }
  set_per_op_counters(state, n);
}

template <class S>
const char* scalar_name() {
  return std::is_same_v<S, float> ? "float" : "double";
}

template <class F>
void add(const std::string& op, const char* impl, const char* scalar, const char* mode, F f) {
  const std::string name = op + "/" + impl + "/" + scalar + "/" + mode;
  benchmark::RegisterBenchmark(name.c_str(), f);
}

// Registers an operation in the three patterns: op_at(pools, i) is the operation on input i
// (throughput and window), latency(state, pools) its dependent chain.
template <class I, class S, class OpAt, class Latency>
void add_op(const std::string& op, OpAt op_at, Latency latency) {
  const char* sn = scalar_name<S>();
  add(op, I::name, sn, "throughput", [op_at](benchmark::State& s) {
    const auto& p = pools<I, S>();
    throughput(s, [&](std::size_t i) { return op_at(p, i); });
  });
  add(op, I::name, sn, "latency", [latency](benchmark::State& s) { latency(s, pools<I, S>()); });
  add(op, I::name, sn, "window", [op_at](benchmark::State& s) {
    const auto& p = pools<I, S>();
    window(s, [&](std::size_t i) { return op_at(p, i); });
  });
}

// Registers every operation of adapter I in scalar S, every pattern (every adapter has every
// operation; Eigen's quaternion → Euler goes through the matrix).
template <template <class> class Impl, class S>
void register_impl() {
  using I = Impl<S>;
  using P = Pools<I, S>;
  using Q = typename I::Q;
  using M = typename I::M;
  using V = typename I::V;

  add_op<I, S>(
      "quat_mul", [](const P& p, std::size_t i) { return I::qmul(p.qa[i], p.qb[i]); },
      [](benchmark::State& s, const P& p) { chain(s, p.qa[0], [&](const Q& x, std::size_t i) { return I::qmul(x, p.qb[i]); }); });
  add_op<I, S>(
      "quat_mul_plain", [](const P& p, std::size_t i) { return I::qmul_plain(p.qa[i], p.qb[i]); },
      [](benchmark::State& s, const P& p) { chain(s, p.qa[0], [&](const Q& x, std::size_t i) { return I::qmul_plain(x, p.qb[i]); }); });
  add_op<I, S>(
      "mat_mul", [](const P& p, std::size_t i) { return I::mmul(p.ma[i], p.mb[i]); },
      [](benchmark::State& s, const P& p) { chain(s, p.ma[0], [&](const M& x, std::size_t i) { return I::mmul(x, p.mb[i]); }); });
  add_op<I, S>(
      "mat_vec", [](const P& p, std::size_t i) { return I::mv(p.ma[i], p.v[i]); },
      [](benchmark::State& s, const P& p) { chain(s, p.v[0], [&](const V& x, std::size_t i) { return I::mv(p.ma[i], x); }); });
  add_op<I, S>(
      "quat_rotate_sandwich", [](const P& p, std::size_t i) { return I::sandwich(p.qa[i], p.v[i]); },
      [](benchmark::State& s, const P& p) { chain(s, p.v[0], [&](const V& x, std::size_t i) { return I::sandwich(p.qa[i], x); }); });
  add_op<I, S>(
      "quat_rotate_fast", [](const P& p, std::size_t i) { return I::fast(p.qa[i], p.v[i]); },
      [](benchmark::State& s, const P& p) { chain(s, p.v[0], [&](const V& x, std::size_t i) { return I::fast(p.qa[i], x); }); });
  add_op<I, S>(
      "quat_rotate", [](const P& p, std::size_t i) { return I::qrot(p.qa[i], p.v[i]); },
      [](benchmark::State& s, const P& p) { chain(s, p.v[0], [&](const V& x, std::size_t i) { return I::qrot(p.qa[i], x); }); });
  add_op<I, S>(
      "axis_angle_rotate", [](const P& p, std::size_t i) { return I::aarot(p.aa[i], p.v[i]); },
      [](benchmark::State& s, const P& p) { chain(s, p.v[0], [&](const V& x, std::size_t i) { return I::aarot(p.aa[i], x); }); });
  add_op<I, S>(
      "quat_to_mat", [](const P& p, std::size_t i) { return I::q2m(p.qa[i]); },
      [](benchmark::State& s, const P& p) { unary_chain<I, S>(s, p.qa, [](const Q& x) { return I::q2m(x); }); });
  add_op<I, S>(
      "mat_to_quat", [](const P& p, std::size_t i) { return I::m2q(p.ma[i]); },
      [](benchmark::State& s, const P& p) { unary_chain<I, S>(s, p.ma, [](const M& x) { return I::m2q(x); }); });
  add_op<I, S>(
      "slerp", [](const P& p, std::size_t i) { return I::slerp(p.qa[i], p.qb[i], p.t[i]); },
      [](benchmark::State& s, const P& p) {
        chain(s, p.qa[0], [&](const Q& x, std::size_t i) { return I::slerp(x, p.qb[i], p.t[i]); });
      });
  add_op<I, S>(
      "normalize", [](const P& p, std::size_t i) { return I::normalize(p.qn[i]); },
      [](benchmark::State& s, const P& p) { unary_chain<I, S>(s, p.qn, [](const Q& x) { return I::normalize(x); }); });
  // The renormalization of a chain: inputs off unit norm by a few u (rot's near-unit path).
  add_op<I, S>(
      "normalize_near_unit", [](const P& p, std::size_t i) { return I::normalize(p.qu[i]); },
      [](benchmark::State& s, const P& p) { unary_chain<I, S>(s, p.qu, [](const Q& x) { return I::normalize(x); }); });
  add_op<I, S>(
      "euler_from_mat", [](const P& p, std::size_t i) { return I::euler_m(p.ma[i]); },
      [](benchmark::State& s, const P& p) { unary_chain<I, S>(s, p.ma, [](const M& x) { return I::euler_m(x); }); });
  add_op<I, S>(
      "euler_from_quat", [](const P& p, std::size_t i) { return I::euler_q(p.qa[i]); },
      [](benchmark::State& s, const P& p) { unary_chain<I, S>(s, p.qa, [](const Q& x) { return I::euler_q(x); }); });
}

// ---- validation ----------------------------------------------------------------------------
// The reference: rot in long double on the double inputs (the pools are these inputs rounded to
// the scalar). The bound is √ε of the scalar (1.5e-8 in double, 3.5e-4 in float), in absolute
// terms on unit-size quantities: an adapter with another convention (axis order, a transposed
// matrix, the other Euler angle order, the inverse rotation) is off by O(1), while every
// library's error on these inputs is at most ~10^3 u (Euler angles near gimbal lock: the
// asin of glm's quaternion → Euler loses ~u / cos b, and among 2^15 random rotations
// cos b > 10^-3), far below √ε. Quaternions that stand for a rotation (conversions, slerp,
// normalize) compare up to sign; Euler angles compare by the rotation they give (the
// libraries' angle ranges differ).
struct Reference {
  std::vector<Quaternion<long double>> qmul, m2q, slerp, normalize, normalize_near_unit;
  std::vector<Mat3<long double>> mmul, q2m, euler_m, euler_q;
  std::vector<Vec3<long double>> mv, qrot, aarot;
};

template <class T>
Quaternion<long double> ld(const Quaternion<T>& q) {
  return {L(q.w), L(q.x), L(q.y), L(q.z)};
}
template <class T>
Vec3<long double> ld(const Vec3<T>& v) {
  return {L(v.x), L(v.y), L(v.z)};
}
template <class T>
Mat3<long double> ld(const Mat3<T>& a) {
  Mat3<long double> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = L(a.m[i][j]);
  return r;
}

const Reference& reference() {
  static const Reference r = [] {
    Reference x;
    const Inputs& in = inputs();
    for (std::size_t i = 0; i < pool_size(); ++i) {
      const auto qa = ld(in.qa[i]), qb = ld(in.qb[i]), qn = ld(in.qn[i]), qu = ld(in.qu[i]);
      const auto ma = ld(in.ma[i]), mb = ld(in.mb[i]);
      const auto v = ld(in.v[i]);
      x.qmul.push_back(compose(qa, qb));
      x.mmul.push_back(compose(ma, mb));
      x.mv.push_back(rotate(ma, v));
      x.qrot.push_back(rotate(qa, v));
      x.aarot.push_back(rotate(AxisAngle<long double>{ld(in.axis[i]), L(in.angle[i])}, v));
      x.q2m.push_back(to_matrix(qa));
      x.m2q.push_back(to_quaternion(ma));
      x.slerp.push_back(rot::slerp(qa, qb, L(in.t[i])));
      x.normalize.push_back(normalize(qn));
      x.normalize_near_unit.push_back(normalize(qu));
      x.euler_m.push_back(ma);
      x.euler_q.push_back(to_matrix(qa));
    }
    return x;
  }();
  return r;
}

long double distance(const Vec3<long double>& a, const Vec3<long double>& b) {
  return std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}
long double distance(const Mat3<long double>& a, const Mat3<long double>& b) {
  long double d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::fabs(a.m[i][j] - b.m[i][j]));
  return d;
}
long double distance(const Quaternion<long double>& a, const Quaternion<long double>& b) {
  return std::max({std::fabs(a.w - b.w), std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}
long double distance_up_to_sign(const Quaternion<long double>& a, const Quaternion<long double>& b) {
  const Quaternion<long double> nb{-b.w, -b.x, -b.y, -b.z};
  return std::min(distance(a, b), distance(a, nb));
}

// Checks one operation of one adapter on every input: the number of failing operations (0 or 1),
// with the worst input printed.
template <class F>
int check(const std::string& what, long double bound, F error_at) {
  long double worst = 0;
  std::size_t where = 0;
  for (std::size_t i = 0; i < pool_size(); ++i) {
    const long double e = error_at(i);
    if (!(e <= worst)) {  // NaN counts as the worst
      worst = e;
      where = i;
      if (std::isnan(e)) break;
    }
  }
  if (worst <= bound) return 0;
  std::fprintf(stderr, "rot_bench: validation: %s differs from the reference by %Lg at input %zu (bound %Lg)\n", what.c_str(), worst,
               where, bound);
  return 1;
}

template <template <class> class Impl, class S>
int validate_impl() {
  using I = Impl<S>;
  const auto& p = pools<I, S>();
  const Reference& r = reference();
  const long double bound = std::sqrt(static_cast<long double>(std::numeric_limits<S>::epsilon()));
  const std::string tag = std::string("/") + I::name + "/" + scalar_name<S>();
  int bad = 0;
  bad += check("quat_mul" + tag, bound, [&](std::size_t i) { return distance(I::lq(I::qmul(p.qa[i], p.qb[i])), r.qmul[i]); });
  bad += check("quat_mul_plain" + tag, bound, [&](std::size_t i) { return distance(I::lq(I::qmul_plain(p.qa[i], p.qb[i])), r.qmul[i]); });
  bad += check("mat_mul" + tag, bound, [&](std::size_t i) { return distance(I::lm(I::mmul(p.ma[i], p.mb[i])), r.mmul[i]); });
  bad += check("mat_vec" + tag, bound, [&](std::size_t i) { return distance(I::lv(I::mv(p.ma[i], p.v[i])), r.mv[i]); });
  bad += check("quat_rotate_sandwich" + tag, bound,
               [&](std::size_t i) { return distance(I::lv(I::sandwich(p.qa[i], p.v[i])), r.qrot[i]); });
  bad += check("quat_rotate_fast" + tag, bound, [&](std::size_t i) { return distance(I::lv(I::fast(p.qa[i], p.v[i])), r.qrot[i]); });
  bad += check("quat_rotate" + tag, bound, [&](std::size_t i) { return distance(I::lv(I::qrot(p.qa[i], p.v[i])), r.qrot[i]); });
  bad += check("axis_angle_rotate" + tag, bound,
               [&](std::size_t i) { return distance(I::lv(I::aarot(p.aa[i], p.v[i])), r.aarot[i]); });
  bad += check("quat_to_mat" + tag, bound, [&](std::size_t i) { return distance(I::lm(I::q2m(p.qa[i])), r.q2m[i]); });
  bad += check("mat_to_quat" + tag, bound, [&](std::size_t i) { return distance_up_to_sign(I::lq(I::m2q(p.ma[i])), r.m2q[i]); });
  bad += check("slerp" + tag, bound,
               [&](std::size_t i) { return distance_up_to_sign(I::lq(I::slerp(p.qa[i], p.qb[i], p.t[i])), r.slerp[i]); });
  bad += check("normalize" + tag, bound, [&](std::size_t i) { return distance_up_to_sign(I::lq(I::normalize(p.qn[i])), r.normalize[i]); });
  bad += check("normalize_near_unit" + tag, bound,
               [&](std::size_t i) { return distance_up_to_sign(I::lq(I::normalize(p.qu[i])), r.normalize_near_unit[i]); });
  bad += check("euler_from_mat" + tag, bound, [&](std::size_t i) { return distance(I::le_m(I::euler_m(p.ma[i])), r.euler_m[i]); });
  bad += check("euler_from_quat" + tag, bound, [&](std::size_t i) { return distance(I::le_q(I::euler_q(p.qa[i])), r.euler_q[i]); });
  return bad;
}

}  // namespace

int validate_op_adapters() {
  return validate_impl<RotImpl, double>() + validate_impl<EigenImpl, double>() + validate_impl<GlmImpl, double>() +
         validate_impl<RotImpl, float>() + validate_impl<EigenImpl, float>() + validate_impl<GlmImpl, float>();
}

// The order of registration does not matter for the comparison: main() runs with random
// interleaving of the repetitions, so drifting load on a shared machine spreads over all
// implementations alike.
void register_op_benchmarks() {
  register_impl<RotImpl, double>();
  register_impl<EigenImpl, double>();
  register_impl<GlmImpl, double>();
  register_impl<RotImpl, float>();
  register_impl<EigenImpl, float>();
  register_impl<GlmImpl, float>();
}

}  // namespace rot::bench

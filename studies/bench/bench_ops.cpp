// The everyday operations of rot, Eigen 3.4 and glm side by side, on the same random inputs
// (issue 7; studies/bench/README.md). Each implementation is wrapped in an adapter with the
// same static functions, and every benchmark is one generic driver over an adapter:
//   throughput  out[j] = op(in[i]) over a pool of 2^14 independent inputs, the outputs going
//               to a ring of 64 that is made observable after every block;
//   latency     a dependent chain through the same pool: the output is the next input
//               (x ← x·b[i]; v ← R[i] v; x ← slerp(x, b[i], t[i])), or for a unary
//               operation the next input is pool[i] + 0·output (an opaque zero, one
//               multiply-add on the chain for every implementation alike).
// Names: <op>/<impl>/<scalar>/<mode>, counter ns_per_op (see /work/helpers/API.md).
#include <Eigen/Geometry>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/gtx/rotate_vector.hpp>

#include <random>
#include <string>
#include <vector>

#include "bench_common.hpp"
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
    for (std::size_t i = 0; i < kPool; ++i) {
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
    for (std::size_t i = 0; i < kPool; ++i) r.qu.push_back(compose(r.qa[i], r.qb[i]));
    return r;
  }();
  return in;
}

// ---- adapters ----------------------------------------------------------------------------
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

  static Q qmul(const Q& a, const Q& b) { return compose(a, b); }
  static M mmul(const M& a, const M& b) { return compose(a, b); }
  static V mv(const M& a, const V& x) { return rotate(a, x); }
  static V sandwich(const Q& a, const V& x) { return rotate_sandwich(a, x); }
  static V fast(const Q& a, const V& x) { return rotate_fast(a, x); }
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
  static M mmul(const M& a, const M& b) { return a * b; }
  static V mv(const M& a, const V& x) { return a * x; }
  static V sandwich(const Q& a, const V& x) {
    return (a * Q(S(0), x.x(), x.y(), x.z()) * a.conjugate()).vec();
  }
  static V fast(const Q& a, const V& x) { return a * x; }  // Eigen's _transformVector: t = 2 u × v form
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
  static M mmul(const M& a, const M& b) { return a * b; }
  static V mv(const M& a, const V& x) { return a * x; }
  static V sandwich(const Q& a, const V& x) {
    const Q r = a * Q(S(0), x.x, x.y, x.z) * glm::conjugate(a);
    return V(r.x, r.y, r.z);
  }
  static V fast(const Q& a, const V& x) { return a * x; }  // glm: v + 2(w (u × v) + u × (u × v))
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
    for (std::size_t i = 0; i < kPool; ++i) {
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
template <class F>
void throughput(benchmark::State& state, F op_at) {
  using Out = decltype(op_at(std::size_t{0}));
  std::vector<Out> out(kBlock);
  PassOrder order;
  for (auto _ : state) {
    order.next();
    for (std::size_t i = 0; i < kPool; i += kBlock) {
      for (std::size_t j = 0; j < kBlock; ++j) out[j] = op_at(order(i + j));
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  }
  set_per_op_counters(state, kPool);
}

// x ← step(x, i) along the pool, restarted from x0 at every iteration.
template <class X, class F>
void chain(benchmark::State& state, const X& x0, F step) {
  PassOrder order;
  for (auto _ : state) {
    order.next();
    X x = x0;
    for (std::size_t i = 0; i < kPool; ++i) x = step(x, order(i));
    benchmark::DoNotOptimize(x);
  }
  set_per_op_counters(state, kPool);
}

// The chain of a unary operation: in = pool[i] + 0·first(previous output).
template <class I, class S, class In, class F>
void unary_chain(benchmark::State& state, const std::vector<In>& pool, F op) {
  const S zero = S(opaque_zero());
  using Out = decltype(op(pool[0]));
  PassOrder order;
  for (auto _ : state) {
    order.next();
    Out out = op(pool[order(0)]);
    for (std::size_t i = 1; i < kPool; ++i) {
      In in = pool[order(i)];
      I::nudge(in, S(I::first(out) * zero));
      out = op(in);
      I::consume(out);
    }
    benchmark::DoNotOptimize(out);
  }
  set_per_op_counters(state, kPool);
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

// Registers every operation of adapter I in scalar S, both modes (every adapter has every
// operation; Eigen's quaternion → Euler goes through the matrix).
template <template <class> class Impl, class S>
void register_impl() {
  using I = Impl<S>;
  const char* sn = scalar_name<S>();
  const char* in = I::name;
  auto P = [] () -> const Pools<I, S>& { return pools<I, S>(); };
  using Q = typename I::Q;
  using M = typename I::M;
  using V = typename I::V;

  add("quat_mul", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::qmul(p.qa[i], p.qb[i]); });
  });
  add("quat_mul", in, sn, "latency", [P](benchmark::State& s) {
    const auto& p = P();
    chain(s, p.qa[0], [&](const Q& x, std::size_t i) { return I::qmul(x, p.qb[i]); });
  });
  add("mat_mul", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::mmul(p.ma[i], p.mb[i]); });
  });
  add("mat_mul", in, sn, "latency", [P](benchmark::State& s) {
    const auto& p = P();
    chain(s, p.ma[0], [&](const M& x, std::size_t i) { return I::mmul(x, p.mb[i]); });
  });
  add("mat_vec", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::mv(p.ma[i], p.v[i]); });
  });
  add("mat_vec", in, sn, "latency", [P](benchmark::State& s) {
    const auto& p = P();
    chain(s, p.v[0], [&](const V& x, std::size_t i) { return I::mv(p.ma[i], x); });
  });
  add("quat_rotate_sandwich", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::sandwich(p.qa[i], p.v[i]); });
  });
  add("quat_rotate_sandwich", in, sn, "latency", [P](benchmark::State& s) {
    const auto& p = P();
    chain(s, p.v[0], [&](const V& x, std::size_t i) { return I::sandwich(p.qa[i], x); });
  });
  add("quat_rotate_fast", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::fast(p.qa[i], p.v[i]); });
  });
  add("quat_rotate_fast", in, sn, "latency", [P](benchmark::State& s) {
    const auto& p = P();
    chain(s, p.v[0], [&](const V& x, std::size_t i) { return I::fast(p.qa[i], x); });
  });
  add("axis_angle_rotate", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::aarot(p.aa[i], p.v[i]); });
  });
  add("axis_angle_rotate", in, sn, "latency", [P](benchmark::State& s) {
    const auto& p = P();
    chain(s, p.v[0], [&](const V& x, std::size_t i) { return I::aarot(p.aa[i], x); });
  });
  add("quat_to_mat", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::q2m(p.qa[i]); });
  });
  add("quat_to_mat", in, sn, "latency", [P](benchmark::State& s) {
    unary_chain<I, S>(s, P().qa, [](const Q& x) { return I::q2m(x); });
  });
  add("mat_to_quat", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::m2q(p.ma[i]); });
  });
  add("mat_to_quat", in, sn, "latency", [P](benchmark::State& s) {
    unary_chain<I, S>(s, P().ma, [](const M& x) { return I::m2q(x); });
  });
  add("slerp", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::slerp(p.qa[i], p.qb[i], p.t[i]); });
  });
  add("slerp", in, sn, "latency", [P](benchmark::State& s) {
    const auto& p = P();
    chain(s, p.qa[0], [&](const Q& x, std::size_t i) { return I::slerp(x, p.qb[i], p.t[i]); });
  });
  add("normalize", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::normalize(p.qn[i]); });
  });
  add("normalize", in, sn, "latency", [P](benchmark::State& s) {
    unary_chain<I, S>(s, P().qn, [](const Q& x) { return I::normalize(x); });
  });
  // The renormalization of a chain: inputs off unit norm by a few u (rot's near-unit path).
  add("normalize_near_unit", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::normalize(p.qu[i]); });
  });
  add("normalize_near_unit", in, sn, "latency", [P](benchmark::State& s) {
    unary_chain<I, S>(s, P().qu, [](const Q& x) { return I::normalize(x); });
  });
  add("euler_from_mat", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::euler_m(p.ma[i]); });
  });
  add("euler_from_mat", in, sn, "latency", [P](benchmark::State& s) {
    unary_chain<I, S>(s, P().ma, [](const M& x) { return I::euler_m(x); });
  });
  add("euler_from_quat", in, sn, "throughput", [P](benchmark::State& s) {
    const auto& p = P();
    throughput(s, [&](std::size_t i) { return I::euler_q(p.qa[i]); });
  });
  add("euler_from_quat", in, sn, "latency", [P](benchmark::State& s) {
    unary_chain<I, S>(s, P().qa, [](const Q& x) { return I::euler_q(x); });
  });
}

}  // namespace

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

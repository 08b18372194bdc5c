// The cost of one composition step of a reference chain (issue 7): R ← R·S with S a double
// rotation (unit quaternion or its matrix), in each high-precision type the studies use,
// next to the double chain under test. Names <op>/<type>/<bits>/latency with op
// ref_quat_step or ref_mat_step (see /work/helpers/API.md). `study` is the drift study's
// own reference (studies/drift/reference.hpp); `mpfr_c` is the straightforward C-interface
// chain (16 mul + 12 add per quaternion step, each a separate call), kept here as the
// baseline the study's reference is measured against.
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>

#include <random>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "drift/reference.hpp"
#include "rot/convert.hpp"
#include "rot/random.hpp"

namespace rot::bench {
namespace {

namespace mp = boost::multiprecision;
namespace drift = rot::studies::drift;

// Shorter than the operation pools: a chain of multiprecision steps has no branches on
// the data worth learning, and a long pool would only lengthen each iteration.
constexpr std::size_t kRefPool = 4096;
constexpr mpfr_prec_t kBits = 256;

struct RefInputs {
  std::vector<Quaternion<double>> q;
  std::vector<Mat3<double>> m;
};

const RefInputs& ref_inputs() {
  static const RefInputs in = [] {
    RefInputs r;
    std::mt19937_64 rng(kSeed + 1);
    for (std::size_t i = 0; i < kRefPool; ++i) {
      r.q.push_back(random_rotation<double>(rng));
      r.m.push_back(to_matrix(r.q.back()));
    }
    return r;
  }();
  return in;
}

// The baseline: every product and sum a separate MPFR call, one temporary.
class BaselineQuaternionChain {
 public:
  explicit BaselineQuaternionChain(mpfr_prec_t prec) : q_(prec), next_(prec), in_(53), tmp_(prec) {}
  void start(const Quaternion<double>& s) {
    mpfr_set_d(q_[0], s.w, MPFR_RNDN);
    mpfr_set_d(q_[1], s.x, MPFR_RNDN);
    mpfr_set_d(q_[2], s.y, MPFR_RNDN);
    mpfr_set_d(q_[3], s.z, MPFR_RNDN);
  }
  void step(const Quaternion<double>& s) {
    mpfr_set_d(in_[0], s.w, MPFR_RNDN);
    mpfr_set_d(in_[1], s.x, MPFR_RNDN);
    mpfr_set_d(in_[2], s.y, MPFR_RNDN);
    mpfr_set_d(in_[3], s.z, MPFR_RNDN);
    const mpfr_srcptr pw = q_[0], px = q_[1], py = q_[2], pz = q_[3];
    const mpfr_srcptr sw = in_[0], sx = in_[1], sy = in_[2], sz = in_[3];
    constexpr mpfr_rnd_t r = MPFR_RNDN;
    mpfr_ptr w = next_[0], x = next_[1], y = next_[2], z = next_[3];
    mpfr_ptr t = tmp_[0];
    mpfr_mul(w, pw, sw, r);
    mpfr_mul(t, px, sx, r); mpfr_sub(w, w, t, r);
    mpfr_mul(t, py, sy, r); mpfr_sub(w, w, t, r);
    mpfr_mul(t, pz, sz, r); mpfr_sub(w, w, t, r);
    mpfr_mul(x, pw, sx, r);
    mpfr_mul(t, px, sw, r); mpfr_add(x, x, t, r);
    mpfr_mul(t, py, sz, r); mpfr_add(x, x, t, r);
    mpfr_mul(t, pz, sy, r); mpfr_sub(x, x, t, r);
    mpfr_mul(y, pw, sy, r);
    mpfr_mul(t, px, sz, r); mpfr_sub(y, y, t, r);
    mpfr_mul(t, py, sw, r); mpfr_add(y, y, t, r);
    mpfr_mul(t, pz, sx, r); mpfr_add(y, y, t, r);
    mpfr_mul(z, pw, sz, r);
    mpfr_mul(t, px, sy, r); mpfr_add(z, z, t, r);
    mpfr_mul(t, py, sx, r); mpfr_sub(z, z, t, r);
    mpfr_mul(t, pz, sw, r); mpfr_add(z, z, t, r);
    q_.swap(next_);
  }

 private:
  drift::MpfrArray<4> q_, next_, in_;
  drift::MpfrArray<1> tmp_;
};

class BaselineMatrixChain {
 public:
  explicit BaselineMatrixChain(mpfr_prec_t prec) : m_(prec), next_(prec), in_(53), tmp_(prec) {}
  void start(const Mat3<double>& s) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mpfr_set_d(m_[3 * i + j], s.m[i][j], MPFR_RNDN);
  }
  void step(const Mat3<double>& s) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mpfr_set_d(in_[3 * i + j], s.m[i][j], MPFR_RNDN);
    constexpr mpfr_rnd_t r = MPFR_RNDN;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        mpfr_ptr e = next_[3 * i + j];
        mpfr_ptr t = tmp_[0];
        mpfr_mul(e, m_[3 * i + 0], in_[0 + j], r);
        mpfr_mul(t, m_[3 * i + 1], in_[3 + j], r);
        mpfr_add(e, e, t, r);
        mpfr_mul(t, m_[3 * i + 2], in_[6 + j], r);
        mpfr_add(e, e, t, r);
      }
    }
    m_.swap(next_);
  }

 private:
  drift::MpfrArray<9> m_, next_, in_;
  drift::MpfrArray<1> tmp_;
};

// A chain of plain values of type T through rot::compose (double, long double, float128,
// cpp_bin_float, Boost mpfr_float): the study's GenericChain with T = double being the chain
// under test itself.
template <class T>
struct ValueQuaternionChain {
  Quaternion<T> q;
  void start(const Quaternion<double>& s) { q = promote(s); }
  void step(const Quaternion<double>& s) { q = compose(q, promote(s)); }
  static Quaternion<T> promote(const Quaternion<double>& s) { return {T(s.w), T(s.x), T(s.y), T(s.z)}; }
};

template <class T>
struct ValueMatrixChain {
  Mat3<T> m;
  void start(const Mat3<double>& s) { m = promote(s); }
  void step(const Mat3<double>& s) { m = compose(m, promote(s)); }
  static Mat3<T> promote(const Mat3<double>& s) {
    Mat3<T> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = T(s.m[i][j]);
    return r;
  }
};

template <class Chain, class In, class Make>
void run_chain(benchmark::State& state, const std::vector<In>& pool, Make make) {
  Chain chain = make();
  for (auto _ : state) {
    chain.start(pool[0]);
    for (std::size_t i = 1; i < pool.size(); ++i) chain.step(pool[i]);
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(chain);
  set_per_op_counters(state, pool.size() - 1);
}

template <class QChain, class MChain, class Make>
void add_pair(const std::string& type, int bits, Make make) {
  const std::string tail = "/" + type + "/" + std::to_string(bits) + "/latency";
  benchmark::RegisterBenchmark(("ref_quat_step" + tail).c_str(), [make](benchmark::State& s) {
    run_chain<QChain>(s, ref_inputs().q, [&] { return make.template operator()<QChain>(); });
  });
  benchmark::RegisterBenchmark(("ref_mat_step" + tail).c_str(), [make](benchmark::State& s) {
    run_chain<MChain>(s, ref_inputs().m, [&] { return make.template operator()<MChain>(); });
  });
}

template <class T>
void add_value_type(const std::string& type) {
  add_pair<ValueQuaternionChain<T>, ValueMatrixChain<T>>(
      type, std::numeric_limits<T>::digits, []<class C>() { return C{}; });
}

}  // namespace

void register_reference_benchmarks() {
  add_value_type<double>("double");
  add_value_type<long double>("long_double");
  add_value_type<mp::float128>("float128");
  add_value_type<mp::cpp_bin_float_50>("cpp_bin_float_50");
  add_value_type<mp::cpp_bin_float_100>("cpp_bin_float_100");
  // Boost's mpfr_float at 77 decimal digits (≥ 256 bits, the tests' MPFR type), with the
  // default (heap) allocation and with the stack allocation.
  add_value_type<mp::number<mp::mpfr_float_backend<77>, mp::et_off>>("mpfr_float");
  add_value_type<mp::number<mp::mpfr_float_backend<77, mp::allocate_stack>, mp::et_off>>(
      "mpfr_float_static");
  add_pair<BaselineQuaternionChain, BaselineMatrixChain>(
      "mpfr_c", static_cast<int>(kBits), []<class C>() { return C(kBits); });
  add_pair<drift::MpfrQuaternionChain<double>, drift::MpfrMatrixChain<double>>(
      "study", static_cast<int>(kBits), []<class C>() { return C(kBits); });
}

}  // namespace rot::bench

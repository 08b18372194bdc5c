// The accuracy study's Euler-angle operations, for the 12 intrinsic sequences: quaternion →
// Euler and matrix → Euler (the library's direct method against the textbook asin/acos
// formulas, naive.hpp), and Euler → quaternion, Euler → matrix. For Euler outputs two errors
// are measured: the forward angle error (the largest of the three angle errors, circular),
// which is unbounded at gimbal lock where the angles are not determined, and the backward
// error — the geodesic distance between the input rotation and the rotation rebuilt in MPFR
// from the returned angles — which is the 4u goal's metric.
#include <exception>
#include <string>

#include "accuracy/naive.hpp"
#include "accuracy/ops.hpp"

namespace rot_study::accuracy {

namespace {

template <class S>
Errors quaternion_to_euler(std::mt19937_64& rng, const rot::EulerSequence& seq, Kind kind,
                           long double d) {
  const rot::Quaternion<S> q = euler_input<S>(rng, seq, kind, d);
  const rot::Quaternion<Mp> qp = promote(q);
  const rot::EulerAngles<Mp> ref = rot::to_euler(qp, seq);
  Errors out;
  out.e[0] = guarded([&] { return euler_error(rot::to_euler(q, seq), ref, qp); });
  out.e[1] = guarded([&] { return euler_error(naive::to_euler_asin(rot::to_matrix(q), seq), ref, qp); });
  out.e[2] = guarded([&] { return euler_error(down<S>(ref), ref, qp); });
  return out;
}

// Matrix input: to_matrix of the quaternion input, rounded in S; orthogonal only to ~u, so
// "the input rotation" is the one the exact (MPFR) conversion assigns to it: the rotation
// rebuilt from the reference angles.
template <class S>
Errors matrix_to_euler(std::mt19937_64& rng, const rot::EulerSequence& seq, Kind kind,
                       long double d) {
  const rot::Mat3<S> m = rot::to_matrix(euler_input<S>(rng, seq, kind, d));
  const rot::EulerAngles<Mp> ref = rot::to_euler(promote(m), seq);
  const rot::Quaternion<Mp> input = rot::to_quaternion(ref);
  Errors out;
  out.e[0] = guarded([&] { return euler_error(rot::to_euler(m, seq), ref, input); });
  out.e[1] = guarded([&] { return euler_error(naive::to_euler_asin(m, seq), ref, input); });
  out.e[2] = guarded([&] { return euler_error(down<S>(ref), ref, input); });
  return out;
}

template <class S>
Errors euler_to_quaternion(std::mt19937_64& rng, const rot::EulerSequence& seq, Kind kind,
                           long double d) {
  const rot::EulerAngles<S> e = euler_near<S>(rng, seq, kind, d);
  const rot::Quaternion<Mp> ref = rot::to_quaternion(promote(e));
  Errors out;
  out.e[0] = guarded([&]() -> SampleError {
    const rot::Quaternion<S> q = rot::to_quaternion(e);
    if (!finite(q)) return {0, 0, true, false};
    return {geodesic(promote(q), ref), 0};
  });
  out.e[1] = SampleError{geodesic(promote(down<S>(ref)), ref), 0};
  return out;
}

template <class S>
Errors euler_to_matrix(std::mt19937_64& rng, const rot::EulerSequence& seq, Kind kind,
                       long double d) {
  const rot::EulerAngles<S> e = euler_near<S>(rng, seq, kind, d);
  const rot::Mat3<Mp> ref = rot::to_matrix(promote(e));
  Errors out;
  out.e[0] = guarded([&]() -> SampleError {
    const rot::Mat3<S> m = rot::to_matrix(e);
    if (!finite(m)) return {0, 0, true, false};
    return {geodesic(promote(m), ref), 0};
  });
  out.e[1] = SampleError{geodesic(promote(down<S>(ref)), ref), 0};
  return out;
}


using SeqFn = Errors (*)(std::mt19937_64&, const rot::EulerSequence&, Kind, long double);

std::array<EvalFn, 3> bind(const rot::EulerSequence& seq, SeqFn f, SeqFn g, SeqFn h) {
  return {EvalFn([seq, f](std::mt19937_64& r, Kind k, long double d) { return f(r, seq, k, d); }),
          EvalFn([seq, g](std::mt19937_64& r, Kind k, long double d) { return g(r, seq, k, d); }),
          EvalFn([seq, h](std::mt19937_64& r, Kind k, long double d) { return h(r, seq, k, d); })};
}

}  // namespace

void add_euler_ops(std::vector<OpDesc>& ops, const std::vector<std::string>& sweep_sequences) {
  using R = Regime::Range;
  const std::vector<Regime> regimes{{"uniform", Kind::uniform, R::none},
                                    {"gimbal", Kind::gimbal, R::gimbal}};
  const auto all = rot::all_euler_sequences();
  for (std::size_t n = 0; n < 12; ++n) {  // the 12 intrinsic sequences
    const rot::EulerSequence seq = all[n];
    const std::string name = rot::to_string(seq);
    bool swept = false;
    for (const auto& s : sweep_sequences) swept = swept || s == name;
    const std::vector<Kind> sweeps = swept ? std::vector<Kind>{Kind::gimbal} : std::vector<Kind>{};
    auto add = [&](std::string op, std::vector<std::string> algs, bool euler_out, std::array<EvalFn, 3> eval) {
      OpDesc d;
      d.operation = std::move(op);
      d.algorithms = std::move(algs);
      d.regimes = regimes;
      d.sweeps = sweeps;
      d.has_angle = euler_out;
      d.euler = euler_out;
      d.eval = std::move(eval);
      ops.push_back(std::move(d));
    };
    add("quaternion_to_euler_" + name, {"rot", "naive-asin", "correctly-rounded"}, true,
        bind(seq, quaternion_to_euler<float>, quaternion_to_euler<double>, quaternion_to_euler<long double>));
    add("matrix_to_euler_" + name, {"rot", "naive-asin", "correctly-rounded"}, true,
        bind(seq, matrix_to_euler<float>, matrix_to_euler<double>, matrix_to_euler<long double>));
    add("euler_to_quaternion_" + name, {"rot", "correctly-rounded"}, false,
        bind(seq, euler_to_quaternion<float>, euler_to_quaternion<double>, euler_to_quaternion<long double>));
    add("euler_to_matrix_" + name, {"rot", "correctly-rounded"}, false,
        bind(seq, euler_to_matrix<float>, euler_to_matrix<double>, euler_to_matrix<long double>));
  }
}

}  // namespace rot_study::accuracy

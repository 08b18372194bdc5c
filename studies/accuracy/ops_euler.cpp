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

template <class S>
SampleError euler_error(const rot::EulerAngles<S>& e, const rot::EulerAngles<Mp>& ref,
                        const rot::Quaternion<Mp>& input) {
  if (!finite(e.a) || !finite(e.b) || !finite(e.c)) {
    SampleError r;
    r.nan = true;
    return r;
  }
  const rot::EulerAngles<Mp> p = promote(e);
  double angle = angle_error(p.a, ref.a);
  const double eb = angle_error(p.b, ref.b), ec = angle_error(p.c, ref.c);
  if (eb > angle) angle = eb;
  if (ec > angle) angle = ec;
  return {geodesic(rot::to_quaternion(p), input), angle};
}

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

// The drift study's engine: generate → run (reference, self-check, chains) → measure → write.
// See drift.hpp and README.md.
#include "drift/drift.hpp"

#include <boost/multiprecision/mpfr.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <chrono>
#include <ctime>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <tuple>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "common/checkpoints.hpp"
#include "common/fit.hpp"
#include "common/interrupt.hpp"
#include "common/parallel.hpp"
#include "common/progress.hpp"
#include "common/study_io.hpp"
#include "drift/checkpoint.hpp"
#include "drift/policy.hpp"
#include "drift/reference.hpp"
#include "drift/steps.hpp"
#include "lecture/forms.hpp"
#include "rot/distance.hpp"
#include "rot/orthonormalize.hpp"

namespace rot::studies::drift {

namespace {

using json = nlohmann::ordered_json;
namespace mp = boost::multiprecision;

// The reference precision and the self-check's higher precision (bits).
constexpr mpfr_prec_t kReferenceBits = 256;
constexpr mpfr_prec_t kCheckBits = 320;
// The self-check runs the 320-bit chain over the checkpoints up to this step (all of them
// when N is smaller): the "subset of checkpoints" of issue 5.
constexpr std::int64_t kCheckSteps = 100000;
// Metrics are computed from the stored states in ≥ 333 bits (100 decimal digits), which
// holds the 320-bit states exactly.
using Mp = mp::number<mp::mpfr_float_backend<100>, mp::et_off>;
// The fits use checkpoints from this step on (before it the error is a few roundings).
constexpr std::int64_t kFitMinStep = 10;
// How often (in steps) the chains poll for Ctrl-C and report progress.
constexpr std::int64_t kPollEvery = 4096;

const std::vector<std::string>& metrics_for(Representation r) {
  static const std::vector<std::string> matrix{"angle_rad", "angle_u", "ortho_defect", "det_defect", "vector_error"};
  static const std::vector<std::string> quaternion{"angle_rad", "angle_u", "norm_defect", "vector_error"};
  return r == Representation::matrix ? matrix : quaternion;
}

// The unit roundoff u = ε/2 = 2^-p of each scalar (p its significand digits).
double unit_roundoff(ScalarKind s) {
  switch (s) {
    case ScalarKind::float32: return std::ldexp(1.0, -std::numeric_limits<float>::digits);
    case ScalarKind::float64: return std::ldexp(1.0, -std::numeric_limits<double>::digits);
    case ScalarKind::long_double: return std::ldexp(1.0, -std::numeric_limits<long double>::digits);
  }
  return 0;
}

struct Family {
  ScalarKind scalar;
  Representation rep;
  std::uint64_t seed;
  std::size_t index;
};

std::vector<Family> families_of(const Config& c) {
  std::vector<Family> out;
  for (ScalarKind s : c.scalars)
    for (Representation r : c.representations)
      for (int k = 0; k < c.seeds; ++k) out.push_back({s, r, c.seed + static_cast<std::uint64_t>(k), out.size()});
  return out;
}

bool in_shard(const Config& c, std::size_t family_index) {
  return family_index % static_cast<std::size_t>(c.shard_count) == static_cast<std::size_t>(c.shard_index - 1);
}

struct FamilyResult {
  bool done = false;
  std::vector<std::string> lines;  // CSV rows of this family, in output order
  json info;                       // deterministic: reference defect, self-check
  double check_discrepancy = 0;
  double reference_ns = 0, check_ns = 0;
  std::map<std::string, double> chain_ns;  // per policy
};

Mp to_mp(mpfr_srcptr v) {
  Mp r;
  mpfr_set(r.backend().data(), v, MPFR_RNDN);  // exact: Mp holds ≥ 320 bits
  return r;
}


template <class In>
Quaternion<Mp> snapshot(const MpfrQuaternionChain<In>& c) {
  return {to_mp(c.component(0)), to_mp(c.component(1)), to_mp(c.component(2)), to_mp(c.component(3))};
}

template <class In>
Mat3<Mp> snapshot(const MpfrMatrixChain<In>& c) {
  Mat3<Mp> m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[i][j] = to_mp(c.entry(i, j));
  return m;
}

template <class S>
Quaternion<Mp> promote(const Quaternion<S>& q) {
  return {Mp(q.w), Mp(q.x), Mp(q.y), Mp(q.z)};
}

template <class S>
Mat3<Mp> promote(const Mat3<S>& m) {
  Mat3<Mp> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = Mp(m.m[i][j]);
  return r;
}

Mp max_abs_difference(const Quaternion<Mp>& a, const Quaternion<Mp>& b) {
  using std::abs;
  Mp m = abs(Mp(a.w - b.w));
  for (const Mp& d : {Mp(a.x - b.x), Mp(a.y - b.y), Mp(a.z - b.z)})
    if (abs(d) > m) m = abs(d);
  return m;
}

Mp max_abs_difference(const Mat3<Mp>& a, const Mat3<Mp>& b) {
  using std::abs;
  Mp m(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (abs(Mp(a.m[i][j] - b.m[i][j])) > m) m = abs(Mp(a.m[i][j] - b.m[i][j]));
  return m;
}

Vec3<Mp> test_vector() { return {Mp(2) / Mp(3), Mp(2) / Mp(3), Mp(1) / Mp(3)}; }

// The metrics of one checkpoint. The chain's state (in S) is promoted exactly; everything is
// then computed in Mp, so that the metric carries no rounding of S.
//   angle_rad     geodesic angle between the rotation of the chain and the rotation of the
//                 reference, each taken as its nearest rotation (q/|q|; the polar factor of
//                 a matrix): what is left when the defect is projected away.
//   vector_error  |A v − R_ref v| with A the chain's state applied as it stands (rot::rotate
//                 of the unnormalized quaternion, the matrix product) and R_ref the rotation
//                 of the reference: the error a user of the chain sees, defect included.
std::vector<double> quaternion_metrics(const Quaternion<Mp>& chain, const Quaternion<Mp>& ref, double u) {
  using std::abs;
  const Mp angle = angular_distance(chain, ref);
  const Vec3<Mp> v = test_vector();
  const Mp verr = norm(Vec3<Mp>(rotate(chain, v) - rotate(normalize(ref), v)));
  return {static_cast<double>(angle), static_cast<double>(Mp(angle / Mp(u))),
          static_cast<double>(abs(Mp(norm(chain) - Mp(1)))), static_cast<double>(verr)};
}

std::vector<double> matrix_metrics(const Mat3<Mp>& chain, const Mat3<Mp>& ref_rotation, double u) {
  using std::abs;
  const Mp angle = angular_distance(nearest_rotation(chain), ref_rotation);
  const Vec3<Mp> v = test_vector();
  const Mp verr = norm(Vec3<Mp>(chain * v - ref_rotation * v));
  return {static_cast<double>(angle), static_cast<double>(Mp(angle / Mp(u))),
          static_cast<double>(orthogonality_defect(chain)), static_cast<double>(abs(Mp(determinant(chain) - Mp(1)))),
          static_cast<double>(verr)};
}

// Timings are CPU time of the calling thread, so that they stay meaningful on a loaded
// machine (the shared 2-core machine of this project often runs many builds at once).
struct CpuClock {
  static double now_ns() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
  }
};
double elapsed_ns(double since_ns) { return CpuClock::now_ns() - since_ns; }

// Rough cost of one step in each pass (ns), to weigh the progress bar.
std::uint64_t weight(bool reference, Representation r) {
  if (reference) return r == Representation::matrix ? 1700 : 1000;
  return r == Representation::matrix ? 60 : 40;
}

// A family's checkpoint and the result of a finished family read from it (defined below).
struct FamilyCheckpoint;
FamilyResult finished_result(const Config& c, const FamilyCheckpoint& ck);

// ---- configuration ↔ JSON (the merge reads the sweep's configuration back) ----

json config_json(const Config& c) {
  json j;
  j["preset"] = c.preset;
  j["steps"] = c.steps;
  json reps = json::array(), scalars = json::array(), policies = json::array();
  for (auto r : c.representations) reps.push_back(to_string(r));
  for (auto s : c.scalars) scalars.push_back(to_string(s));
  for (const auto& p : c.policies) policies.push_back(p.name());
  j["representations"] = reps;
  j["scalars"] = scalars;
  j["policies"] = policies;
  j["generator"] = c.generator.name();
  j["seed"] = c.seed;
  j["seeds"] = c.seeds;
  json seeds = json::array();
  for (int k = 0; k < c.seeds; ++k) seeds.push_back(c.seed + static_cast<std::uint64_t>(k));
  j["seed_list"] = seeds;
  j["checkpoints"] = log_checkpoints(c.steps);
  j["chain"] = "R_1 = S_1, R_n = R_(n-1) * S_n; the steps S_n are drawn in the chain's scalar from the seed "
               "(rot::random_rotation / random_small_rotation / one fixed rotation about a random axis) and a "
               "matrix step is to_matrix of the quaternion step in that scalar";
  j["test_vector"] = "(2, 2, 1)/3";
  return j;
}

Config config_from_json(const json& j) {
  Config c;
  c.preset = j.at("preset").get<std::string>();
  c.steps = j.at("steps").get<std::int64_t>();
  auto join = [](const json& a) {
    std::string s;
    for (const auto& v : a) s += (s.empty() ? "" : ",") + v.get<std::string>();
    return s;
  };
  c.representations = parse_representations(join(j.at("representations")));
  c.scalars = parse_scalars(join(j.at("scalars")));
  c.policies = parse_policies(join(j.at("policies")));
  c.generator = parse_generator(j.at("generator").get<std::string>());
  c.seed = j.at("seed").get<std::uint64_t>();
  c.seeds = j.at("seeds").get<int>();
  return c;
}

// ---- checkpoints (checkpoint.hpp) ----

// The exact text of a state: MPFR values (the reference chains, the Mp snapshots) as
// hexadecimal floats, values in S as "%La".
std::string hex(const Mp& v) { return checkpoint::mpfr_hex(v.backend().data()); }
Mp mp_from(const json& text) {
  Mp r;
  checkpoint::mpfr_from_hex(r.backend().data(), text.get<std::string>());
  return r;
}
json state_json(const Quaternion<Mp>& q) { return json::array({hex(q.w), hex(q.x), hex(q.y), hex(q.z)}); }
json state_json(const Mat3<Mp>& m) {
  json a = json::array();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a.push_back(hex(m.m[i][j]));
  return a;
}
void state_from(const json& a, Quaternion<Mp>& q) {
  q = {mp_from(a.at(0)), mp_from(a.at(1)), mp_from(a.at(2)), mp_from(a.at(3))};
}
void state_from(const json& a, Mat3<Mp>& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[i][j] = mp_from(a.at(static_cast<std::size_t>(3 * i + j)));
}
template <class State>
json states_json(const std::vector<State>& v) {
  json a = json::array();
  for (const State& s : v) a.push_back(state_json(s));
  return a;
}
template <class State>
std::vector<State> states_from(const json& a) {
  std::vector<State> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) state_from(a.at(i), out[i]);
  return out;
}
template <class In>
json state_json(const MpfrQuaternionChain<In>& c) {
  json a = json::array();
  for (int i = 0; i < 4; ++i) a.push_back(checkpoint::mpfr_hex(c.component(i)));
  return a;
}
template <class In>
void state_from(const json& a, MpfrQuaternionChain<In>& c) {
  for (int i = 0; i < 4; ++i) checkpoint::mpfr_from_hex(c.component(i), a.at(static_cast<std::size_t>(i)).get<std::string>());
}
template <class In>
json state_json(const MpfrMatrixChain<In>& c) {
  json a = json::array();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a.push_back(checkpoint::mpfr_hex(c.entry(i, j)));
  return a;
}
template <class In>
void state_from(const json& a, MpfrMatrixChain<In>& c) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      checkpoint::mpfr_from_hex(c.entry(i, j), a.at(static_cast<std::size_t>(3 * i + j)).get<std::string>());
}
template <class S>
json state_json(const Quaternion<S>& q) {
  return json::array({checkpoint::scalar_hex(q.w), checkpoint::scalar_hex(q.x), checkpoint::scalar_hex(q.y),
                      checkpoint::scalar_hex(q.z)});
}
template <class S>
void state_from(const json& a, Quaternion<S>& q) {
  q = {checkpoint::scalar_from_hex<S>(a.at(0)), checkpoint::scalar_from_hex<S>(a.at(1)),
       checkpoint::scalar_from_hex<S>(a.at(2)), checkpoint::scalar_from_hex<S>(a.at(3))};
}
template <class S>
json state_json(const Mat3<S>& m) {
  json a = json::array();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a.push_back(checkpoint::scalar_hex(m.m[i][j]));
  return a;
}
template <class S>
void state_from(const json& a, Mat3<S>& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[i][j] = checkpoint::scalar_from_hex<S>(a.at(static_cast<std::size_t>(3 * i + j)));
}

// What makes two runs the same sweep: a checkpoint of another one is never resumed.
json fingerprint(const Config& c) {
  json build = build_info_json();
  build.erase("machine");  // a requeued task may land on another node
  return json{{"configuration", config_json(c)}, {"build", build}, {"shard", fmt::format("{}/{}", c.shard_index, c.shard_count)}};
}

std::filesystem::path checkpoint_file(const Config& c, std::size_t family) {
  return c.checkpoint_dir / fmt::format("family-{}.json", family);
}

// The checkpoint of one family, in memory; written (whole, atomically) at each log
// checkpoint of each pass, when the family is interrupted, and when it has finished.
//   pass     0: the 256-bit reference, 1: the 320-bit self-check, 2 + k: the chain of policy k
//            (its index in Config::policies)
//   step     steps done in that pass (0: not started)
//   current  the pass's state after `step` steps: rng, chain, the snapshots recorded so far
// What the checkpoints cost, for the `run` object of drift.json (wall time in the writes).
struct CheckpointStats {
  std::atomic<std::uint64_t> written{0}, bytes{0}, ns{0};
};

struct FamilyCheckpoint {
  json data;  // {"fingerprint", "family", "pass", "step", "current", "reference", "check_discrepancy", "lines", "ns", "done", "info"}
  bool enabled = false;
  CheckpointStats* stats = nullptr;
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  // Whether a log checkpoint should be written (see Config::checkpoint_interval_seconds).
  bool due(const Config& c) const {
    return enabled && std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count() >= c.checkpoint_interval_seconds;
  }
  void save(const Config& c, std::size_t family, std::int64_t step) {
    if (!enabled) return;
    const auto t0 = std::chrono::steady_clock::now();
    last = t0;
    const std::string text = data.dump() + "\n";
    write_file_atomically(checkpoint_file(c, family), text);
    if (stats != nullptr) {
      stats->written += 1;
      stats->bytes += text.size();
      stats->ns += static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
    }
    if (c.on_checkpoint) c.on_checkpoint(family, step);
  }
};

std::string pass_name(const Config& c, int pass) {
  if (pass == 0) return fmt::format("the {}-bit reference", kReferenceBits);
  if (pass == 1) return fmt::format("the {}-bit self-check", kCheckBits);
  return "the chain of policy " + c.policies.at(static_cast<std::size_t>(pass - 2)).name();
}

// One pass over the steps n0 + 1 .. steps of a family (n0 from its checkpoint, 0 for a fresh
// start). advance(n) does step n; record() keeps the state at a log checkpoint; save(n, forced)
// writes the family's checkpoint after step n — at a log checkpoint before the last when it
// is due (FamilyCheckpoint::due), and always (forced) when interrupted. The interrupt is polled every kPollEvery steps and after each checkpoint
// (the safe points). Returns false if interrupted (the checkpoint then holds where).
template <class Advance, class Record, class Save>
bool drive(std::int64_t n0, std::int64_t steps, const std::vector<std::int64_t>& cps, Advance advance, Record record,
           Save save, Progress& progress, std::uint64_t w) {
  auto ci = static_cast<std::size_t>(std::upper_bound(cps.begin(), cps.end(), n0) - cps.begin());
  progress.add(w * static_cast<std::uint64_t>(n0 - n0 % kPollEvery));
  for (std::int64_t n = n0 + 1; n <= steps; ++n) {
    advance(n);
    bool stop = false;
    if (ci < cps.size() && cps[ci] == n) {
      record();
      ++ci;
      if (n == steps) return true;
      stop = interrupt_requested();
      save(n, stop);
    }
    if (n == steps) return true;
    if (n % kPollEvery == 0) {
      progress.add(w * kPollEvery);
      if (!stop && interrupt_requested()) {
        save(n, true);
        stop = true;
      }
    }
    if (stop) return false;
  }
  return true;
}

// A reference pass (Chain: MpfrQuaternionChain or MpfrMatrixChain at `bits`), resumed from
// the checkpoint if it stopped in this pass.
template <class S, class Chain, class State>
std::optional<std::vector<State>> reference_pass(const Config& c, const Family& f, FamilyCheckpoint& ck, int pass,
                                                 mpfr_prec_t bits, const std::vector<std::int64_t>& cps, std::int64_t steps,
                                                 Progress& progress, std::uint64_t w) {
  Chain chain(bits);
  StepSource<S> src(c.generator, f.seed);
  std::vector<State> out;
  std::int64_t n0 = 0;
  if (ck.data.value("pass", 0) == pass && ck.data.value("step", std::int64_t{0}) > 0) {
    const json& cur = ck.data.at("current");
    n0 = ck.data.at("step").get<std::int64_t>();
    state_from(cur.at("chain"), chain);
    checkpoint::engine_from_text(src.engine(), cur.at("rng").get<std::string>());
    out = states_from<State>(cur.at("snapshots"));
  }
  auto next = [&] {
    if constexpr (std::is_same_v<State, Mat3<Mp>>) return src.next_matrix();
    else return src.next_quaternion();
  };
  const double t0 = CpuClock::now_ns();
  const double ns_before = n0 > 0 ? ck.data.at("current").value("ns", 0.0) : 0.0;
  const bool finished = drive(
      n0, steps, cps,
      [&](std::int64_t n) {
        if (n == 1) chain.start(next());
        else chain.step(next());
      },
      [&] { out.push_back(snapshot(chain)); },
      [&](std::int64_t n, bool forced) {
        if (!forced && !ck.due(c)) return;
        ck.data["pass"] = pass;
        ck.data["step"] = n;
        ck.data["current"] = json{{"rng", checkpoint::engine_text(src.engine())},
                                  {"chain", state_json(chain)},
                                  {"snapshots", states_json(out)},
                                  {"ns", ns_before + elapsed_ns(t0)}};
        ck.save(c, f.index, n);
      },
      progress, w);
  if (!finished) return std::nullopt;
  ck.data["ns"][std::to_string(pass)] = ns_before + elapsed_ns(t0);
  return out;
}

// One step of a chain under test: the matrix product (rot::compose), and for quaternions the
// plain Hamilton product, 16 multiplications and 12 additions each rounded (lecture::hamilton):
// the product Eigen and glm compute, whose drift this study measures. rot::compose of two
// quaternions is compensated in double (within the correctly rounded floor per step,
// studies/accuracy, compose_quaternion) and so drifts less than the double chains here; in
// float and long double it is this plain product.
template <class S>
Mat3<S> chain_product(const Mat3<S>& a, const Mat3<S>& b) {
  return compose(a, b);
}
template <class S>
Quaternion<S> chain_product(const Quaternion<S>& a, const Quaternion<S>& b) {
  return lecture::hamilton(a, b);
}

// The chain under test of policy k in S, resumed likewise; returns its states at the
// checkpoints, promoted exactly.
template <class S, class X, class State>
std::optional<std::vector<State>> chain_pass(const Config& c, const Family& f, FamilyCheckpoint& ck, std::size_t k,
                                             const std::vector<std::int64_t>& cps, Progress& progress, std::uint64_t w) {
  const Policy& p = c.policies[k];
  const int pass = 2 + static_cast<int>(k);
  StepSource<S> src(c.generator, f.seed);
  X x{};
  std::vector<State> out;
  std::int64_t n0 = 0;
  if (ck.data.value("pass", 0) == pass && ck.data.value("step", std::int64_t{0}) > 0) {
    const json& cur = ck.data.at("current");
    n0 = ck.data.at("step").get<std::int64_t>();
    state_from(cur.at("chain"), x);
    checkpoint::engine_from_text(src.engine(), cur.at("rng").get<std::string>());
    out = states_from<State>(cur.at("snapshots"));
  }
  auto next = [&] {
    if constexpr (std::is_same_v<X, Mat3<S>>) return src.next_matrix();
    else return src.next_quaternion();
  };
  const double t0 = CpuClock::now_ns();
  const double ns_before = n0 > 0 ? ck.data.at("current").value("ns", 0.0) : 0.0;
  const bool finished = drive(
      n0, c.steps, cps,
      [&](std::int64_t n) {
        if (n == 1) x = next();
        else x = chain_product(x, next());
        apply_policy(p, n, x);
      },
      [&] { out.push_back(promote(x)); },
      [&](std::int64_t n, bool forced) {
        if (!forced && !ck.due(c)) return;
        ck.data["pass"] = pass;
        ck.data["step"] = n;
        ck.data["current"] = json{{"rng", checkpoint::engine_text(src.engine())},
                                  {"chain", state_json(x)},
                                  {"snapshots", states_json(out)},
                                  {"ns", ns_before + elapsed_ns(t0)}};
        ck.save(c, f.index, n);
      },
      progress, w);
  if (!finished) return std::nullopt;
  ck.data["ns"][std::to_string(pass)] = ns_before + elapsed_ns(t0);
  return out;
}

// Moves the checkpoint on to the start of `pass` (the previous pass has finished).
void begin_pass(FamilyCheckpoint& ck, int pass) {
  if (ck.data.value("pass", 0) >= pass) return;  // resumed in or after it
  ck.data["pass"] = pass;
  ck.data["step"] = 0;
  ck.data["current"] = nullptr;
}

template <class S>
FamilyResult run_family(const Config& c, const Family& f, Progress& progress, FamilyCheckpoint& ck) {
  FamilyResult res;
  const std::vector<std::int64_t> cps = log_checkpoints(c.steps);
  const std::int64_t check_steps = std::min(c.steps, kCheckSteps);
  std::vector<std::int64_t> check_cps;
  for (std::int64_t s : cps)
    if (s <= check_steps) check_cps.push_back(s);
  const double u = unit_roundoff(f.scalar);
  const bool is_matrix = f.rep == Representation::matrix;
  const std::uint64_t wref = weight(true, f.rep), wchain = weight(false, f.rep);
  if (!ck.data.contains("lines")) ck.data["lines"] = json::array();

  std::vector<Quaternion<Mp>> qref;
  std::vector<Mat3<Mp>> mref;
  // 1. The reference (256 bits) and its self-check (320 bits) from the same inputs.
  if (ck.data.value("pass", 0) == 0) {
    if (is_matrix) {
      auto r = reference_pass<S, MpfrMatrixChain<S>, Mat3<Mp>>(c, f, ck, 0, kReferenceBits, cps, c.steps, progress, wref);
      if (!r) return res;
      mref = std::move(*r);
      ck.data["reference"] = states_json(mref);
    } else {
      auto r = reference_pass<S, MpfrQuaternionChain<S>, Quaternion<Mp>>(c, f, ck, 0, kReferenceBits, cps, c.steps, progress, wref);
      if (!r) return res;
      qref = std::move(*r);
      ck.data["reference"] = states_json(qref);
    }
    begin_pass(ck, 1);
  } else if (is_matrix) {
    mref = states_from<Mat3<Mp>>(ck.data.at("reference"));
  } else {
    qref = states_from<Quaternion<Mp>>(ck.data.at("reference"));
  }
  if (ck.data.value("pass", 0) == 1) {
    Mp discrepancy(0);
    if (is_matrix) {
      auto r = reference_pass<S, MpfrMatrixChain<S>, Mat3<Mp>>(c, f, ck, 1, kCheckBits, check_cps, check_steps, progress, wref);
      if (!r) return res;
      for (std::size_t i = 0; i < check_cps.size(); ++i)
        if (const Mp d = max_abs_difference(mref[i], (*r)[i]); d > discrepancy) discrepancy = d;
    } else {
      auto r = reference_pass<S, MpfrQuaternionChain<S>, Quaternion<Mp>>(c, f, ck, 1, kCheckBits, check_cps, check_steps, progress, wref);
      if (!r) return res;
      for (std::size_t i = 0; i < check_cps.size(); ++i)
        if (const Mp d = max_abs_difference(qref[i], (*r)[i]); d > discrepancy) discrepancy = d;
    }
    ck.data["check_discrepancy"] = static_cast<double>(discrepancy);  // JSON keeps a double exactly
    begin_pass(ck, 2);
  }
  res.check_discrepancy = ck.data.at("check_discrepancy").get<double>();
  // The rotation of the reference at each checkpoint: q/|q| is implicit in angular_distance;
  // for a matrix the polar factor (the inputs, rounded to S, are orthogonal only to ~u).
  std::vector<Mat3<Mp>> mref_rotation;
  if (is_matrix)
    for (const auto& m : mref) mref_rotation.push_back(nearest_rotation(m));

  // 2. The chains under test, one per policy, and their metrics.
  const std::string prefix = fmt::format("drift,{},{},", to_string(f.scalar), to_string(f.rep));
  for (std::size_t k = 0; k < c.policies.size(); ++k) {
    const Policy& p = c.policies[k];
    const int pass = 2 + static_cast<int>(k);
    if (!p.applies_to(f.rep) || ck.data.value("pass", 0) > pass) continue;
    begin_pass(ck, pass);
    std::vector<std::vector<double>> values;
    if (is_matrix) {
      auto r = chain_pass<S, Mat3<S>, Mat3<Mp>>(c, f, ck, k, cps, progress, wchain);
      if (!r) return res;
      for (std::size_t i = 0; i < cps.size(); ++i) values.push_back(matrix_metrics((*r)[i], mref_rotation[i], u));
    } else {
      auto r = chain_pass<S, Quaternion<S>, Quaternion<Mp>>(c, f, ck, k, cps, progress, wchain);
      if (!r) return res;
      for (std::size_t i = 0; i < cps.size(); ++i) values.push_back(quaternion_metrics((*r)[i], qref[i], u));
    }
    const auto& names = metrics_for(f.rep);
    for (std::size_t i = 0; i < cps.size(); ++i)
      for (std::size_t m = 0; m < names.size(); ++m) {
        if (!std::isfinite(values[i][m]))
          throw std::runtime_error(fmt::format("drift: {} {} {} seed {}: metric {} is not finite at step {}",
                                               to_string(f.scalar), to_string(f.rep), p.name(), f.seed, names[m], cps[i]));
        ck.data["lines"].push_back(prefix + fmt::format("{},{},{},{},{},{}\n", p.name(), c.generator.name(), f.seed, cps[i],
                                                        names[m], format_value(values[i][m])));
      }
    begin_pass(ck, pass + 1);
  }
  // The reference's own distance from the rotation group at N: the inputs are rotations
  // rounded to S, so the exact product drifts off the group too (by ~√N u); the chains'
  // defects include it, their angles do not.
  res.info["family"] = f.index;
  res.info["scalar"] = to_string(f.scalar);
  res.info["representation"] = to_string(f.rep);
  res.info["seed"] = f.seed;
  if (is_matrix) {
    res.info["reference_ortho_defect_at_N"] = static_cast<double>(orthogonality_defect(mref.back()));
  } else {
    using std::abs;
    res.info["reference_norm_defect_at_N"] = static_cast<double>(abs(Mp(norm(qref.back()) - Mp(1))));
  }
  res.info["self_check_steps"] = check_steps;
  res.info["self_check_max_discrepancy"] = res.check_discrepancy;
  ck.data["done"] = true;
  ck.data["info"] = res.info;
  ck.data.erase("current");
  ck.data.erase("reference");  // the rows and the info are all a finished family needs
  ck.save(c, f.index, c.steps);
  return finished_result(c, ck);
}

// The result of a finished family from its checkpoint (also for one finished before a
// restart): rows, deterministic info, timings.
FamilyResult finished_result(const Config& c, const FamilyCheckpoint& ck) {
  FamilyResult res;
  res.done = true;
  for (const json& l : ck.data.at("lines")) res.lines.push_back(l.get<std::string>());
  res.info = ck.data.at("info");
  res.check_discrepancy = ck.data.at("check_discrepancy").get<double>();
  const json ns = ck.data.value("ns", json::object());
  const std::int64_t check_steps = std::min(c.steps, kCheckSteps);
  res.reference_ns = ns.value("0", 0.0) / static_cast<double>(c.steps);
  res.check_ns = ns.value("1", 0.0) / static_cast<double>(check_steps);
  for (std::size_t k = 0; k < c.policies.size(); ++k)
    if (ns.contains(std::to_string(2 + k)))
      res.chain_ns[c.policies[k].name()] = ns.at(std::to_string(2 + k)).get<double>() / static_cast<double>(c.steps);
  return res;
}

FamilyResult run_family_dispatch(const Config& c, const Family& f, Progress& progress, FamilyCheckpoint& ck) {
  if (ck.data.value("done", false)) return finished_result(c, ck);
  switch (f.scalar) {
    case ScalarKind::float32: return run_family<float>(c, f, progress, ck);
    case ScalarKind::float64: return run_family<double>(c, f, progress, ck);
    case ScalarKind::long_double: return run_family<long double>(c, f, progress, ck);
  }
  throw std::logic_error("drift: unknown scalar");
}

std::string csv_header() { return "study,scalar,representation,policy,generator,seed,step,metric,value\n"; }
std::string fits_header() {
  return "study,scalar,representation,policy,generator,metric,seeds,exponent,exponent_min,exponent_max,c_sqrtN,c_sqrtN_min,c_sqrtN_max\n";
}

// The fits, from the CSV rows themselves (so that a merge, which re-reads them, computes the
// same bytes). For each (scalar, representation, policy, metric) and each seed:
//   exponent  the slope of log(value) against log(N) by least squares,
//   c         the constant of value ≈ c·√N·u fitted in log space (slope fixed at ½):
//             log c = mean(log value − ½ log N − log u)   (angle_u is already in units of u),
// over the checkpoints N ≥ 10 with value > 0 (at least 3 of them, else the seed is left out);
// the row gives the mean exponent and the geometric mean of c over seeds, with min and max.
std::string fits_csv(const Config& c, const std::vector<std::string>& lines) {
  struct Series {
    std::vector<double> n, v;
  };
  // key: scalar|rep|policy|metric → seed → series
  std::map<std::string, std::map<std::string, Series>> data;
  for (const std::string& line : lines) {
    const std::string row = line.substr(0, line.size() - (line.ends_with('\n') ? 1 : 0));
    const auto f = split_csv_line(row);
    if (f.size() != 9) throw std::runtime_error("drift: malformed CSV row: " + line);
    const std::string key = fmt::format("{}|{}|{}|{}", f[1], f[2], f[3], f[7]);
    Series& s = data[key][std::string(f[5])];
    s.n.push_back(parse_value(f[6]));
    s.v.push_back(parse_value(f[8]));
  }
  std::string out = fits_header();
  for (ScalarKind sk : c.scalars)
    for (Representation r : c.representations)
      for (const Policy& p : c.policies) {
        if (!p.applies_to(r)) continue;
        for (const std::string& metric : metrics_for(r)) {
          const auto it = data.find(fmt::format("{}|{}|{}|{}", to_string(sk), to_string(r), p.name(), metric));
          if (it == data.end()) continue;
          const double u = metric == "angle_u" ? 1.0 : unit_roundoff(sk);
          std::vector<double> exps, logcs;
          for (const auto& [seed, s] : it->second) {
            std::vector<double> n, v;
            for (std::size_t i = 0; i < s.n.size(); ++i)
              if (s.n[i] >= static_cast<double>(kFitMinStep) && s.v[i] > 0) {
                n.push_back(s.n[i]);
                v.push_back(s.v[i]);
              }
            if (n.size() < 3) continue;
            const LineFit fit = loglog_fit(n, v);
            double lc = 0;
            for (std::size_t i = 0; i < n.size(); ++i) lc += std::log(v[i]) - 0.5 * std::log(n[i]) - std::log(u);
            exps.push_back(fit.slope);
            logcs.push_back(lc / static_cast<double>(n.size()));
          }
          if (exps.empty()) continue;
          double me = 0, mc = 0;
          for (double e : exps) me += e;
          for (double l : logcs) mc += l;
          me /= static_cast<double>(exps.size());
          mc /= static_cast<double>(logcs.size());
          const auto [emin, emax] = std::minmax_element(exps.begin(), exps.end());
          const auto [cmin, cmax] = std::minmax_element(logcs.begin(), logcs.end());
          out += csv_line({"drift", to_string(sk), to_string(r), p.name(), c.generator.name(), metric,
                           std::to_string(exps.size()), format_value(me), format_value(*emin), format_value(*emax),
                           format_value(std::exp(mc)), format_value(std::exp(*cmin)), format_value(std::exp(*cmax))});
        }
      }
  return out;
}

// The sidecar: deterministic apart from the `run` object.
json sidecar(const Config& c, const std::vector<json>& infos, std::size_t families_total, const json& run) {
  json j;
  j["study"] = "drift";
  const json build = build_info_json();
  for (const auto& [k, v] : build.items()) j[k] = v;
  j["configuration"] = config_json(c);
  json ur;
  for (ScalarKind s : c.scalars) ur[to_string(s)] = unit_roundoff(s);
  j["unit_roundoff"] = ur;
  double worst = 0, worst_ratio = 0;
  bool passed = true;
  for (const json& i : infos) {
    const double d = i.at("self_check_max_discrepancy").get<double>();
    const double thr = unit_roundoff(parse_scalars(i.at("scalar").get<std::string>()).front()) * std::ldexp(1.0, -64);
    worst = std::max(worst, d);
    worst_ratio = std::max(worst_ratio, d / thr);
    passed = passed && d <= thr;
  }
  json ref;
  ref["backend"] = "MPFR " MPFR_VERSION_STRING " C interface, preallocated temporaries, fixed precision";
  ref["precision_bits"] = kReferenceBits;
  ref["inputs"] = "the chain's own step values, promoted exactly";
  ref["renormalization"] = "none: the reference is the exact product of the steps; every policy is compared with it";
  json check;
  check["precision_bits"] = kCheckBits;
  check["checkpoints"] = fmt::format("all checkpoints up to step min(N, {})", kCheckSteps);
  check["metric"] = "max |component(256-bit) - component(320-bit)| over those checkpoints";
  check["threshold"] = "u of the chain's scalar * 2^-64 (far below any error measured)";
  check["max_discrepancy"] = worst;
  check["max_discrepancy_over_threshold"] = worst_ratio;
  check["passed"] = passed;
  ref["self_check"] = check;
  ref["chains"] = infos;
  j["reference"] = ref;
  json fit;
  fit["exponent"] = "least-squares slope of log(value) vs log(N), per seed; mean, min, max over seeds";
  fit["c_sqrtN"] = "value ~ c sqrt(N) u fitted in log space with slope 1/2, per seed; geometric mean, min, max over seeds";
  fit["points"] = fmt::format("checkpoints N >= {} with value > 0, at least 3 per seed", kFitMinStep);
  j["fit"] = fit;
  j["families_total"] = families_total;
  j["families_done"] = infos.size();
  j["complete"] = infos.size() == families_total;
  j["run"] = run;
  return j;
}

std::string assemble_csv(const std::map<std::size_t, std::vector<std::string>>& by_family) {
  std::string out = csv_header();
  for (const auto& [index, lines] : by_family)
    for (const std::string& l : lines) out += l;
  return out;
}

std::vector<std::string> all_lines(const std::map<std::size_t, std::vector<std::string>>& by_family) {
  std::vector<std::string> out;
  for (const auto& [index, lines] : by_family) out.insert(out.end(), lines.begin(), lines.end());
  return out;
}

std::vector<std::filesystem::path> write_outputs(const std::filesystem::path& dir, const std::string& csv,
                                                 const std::string& fits, const json& side) {
  const std::vector<std::filesystem::path> files{dir / "drift.csv", dir / "drift_fits.csv", dir / "drift.json"};
  write_file_atomically(files[0], csv);
  write_file_atomically(files[1], fits);
  write_file_atomically(files[2], side.dump(2) + "\n");
  return files;
}


// The checkpoints of this run's families found in config.checkpoint_dir (null data for a
// family without one). A checkpoint of another sweep (other options, build or shard) is
// refused: resuming it would mix two sweeps, and silently starting afresh could throw away
// hours of work that the same command would have resumed.
std::vector<FamilyCheckpoint> load_checkpoints(const Config& c, const std::vector<Family>& mine) {
  std::vector<FamilyCheckpoint> out(mine.size());
  if (c.checkpoint_dir.empty()) return out;
  for (auto& ck : out) ck.enabled = true;
  if (!std::filesystem::exists(c.checkpoint_dir)) return out;
  const json expected = fingerprint(c);
  std::map<std::size_t, std::size_t> slot;
  for (std::size_t i = 0; i < mine.size(); ++i) slot[mine[i].index] = i;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(c.checkpoint_dir)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& path : files) {
    const std::string name = path.filename().string();
    if (name.starts_with(".")) {  // the temporary of a write that was killed: never the checkpoint itself
      std::filesystem::remove(path);
      continue;
    }
    json d;
    try {
      d = json::parse(read_file(path));
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("drift: the checkpoint {} does not parse ({}); delete it to redo that chain family", path.string(), e.what()));
    }
    if (!d.is_object() || d.value("fingerprint", json()) != expected) {
      std::string what = "its configuration, build or shard differ";
      if (d.is_object() && d.contains("fingerprint")) {
        const json& got = d.at("fingerprint");
        for (const char* k : {"configuration", "build", "shard"})
          if (got.value(k, json()) != expected.at(k)) {
            what = fmt::format("its {} differs: {} here, {} in the checkpoint", k, expected.at(k).dump(), got.value(k, json()).dump());
            break;
          }
      }
      throw std::runtime_error(fmt::format(
          "drift: {} holds a checkpoint of another sweep ({}); rerun with the options it was made with to resume it, or "
          "delete {} to start afresh",
          path.string(), what, c.checkpoint_dir.string()));
    }
    const auto it = slot.find(d.value("family", std::size_t{0}));
    if (it == slot.end()) throw std::runtime_error(fmt::format("drift: the checkpoint {} names no chain family of this shard", path.string()));
    out[it->second].data = std::move(d);
  }
  return out;
}

// Boost 1.74's std::numeric_limits for mpfr_float_backend numbers computes epsilon(), min(),
// max(), ... on first use behind a plain flag that is set before the value is (mpfr.hpp), and
// its static initializer warms up only the expression-template variant, not Mp (et_off):
// two worker threads that first reach rot::nearest_rotation together could read a half-made
// epsilon ("matrix is singular (det = 1)", ~3 % of quick runs on 2 threads). Take them once
// here, on one thread, before any worker starts.
void warm_up_multiprecision_limits() {
  using L = std::numeric_limits<Mp>;
  static_cast<void>(L::epsilon());
  static_cast<void>(L::round_error());
  static_cast<void>((L::min)());
  static_cast<void>((L::max)());
  static_cast<void>(L::lowest());
  static_cast<void>(L::infinity());
  static_cast<void>(L::quiet_NaN());
}

}  // namespace

RunSummary run(const Config& config) {
  validate(config);
  warm_up_multiprecision_limits();
  const auto start = std::chrono::steady_clock::now();
  const std::string started = utc_now_iso8601();
  const std::vector<Family> all = families_of(config);
  std::vector<Family> mine;
  for (const Family& f : all)
    if (in_shard(config, f.index)) mine.push_back(f);
  const unsigned threads = config.threads ? config.threads : hardware_threads();

  std::uint64_t total = 0;
  const std::int64_t check_steps = std::min(config.steps, kCheckSteps);
  for (const Family& f : mine) {
    std::size_t pols = 0;
    for (const Policy& p : config.policies) pols += p.applies_to(f.rep) ? 1 : 0;
    total += weight(true, f.rep) * static_cast<std::uint64_t>(config.steps + check_steps) +
             weight(false, f.rep) * pols * static_cast<std::uint64_t>(config.steps);
  }
  std::vector<FamilyCheckpoint> checkpoints = load_checkpoints(config, mine);
  CheckpointStats checkpoint_stats;
  for (auto& ck : checkpoints) ck.stats = &checkpoint_stats;
  std::size_t resumed = 0;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const json& d = checkpoints[i].data;
    if (d.is_null()) continue;
    ++resumed;
    const std::string which = fmt::format("family {} ({} {} seed {})", mine[i].index, to_string(mine[i].scalar),
                                          to_string(mine[i].rep), mine[i].seed);
    if (d.value("done", false))
      std::fprintf(stderr, "study drift: %s had finished before the interruption: taken from its checkpoint\n", which.c_str());
    else
      std::fprintf(stderr, "study drift: resuming from step %lld of %s, in %s (checkpoint %s)\n",
                   static_cast<long long>(d.value("step", std::int64_t{0})), which.c_str(),
                   pass_name(config, d.value("pass", 0)).c_str(), checkpoint_file(config, mine[i].index).string().c_str());
  }
  std::vector<FamilyResult> results(mine.size());
  int signal = 0;
  {
    InterruptScope interrupt_scope;
    Progress progress("drift", total, config.progress);
    parallel_for(mine.size(), threads, [&](std::size_t i) {
      if (interrupt_requested()) return;
      if (checkpoints[i].data.is_null()) checkpoints[i].data = json{{"fingerprint", fingerprint(config)}, {"family", mine[i].index}};
      checkpoints[i].last = std::chrono::steady_clock::now();
      results[i] = run_family_dispatch(config, mine[i], progress, checkpoints[i]);
    });
    progress.finish();
    signal = interrupt_signal();
  }
  // The self-check: the reference must agree with its 320-bit twin far below the errors.
  for (std::size_t i = 0; i < mine.size(); ++i) {
    if (!results[i].done) continue;
    const double thr = unit_roundoff(mine[i].scalar) * std::ldexp(1.0, -64);
    if (!(results[i].check_discrepancy <= thr))
      throw std::runtime_error(fmt::format(
          "drift: the reference is not good enough: for {} {} seed {} the {}-bit and {}-bit chains differ by {:.3g} "
          "(threshold {:.3g} = u * 2^-64); nothing was written",
          to_string(mine[i].scalar), to_string(mine[i].rep), mine[i].seed, kReferenceBits, kCheckBits,
          results[i].check_discrepancy, thr));
  }
  std::map<std::size_t, std::vector<std::string>> by_family;
  std::vector<json> infos;
  json timing = json::array();
  for (std::size_t i = 0; i < mine.size(); ++i) {
    if (!results[i].done) continue;
    by_family[mine[i].index] = std::move(results[i].lines);
    infos.push_back(results[i].info);
    json t;
    t["scalar"] = to_string(mine[i].scalar);
    t["representation"] = to_string(mine[i].rep);
    t["seed"] = mine[i].seed;
    t["reference_ns_per_step"] = results[i].reference_ns;
    t["check_ns_per_step"] = results[i].check_ns;
    json chains;
    for (const auto& [name, ns] : results[i].chain_ns) chains[name] = ns;
    t["chain_ns_per_step"] = chains;
    timing.push_back(t);
  }
  RunSummary summary;
  summary.signal = signal;
  summary.families_resumed = resumed;
  summary.families_total = mine.size();
  summary.families_done = infos.size();
  summary.complete = summary.families_done == summary.families_total;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json run_info;
  run_info["started_utc"] = started;
  run_info["seconds"] = summary.seconds;
  run_info["threads"] = threads;
  run_info["shard"] = fmt::format("{}/{}", config.shard_index, config.shard_count);
  json shard_families = json::array();
  for (const Family& f : mine) shard_families.push_back(f.index);
  run_info["shard_families"] = shard_families;
  run_info["interrupted"] = !summary.complete;
  run_info["families_resumed_from_checkpoints"] = resumed;
  run_info["checkpoints"] = json{{"folder", config.checkpoint_dir.string()},
                                 {"written", checkpoint_stats.written.load()},
                                 {"bytes", checkpoint_stats.bytes.load()},
                                 {"seconds", static_cast<double>(checkpoint_stats.ns.load()) * 1e-9}};
  run_info["timing"] = timing;
  const std::vector<std::string> lines = all_lines(by_family);
  summary.files = write_outputs(config.out, assemble_csv(by_family), fits_csv(config, lines),
                                sidecar(config, infos, all.size(), run_info));
  return summary;
}

RunSummary merge(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out) {
  const auto start = std::chrono::steady_clock::now();
  if (shard_dirs.empty()) throw config_error("study merge: no shard folders given");
  std::optional<json> configuration, build;
  std::optional<Config> config;
  std::map<std::size_t, std::vector<std::string>> by_family;
  std::map<std::size_t, json> infos;
  json merged_from = json::array();
  json merged_timing = json::array();
  std::vector<std::string> unfinished;   // folders without drift.json
  std::map<int, std::string> shard_seen;  // shard number → its folder
  int shard_count = 0;
  for (const auto& dir : shard_dirs) {
    const auto side_path = dir / "drift.json";
    if (!std::filesystem::exists(side_path)) {
      unfinished.push_back(fmt::format("{} has no drift.json (has its shard finished? merge combines drift shards)", dir.string()));
      continue;
    }
    const json side = json::parse(read_file(side_path));
    if (side.at("run").at("interrupted").get<bool>())
      throw std::runtime_error(fmt::format("study merge: shard {} was interrupted; rerun it first (it resumes from its checkpoint)", dir.string()));
    {
      int si = 0, sn = 0;
      parse_shard(side.at("run").at("shard").get<std::string>(), si, sn);
      if (shard_count != 0 && sn != shard_count)
        throw std::runtime_error(fmt::format("study merge: {} is shard {}/{}, but {} is of {} shards", dir.string(), si, sn,
                                             shard_seen.begin()->second, shard_count));
      shard_count = sn;
      if (const auto it = shard_seen.find(si); it != shard_seen.end())
        throw std::runtime_error(fmt::format("study merge: shard {}/{} is given twice: {} and {}", si, sn, it->second, dir.string()));
      shard_seen[si] = dir.string();
    }
    json b;
    const json own_build = build_info_json();
    // The build must agree (same code, compiler and flags: same numbers). The machine is
    // provenance only — an array job runs its shards on different machines — so it is not
    // compared; each shard's is kept in merged_from (absent in shards from older builds).
    for (const auto& [k, v] : own_build.items())
      if (k != "machine") b[k] = side.at(k);
    if (!configuration) {
      configuration = side.at("configuration");
      build = b;
      config = config_from_json(*configuration);
    } else {
      if (side.at("configuration") != *configuration)
        throw std::runtime_error(fmt::format("study merge: {} belongs to a different sweep (its configuration differs from {})",
                                             dir.string(), shard_dirs.front().string()));
      if (b != *build)
        throw std::runtime_error(fmt::format("study merge: {} was written by a different build ({} vs {})", dir.string(),
                                             b.dump(), build->dump()));
    }
    merged_from.push_back(json{{"dir", dir.string()},
                               {"shard", side.at("run").at("shard")},
                               {"machine", side.contains("machine") ? side.at("machine") : json("unknown")},
                               {"seconds", side.at("run").value("seconds", 0.0)},
                               {"threads", side.at("run").value("threads", 0)}});
    // Each shard's per-family cost (ns per step of the reference, the self-check and each
    // policy's chain), so that the merged sidecar says what the sweep cost (run.timing).
    if (side.at("run").contains("timing"))
      for (const json& t : side.at("run").at("timing")) merged_timing.push_back(t);
    for (const json& info : side.at("reference").at("chains")) {
      const std::size_t idx = info.at("family").get<std::size_t>();
      if (infos.count(idx))
        throw std::runtime_error(fmt::format("study merge: chain family {} appears in two shards", idx));
      infos[idx] = info;
      by_family[idx];
    }
    // Rows belong to the family of their (scalar, representation, seed).
    std::map<std::string, std::size_t> family_of;
    for (const Family& f : families_of(*config))
      family_of[fmt::format("{},{},{}", to_string(f.scalar), to_string(f.rep), f.seed)] = f.index;
    const auto lines = split_lines(read_file(dir / "drift.csv"));
    if (lines.empty() || lines.front() + "\n" != csv_header())
      throw std::runtime_error(fmt::format("study merge: {}/drift.csv has no drift header", dir.string()));
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const auto f = split_csv_line(lines[i]);
      if (f.size() != 9) throw std::runtime_error(fmt::format("study merge: {}/drift.csv line {} is malformed", dir.string(), i + 1));
      const auto it = family_of.find(fmt::format("{},{},{}", f[1], f[2], f[5]));
      if (it == family_of.end() || !infos.count(it->second))
        throw std::runtime_error(fmt::format("study merge: {}/drift.csv line {} belongs to no chain of this shard", dir.string(), i + 1));
      by_family[it->second].push_back(lines[i] + "\n");
    }
  }
  if (!config) throw std::runtime_error("study merge: no shard has finished: " + fmt::format("{}", fmt::join(unfinished, "; ")));
  const std::size_t total = families_of(*config).size();
  std::vector<std::size_t> missing;
  std::set<int> missing_shards;
  for (std::size_t i = 0; i < total; ++i)
    if (!infos.count(i)) {
      missing.push_back(i);
      missing_shards.insert(static_cast<int>(i % static_cast<std::size_t>(shard_count)) + 1);
    }
  if (!missing.empty() || !unfinished.empty()) {
    std::string msg = "study merge: ";
    if (!missing.empty())
      msg += fmt::format("the shards do not cover the sweep: shard{} {} of {} missing ({} of {} chain families: {})",
                         missing_shards.size() == 1 ? "" : "s", fmt::join(missing_shards, ", "), shard_count, missing.size(),
                         total, fmt::join(missing, ", "));
    for (const std::string& u : unfinished) msg += (msg.ends_with(": ") ? "" : "; ") + u;
    throw std::runtime_error(msg);
  }
  std::vector<json> info_list;
  for (auto& [k, v] : infos) info_list.push_back(v);
  RunSummary summary;
  summary.families_total = summary.families_done = total;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json run_info;
  run_info["started_utc"] = utc_now_iso8601();
  run_info["seconds"] = summary.seconds;
  run_info["merged_from"] = merged_from;
  std::vector<json> timing(merged_timing.begin(), merged_timing.end());
  std::stable_sort(timing.begin(), timing.end(), [](const json& a, const json& b) {
    return std::tuple(a.value("scalar", std::string()), a.value("representation", std::string()), a.value("seed", 0)) <
           std::tuple(b.value("scalar", std::string()), b.value("representation", std::string()), b.value("seed", 0));
  });
  run_info["timing"] = timing;
  run_info["interrupted"] = false;
  // The sidecar is built by the same function as a run's: identical apart from `run`
  // (and the build fields, which were checked to agree, are this binary's — see README).
  json side = sidecar(*config, info_list, total, run_info);
  for (auto& [k, v] : build->items()) side[k] = v;
  summary.files = write_outputs(out, assemble_csv(by_family), fits_csv(*config, all_lines(by_family)), side);
  return summary;
}

}  // namespace rot::studies::drift

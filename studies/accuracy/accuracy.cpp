// The accuracy study's engine: tasks (one per operation and scalar), threads, statistics,
// the goal (within 2u of the correctly rounded floor), and the output files. See accuracy.hpp and README.md.
#include "accuracy/accuracy.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <chrono>

#include "accuracy/ops.hpp"
#include "common/interrupt.hpp"
#include "common/parallel.hpp"
#include "common/study_io.hpp"

namespace rot_study::accuracy {

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::uniform: return "uniform";
    case Kind::zero: return "zero";
    case Kind::pi: return "pi";
    case Kind::gimbal: return "gimbal";
    case Kind::antipodal: return "antipodal";
  }
  return "?";
}

// ---- metrics ------------------------------------------------------------------------------

namespace {
double small_or_atan2(const Mp& s, const Mp& c) {
  using std::atan2;
  if (!(s == s) || !(c == c)) return std::numeric_limits<double>::quiet_NaN();
  // tan θ = s/c; below 2^-10 the ratio itself is θ to a relative 3.2e-7 (θ²/3).
  if (s * Mp(1024) <= c) return to_double(Mp(s / c));
  return to_double(Mp(atan2(s, c)));
}

Mp vnorm(const Mp& x, const Mp& y, const Mp& z) {
  using std::sqrt;
  return Mp(sqrt(Mp(x * x + y * y + z * z)));
}
}  // namespace

double geodesic(const rot::Quaternion<Mp>& a, const rot::Quaternion<Mp>& b) {
  using std::abs;
  const rot::Quaternion<Mp> p = conjugate(a) * b;
  return 2 * small_or_atan2(vnorm(p.x, p.y, p.z), Mp(abs(p.w)));
}

double geodesic(const rot::Mat3<Mp>& a, const rot::Mat3<Mp>& b) {
  const rot::Mat3<Mp> m = transpose(a) * b;
  const Mp s = vnorm(Mp(m.m[2][1] - m.m[1][2]), Mp(m.m[0][2] - m.m[2][0]), Mp(m.m[1][0] - m.m[0][1]));
  const Mp c = Mp(m.m[0][0] + m.m[1][1] + m.m[2][2] - Mp(1));
  if (c <= Mp(0)) {
    using std::atan2;
    return to_double(Mp(atan2(s, c)));
  }
  return small_or_atan2(s, c);
}

double relative_error(const rot::Vec3<Mp>& a, const rot::Vec3<Mp>& b) {
  const Mp n = vnorm(b.x, b.y, b.z);
  const Mp e = vnorm(Mp(a.x - b.x), Mp(a.y - b.y), Mp(a.z - b.z));
  if (n == Mp(0)) return e == Mp(0) ? 0.0 : std::numeric_limits<double>::infinity();
  return to_double(Mp(e / n));
}

double relative_error(const rot::Quaternion<Mp>& a, const rot::Quaternion<Mp>& b) {
  using std::sqrt;
  const rot::Quaternion<Mp> d = a - b;
  const Mp n = Mp(sqrt(squared_norm(b)));
  const Mp e = Mp(sqrt(squared_norm(d)));
  if (n == Mp(0)) return e == Mp(0) ? 0.0 : std::numeric_limits<double>::infinity();
  return to_double(Mp(e / n));
}

double angle_error(const Mp& a, const Mp& b) {
  using std::abs;
  Mp d = Mp(a - b);
  const Mp two_pi = Mp(Mp(2) * mp_pi());
  // reduce to (−π, π]: angles are circular (π and −π are the same first angle).
  while (d > mp_pi()) d = Mp(d - two_pi);
  while (d <= Mp(-mp_pi())) d = Mp(d + two_pi);
  return to_double(Mp(abs(d)));
}

// ---- configuration ---------------------------------------------------------------------------

Config preset_config(const std::string& preset) {
  Config c;
  c.preset = preset;
  if (preset == "quick") {
    c.samples = 600;
    c.sweep_samples = 6;
    c.sweep_points_per_decade = 2;
  } else if (preset == "default") {
    // 100 000 per operation and scalar, what fits `make report`'s 10 minutes on 2 cores:
    // ~8.6 ms of CPU per input index over all 69 operations and 3 scalars (the 259-bit MPFR
    // reference and metrics are ~95% of it), 7 min 12 s on 2 idle cores (measured).
    // 10^6 (`make accuracy-full`, --samples 1000000) is ~2.4 h of CPU: see README.md.
    c.samples = 100000;
    c.sweep_samples = 64;
    c.sweep_points_per_decade = 4;
  } else {
    throw std::invalid_argument("unknown preset \"" + preset + "\" (expected quick or default)");
  }
  return c;
}

namespace {

std::vector<OpDesc> all_ops(const Config& config) {
  std::vector<OpDesc> ops;
  add_conversion_ops(ops);
  add_euler_ops(ops, config.sweep_sequences);
  add_peer_ops(ops);
  if (!config.only.empty()) {
    std::vector<OpDesc> kept;
    for (auto& op : ops)
      if (op.operation.find(config.only) != std::string::npos) kept.push_back(std::move(op));
    ops = std::move(kept);
  }
  return ops;
}

int scalar_index(const std::string& s) {
  if (s == "float") return 0;
  if (s == "double") return 1;
  if (s == "long-double") return 2;
  throw std::invalid_argument("unknown scalar \"" + s + "\" (expected float, double or long-double)");
}

long double scalar_u(int idx) {
  switch (idx) {
    case 0: return unit_roundoff<float>();
    case 1: return unit_roundoff<double>();
    default: return unit_roundoff<long double>();
  }
}

// Smallest distance of the `tiny` regime: 2^24 above the smallest normal of the scalar (so
// that sin(d/2) and the products of the generators stay normal), and not below 1e-300.
long double tiny_low(int idx) {
  long double m;
  switch (idx) {
    case 0: m = std::numeric_limits<float>::min(); break;
    case 1: m = std::numeric_limits<double>::min(); break;
    default: m = std::numeric_limits<long double>::min(); break;
  }
  m *= 16777216.0L;
  return std::max(m, 1e-300L);
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : s) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return h;
}

// The generator of one stream of inputs: a function of the seed and the stream's name only,
// so that results do not depend on the number of threads or on the order of the tasks.
std::mt19937_64 stream(std::uint64_t seed, const std::string& name) {
  return std::mt19937_64(splitmix64(seed ^ fnv1a(name)));
}

long double log_uniform(std::mt19937_64& rng, long double lo, long double hi) {
  const long double t = rot::uniform_01<long double>(rng);
  return std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo)));
}

long double draw_distance(std::mt19937_64& rng, Regime::Range range, long double u, long double tiny_lo) {
  switch (range) {
    case Regime::Range::none: return 0;
    case Regime::Range::small: return log_uniform(rng, u, 0.1L);
    case Regime::Range::tiny: return log_uniform(rng, tiny_lo, u);
    case Regime::Range::gimbal:
      if ((rng() & 15u) == 0) return 0;  // 1 in 16 exactly at lock (the rounded singular value)
      return log_uniform(rng, u, 0.1L);
  }
  return 0;
}

// The 99.9th percentile (nearest rank: the ⌈0.999 n⌉-th smallest) and the maximum.
void stats(std::vector<double>& v, double& max, double& p999, double& median) {
  if (v.empty()) {
    max = p999 = median = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const std::size_t n = v.size();
  std::size_t rank = static_cast<std::size_t>(std::ceil(0.999 * static_cast<double>(n)));
  if (rank < 1) rank = 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank - 1), v.end());
  p999 = v[rank - 1];
  max = *std::max_element(v.begin() + static_cast<std::ptrdiff_t>(rank - 1), v.end());
  const std::size_t mid = (n - 1) / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.begin() + static_cast<std::ptrdiff_t>(rank));
  median = v[mid];
}

struct Accum {
  std::vector<double> primary, angle;
  std::uint64_t count = 0, nans = 0, throws = 0;
  void add(const SampleError& e, long double u) {
    ++count;
    if (e.threw) {
      ++throws;
      return;
    }
    if (e.nan || !std::isfinite(e.primary)) {
      ++nans;
      return;
    }
    primary.push_back(static_cast<double>(e.primary / u));
    angle.push_back(static_cast<double>(e.angle / u));
  }
};

const char* scalar_names[3] = {"float", "double", "long-double"};

struct TaskOut {
  std::vector<Row> rows;
  std::vector<SweepRow> sweep;
};

void emit_table(TaskOut& out, const OpDesc& op, const std::string& scalar, std::size_t alg,
                const std::string& regime, Accum& a) {
  auto row = [&](const std::string& metric, double value) {
    out.rows.push_back({scalar, op.operation, op.algorithms[alg], regime, metric, value});
  };
  double mx, p, med;
  row("count", static_cast<double>(a.count));
  row("nan_count", static_cast<double>(a.nans));
  row("throw_count", static_cast<double>(a.throws));
  stats(a.primary, mx, p, med);
  row("max_u", mx);
  row("p999_u", p);
  if (op.euler) {
    row("backward_max_u", mx);
    row("backward_p999_u", p);
  }
  if (op.has_angle) {
    stats(a.angle, mx, p, med);
    row("angle_max_u", mx);
    row("angle_p999_u", p);
  }
}

void run_table(TaskOut& out, const OpDesc& op, int sidx, const Config& config) {
  const std::string scalar = scalar_names[sidx];
  const long double u = scalar_u(sidx), tlo = tiny_low(sidx);
  const std::size_t nalg = op.algorithms.size();
  const std::uint64_t per = (config.samples + op.regimes.size() - 1) / op.regimes.size();
  std::vector<Accum> all(nalg);
  for (const Regime& regime : op.regimes) {
    const std::string& name = op.stream.empty() ? op.operation : op.stream;
    std::mt19937_64 rng = stream(config.seed, name + "|" + scalar + "|" + regime.name);
    std::vector<Accum> acc(nalg);
    for (std::uint64_t n = 0; n < per; ++n) {
      const long double d = draw_distance(rng, regime.range, u, tlo);
      const Errors e = op.eval[static_cast<std::size_t>(sidx)](rng, regime.kind, d);
      for (std::size_t a = 0; a < nalg; ++a) {
        acc[a].add(e.e[a], u);
        all[a].add(e.e[a], u);
      }
    }
    for (std::size_t a = 0; a < nalg; ++a) emit_table(out, op, scalar, a, regime.name, acc[a]);
  }
  for (std::size_t a = 0; a < nalg; ++a) emit_table(out, op, scalar, a, "all", all[a]);
}

// Distances from 1e-1 down to 4u, `ppd` per decade, log-spaced (the last one exactly 4u).
std::vector<long double> sweep_distances(long double u, int ppd) {
  std::vector<long double> d;
  const long double lo = 4 * u;
  for (int k = 0;; ++k) {
    const long double x = std::pow(10.0L, -1.0L - static_cast<long double>(k) / ppd);
    if (x < lo * 1.0001L) break;
    d.push_back(x);
  }
  d.push_back(lo);
  return d;
}

void run_sweep(TaskOut& out, const OpDesc& op, int sidx, const Config& config) {
  const std::string scalar = scalar_names[sidx];
  const long double u = scalar_u(sidx);
  const std::size_t nalg = op.algorithms.size();
  for (const Kind kind : op.sweeps) {
    std::mt19937_64 rng = stream(config.seed, op.operation + "|" + scalar + "|sweep|" + kind_name(kind));
    for (const long double d : sweep_distances(u, config.sweep_points_per_decade)) {
      std::vector<Accum> acc(nalg);
      for (std::uint64_t n = 0; n < config.sweep_samples; ++n) {
        const Errors e = op.eval[static_cast<std::size_t>(sidx)](rng, kind, d);
        for (std::size_t a = 0; a < nalg; ++a) acc[a].add(e.e[a], u);
      }
      for (std::size_t a = 0; a < nalg; ++a) {
        auto row = [&](const std::string& metric, double value) {
          out.sweep.push_back({scalar, op.operation, op.algorithms[a], kind_name(kind),
                               static_cast<double>(d), metric, value});
        };
        double mx, p, med;
        stats(acc[a].primary, mx, p, med);
        row("max_u", mx);
        row("median_u", med);
        if (op.euler) row("backward_max_u", mx);
        if (op.has_angle) {
          stats(acc[a].angle, mx, p, med);
          row("angle_max_u", mx);
        }
        row("nan_count", static_cast<double>(acc[a].nans + acc[a].throws));
      }
    }
  }
}

}  // namespace

std::vector<std::string> operation_names(const Config& config) {
  std::vector<std::string> names;
  for (const auto& op : all_ops(config)) names.push_back(op.operation);
  return names;
}

Result run(const Config& config,
           const std::function<void(std::size_t, std::size_t, const std::string&)>& progress) {
  // Validate everything before any work.
  std::vector<int> scalars;
  for (const auto& s : config.scalars) scalars.push_back(scalar_index(s));
  if (scalars.empty()) throw std::invalid_argument("no scalar selected");
  if (config.samples == 0) throw std::invalid_argument("--samples must be at least 1");
  if (config.sweep_points_per_decade < 1) throw std::invalid_argument("sweep points per decade must be at least 1");
  for (const auto& s : config.sweep_sequences) {
    const rot::EulerSequence seq = rot::parse_euler_sequence(s);  // throws naming the text
    if (!seq.intrinsic)
      throw std::invalid_argument("sweep sequence \"" + s + "\": only the 12 intrinsic sequences are studied");
  }
  const std::vector<OpDesc> ops = all_ops(config);
  if (ops.empty()) throw std::invalid_argument("no operation matches \"" + config.only + "\"");

  struct Task {
    std::size_t op;
    int scalar;
    bool sweep;
  };
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < ops.size(); ++i)
    for (int s : scalars) {
      tasks.push_back({i, s, false});
      if (!ops[i].sweeps.empty() && config.sweep_samples > 0) tasks.push_back({i, s, true});
    }
  // Each task writes only its own slot; the output order is the task order, whatever the
  // scheduling, so the files do not depend on the number of threads.
  std::vector<TaskOut> outs(tasks.size());
  std::vector<char> finished(tasks.size(), 0);
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  const auto t0 = std::chrono::steady_clock::now();
  const unsigned threads = config.threads ? config.threads : rot::studies::hardware_threads();
  rot::studies::parallel_for(tasks.size(), threads, [&](std::size_t k) {
    if (rot::studies::interrupt_requested()) return;  // Ctrl-C: finish what runs, start nothing
    const Task& t = tasks[k];
    if (t.sweep)
      run_sweep(outs[k], ops[t.op], t.scalar, config);
    else
      run_table(outs[k], ops[t.op], t.scalar, config);
    finished[k] = 1;
    const std::size_t n = ++done;
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress(n, tasks.size(), ops[t.op].operation + " " + scalar_names[t.scalar] + (t.sweep ? " sweep" : ""));
    }
  });

  Result result;
  for (std::size_t k = 0; k < tasks.size(); ++k) result.interrupted = result.interrupted || !finished[k];
  for (auto& o : outs) {
    result.rows.insert(result.rows.end(), o.rows.begin(), o.rows.end());
    result.sweep.insert(result.sweep.end(), o.sweep.begin(), o.sweep.end());
  }
  result.operations = ops.size();
  result.inputs_per_operation = 0;
  for (const auto& r : result.rows)
    if (r.regime == "all" && r.metric == "count") {
      result.inputs_per_operation = static_cast<std::uint64_t>(r.value);
      break;
    }
  // The goal (issue 19): per library algorithm (not naive), in double, the worst over every
  // regime within 2u of the floor — the correctly rounded reference's worst over the same
  // regimes, which no algorithm returning doubles can beat (issue 5's 4u goal sat below the
  // floor of the Euler and rotation-vector outputs, 4.1–6 u, and above others); the peers_
  // comparisons are not library operations (their rot rows repeat a library op's inputs).
  // A formula as written (OpDesc::as_written: src/lecture, outside the library) gets its goal
  // computed and listed with the reason, outside held / held_met.
  for (const auto& op : ops)
    for (const auto& alg : op.algorithms) {
      if (op.peers) continue;
      if (alg.rfind("naive", 0) == 0 || alg == "correctly-rounded") continue;
      Goal g{op.operation, alg, 0, "", 0, 0, false, 0, ""};
      if (const auto it = op.as_written.find(alg); it != op.as_written.end()) g.as_written = it->second;
      bool seen = false;
      for (const auto& r : result.rows) {
        if (r.scalar != "double" || r.operation != op.operation || r.algorithm != alg || r.regime == "all") continue;
        seen = true;
        // NaN (no finite sample in the regime) counts as the worst.
        if (r.metric == "max_u" && (g.worst_regime.empty() || std::isnan(r.value) || r.value > g.worst_u)) {
          if (!std::isnan(g.worst_u)) {
            g.worst_u = r.value;
            g.worst_regime = r.regime;
          }
        }
        if (r.metric == "nan_count") g.nan_count += static_cast<std::uint64_t>(r.value);
        if (r.metric == "throw_count") g.throw_count += static_cast<std::uint64_t>(r.value);
      }
      if (!seen) continue;
      // The floor: the correctly rounded reference's worst error over the same regimes.
      for (const auto& r : result.rows)
        if (r.scalar == "double" && r.operation == op.operation && r.algorithm == "correctly-rounded" &&
            r.regime != "all" && r.metric == "max_u" && r.value > g.floor_u)
          g.floor_u = r.value;
      g.met = g.worst_u <= g.floor_u + kGoalAboveFloorU && g.nan_count == 0 && g.throw_count == 0;
      if (g.as_written.empty()) {
        ++result.held;
        result.held_met += g.met ? 1 : 0;
      }
      result.goals.push_back(g);
    }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

// ---- output ------------------------------------------------------------------------------

namespace {
std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return rot::studies::format_value(v);
}
}  // namespace

std::string accuracy_csv(const Result& result) {
  std::string s = "study,scalar,operation,algorithm,regime,metric,value\n";
  for (const auto& r : result.rows)
    s += "accuracy," + r.scalar + "," + r.operation + "," + r.algorithm + "," + r.regime + "," + r.metric + "," +
         number(r.value) + "\n";
  return s;
}

std::string sweep_csv(const Result& result) {
  std::string s = "study,scalar,operation,algorithm,singularity,distance,metric,value\n";
  for (const auto& r : result.sweep) {
    s += "accuracy," + r.scalar + "," + r.operation + "," + r.algorithm + "," + r.singularity + "," +
         number(r.distance) + "," +
         r.metric + "," + number(r.value) + "\n";
  }
  return s;
}

nlohmann::ordered_json sidecar(const Result& result, const Config& config, const std::string& start_time) {
  nlohmann::ordered_json j;
  j["study"] = "accuracy";
  j["build"] = rot::studies::build_info_json();
  j["start_time"] = start_time;
  j["run_time_seconds"] = result.seconds;
  j["interrupted"] = result.interrupted;
  j["seeds"] = {config.seed};
  j["configuration"] = {{"preset", config.preset},
                        {"samples_per_operation", config.samples},
                        {"sweep_samples_per_point", config.sweep_samples},
                        {"sweep_points_per_decade", config.sweep_points_per_decade},
                        {"scalars", config.scalars},
                        {"sweep_sequences", config.sweep_sequences},
                        {"threads", config.threads ? config.threads : std::thread::hardware_concurrency()},
                        {"only", config.only}};
  j["reference"] = "the same library algorithm in MPFR, 77 decimal digits (259 bits), on the exactly promoted input";
  j["reference_precision_bits"] = static_cast<int>(mpfr_get_prec(Mp(0).backend().data()));
  j["u"] = "unit roundoff epsilon/2: 2^-24 float, 2^-53 double, 2^-64 long double";
  j["euler_sequences"] = "the 12 intrinsic sequences (extrinsic abc = intrinsic CBA with the angles reversed)";
  j["operations"] = result.operations;
  j["inputs_per_operation_per_scalar"] = result.inputs_per_operation;
  j["metrics"] = {
      {"rotation outputs", "geodesic angle between the output rotation and the reference (quaternions: scale-invariant; matrices: skew part of R_ref^T R)"},
      {"axis-angle and rotation-vector outputs", "geodesic angle between the rotations rebuilt in MPFR; angle_* is the error of the angle"},
      {"vector outputs", "relative error |v - v_ref| / |v_ref|; quaternion_exp: relative 4-vector error; quaternion_log: max(relative error of the vector part, absolute error of ln|q|)"},
      {"scalar angle outputs", "absolute error in radians"},
      {"Euler outputs", "max_u = backward_max_u: geodesic distance between the input rotation and the rotation rebuilt in MPFR from the returned angles; angle_*: largest circular error of the three angles"}};
  nlohmann::ordered_json goals = nlohmann::ordered_json::array();
  for (const auto& g : result.goals) {
    nlohmann::ordered_json e = {{"operation", g.operation}, {"algorithm", g.algorithm}, {"worst_max_u", g.worst_u},
                                {"worst_regime", g.worst_regime}, {"nan_count", g.nan_count},
                                {"throw_count", g.throw_count}, {"correctly_rounded_max_u", g.floor_u}, {"met", g.met}};
    if (!g.as_written.empty()) e["as_written"] = g.as_written;
    goals.push_back(std::move(e));
  }
  // met / of count the library's operations; the formulas as written (as_written, with the
  // reason: src/lecture, outside the library) are listed with their own met but not counted.
  j["goal"] = {{"statement", "every library operation within 2 u of the correctly rounded floor (max_u, double, the worst over the regimes against the floor's worst), no NaN, nothing thrown; the formulas as written (src/lecture/forms.hpp, outside the library: the lecture's, and the peers' plain rotation) are measured and listed, not held to it"},
               {"met", result.held_met},
               {"of", result.held},
               {"all_met", result.held_met == result.held},
               {"as_written_listed", result.goals.size() - result.held},
               {"per_operation", goals}};
  return j;
}

void write(const Result& result, const Config& config, const std::string& dir, const std::string& start_time) {
  const std::filesystem::path d(dir);
  rot::studies::write_file_atomically(d / "accuracy.csv", accuracy_csv(result));
  rot::studies::write_file_atomically(d / "accuracy_sweep.csv", sweep_csv(result));
  rot::studies::write_file_atomically(d / "accuracy.json", sidecar(result, config, start_time).dump(2) + "\n");
}

}  // namespace rot_study::accuracy

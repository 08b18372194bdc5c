// The Reynolds 2020 reproduction (reynolds.hpp, README.md): generate (n uniform rotations per
// trial, from a seed per trial) → run (the palindromic chain, per series) → measure (angle,
// norm error; max and RMS over his trial schedule) → compare (his published arrays) → write
// (reynolds.csv, reynolds_compare.csv, reynolds.json, atomically).
#include "reynolds/reynolds.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <cstdio>
#include <set>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/interrupt.hpp"
#include "common/parallel.hpp"
#include "common/study_io.hpp"
#include "lecture/forms.hpp"
#include "rot/convert.hpp"
#include "rot/matrix.hpp"
#include "rot/quaternion.hpp"
#include "rot/random.hpp"

#ifndef ROT_REYNOLDS_PUBLISHED_CSV
#define ROT_REYNOLDS_PUBLISHED_CSV "data/reynolds2020/published.csv"
#endif

namespace rot::studies::reynolds {

namespace {

using json = nlohmann::ordered_json;
using L = long double;
constexpr double kDegPerRad = 57.295779513082320876798154814105;

template <class S>
constexpr double unit_roundoff() {
  return std::ldexp(1.0, -std::numeric_limits<S>::digits);
}

// One 64-bit seed per (seed, x, trial): SplitMix64's finalizer over the three, so that every
// trial is its own stream and the result does not depend on how trials are spread over threads.
std::uint64_t trial_seed(std::uint64_t seed, int x, std::int64_t trial) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(x) << 56) ^ static_cast<std::uint64_t>(trial);
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Marsaglia's method (G. Marsaglia, "Choosing a point from the surface of a sphere", Ann. Math.
// Statist. 43(2), 1972, for S³): (x1, x2) and (x3, x4) uniform in the unit disc by rejection,
// s1 = x1² + x2², s2 = x3² + x4², q = (x1, x2, x3·t, x4·t) with t = √((1 − s1)/s2) — the kind
// of generator Reynolds used (a disc by rejection), here in the scalar S with rot's uniforms.
template <class S>
Quaternion<S> marsaglia_rotation(std::mt19937_64& rng) {
  auto disc = [&rng](S& a, S& b) {
    S s;
    do {
      a = S(S(2) * uniform_01<S>(rng) - S(1));
      b = S(S(2) * uniform_01<S>(rng) - S(1));
      s = S(a * a + b * b);
    } while (s >= S(1) || s == S(0));
    return s;
  };
  S x1, x2, x3, x4;
  const S s1 = disc(x1, x2);
  const S s2 = disc(x3, x4);
  const S t = std::sqrt(S(S(S(1) - s1) / s2));
  return {x1, x2, S(x3 * t), S(x4 * t)};
}

struct Measure {
  double angle = 0;       // rad
  double norm_error = 0;  // quaternions only
};

template <class S>
Measure measure(const Quaternion<S>& q) {
  const L w = q.w, x = q.x, y = q.y, z = q.z;
  const L v = std::sqrt(x * x + y * y + z * z);
  return {static_cast<double>(2 * std::atan2(v, std::fabs(w))),
          static_cast<double>(std::fabs(1 - std::sqrt(v * v + w * w)))};
}

template <class S>
Measure measure(const Mat3<S>& m) {
  const L a = L(m.m[2][1]) - L(m.m[1][2]), b = L(m.m[0][2]) - L(m.m[2][0]), c = L(m.m[1][0]) - L(m.m[0][1]);
  const L t = 1 + L(m.m[0][0]) + L(m.m[1][1]) + L(m.m[2][2]);
  return {static_cast<double>(2 * std::atan2(std::sqrt(a * a + b * b + c * c), t)), 0.0};
}

enum class Kind { quaternion, quaternion_norm, matrix };

struct SeriesInfo {
  std::string name;
  Kind kind;
  bool is_float;
};

const std::vector<SeriesInfo>& series_table() {
  static const std::vector<SeriesInfo> t{{"quaternion-float", Kind::quaternion, true},
                                         {"quaternion-float-norm", Kind::quaternion_norm, true},
                                         {"matrix-float", Kind::matrix, true},
                                         {"quaternion-double", Kind::quaternion, false},
                                         {"matrix-double", Kind::matrix, false}};
  return t;
}

const SeriesInfo& info(const std::string& name) {
  for (const auto& s : series_table())
    if (s.name == name) return s;
  throw config_error("unknown series '" + name + "'");
}

// One trial of one series: the palindromic chain over the steps R.
enum class Variant { none, lost_conjugate, wrong_order };

template <class S>
Measure run_trial(Kind kind, Variant variant, const std::vector<Quaternion<S>>& R, std::vector<Mat3<S>>& M) {
  if (kind == Kind::matrix) {
    M.resize(R.size());
    for (std::size_t i = 0; i < R.size(); ++i) M[i] = to_matrix(R[i]);
    Mat3<S> m = Mat3<S>::identity();
    for (const auto& mi : M) m = mi * m;
    for (const auto& mi : M)
      m = variant == Variant::none ? m * transpose(mi) : variant == Variant::lost_conjugate ? m * mi : transpose(mi) * m;
    return measure(m);
  }
  // The quaternion products are the plain Hamilton product (lecture::hamilton: 16
  // multiplications and 12 additions, each rounded), as Reynolds' and the peers' code computes
  // them; rot's operator* is compensated in double (quaternion.hpp) and is not what his arrays
  // measure.
  const auto mul = [](const Quaternion<S>& a, const Quaternion<S>& b) { return lecture::hamilton(a, b); };
  Quaternion<S> q{S(1), S(0), S(0), S(0)};
  const bool norm = kind == Kind::quaternion_norm;
  for (const auto& r : R) {
    q = mul(r, q);
    if (norm) q = normalize(q);
  }
  for (const auto& r : R) {
    q = variant == Variant::none ? mul(q, conjugate(r)) : variant == Variant::lost_conjugate ? mul(q, r) : mul(conjugate(r), q);
    if (norm) q = normalize(q);
  }
  return measure(q);
}

// His schedule for one series at one level, fed the trials in order.
struct Schedule {
  std::int64_t remaining = 0;
  int extension = 0;
  bool track_norm = true;
  std::int64_t trials = 0;
  double max_angle = 0, max_norm = 0, first_angle = 0;
  long double sum_sq = 0;
  bool done() const { return remaining == 0; }
  void feed(const Measure& m) {
    --remaining;
    if (trials == 0) first_angle = m.angle;
    ++trials;
    sum_sq += static_cast<long double>(m.angle) * m.angle;
    if (track_norm && m.norm_error > max_norm) {
      max_norm = m.norm_error;
      remaining += extension;
    }
    if (m.angle > max_angle) {
      max_angle = m.angle;
      remaining += extension;
    }
  }
};

// Every series of one scalar at level x; trials in parallel batches, fed to each series'
// schedule in trial order (so the bytes do not depend on the threads).
template <class S>
bool run_level(const Config& c, const std::vector<const SeriesInfo*>& series, int x, unsigned threads,
               std::vector<Level>& out) {
  const std::int64_t n = std::int64_t(1) << x;
  const Variant variant = c.variant == "lost-conjugate" ? Variant::lost_conjugate
                          : c.variant == "wrong-order"  ? Variant::wrong_order
                                                        : Variant::none;
  std::vector<Schedule> sched(series.size());
  for (std::size_t k = 0; k < series.size(); ++k) {
    sched[k].remaining = ((std::int64_t(1) << c.budget_log2) - 1) >> x;
    sched[k].extension = c.extension;
    sched[k].track_norm = series[k]->kind != Kind::matrix;
  }
  const std::int64_t batch = std::clamp<std::int64_t>(std::int64_t(1) << std::max(0, 18 - x), 8 * std::int64_t(threads), 65536);
  std::vector<std::vector<Measure>> results(series.size(), std::vector<Measure>(static_cast<std::size_t>(batch)));
  std::int64_t start = 0;
  auto active = [&] {
    for (const auto& s : sched)
      if (!s.done()) return true;
    return false;
  };
  while (active()) {
    if (interrupt_requested()) return false;
    std::vector<bool> live(series.size());
    std::int64_t need = 0;  // no more trials than the longest schedule still asks for
    for (std::size_t k = 0; k < series.size(); ++k) {
      live[k] = !sched[k].done();
      need = std::max(need, sched[k].remaining);
    }
    const std::int64_t count = std::min(batch, need);
    parallel_for(static_cast<std::size_t>(count), threads, [&](std::size_t b) {
      thread_local std::vector<Quaternion<S>> R;
      thread_local std::vector<Mat3<S>> M;
      std::mt19937_64 rng(trial_seed(c.seed, x, start + static_cast<std::int64_t>(b)));
      R.resize(static_cast<std::size_t>(n));
      for (auto& r : R) r = c.generator == "marsaglia" ? marsaglia_rotation<S>(rng) : random_rotation<S>(rng);
      for (std::size_t k = 0; k < series.size(); ++k)
        if (live[k]) results[k][b] = run_trial<S>(series[k]->kind, variant, R, M);
    });
    for (std::size_t k = 0; k < series.size(); ++k)
      for (std::int64_t b = 0; b < count && !sched[k].done(); ++b) sched[k].feed(results[k][static_cast<std::size_t>(b)]);
    start += count;
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    Level l;
    l.series = series[k]->name;
    l.x = x;
    l.products = 2 * n - 1;
    l.trials = sched[k].trials;
    l.max_angle_rad = sched[k].max_angle;
    l.rms_angle_rad = static_cast<double>(std::sqrt(sched[k].sum_sq / static_cast<long double>(sched[k].trials)));
    l.first_angle_rad = sched[k].first_angle;
    l.max_norm_error = sched[k].max_norm;
    out.push_back(l);
  }
  return true;
}

struct Published {
  std::string series, metric;
  int x;
  std::int64_t products;
  double value;
};

std::vector<Published> read_published(const std::filesystem::path& p) {
  const auto lines = split_lines(read_file(p));
  if (lines.empty() || lines[0] != "series,x,products,metric,value")
    throw std::runtime_error(p.string() + ": expected the header series,x,products,metric,value");
  std::vector<Published> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const auto f = split_csv_line(lines[i]);
    if (f.size() != 5) throw std::runtime_error(fmt::format("{}:{}: expected 5 fields", p.string(), i + 1));
    try {
      out.push_back({std::string(f[0]), std::string(f[3]), std::stoi(std::string(f[1])), std::stoll(std::string(f[2])),
                     std::stod(std::string(f[4]))});
    } catch (const std::exception&) {
      throw std::runtime_error(fmt::format("{}:{}: not a number in '{}'", p.string(), i + 1, lines[i]));
    }
  }
  return out;
}

// Which of his series each of ours is compared with, and whether the arithmetic is the same:
// his program's header says the data were made with clang -O3 -ffast-math -march=haswell
// (FMA contraction) except the no-fma traces; rot is built for x86-64 without FMA.
struct Pairing {
  std::string ours, his, metric;
  bool same_arithmetic;
  std::string note;
};
const std::vector<Pairing>& pairings() {
  static const std::vector<Pairing> p{
      {"quaternion-float", "quaternion-float-nofma", "angle", true, "his no-fma trace: contraction off, as rot's build"},
      {"quaternion-float", "quaternion-float", "angle", false, "his unity trace: -ffast-math, FMA contraction"},
      {"quaternion-float", "quaternion-float", "norm_error", false, "his magnitude error (unity build)"},
      {"quaternion-float-norm", "quaternion-float-norm", "angle", false, "normalized after every product; his with FMA contraction"},
      {"matrix-float", "matrix-float-nofma", "angle", true, "his matrix no-fma trace"},
      {"matrix-float", "matrix-float", "angle", false, "his matrix trace (FMA contraction)"},
      {"quaternion-double", "quaternion-double", "angle", false, "his binary64 trace (FMA contraction)"}};
  return p;
}

std::string num(double v) { return format_value(v); }

}  // namespace

std::vector<std::string> all_series() {
  std::vector<std::string> out;
  for (const auto& s : series_table()) out.push_back(s.name);
  return out;
}

std::vector<std::string> parse_series(std::string_view text) {
  std::set<std::string> want;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string name(text.substr(pos, comma - pos));
    if (name.empty()) throw config_error("--series: an empty name in '" + std::string(text) + "'");
    bool known = false;
    for (const auto& s : series_table()) known = known || s.name == name;
    if (!known) {
      std::string names;
      for (const auto& s : series_table()) names += (names.empty() ? "" : ", ") + s.name;
      throw config_error("--series: unknown series '" + name + "' (known: " + names + ")");
    }
    want.insert(name);
    pos = comma + 1;
  }
  std::vector<std::string> out;
  for (const auto& s : series_table())
    if (want.count(s.name)) out.push_back(s.name);
  return out;
}

std::filesystem::path default_published_csv() { return ROT_REYNOLDS_PUBLISHED_CSV; }

Config preset_config(std::string_view name) {
  Config c;
  c.series = all_series();
  c.published = default_published_csv();
  if (name == "default") {
    c.preset = "default";
    return c;
  }
  if (name == "quick") {
    c.preset = "quick";
    c.max_power = 8;
    c.budget_log2 = 14;
    c.extension = 16;
    return c;
  }
  throw config_error("--preset: unknown preset '" + std::string(name) + "' (known: default, quick)");
}

void validate(const Config& c) {
  if (c.max_power < 1 || c.max_power > 20)
    throw config_error(fmt::format("--max-power {}: must be in 1 … 20 (n = 2^x rotations per trial)", c.max_power));
  if (c.budget_log2 < c.max_power || c.budget_log2 > 40)
    throw config_error(fmt::format("--budget-log2 {}: must be in --max-power ({}) … 40, so that every level has a trial",
                                   c.budget_log2, c.max_power));
  if (c.extension < 0 || c.extension > 1 << 20)
    throw config_error(fmt::format("--extension {}: must be in 0 … 1048576", c.extension));
  if (c.series.empty()) throw config_error("--series: no series");
  for (const auto& s : c.series) (void)info(s);
  if (c.generator != "shoemake" && c.generator != "marsaglia")
    throw config_error("--generator: unknown generator '" + c.generator + "' (known: shoemake, marsaglia)");
  if (!c.variant.empty() && c.variant != "lost-conjugate" && c.variant != "wrong-order")
    throw config_error("unknown variant '" + c.variant + "' (known: lost-conjugate, wrong-order)");
  if (!std::filesystem::exists(c.published))
    throw config_error("--published: " + c.published.string() + " does not exist (the published arrays, data/reynolds2020/published.csv)");
}

RunSummary run(const Config& c) {
  validate(c);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string started = utc_now_iso8601();
  const std::vector<Published> published = read_published(c.published);
  const unsigned threads = c.threads ? c.threads : hardware_threads();
  RunSummary summary;
  std::vector<const SeriesInfo*> floats, doubles;
  for (const auto& s : c.series) (info(s).is_float ? floats : doubles).push_back(&info(s));
  const bool tty = ::isatty(2) != 0;
  for (int x = 1; x <= c.max_power; ++x) {
    if (tty) std::fprintf(stderr, "\rstudy reynolds: level x = %d of %d (%.0f s)   ", x, c.max_power,
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (!floats.empty() && !run_level<float>(c, floats, x, threads, summary.levels)) summary.complete = false;
    if (summary.complete && !doubles.empty() && !run_level<double>(c, doubles, x, threads, summary.levels)) summary.complete = false;
    if (!summary.complete) break;
  }
  if (tty) std::fprintf(stderr, "\n");
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!summary.complete) return summary;
  std::stable_sort(summary.levels.begin(), summary.levels.end(), [](const Level& a, const Level& b) {
    auto rank = [](const std::string& s) {
      const auto& t = series_table();
      return std::find_if(t.begin(), t.end(), [&](const SeriesInfo& i) { return i.name == s; }) - t.begin();
    };
    return std::pair(rank(a.series), a.x) < std::pair(rank(b.series), b.x);
  });

  auto u_of = [](const std::string& series) { return info(series).is_float ? unit_roundoff<float>() : unit_roundoff<double>(); };
  auto c_of = [](double angle, std::int64_t products, double u) { return angle / (std::sqrt(double(products)) * u); };

  std::string csv = csv_line({"study", "series", "generator", "x", "products", "trials", "max_angle_deg", "rms_angle_deg",
                              "first_angle_deg", "max_norm_error", "c_max", "c_rms"});
  for (const auto& l : summary.levels) {
    const double u = u_of(l.series);
    csv += csv_line({"reynolds", l.series, c.generator, std::to_string(l.x), std::to_string(l.products), std::to_string(l.trials),
                     num(l.max_angle_rad * kDegPerRad), num(l.rms_angle_rad * kDegPerRad), num(l.first_angle_rad * kDegPerRad),
                     num(l.max_norm_error), num(c_of(l.max_angle_rad, l.products, u)), num(c_of(l.rms_angle_rad, l.products, u))});
  }

  // The comparison with his published values, level by level.
  std::string cmp = csv_line({"study", "ours", "his", "metric", "same_arithmetic", "x", "products", "his_value", "our_max",
                              "our_rms", "ratio_max", "ratio_rms"});
  json comparison = json::object();
  for (const auto& p : pairings()) {
    if (std::find(c.series.begin(), c.series.end(), p.ours) == c.series.end()) continue;
    const std::string his_metric = p.metric == "angle" ? "angle_deg" : "norm_error";
    std::vector<double> ratios_max, ratios_rms;
    json levels = json::array();
    for (const auto& l : summary.levels) {
      if (l.series != p.ours) continue;
      const Published* his = nullptr;
      for (const auto& h : published)
        if (h.series == p.his && h.metric == his_metric && h.x == l.x) his = &h;
      if (!his) continue;
      if (his->products != l.products)
        throw std::runtime_error(fmt::format("{}: x = {} has {} products, ours {}", c.published.string(), l.x, his->products, l.products));
      const double ours_max = p.metric == "angle" ? l.max_angle_rad * kDegPerRad : l.max_norm_error;
      const double ours_rms = p.metric == "angle" ? l.rms_angle_rad * kDegPerRad : std::nan("");
      const double rmax = ours_max / his->value, rrms = ours_rms / his->value;
      ratios_max.push_back(rmax);
      if (std::isfinite(rrms)) ratios_rms.push_back(rrms);
      cmp += csv_line({"reynolds", p.ours, p.his, p.metric, p.same_arithmetic ? "true" : "false", std::to_string(l.x),
                       std::to_string(l.products), num(his->value), num(ours_max), std::isfinite(ours_rms) ? num(ours_rms) : "",
                       num(rmax), std::isfinite(rrms) ? num(rrms) : ""});
    }
    if (ratios_max.empty()) continue;
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t m = v.size() / 2;
      return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
    };
    json e = {{"ours", p.ours}, {"his", p.his}, {"metric", p.metric}, {"same_arithmetic", p.same_arithmetic}, {"note", p.note},
              {"levels", ratios_max.size()},
              {"ratio_max_median", median(ratios_max)},
              {"ratio_max_min", *std::min_element(ratios_max.begin(), ratios_max.end())},
              {"ratio_max_max", *std::max_element(ratios_max.begin(), ratios_max.end())}};
    if (!ratios_rms.empty()) e["ratio_rms_median"] = median(ratios_rms);
    comparison[p.ours + "_vs_" + p.his + "_" + p.metric] = e;
    summary.headline.push_back(fmt::format("{} vs his {} ({}): our max / his value, median over x = {:.2f} [{:.2f}, {:.2f}]",
                                           p.ours, p.his, p.metric, median(ratios_max), e["ratio_max_min"].get<double>(),
                                           e["ratio_max_max"].get<double>()));
  }

  // The explanation's numbers: per series, at the last level and over all levels, the factor
  // between his statistic (the max over his trials) and the drift study's (the RMS).
  json factors = json::object();
  for (const auto& s : c.series) {
    std::vector<double> ratio;
    const Level* last = nullptr;
    const double u = u_of(s);
    double c_rms_sum = 0;  // the RMS constant averaged over the levels x >= 4 (a steadier estimate)
    int c_rms_n = 0;
    for (const auto& l : summary.levels)
      if (l.series == s) {
        ratio.push_back(l.max_angle_rad / l.rms_angle_rad);
        last = &l;
        if (l.x >= 4) {
          c_rms_sum += c_of(l.rms_angle_rad, l.products, u);
          ++c_rms_n;
        }
      }
    if (!last) continue;
    factors[s] = {{"x", last->x}, {"products", last->products}, {"trials", last->trials},
                  {"max_angle_deg", last->max_angle_rad * kDegPerRad}, {"rms_angle_deg", last->rms_angle_rad * kDegPerRad},
                  {"c_max", c_of(last->max_angle_rad, last->products, u)}, {"c_rms", c_of(last->rms_angle_rad, last->products, u)},
                  {"max_over_rms", last->max_angle_rad / last->rms_angle_rad},
                  {"max_over_rms_first_level", ratio.front()}, {"first_level_trials", summary.levels.front().trials}};
    if (c_rms_n) factors[s]["c_rms_mean_x_ge_4"] = c_rms_sum / c_rms_n;
    if (info(s).kind != Kind::matrix) factors[s]["max_norm_error"] = last->max_norm_error;
  }
  // His constant at the last level, per published series: value/(√products · u).
  json his_c = json::object();
  for (const auto& h : published)
    if (h.metric == "angle_deg" && h.x == c.max_power) {
      const double u = h.series.find("double") != std::string::npos ? unit_roundoff<double>() : unit_roundoff<float>();
      his_c[h.series] = c_of(h.value / kDegPerRad, h.products, u);
    }

  json j;
  j["study"] = "reynolds";
  const json build = build_info_json();
  for (const auto& [k, v] : build.items()) j[k] = v;
  j["configuration"] = {{"preset", c.preset}, {"max_power", c.max_power}, {"budget_log2", c.budget_log2},
                        {"extension", c.extension}, {"series", c.series}, {"generator", c.generator}, {"seed", c.seed},
                        {"published", c.published.filename().string()}};
  if (!c.variant.empty()) j["configuration"]["variant"] = c.variant;
  j["definitions"] = {
      {"test", "n = 2^x uniform random rotations R_i; Q <- R_i Q for i = 1..n from Q = 1, then Q <- Q R_i* for i = 1..n "
               "(matrices: M <- M_i M, then M <- M M_i^T); 2n - 1 inexact products; exact result: a positive multiple of "
               "the identity (R R* = |R|^2, A A^T symmetric), so the rounding of the inputs cancels exactly"},
      {"angle", "2 atan2(|v|, |w|) of the final quaternion; matrices: 2 atan2(|(m21-m12, m02-m20, m10-m01)|, 1 + trace); "
                "long double"},
      {"norm_error", "|1 - |Q|| of the final quaternion"},
      {"schedule", "his: (2^budget_log2 - 1) >> x trials at level x, `extension` more at each new record of the angle "
                   "or (quaternions) of the norm error; max_* is his statistic, rms_* the drift study's"},
      {"c", "angle / (sqrt(products) u), u = 2^-24 (float), 2^-53 (double)"},
      {"trial_seed", "SplitMix64 finalizer of (seed, x, trial); std::mt19937_64 per trial"}};
  j["comparison"] = comparison;
  j["factors"] = factors;
  j["published_c_at_last_level"] = his_c;
  j["source"] = "Marc B. Reynolds, Error growth of composing rotations (2020-08-14): data/reynolds2020/README.md";
  j["run"] = {{"started_utc", started}, {"seconds", summary.seconds}, {"threads", threads}};
  write_file_atomically(c.out / "reynolds.csv", csv);
  write_file_atomically(c.out / "reynolds_compare.csv", cmp);
  write_file_atomically(c.out / "reynolds.json", j.dump(2) + "\n");
  return summary;
}

}  // namespace rot::studies::reynolds

// Option parsing and validation of the drift study (drift.hpp).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "drift/drift.hpp"

namespace rot::studies::drift {

namespace {

std::vector<std::string_view> split_list(std::string_view text, const char* what) {
  std::vector<std::string_view> items;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string_view::npos) comma = text.size();
    std::string_view item = text.substr(start, comma - start);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item.empty()) throw config_error(fmt::format("--{}: empty item in '{}'", what, text));
    items.push_back(item);
    start = comma + 1;
  }
  return items;
}

std::int64_t parse_positive_integer(std::string_view text, const std::string& context) {
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw config_error(fmt::format("{}: '{}' is not an integer", context, text));
  if (v <= 0) throw config_error(fmt::format("{}: must be at least 1, got {}", context, v));
  return v;
}

double parse_real(std::string_view text, const std::string& context) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
    throw config_error(fmt::format("{}: '{}' is not a finite number", context, text));
  return v;
}

int policy_rank(Policy::Kind k) {
  switch (k) {
    case Policy::Kind::none: return 0;
    case Policy::Kind::exact: return 1;
    case Policy::Kind::gram_schmidt: return 2;
    case Policy::Kind::rescale: return 3;
    case Policy::Kind::div_sqrt: return 4;
    case Policy::Kind::max_scaled: return 5;
  }
  return 6;
}

}  // namespace

std::string to_string(Representation r) { return r == Representation::matrix ? "matrix" : "quaternion"; }

std::string to_string(ScalarKind s) {
  switch (s) {
    case ScalarKind::float32: return "float";
    case ScalarKind::float64: return "double";
    case ScalarKind::long_double: return "long-double";
  }
  return "?";
}

std::string Policy::name() const {
  switch (kind) {
    case Kind::none: return "none";
    case Kind::exact: return fmt::format("exact:{}", every);
    case Kind::gram_schmidt: return fmt::format("gram-schmidt:{}", every);
    case Kind::rescale: return "rescale";
    case Kind::div_sqrt: return fmt::format("div-sqrt:{}", every);
    case Kind::max_scaled: return fmt::format("max-scaled:{}", every);
  }
  return "?";
}

std::string Generator::name() const {
  switch (kind) {
    case Kind::uniform: return "uniform";
    case Kind::small: return fmt::format("small:{}", parameter);
    case Kind::fixed: return fmt::format("fixed:{}", parameter);
  }
  return "?";
}

std::vector<Representation> parse_representations(std::string_view text) {
  std::vector<Representation> out;
  for (std::string_view item : split_list(text, "reps")) {
    if (item == "matrix") out.push_back(Representation::matrix);
    else if (item == "quaternion") out.push_back(Representation::quaternion);
    else throw config_error(fmt::format("--reps: unknown representation '{}' (accepted: matrix, quaternion)", item));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<ScalarKind> parse_scalars(std::string_view text) {
  std::vector<ScalarKind> out;
  for (std::string_view item : split_list(text, "scalars")) {
    if (item == "float") out.push_back(ScalarKind::float32);
    else if (item == "double") out.push_back(ScalarKind::float64);
    else if (item == "long-double" || item == "long_double") out.push_back(ScalarKind::long_double);
    else throw config_error(fmt::format("--scalars: unknown scalar '{}' (accepted: float, double, long-double)", item));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Policy> parse_policies(std::string_view text) {
  std::vector<Policy> out;
  for (std::string_view item : split_list(text, "policies")) {
    const std::size_t colon = item.find(':');
    const std::string_view head = item.substr(0, colon);
    Policy p;
    if (head == "none" || head == "rescale") {
      if (colon != std::string_view::npos)
        throw config_error(fmt::format("--policies: '{}' takes no ':K' (it applies at every step)", item));
      p.kind = head == "none" ? Policy::Kind::none : Policy::Kind::rescale;
    } else if (head == "exact" || head == "gram-schmidt" || head == "div-sqrt" || head == "max-scaled") {
      p.kind = head == "exact"          ? Policy::Kind::exact
               : head == "gram-schmidt" ? Policy::Kind::gram_schmidt
               : head == "div-sqrt"     ? Policy::Kind::div_sqrt
                                        : Policy::Kind::max_scaled;
      if (colon == std::string_view::npos)
        throw config_error(fmt::format("--policies: '{}' needs ':K' (renormalize every K steps, K >= 1), e.g. {}:1", item, head));
      std::int64_t k = 0;
      const std::string_view ktext = item.substr(colon + 1);
      const auto [ptr, ec] = std::from_chars(ktext.data(), ktext.data() + ktext.size(), k);
      if (ec != std::errc() || ptr != ktext.data() + ktext.size())
        throw config_error(fmt::format("--policies: '{}': K = '{}' is not an integer", item, ktext));
      if (k < 1) throw config_error(fmt::format("--policies: '{}': K must be at least 1 (renormalize every K steps), got {}", item, k));
      p.every = k;
    } else {
      throw config_error(fmt::format("--policies: unknown policy '{}' (accepted: none, exact:K, gram-schmidt:K, rescale, div-sqrt:K, max-scaled:K)", item));
    }
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const Policy& a, const Policy& b) {
    return policy_rank(a.kind) != policy_rank(b.kind) ? policy_rank(a.kind) < policy_rank(b.kind) : a.every < b.every;
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Generator parse_generator(std::string_view text) {
  Generator g;
  const std::size_t colon = text.find(':');
  const std::string_view head = text.substr(0, colon);
  if (head == "uniform") {
    if (colon != std::string_view::npos) throw config_error(fmt::format("--generator: 'uniform' takes no parameter, got '{}'", text));
    g.kind = Generator::Kind::uniform;
    return g;
  }
  if (head != "small" && head != "fixed")
    throw config_error(fmt::format("--generator: unknown generator '{}' (accepted: uniform, small:SCALE, fixed:ANGLE)", text));
  if (colon == std::string_view::npos)
    throw config_error(fmt::format("--generator: '{}' needs a parameter in radians, e.g. {}:0.1", text, head));
  g.kind = head == "small" ? Generator::Kind::small : Generator::Kind::fixed;
  g.parameter = parse_real(text.substr(colon + 1), fmt::format("--generator {}", text));
  if (!(g.parameter > 0) || g.parameter > 3.141592653589793)
    throw config_error(fmt::format("--generator: '{}': the angle must be in (0, pi] radians", text));
  return g;
}

void parse_shard(std::string_view text, int& index, int& count) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) throw config_error(fmt::format("--shard: '{}' is not of the form I/N (e.g. 1/4)", text));
  const std::int64_t i = parse_positive_integer(text.substr(0, slash), fmt::format("--shard {}: I", text));
  const std::int64_t n = parse_positive_integer(text.substr(slash + 1), fmt::format("--shard {}: N", text));
  if (i > n) throw config_error(fmt::format("--shard: '{}': I must be between 1 and N", text));
  if (n > 100000) throw config_error(fmt::format("--shard: '{}': N is too large", text));
  index = static_cast<int>(i);
  count = static_cast<int>(n);
}

Config preset_config(std::string_view name) {
  Config c;
  if (name == "default") {
    // What `make report` runs (issue 5): N = 10^6, both representations, float and double,
    // policies none and exact:1 (each representation's exact projection after every step,
    // the common practice and the fairest comparison for C26), 3 seeds, small steps of up
    // to 0.1 rad about random axes (the setting of the prior experiment).
    c.preset = "default";
    c.steps = 1000000;
    c.scalars = {ScalarKind::float32, ScalarKind::float64};
    c.policies = {Policy{Policy::Kind::none, 1}, Policy{Policy::Kind::exact, 1}};
    c.generator = Generator{Generator::Kind::small, 0.1};
    c.seed = 1;
    c.seeds = 3;
    return c;
  }
  if (name == "quick") {
    // The tests' configuration: seconds, not minutes.
    c.preset = "quick";
    c.steps = 2000;
    c.scalars = {ScalarKind::float32, ScalarKind::float64};
    c.policies = {Policy{Policy::Kind::none, 1}, Policy{Policy::Kind::exact, 1}};
    c.generator = Generator{Generator::Kind::small, 0.1};
    c.seed = 1;
    c.seeds = 2;
    return c;
  }
  if (name == "gate") {
    // What the report gate runs in `make test` (reports/tests/quick_pipeline.sh): chains long
    // enough that the fitted constants are steady, so that a change of 1.5× in c_sqrtN or
    // in an exponent stands out (README, "The report gate"): double, both representations,
    // none and exact:1, 10^5 steps, 8 seeds, small:0.1 (the default run's setting). Over
    // 8 seeds the constants of disjoint seed groups agree within 8 %, over 4 within 22 %.
    c.preset = "gate";
    c.steps = 100000;
    c.scalars = {ScalarKind::float64};
    c.policies = {Policy{Policy::Kind::none, 1}, Policy{Policy::Kind::exact, 1}};
    c.generator = Generator{Generator::Kind::small, 0.1};
    c.seed = 1;
    c.seeds = 8;
    return c;
  }
  throw config_error(fmt::format("--preset: unknown preset '{}' (accepted: default, quick, gate)", name));
}

void validate(const Config& c) {
  if (c.steps < 1) throw config_error(fmt::format("--steps: must be at least 1, got {}", c.steps));
  if (c.steps > 1000000000) throw config_error(fmt::format("--steps: {} is more than the 10^9 this study supports", c.steps));
  if (c.representations.empty()) throw config_error("--reps: no representation given");
  if (c.scalars.empty()) throw config_error("--scalars: no scalar given");
  if (c.policies.empty()) throw config_error("--policies: no policy given");
  if (c.seeds < 1) throw config_error(fmt::format("--seeds: must be at least 1, got {}", c.seeds));
  if (c.shard_count < 1 || c.shard_index < 1 || c.shard_index > c.shard_count)
    throw config_error(fmt::format("--shard: {}/{} is not a shard (I must be between 1 and N)", c.shard_index, c.shard_count));
  if (c.out.empty()) throw config_error("--out: an output folder is required");
  for (const Policy& p : c.policies) {
    if (p.kind != Policy::Kind::none && p.kind != Policy::Kind::rescale && p.every < 1)
      throw config_error(fmt::format("--policies: {}: K must be at least 1", p.name()));
    for (Representation r : c.representations)
      if (!p.applies_to(r))
        throw config_error(p.matrices_only()
                               ? fmt::format("--policies: {} applies to matrices only, but --reps includes quaternion "
                                             "(normalize quaternions with exact:K or rescale)", p.name())
                               : fmt::format("--policies: {} applies to quaternions only, but --reps includes matrix "
                                             "(run it with --reps quaternion)", p.name()));
  }
  if (c.generator.kind != Generator::Kind::uniform && !(c.generator.parameter > 0))
    throw config_error(fmt::format("--generator: {}: the angle must be positive", c.generator.name()));
}

}  // namespace rot::studies::drift

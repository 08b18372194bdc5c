// rotcheck mean [--geodesic] [--json]: the weighted mean of the rotations read from standard
// input, one quaternion per line (w x y z [weight]); rot/mean.hpp.
// rotcheck align [--json]: the rotation R minimizing Σ wᵢ|aᵢ − R bᵢ|² for the vector pairs read
// from standard input, one per line (ax ay az bx by bz [weight]); rot/align.hpp (one pair: the
// minimal rotation from b to a, accurate also when they are nearly antiparallel).
//
// Input as `rotcheck convert` reads it (input_text.hpp): blank lines and lines starting with '#'
// are skipped; the first bad line stops the command with its number, the reason and the input
// (exit 1); no rotation / no pair at all is an error too. Output: the quaternion, 17 significant
// digits, w ≥ 0; a result that is not unique (a double eigenvalue, exactly antiparallel or
// collinear vectors, a single pair) is said so on stderr (and in --json), with exit status 0.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include <rot/align.hpp>
#include <rot/error.hpp>
#include <rot/mean.hpp>
#include <rot/quaternion.hpp>

#include "commands.hpp"
#include "input_text.hpp"

namespace rotcheck::cli {
namespace {

using Quat = rot::Quaternion<double>;
using V = rot::Vec3<double>;

// Every non-blank, non-comment line of standard input, with its number, handed to `take`;
// an input_error from `take` becomes "WHAT: line N: reason (input: "...")".
template <class Take>
std::size_t read_lines(const char* what, Take take) {
  std::size_t line_no = 0;
  const auto process = [&](std::string_view line) {
    ++line_no;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') return;
    try {
      take(line);
    } catch (const input_error& e) {
      throw input_error(std::string(what) + ": line " + std::to_string(line_no) + ": " + e.what() + " " + quoted_input(line));
    } catch (const rot::invalid_rotation& e) {
      throw input_error(std::string(what) + ": line " + std::to_string(line_no) + ": " + e.what() + " " + quoted_input(line));
    }
  };
  for_each_stdin_line(what, process);
  return line_no;
}

std::vector<double> numbers_of(std::string_view line, std::size_t want, const char* layout) {
  const std::vector<std::string_view> toks = split_whitespace(line);
  if (toks.size() != want && toks.size() != want + 1)
    throw input_error("expected " + std::to_string(want) + " values (" + layout + ") and an optional weight, got " + std::to_string(toks.size()));
  std::vector<double> v;
  for (const auto& t : toks) v.push_back(parse_number(t));
  if (v.size() == want + 1 && v.back() < 0) throw input_error("the weight is negative");
  if (v.size() == want) v.push_back(1.0);
  return v;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v + 0.0);  // +0 for −0
  return buf;
}

std::string quaternion_text(const Quat& q) {
  return number_text(q.w) + " " + number_text(q.x) + " " + number_text(q.y) + " " + number_text(q.z) + "\n";
}

void write_out(const std::string& s, const char* what) {
  if (std::fwrite(s.data(), 1, s.size(), stdout) != s.size()) throw std::runtime_error(std::string(what) + ": cannot write to standard output");
}

// The weights are each ≥ 0 (numbers_of checks them); at least one must be positive.
void require_a_positive_weight(const std::vector<double>& w, const char* command) {
  for (double x : w)
    if (x > 0) return;
  throw input_error(std::string(command) + ": every weight is zero");
}

// w x y z as a JSON array (+ 0.0: no −0 in the output).
nlohmann::json quaternion_json(const Quat& q) { return {q.w + 0.0, q.x + 0.0, q.y + 0.0, q.z + 0.0}; }

struct MeanOptions {
  bool geodesic = false;
  bool json = false;
};

int run_mean(const MeanOptions& opt) {
  std::vector<Quat> q;
  std::vector<double> w;
  read_lines("mean", [&](std::string_view line) {
    const std::vector<double> v = numbers_of(line, 4, "w x y z");
    const Quat r{v[0], v[1], v[2], v[3]};
    if (r.w == 0 && r.x == 0 && r.y == 0 && r.z == 0) throw input_error("quaternion is zero (no rotation)");
    q.push_back(r);
    w.push_back(v[4]);
  });
  if (q.empty()) throw input_error("mean: no rotations on standard input (one per line: w x y z [weight])");
  require_a_positive_weight(w, "mean");
  const rot::RotationMean<double> m = opt.geodesic ? rot::geodesic_mean<double>(q, w) : rot::chordal_mean<double>(q, w);
  const char* method = opt.geodesic ? "geodesic" : "chordal";
  if (opt.json) {
    nlohmann::json o;
    o["method"] = method;
    o["quaternion"] = quaternion_json(m.q);
    o["rotations"] = q.size();
    o["unique"] = m.unique;
    o["iterations"] = m.iterations;
    write_out(o.dump() + "\n", "mean");
  } else {
    write_out(quaternion_text(m.q), "mean");
  }
  if (!m.unique)
    std::fprintf(stderr, opt.geodesic ? "rotcheck: note: mean: the geodesic iteration did not settle (the rotations are not within a ball of "
                                        "radius pi/2, or the chordal mean is not unique): the result is a local minimizer\n"
                                      : "rotcheck: note: mean: the chordal mean is not unique (the largest eigenvalue of sum w q q^T is "
                                        "double): the result is one of several equally good rotations\n");
  return 0;
}

struct AlignOptions {
  bool json = false;
};

int run_align(const AlignOptions& opt) {
  std::vector<V> a, b;
  std::vector<double> w;
  read_lines("align", [&](std::string_view line) {
    const std::vector<double> v = numbers_of(line, 6, "ax ay az bx by bz");
    const V va{v[0], v[1], v[2]}, vb{v[3], v[4], v[5]};
    if (va.x == 0 && va.y == 0 && va.z == 0) throw input_error("the target vector a is zero (a pair needs two directions)");
    if (vb.x == 0 && vb.y == 0 && vb.z == 0) throw input_error("the source vector b is zero (a pair needs two directions)");
    a.push_back(va);
    b.push_back(vb);
    w.push_back(v[6]);
  });
  if (a.empty()) throw input_error("align: no vector pairs on standard input (at least one is needed; one per line: ax ay az bx by bz [weight])");
  require_a_positive_weight(w, "align");
  const rot::Alignment<double> al = rot::align_vectors<double>(a, b, w);
  if (opt.json) {
    nlohmann::json o;
    o["quaternion"] = quaternion_json(al.q);
    o["pairs"] = a.size();
    o["cost"] = al.cost;
    o["degenerate"] = rot::to_string(al.degeneracy);
    write_out(o.dump() + "\n", "align");
  } else {
    write_out(quaternion_text(al.q), "align");
  }
  switch (al.degeneracy) {
    case rot::AlignDegeneracy::none: break;
    case rot::AlignDegeneracy::antiparallel:
      std::fprintf(stderr, "rotcheck: note: align: degenerate input: b is exactly antiparallel to a; every half turn about an axis "
                           "perpendicular to them is a minimal rotation, one of them is printed\n");
      break;
    case rot::AlignDegeneracy::single_pair:
      std::fprintf(stderr, "rotcheck: note: align: degenerate input: one pair; any rotation about a may follow, the minimal rotation "
                           "from b to a is printed\n");
      break;
    case rot::AlignDegeneracy::collinear:
      std::fprintf(stderr, "rotcheck: note: align: degenerate input: the vectors lie on one line; the rotation about it is not "
                           "determined, one of the equally good rotations is printed\n");
      break;
  }
  return 0;
}

}  // namespace

void add_mean_command(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand("mean", "The weighted mean of rotations read from stdin (chordal L2, or --geodesic)");
  cmd->footer(
      "Input: one rotation per line on standard input, a quaternion w x y z (any non-zero norm: normalized;\n"
      "q and -q are the same rotation) and an optional weight >= 0 (default 1). Blank lines and lines starting\n"
      "with # are skipped. The first bad line (not a number, NaN or infinity, a wrong count, a zero quaternion, a\n"
      "negative weight) is an error naming the line (exit 1), as is no rotation at all or all weights zero.\n"
      "Output: the mean as w x y z (17 significant digits, w >= 0). Chordal: the rotation minimizing\n"
      "sum w |R - R_i|_F^2, the largest eigenvector of sum w q q^T (Markley et al. 2007); --geodesic: the\n"
      "Karcher mean minimizing sum w angle(R, R_i)^2 (unique for rotations within a ball of radius pi/2).\n"
      "A mean that is not unique is said so on stderr (exit 0).");
  auto opt = std::make_shared<MeanOptions>();
  cmd->add_flag("--geodesic", opt->geodesic, "The geodesic (Karcher) mean instead of the chordal one");
  cmd->add_flag("--json", opt->json, "Print a JSON object (quaternion, method, unique, rotations, iterations)");
  cmd->callback([opt, &ctx] { ctx.exit_code = run_mean(*opt); });
}

void add_align_command(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand("align", "The rotation R minimizing sum w |a - R b|^2 for vector pairs read from stdin");
  cmd->footer(
      "Input: one pair per line on standard input, the target a and the source b (ax ay az bx by bz) and an\n"
      "optional weight >= 0 (default 1). Blank lines and lines starting with # are skipped. The first bad line\n"
      "(not a number, NaN or infinity, a wrong count, a zero vector, a negative weight) is an error naming the\n"
      "line (exit 1), as is no pair at all or all weights zero.\n"
      "Output: R as a quaternion w x y z (17 significant digits, w >= 0), R b ~ a. Davenport's q-method (Wahba's\n"
      "problem); one pair: the minimal rotation from b to a, accurate also when b is nearly antiparallel to a.\n"
      "Degenerate input (one pair, exactly antiparallel vectors, all vectors on one line) is said so on stderr\n"
      "(exit 0): the rotation printed is then one of several equally good ones.");
  auto opt = std::make_shared<AlignOptions>();
  cmd->add_flag("--json", opt->json, "Print a JSON object (quaternion, pairs, cost, degenerate)");
  cmd->callback([opt, &ctx] { ctx.exit_code = run_align(*opt); });
}

}  // namespace rotcheck::cli

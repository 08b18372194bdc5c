// rotcheck convert --from REP --to REP [--degrees] [--json] [VALUES...]: convert rotations
// between representations with the library's own conversions (rot/convert.hpp,
// rot/euler.hpp), one rotation from the command line or one per line from standard input.
//
// Every pair goes through the library: the direct conversion where the library has one
// (quaternion ↔ matrix, axis-angle, rotation vector, Euler; matrix → axis-angle, rotation
// vector, Euler; axis-angle and rotation vector → quaternion, matrix, each other; Euler →
// quaternion, matrix), otherwise through the quaternion. Converting a representation to
// itself canonicalizes it through the quaternion (angle in [0, π], |rotvec| ≤ π, Euler angles
// in their ranges); a matrix to a matrix is the input's nearest rotation.
#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <variant>
#include <vector>

#include <rot/axis_angle.hpp>
#include <rot/convert.hpp>
#include <rot/error.hpp>
#include <rot/euler.hpp>
#include <rot/matrix.hpp>
#include <rot/orthonormalize.hpp>
#include <rot/quaternion.hpp>

#include "commands.hpp"
#include "input_text.hpp"

namespace rotcheck::cli {
namespace {

using Quat = rot::Quaternion<double>;
using Mat = rot::Mat3<double>;
using AxisAngle = rot::AxisAngle<double>;
using RotVec = rot::RotationVector<double>;
using Euler = rot::EulerAngles<double>;
using Rotation = std::variant<Quat, Mat, AxisAngle, RotVec, Euler>;

// How far from a rotation an input matrix may be: ‖RᵀR − I‖_F ≤ 1e-5 and |det R − 1| ≤ 1e-5.
// Why 1e-5: a rotation printed with 6 significant digits (printf's %g default, and more than
// float's 6 guaranteed digits) has every entry off by at most δ = 5e-7, so ‖δ‖_F ≤ 3δ = 1.5e-6,
// ‖RᵀR − I‖_F ≈ ‖Rᵀδ + δᵀR‖_F ≤ 2‖δ‖_F = 3e-6 and |det R − 1| ≈ |tr(Rᵀδ)| ≤ √3‖δ‖_F ≈ 2.6e-6:
// such inputs pass with a margin of 3. A matrix scaled by 1 + s fails once s > 2.9e-6, and a
// reflection (det −1) or a shear fails by orders of magnitude.
constexpr double kMatrixTolerance = 1e-5;

enum class Kind { quat, matrix, axis_angle, rotvec, euler };

struct Rep {
  Kind kind = Kind::quat;
  rot::EulerSequence seq{};
  std::string name;  // as the user wrote it
};

std::size_t arity(Kind k) {
  switch (k) {
    case Kind::quat: return 4;
    case Kind::matrix: return 9;
    case Kind::axis_angle: return 4;
    case Kind::rotvec: return 3;
    case Kind::euler: return 3;
  }
  return 0;
}

std::string layout(const Rep& r) {
  switch (r.kind) {
    case Kind::quat: return "w x y z";
    case Kind::matrix: return "9 entries, row-major";
    case Kind::axis_angle: return "x y z angle";
    case Kind::rotvec: return "x y z";
    case Kind::euler: return "3 angles";
  }
  return "";
}

Rep parse_rep(const std::string& text, const char* option) {
  Rep r;
  r.name = text;
  if (text == "quat") {
    r.kind = Kind::quat;
  } else if (text == "matrix") {
    r.kind = Kind::matrix;
  } else if (text == "axis-angle") {
    r.kind = Kind::axis_angle;
  } else if (text == "rotvec") {
    r.kind = Kind::rotvec;
  } else if (text.rfind("euler:", 0) == 0) {
    r.kind = Kind::euler;
    try {
      r.seq = rot::parse_euler_sequence(std::string_view(text).substr(6));
    } catch (const rot::invalid_rotation& e) {
      throw usage_error(std::string("convert: ") + option + " " + text + ": " + e.what());
    }
  } else {
    throw usage_error(std::string("convert: ") + option + ": unknown representation \"" + text +
                      "\" (expected quat, matrix, axis-angle, rotvec or euler:SEQ, e.g. euler:ZXZ)");
  }
  return r;
}

// ---- numbers in and out ---------------------------------------------------------------

// Degrees ↔ radians in long double, so that 90° is the double nearest π/2 and back.
double to_radians(double deg) {
  return static_cast<double>(static_cast<long double>(deg) * std::numbers::pi_v<long double> / 180.0L);
}
double to_degrees(double rad) {
  return static_cast<double>(static_cast<long double>(rad) * 180.0L / std::numbers::pi_v<long double>);
}

// +0 for −0: the sign of a zero carries no information about a rotation.
double clean(double v) { return v + 0.0; }

void append_number(std::string& out, double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.17g", clean(v));
  out.append(buf, static_cast<std::size_t>(n));
}

// ---- input → Rotation --------------------------------------------------------------------

Rotation parse_rotation(const Rep& rep, std::string_view text, bool degrees) {
  const std::vector<std::string_view> toks = split_whitespace(text);
  const std::size_t want = arity(rep.kind);
  if (toks.size() != want)
    throw input_error(rep.name + " takes " + std::to_string(want) + " values (" + layout(rep) + "), got " +
                      std::to_string(toks.size()));
  std::array<double, 9> v{};
  for (std::size_t i = 0; i < want; ++i) v[i] = parse_number(toks[i]);
  // An angle of 2^50 rad or more is known only to its rounding, ulp/2 >= 1/8 rad (7 deg): its
  // remainder modulo 2 pi, which is the rotation, is lost. Refused rather than converted into a
  // rotation that the digits do not determine.
  constexpr double kAngleMax = 1125899906842624.0;  // 2^50 rad ≈ 1.1e15
  const auto angle = [&](double a) {
    const double r = degrees ? to_radians(a) : a;
    if (std::fabs(r) >= kAngleMax)
      throw input_error(fmt::format("angle {:g} {} is too large: at 2^50 rad (1.1e15) or more a double is known only to 1/8 rad, so the "
                                    "rotation (the angle modulo 2 pi) is lost",
                                    a, degrees ? "deg" : "rad"));
    return r;
  };
  switch (rep.kind) {
    case Kind::quat: {
      const Quat q{v[0], v[1], v[2], v[3]};
      if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)
        throw input_error("quaternion is zero (no rotation: only a non-zero quaternion q rotates, by v -> q v q^-1)");
      // Any non-zero q rotates by v ↦ q v q⁻¹, the rotation of q/|q|: normalize it.
      return rot::normalize(q);
    }
    case Kind::matrix: {
      const Mat m{{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}}};
      try {
        rot::require_rotation(m, kMatrixTolerance, "not a rotation matrix");
      } catch (const rot::invalid_rotation& e) {
        throw input_error(e.what());
      }
      // Within the tolerance: use the nearest rotation (polar decomposition), so that a matrix
      // printed with few digits converts to the rotation it stands for.
      return rot::nearest_rotation(m);
    }
    case Kind::axis_angle: {
      const rot::Vec3<double> axis{v[0], v[1], v[2]};
      if (axis.x == 0 && axis.y == 0 && axis.z == 0)
        throw input_error("axis has zero length (an axis-angle needs a direction)");
      return AxisAngle{axis, angle(v[3])};  // the library normalizes the axis
    }
    case Kind::rotvec: {
      const rot::Vec3<double> r{angle(v[0]), angle(v[1]), angle(v[2])};  // each component is an angle's share
      return RotVec{r};
    }
    case Kind::euler: {
      Euler e;
      e.a = angle(v[0]);
      e.b = angle(v[1]);
      e.c = angle(v[2]);
      e.seq = rep.seq;
      return e;
    }
  }
  throw input_error("unknown representation");
}

// ---- Rotation → output representation (the library's conversions) -------------------------

template <class... F>
struct overloaded : F... {
  using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

Quat as_quaternion(const Rotation& r) {
  return std::visit(overloaded{[](const Quat& q) { return q; },
                               [](const Mat& m) { return rot::to_quaternion(m); },
                               [](const AxisAngle& a) { return rot::to_quaternion(a); },
                               [](const RotVec& v) { return rot::to_quaternion(v); },
                               [](const Euler& e) { return rot::to_quaternion(e); }},
                    r);
}

Mat as_matrix(const Rotation& r) {
  return std::visit(overloaded{[](const Quat& q) { return rot::to_matrix(q); }, [](const Mat& m) { return m; },
                               [](const AxisAngle& a) { return rot::to_matrix(a); },
                               [](const RotVec& v) { return rot::to_matrix(v); },
                               [](const Euler& e) { return rot::to_matrix(e); }},
                    r);
}

AxisAngle as_axis_angle(const Rotation& r) {
  return std::visit(overloaded{[](const Quat& q) { return rot::to_axis_angle(q); },
                               [](const Mat& m) { return rot::to_axis_angle(m); },
                               [](const AxisAngle& a) { return rot::to_axis_angle(rot::to_quaternion(a)); },
                               [](const RotVec& v) { return rot::to_axis_angle(v); },
                               [](const Euler& e) { return rot::to_axis_angle(rot::to_quaternion(e)); }},
                    r);
}

RotVec as_rotvec(const Rotation& r) {
  return std::visit(overloaded{[](const Quat& q) { return rot::to_rotation_vector(q); },
                               [](const Mat& m) { return rot::to_rotation_vector(m); },
                               [](const AxisAngle& a) { return rot::to_rotation_vector(a); },
                               [](const RotVec& v) { return rot::to_rotation_vector(rot::to_quaternion(v)); },
                               [](const Euler& e) { return rot::to_rotation_vector(rot::to_quaternion(e)); }},
                    r);
}

Euler as_euler(const Rotation& r, const rot::EulerSequence& seq) {
  return std::visit(overloaded{[&](const Quat& q) { return rot::to_euler(q, seq); },
                               [&](const Mat& m) { return rot::to_euler(m, seq); },
                               [&](const auto& other) { return rot::to_euler(as_quaternion(Rotation(other)), seq); }},
                    r);
}

// The printed sign of a quaternion: w > 0, or for w = 0 the first non-zero of x, y, z > 0.
Quat canonical_sign(const Quat& q) {
  const double lead = q.w != 0 ? q.w : q.x != 0 ? q.x : q.y != 0 ? q.y : q.z;
  return lead < 0 ? -q : q;
}

struct Converted {
  std::array<double, 9> v{};
  std::size_t n = 0;
  bool gimbal_lock = false;
};

Converted convert_one(const Rotation& in, const Rep& to, bool degrees) {
  Converted c;
  const auto angle = [&](double a) { return degrees ? to_degrees(a) : a; };
  switch (to.kind) {
    case Kind::quat: {
      const Quat q = canonical_sign(rot::normalize(as_quaternion(in)));
      c.v = {q.w, q.x, q.y, q.z};
      c.n = 4;
      break;
    }
    case Kind::matrix: {
      const Mat m = as_matrix(in);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) c.v[static_cast<std::size_t>(3 * i + j)] = m.m[i][j];
      c.n = 9;
      break;
    }
    case Kind::axis_angle: {
      const AxisAngle a = as_axis_angle(in);
      c.v = {a.axis.x, a.axis.y, a.axis.z, angle(a.angle)};
      c.n = 4;
      break;
    }
    case Kind::rotvec: {
      const RotVec r = as_rotvec(in);
      c.v = {angle(r.v.x), angle(r.v.y), angle(r.v.z)};
      c.n = 3;
      break;
    }
    case Kind::euler: {
      const Euler e = as_euler(in, to.seq);
      c.v = {angle(e.a), angle(e.b), angle(e.c)};
      c.n = 3;
      c.gimbal_lock = e.gimbal_lock;
      break;
    }
  }
  for (std::size_t i = 0; i < c.n; ++i)
    if (!std::isfinite(c.v[i]))  // never print a NaN: that would be a library bug, say so
      throw std::logic_error("conversion produced a non-finite value (a bug in rot: please report the input)");
  return c;
}

void append_text(std::string& out, const Converted& c) {
  for (std::size_t i = 0; i < c.n; ++i) {
    if (i) out += ' ';
    append_number(out, c.v[i]);
  }
  out += '\n';
}

void append_json(std::string& out, const Converted& c, const Rep& to, bool degrees) {
  nlohmann::ordered_json o;
  const char* units = degrees ? "degrees" : "radians";
  const auto num = [](double v) { return clean(v); };
  switch (to.kind) {
    case Kind::quat:
      o["rep"] = "quat";
      o["w"] = num(c.v[0]);
      o["x"] = num(c.v[1]);
      o["y"] = num(c.v[2]);
      o["z"] = num(c.v[3]);
      break;
    case Kind::matrix:
      o["rep"] = "matrix";
      o["rows"] = {{num(c.v[0]), num(c.v[1]), num(c.v[2])},
                   {num(c.v[3]), num(c.v[4]), num(c.v[5])},
                   {num(c.v[6]), num(c.v[7]), num(c.v[8])}};
      break;
    case Kind::axis_angle:
      o["rep"] = "axis-angle";
      o["axis"] = {num(c.v[0]), num(c.v[1]), num(c.v[2])};
      o["angle"] = num(c.v[3]);
      o["units"] = units;
      break;
    case Kind::rotvec:
      o["rep"] = "rotvec";
      o["vector"] = {num(c.v[0]), num(c.v[1]), num(c.v[2])};
      o["units"] = units;
      break;
    case Kind::euler:
      o["rep"] = "euler";
      o["sequence"] = rot::to_string(to.seq);
      o["intrinsic"] = to.seq.intrinsic;
      o["angles"] = {num(c.v[0]), num(c.v[1]), num(c.v[2])};
      o["units"] = units;
      o["gimbal_lock"] = c.gimbal_lock;
      break;
  }
  out += o.dump();
  out += '\n';
}

struct Options {
  std::string from, to;
  bool degrees = false;
  bool json = false;
  bool keep_going = false;  // stream mode: report every bad line and go on
};

// One input (a line, or the command line's values) → its output line, or input_error.
void convert_text(std::string_view text, const Rep& from, const Rep& to, const Options& opt, std::string& out,
                  bool& locked) {
  Converted c;
  try {
    c = convert_one(parse_rotation(from, text, opt.degrees), to, opt.degrees);
  } catch (const rot::invalid_rotation& e) {
    throw input_error(e.what());
  }
  locked = c.gimbal_lock;
  if (opt.json) {
    append_json(out, c, to, opt.degrees);
  } else {
    append_text(out, c);
  }
}

void write_all(const std::string& s) {
  if (!s.empty() && std::fwrite(s.data(), 1, s.size(), stdout) != s.size())
    throw std::runtime_error("convert: cannot write to standard output");
}

void gimbal_notice(std::size_t count, std::size_t first_line, std::size_t total, bool stream, const Rep& to) {
  const std::string where =
      stream ? std::to_string(count) + " of " + std::to_string(total) + " rotations (first at line " +
                   std::to_string(first_line) + ")"
             : std::string("the rotation");
  std::fprintf(stderr,
               "rotcheck: note: %s at gimbal lock for %s: the first and third axes are aligned, only their "
               "combined angle is determined; the third angle is set to 0 and the first carries it (the angles "
               "still reproduce the rotation)\n",
               where.c_str(), to.name.c_str());
}

int run_convert(const Options& opt, const std::vector<std::string>& values) {
  const Rep from = parse_rep(opt.from, "--from");
  const Rep to = parse_rep(opt.to, "--to");
  for (const std::string& v : values)
    if (v.size() > 2 && v.rfind("--", 0) == 0) throw usage_error("convert: unknown option " + v);

  std::string out;
  if (!values.empty()) {
    std::string text;
    for (const std::string& v : values) text += v + " ";
    bool locked = false;
    try {
      convert_text(text, from, to, opt, out, locked);
    } catch (const input_error& e) {
      std::string joined;
      for (const std::string& v : values) joined += (joined.empty() ? "" : " ") + v;
      throw input_error(std::string(e.what()) + " " + quoted_input(joined));
    }
    write_all(out);
    if (locked) gimbal_notice(1, 1, 1, false, to);
    return 0;
  }

  // Stream mode: one rotation per line; output flushed in large blocks. Blank lines and lines
  // starting with '#' are skipped. Conversion stops at the first bad line (its error names the
  // line; the lines before it have been written), or with --keep-going reports each bad line
  // on stderr, writes the good ones and exits 1 at the end.
  constexpr std::size_t kFlush = 1 << 16;
  std::size_t line_no = 0, locked_count = 0, first_locked = 0, bad_lines = 0;
  const auto process = [&](std::string_view line) {
    ++line_no;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') return;  // blank or a comment
    bool locked = false;
    try {
      convert_text(line, from, to, opt, out, locked);
    } catch (const input_error& e) {
      const std::string msg = "line " + std::to_string(line_no) + ": " + e.what() + " " + quoted_input(line);
      if (!opt.keep_going) {
        write_all(out);
        out.clear();
        std::fflush(stdout);
        throw input_error(msg);
      }
      std::fprintf(stderr, "rotcheck: convert: %s\n", msg.c_str());
      ++bad_lines;
      return;
    }
    if (locked && locked_count++ == 0) first_locked = line_no;
    if (out.size() >= kFlush) {
      write_all(out);
      out.clear();
    }
  };
  for_each_stdin_line("convert", process);
  write_all(out);
  if (locked_count > 0) gimbal_notice(locked_count, first_locked, line_no, true, to);
  if (bad_lines > 0) {
    std::fprintf(stderr, "rotcheck: convert: %zu bad line(s) of %zu, reported above; the others were converted\n", bad_lines, line_no);
    return 1;
  }
  return 0;
}

// The usage line with the VALUES that convert takes after its options (CLI11 2.1 builds the
// line from the declared options only, and VALUES are not one: see allow_extras below).
class ConvertFormatter : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App* app, std::string name) const override {
    std::string usage = CLI::Formatter::make_usage(app, std::move(name));
    const auto end = usage.find_last_not_of('\n') + 1;
    return usage.substr(0, end) + " [VALUES...]" + usage.substr(end);
  }
};

}  // namespace

void add_convert_command(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand("convert", "Convert rotations between representations (quat, matrix, axis-angle, rotvec, euler:SEQ)");
  cmd->footer(
      "VALUES: the numbers of one rotation; without VALUES, one rotation per line is read from standard input\n"
      "and one is written per line; blank lines and lines starting with # are skipped; conversion stops at the\n"
      "first bad line, whose number is given (with --keep-going: every bad line is reported, the rest converted).\n"
      "Angles of 2^50 rad (1.1e15) or more are refused: their rotation is lost to rounding.\n"
      "REP: quat (w x y z) | matrix (9 numbers, row-major) | axis-angle (x y z angle) | rotvec (x y z, the axis\n"
      "times the angle) | euler:SEQ (3 angles; SEQ is three letters from xyz, upper case intrinsic, lower case\n"
      "extrinsic: euler:ZXZ is the lecture's precession, nutation, spin).\n"
      "Output: 17 significant digits; quaternions with w >= 0 (for w = 0 the first non-zero component > 0);\n"
      "axis-angle with the angle in [0, pi]; rotvec with length <= pi; Euler angles first and third in (-pi, pi],\n"
      "middle in [0, pi] (proper) or [-pi/2, pi/2] (Tait-Bryan). At gimbal lock the third angle is 0 and a note\n"
      "is printed once on stderr.\n"
      "Inputs: a quaternion may have any non-zero norm (q rotates by v -> q v q^-1, the rotation of q/|q|: it is\n"
      "normalized); an axis any non-zero length (normalized). A matrix must be a rotation within 1e-5:\n"
      "|R^T R - I|_F <= 1e-5 and |det R - 1| <= 1e-5, so that a rotation printed with 6 significant digits\n"
      "(entries off by <= 5e-7, defect <= 3e-6) passes; it is then replaced by its nearest rotation.\n"
      "NaN, infinity, non-numeric text, a wrong count, a zero quaternion or axis are errors (exit 1).\n"
      "Negative numbers are given directly (0 -1 0 0); VALUES may also be one quoted string (\"0 -1 0 0\").");
  auto opt = std::make_shared<Options>();
  cmd->add_option("--from", opt->from, "Input representation REP")->required();
  cmd->add_option("--to", opt->to, "Output representation REP")->required();
  cmd->add_flag("--degrees", opt->degrees, "Angles (axis-angle angle, rotvec length, Euler angles) in degrees, in and out");
  cmd->add_flag("--json", opt->json, "Print one JSON object per rotation instead of numbers");
  cmd->add_flag("--keep-going", opt->keep_going,
                "Stream mode: report every bad line (number, reason) on stderr, convert the good ones, exit 1 at the end");
  // VALUES are taken from the arguments CLI11 does not recognize, in order: a positional
  // option would stop at values such as "-.5" or "-inf", which CLI11 reads as short options.
  cmd->allow_extras();
  cmd->formatter(std::make_shared<ConvertFormatter>());
  cmd->callback([opt, cmd, &ctx] {
    ctx.exit_code = run_convert(*opt, cmd->remaining());
  });
}

}  // namespace rotcheck::cli

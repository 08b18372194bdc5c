// Reading numbers from the command line and standard input, shared by the commands that take
// rotations or vectors as text (convert.cpp, fit.cpp): one finite double per token, clear
// one-line errors naming the offending input.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace rotcheck::cli {

// Calls process(line) for every line of standard input, read in 64 KiB chunks (a last line
// without a newline included); throws "<what>: cannot read standard input" on a read error.
template <class F>
void for_each_stdin_line(const std::string& what, F&& process) {
  std::string pending;
  std::vector<char> chunk(std::size_t{1} << 16);
  for (;;) {
    const std::size_t got = std::fread(chunk.data(), 1, chunk.size(), stdin);
    if (got == 0) break;
    pending.append(chunk.data(), got);
    std::size_t start = 0;
    for (std::size_t nl; (nl = pending.find('\n', start)) != std::string::npos; start = nl + 1)
      process(std::string_view(pending).substr(start, nl - start));
    pending.erase(0, start);
  }
  if (std::ferror(stdin)) throw std::runtime_error(what + ": cannot read standard input");
  if (!pending.empty()) process(std::string_view(pending));
}

// The error of one input: the problem, then the offending input; main prints it as one line.
class input_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One finite double from the whole token, else input_error naming the token. Underflow to a
// subnormal or zero is accepted (1e-400 is a tiny number, not an error); overflow is not.
inline double parse_number(std::string_view tok) {
  std::string_view body = tok;
  // from_chars takes no leading '+'; accept one (but not "+-1" or "++1").
  if (body.size() > 1 && body.front() == '+' && body[1] != '-' && body[1] != '+') body.remove_prefix(1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
  if (ec == std::errc::invalid_argument || ptr != body.data() + body.size())
    throw input_error("\"" + std::string(tok) + "\" is not a number");
  if (ec == std::errc::result_out_of_range) {
    // from_chars reports both overflow and underflow; strtod tells them apart.
    const std::string copy(body);
    v = std::strtod(copy.c_str(), nullptr);
    if (std::abs(v) > 1) throw input_error("\"" + std::string(tok) + "\" is out of the range of double");
  }
  if (!std::isfinite(v))
    throw input_error("\"" + std::string(tok) + "\" is not finite (NaN and infinity are not rotations)");
  return v;
}

inline std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && !(line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// The offending input, quoted for an error message (trailing CR dropped, at most 200 chars).
inline std::string quoted_input(std::string_view text) {
  std::string t(text);
  if (!t.empty() && t.back() == '\r') t.pop_back();
  constexpr std::size_t kMax = 200;  // keep the one error line readable
  if (t.size() > kMax) t = t.substr(0, kMax) + "...";
  return "(input: \"" + t + "\")";
}

}  // namespace rotcheck::cli

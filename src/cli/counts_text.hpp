// "16 mul + 12 add + 1 div ..." for a measured operation count: the one wording that
// `rotcheck opcount` and `rotcheck prove` print.
#pragma once

#include <fmt/format.h>

#include <string>

#include <rot/counted.hpp>

namespace rotcheck::cli {

inline std::string counts_text(const rot::OpCounts& n) {
  std::string s = fmt::format("{} mul + {} add", n.mul, n.add);
  if (n.div) s += fmt::format(" + {} div", n.div);
  if (n.sqrt) s += fmt::format(" + {} sqrt", n.sqrt);
  if (n.trig) s += fmt::format(" + {} trig", n.trig);
  return s;
}

}  // namespace rotcheck::cli

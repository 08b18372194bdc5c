// rot itself under the adapter laws (the reference row): every law must hold.
#include "../rot_check/rot_adapter.hpp"
#include "add_peer.hpp"

namespace {
const bool registered = rot_peers::add_peer<rot::Quaternion<double>>(
    "rot", "0.1.0", {"the laws' own conventions (src/rot/conventions.hpp)"}, {});
}  // namespace

namespace rot_peers {
// The last line of RapidCheck's failure description (the failing bound, without the
// source location of RC_FAIL).
LawResult run_law(const std::string& id, void (*body)()) {
  const rot_props::Outcome o = rot_props::run_property(id, body);
  LawResult r;
  r.passed = o.passed;
  r.cases = o.cases;
  std::string last, line;
  for (std::size_t i = 0; i <= o.failure.size(); ++i) {
    if (i == o.failure.size() || o.failure[i] == '\n') {
      if (!line.empty()) last = line;
      line.clear();
    } else {
      line += o.failure[i];
    }
  }
  r.failure = last;
  for (const auto& [type, value] : o.counterexample) r.counterexample += value + "\n";
  return r;
}
}  // namespace rot_peers

// One law run through RapidCheck for the --json modes (registry.hpp's run_law): its outcome,
// the last line of RapidCheck's failure description (the failing bound, without the source
// location of RC_FAIL) and the counterexample. Included by peer_rot.cpp (rot_peers) and
// ecosystem_main.cpp (rot_peers_ecosystem), each of which defines run_law with it.
#pragma once

#include <string>

#include "../support/check.hpp"
#include "registry.hpp"

namespace rot_peers {
inline LawResult run_law_through_rapidcheck(const std::string& id, void (*body)()) {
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
  r.counterexample = rot_props::counterexample_text(o.counterexample);
  return r;
}
}  // namespace rot_peers

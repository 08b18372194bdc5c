// Assertions for properties: an error, measured in the oracle and expressed in units of the
// tested type's ε, must not exceed its bound (tolerances.hpp). The failure message names the
// quantity, the error and the bound. With ROT_PROPERTY_STATS=1 the largest error seen per
// quantity and type is printed at exit (used to fill the "observed" notes in tolerances.hpp).
#pragma once

#include <rapidcheck.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <string>

#include "scalars.hpp"

namespace rot_props {

namespace detail {
struct Stats {
  std::map<std::string, double> max_u;
  ~Stats() {
    if (!std::getenv("ROT_PROPERTY_STATS")) return;
    for (const auto& [k, v] : max_u) std::fprintf(stderr, "[stats] %-70s max %.3g eps\n", k.c_str(), v);
  }
};
inline Stats& stats() {
  static Stats s;
  return s;
}
}  // namespace detail

template <class S>
void require_within(double error_eps, double bound_eps, const std::string& what) {
  if (std::getenv("ROT_PROPERTY_STATS")) {
    double& m = detail::stats().max_u[scalar_name<S>() + " " + what];
    if (!(error_eps <= m)) m = error_eps;
  }
  if (!(error_eps <= bound_eps)) {
    std::ostringstream os;
    os << what << ": error " << error_eps << " eps exceeds the bound " << bound_eps << " eps";
    RC_FAIL(os.str());
  }
}

inline void require(bool ok, const std::string& what) {
  if (!ok) RC_FAIL(what);
}

}  // namespace rot_props

// Registering a peer (registry.hpp): its laws as GoogleTest tests (../rot_check/gtest.hpp),
// with its known failures asserted, as an entry for `rot_peers --json`, and, for a double
// type other than rot's own, its differential run against rot (differential_peer.hpp).
#pragma once

#include <type_traits>

#include "../rot_check/gtest.hpp"
#include "differential_peer.hpp"
#include "registry.hpp"

namespace rot_peers {

template <rot::check::adapted Q>
bool add_peer(const std::string& peer, const std::string& version, const std::vector<std::string>& conventions,
              const std::vector<rot::check::known_failure>& known) {
  using S = typename rot::check::adapter<Q>::scalar;
  const std::string scalar = rot_props::scalar_name<S>();
  PeerSuite s{peer, version, rot::check::adapter<Q>::name(), scalar, peer + "/" + scalar, conventions, {}, {}};
  for (const rot::check::property& p : rot::check::properties<Q>()) s.laws.push_back({p.name, p.body});
  for (const rot::check::known_failure& k : known) s.known.emplace_back(k.property, k.why);
  suites().push_back(s);
  if constexpr (std::is_same_v<S, double>)
    if (peer != "rot")
      differential_peers().push_back({peer, [peer](std::vector<DiffRow>& rows, std::uint64_t seed, int n) {
                                        diff::compare_peer<Q>(rows, peer, diff::make_inputs(seed, n));
                                      }});
  return rot::check::register_gtest_suite<Q>(s.suite, known);
}

}  // namespace rot_peers

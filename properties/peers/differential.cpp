// The differential comparison (differential.hpp): every registered double-precision peer
// (add_peer.hpp; Eigen and glm in rot_peers, the ecosystem's libraries in
// rot_peers_ecosystem) against rot on the same inputs from std::mt19937_64 (rot's own bits →
// reals mapping), in the regimes that matter: generic rotations, tiny angles, angles near π,
// nearly identical and nearly antipodal SLERP endpoints, Euler angles near gimbal lock
// (differential_peer.hpp).
#include "differential.hpp"

#include "differential_peer.hpp"

namespace rot_peers {

std::vector<DiffRow> differential(std::uint64_t seed, int n) {
  // Registration order is static-initialisation order, which C++ leaves unspecified across
  // translation units: the peers run in name order, so that the rows' order is fixed.
  std::vector<DifferentialPeer> peers = differential_peers();
  std::stable_sort(peers.begin(), peers.end(), [](const DifferentialPeer& a, const DifferentialPeer& b) { return a.peer < b.peer; });
  std::vector<DiffRow> rows;
  for (const DifferentialPeer& p : peers) p.run(rows, seed, n);
  return rows;
}
nlohmann::json differential_json(std::uint64_t seed, int n) {
  nlohmann::json out = nlohmann::json::array();
  for (const DiffRow& r : differential(seed, n))
    out.push_back({{"operation", r.operation}, {"peer", r.peer}, {"scalar", r.scalar}, {"inputs", r.inputs}, {"agree", r.agree},
                   {"double_cover", r.double_cover}, {"convention", r.convention}, {"inaccuracy", r.inaccuracy},
                   {"peer_closer", r.peer_closer}, {"rot_closer", r.rot_closer}, {"rot_max_u", r.rot_max_u},
                   {"peer_max_u", r.peer_max_u}, {"worst", r.worst}});
  return out;
}

}  // namespace rot_peers

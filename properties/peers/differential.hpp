// The differential comparison: the same inputs through rot, Eigen and glm (double), every
// disagreement beyond the operation's tolerance classified as double cover (q against −q),
// convention (a stated, equally valid choice: the other arc of an ambiguous SLERP, another
// Euler triple of the same rotation) or inaccuracy — then measured against the MPFR
// reference to say who is closer to the truth.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rot_peers {

struct DiffRow {
  std::string operation, peer, scalar = "double";
  long inputs = 0, agree = 0, double_cover = 0, convention = 0, inaccuracy = 0, peer_closer = 0, rot_closer = 0;
  double rot_max_u = 0, peer_max_u = 0;
  std::string worst;  // the input of the largest peer error
};

std::vector<DiffRow> differential(std::uint64_t seed, int n);
nlohmann::json differential_json(std::uint64_t seed, int n);

}  // namespace rot_peers

// rot itself under the adapter laws (the reference row): every law must hold.
#include "../rot_check/rot_adapter.hpp"
#include "add_peer.hpp"
#include "run_law.hpp"

namespace {
const bool registered = rot_peers::add_peer<rot::Quaternion<double>>(
    "rot", "0.1.0", {"the laws' own conventions (src/rot/conventions.hpp)"}, {});
}  // namespace

namespace rot_peers {
LawResult run_law(const std::string& id, void (*body)()) { return run_law_through_rapidcheck(id, body); }
}  // namespace rot_peers

// Eigen's Quaterniond and Quaternionf under the adapter laws. The known failures are
// findings about Eigen (README.md), asserted so that a change in Eigen is noticed.
#include "eigen_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "storage x,y,z,w (coeffs()); constructor Quaternion(w,x,y,z)",
    "q1*q2 Hamilton, q*v active (Giesen's form); Matrix3 (row,col)",
    "slerp: shortest path; lerp without renormalising for |q0.q1| >= 1-eps",
    "eulerAngles(a0,a1,a2) = intrinsic R_a0 R_a1 R_a2, ranges [0,pi]x[-pi,pi]x[-pi,pi]"};
const std::vector<rot::check::known_failure> known_double = {};
const std::vector<rot::check::known_failure> known_float = {};
const bool registered_d = rot_peers::add_peer<Eigen::Quaterniond>("Eigen", rot_peers::eigen_version(), conventions, known_double);
const bool registered_f = rot_peers::add_peer<Eigen::Quaternionf>("Eigen", rot_peers::eigen_version(), conventions, known_float);
}  // namespace

// `rotcheck study lecture`: the data behind the lecture's interpolation and gimbal-lock
// figures (API.md: lecture.csv, gimbal.csv, lecture.json):
//  * c2-path: the path on the sphere of the body z-axis rotated by Euler-angle interpolation
//    and by SLERP between the same two orientations (C2);
//  * c20-speed: the angular speed of both (and of NLERP) against t (C20);
//  * c5-matrix-lerp: orthonormality defect and determinant of the element-wise matrix blend
//    (C5), for a half turn (where the determinant reaches 0) and a quarter turn;
//  * gimbal: smallest and largest singular value of the Euler-angle Jacobian (body frame)
//    against the middle angle, log-spaced toward each lock, for ZXZ and ZYX (C3).
// See README.md in this folder.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rot/euler.hpp"

namespace rot_study::lecture {

struct Config {
  std::size_t path_points = 101;      // t = 0, 1/(n−1), ..., 1
  int gimbal_points_per_decade = 4;   // distances to lock 1, ..., 1e-12, log-spaced
  double gimbal_min_distance = 1e-12;
  std::size_t gimbal_linear_points = 181;  // middle angle over its whole range
  std::vector<std::string> sequences{"ZXZ", "ZYX"};
};

struct LectureRow {
  std::string figure, method;
  double t;
  std::string metric;
  double value;
};
struct GimbalRow {
  std::string sequence;
  double middle_angle;
  std::string metric;
  double value;
};

struct Result {
  std::vector<LectureRow> lecture;
  std::vector<GimbalRow> gimbal;
  nlohmann::ordered_json summary;  // key numbers for the sidecar (and the tests)
  double seconds = 0;
};

// Smallest and largest singular value of the body-frame Jacobian of the Euler angles at
// (a, b, c): the 3×3 matrix whose columns are the body angular velocities per unit rate of
// each angle, J = [R_Cᵀ R_Bᵀ e_A, R_Cᵀ e_B, e_C] for intrinsic ABC, formed exactly and
// diagonalised (JᵀJ by cyclic Jacobi) in 259-bit MPFR. Returns {sigma_min, sigma_max}.
std::array<double, 2> euler_jacobian_singular_values(const rot::EulerSequence& seq, long double a,
                                                     long double b, long double c);

Result run(const Config& config);
std::string lecture_csv(const Result& result);
std::string gimbal_csv(const Result& result);
nlohmann::ordered_json sidecar(const Result& result, const Config& config, const std::string& start_time);
// Writes lecture.csv, gimbal.csv, lecture.json into dir, each atomically.
void write(const Result& result, const Config& config, const std::string& dir, const std::string& start_time);

}  // namespace rot_study::lecture

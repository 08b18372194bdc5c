// The lecture figures' data: see lecture.hpp and README.md.
#include "lecture/lecture.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "accuracy/mp.hpp"
#include "common/study_io.hpp"
#include "rot/rot.hpp"

namespace rot_study::lecture {

namespace {

using LD = long double;

// The two orientations of C2 and C20, intrinsic ZXZ (precession ψ, nutation θ, spin φ), far
// apart in every angle: Euler-angle interpolation then visibly leaves the geodesic (its ψ
// runs 4.5 rad the long way round, while the rotation between the ends is shorter).
constexpr LD c2_start[3] = {-2.0L, 0.4L, 1.5L};
constexpr LD c2_end[3] = {2.5L, 2.4L, -2.0L};
// The finite-difference step of the angular speed: central differences, truncation error
// O(h²) ~ 1e-12 relative, rounding error ~ u_ld / h ~ 1e-13 (long double, accurate distance).
constexpr LD speed_step = 1.0L / 1048576.0L;  // 2^-20

rot::EulerAngles<LD> euler(const LD (&v)[3]) {
  rot::EulerAngles<LD> e;
  e.a = v[0];
  e.b = v[1];
  e.c = v[2];
  e.seq = rot::parse_euler_sequence("ZXZ");
  return e;
}

double dbl(LD x) { return static_cast<double>(x); }

// Elemental rotation R_k(θ) in MPFR (active, right-handed).
rot::Mat3<Mp> elemental(int k, const Mp& theta) {
  using std::cos;
  using std::sin;
  const Mp c = cos(theta), s = sin(theta);
  const int j = (k + 1) % 3, l = (k + 2) % 3;
  rot::Mat3<Mp> m = rot::Mat3<Mp>::identity();
  m.m[j][j] = c;
  m.m[j][l] = Mp(-s);
  m.m[l][j] = s;
  m.m[l][l] = c;
  return m;
}

// Eigenvalues of a symmetric 3×3 matrix by cyclic Jacobi rotations (quadratic convergence;
// stops when the off-diagonal part is below 2^-250 of the norm, or after 50 sweeps).
std::array<Mp, 3> symmetric_eigenvalues(rot::Mat3<Mp> a) {
  using std::abs;
  using std::sqrt;
  Mp scale(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) scale += a.m[i][j] * a.m[i][j];
  const Mp tiny = Mp(scale * Mp(ldexp(Mp(1), -500)));
  for (int sweep = 0; sweep < 50; ++sweep) {
    const Mp off = Mp(a.m[0][1] * a.m[0][1] + a.m[0][2] * a.m[0][2] + a.m[1][2] * a.m[1][2]);
    if (off <= tiny) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a.m[p][q] == Mp(0)) continue;
        const Mp theta = Mp((a.m[q][q] - a.m[p][p]) / Mp(Mp(2) * a.m[p][q]));
        const Mp t = Mp((theta >= Mp(0) ? Mp(1) : Mp(-1)) / Mp(abs(theta) + sqrt(Mp(theta * theta + Mp(1)))));
        const Mp c = Mp(Mp(1) / sqrt(Mp(t * t + Mp(1))));
        const Mp s = Mp(t * c);
        rot::Mat3<Mp> g = rot::Mat3<Mp>::identity();
        g.m[p][p] = c;
        g.m[q][q] = c;
        g.m[p][q] = s;
        g.m[q][p] = Mp(-s);
        a = rot::Mat3<Mp>(transpose(g) * rot::Mat3<Mp>(a * g));
        a.m[p][q] = Mp(0);
        a.m[q][p] = Mp(0);
      }
  }
  return {a.m[0][0], a.m[1][1], a.m[2][2]};
}

}  // namespace

std::array<double, 2> euler_jacobian_singular_values(const rot::EulerSequence& seq, long double a,
                                                     long double b, long double c) {
  using std::sqrt;
  if (!seq.intrinsic) throw std::invalid_argument("euler_jacobian_singular_values: intrinsic sequences only");
  (void)a;  // R_A(a) is to the left of everything: the body-frame Jacobian does not depend on a
  const int ka = seq.axes[0], kb = seq.axes[1], kc = seq.axes[2];
  // R = R_A(a) R_B(b) R_C(c): Rᵀ ∂R/∂a = [R_Cᵀ R_Bᵀ e_A]×, Rᵀ ∂R/∂b = [R_Cᵀ e_B]×, Rᵀ ∂R/∂c = [e_C]×.
  const rot::Mat3<Mp> rbt = transpose(elemental(kb, Mp(b))), rct = transpose(elemental(kc, Mp(c)));
  auto unit = [](int k) {
    rot::Vec3<Mp> e{Mp(0), Mp(0), Mp(0)};
    (k == 0 ? e.x : k == 1 ? e.y : e.z) = Mp(1);
    return e;
  };
  const rot::Vec3<Mp> ja = rct * rot::Vec3<Mp>(rbt * unit(ka));
  const rot::Vec3<Mp> jb = rct * unit(kb);
  const rot::Vec3<Mp> jc = unit(kc);
  const rot::Mat3<Mp> j = rot::Mat3<Mp>::from_columns(ja, jb, jc);
  std::array<Mp, 3> ev = symmetric_eigenvalues(rot::Mat3<Mp>(transpose(j) * j));
  std::sort(ev.begin(), ev.end());
  const Mp lo = ev[0] > Mp(0) ? Mp(sqrt(ev[0])) : Mp(0);
  const Mp hi = Mp(sqrt(ev[2]));
  return {to_double(lo), to_double(hi)};
}

Result run(const Config& config) {
  const auto t0 = std::chrono::steady_clock::now();
  if (config.path_points < 2) throw std::invalid_argument("lecture: path_points must be at least 2");
  Result r;
  const rot::EulerAngles<LD> e0 = euler(c2_start), e1 = euler(c2_end);
  const rot::Quaternion<LD> q0 = rot::to_quaternion(e0), q1 = rot::to_quaternion(e1);
  const rot::Vec3<LD> axis{0, 0, 1};  // the body z-axis: the symmetry axis of the top (C1)
  auto euler_q = [&](LD t) { return rot::to_quaternion(rot::lerp_euler(e0, e1, t)); };
  auto slerp_q = [&](LD t) { return rot::slerp(q0, q1, t); };
  auto nlerp_q = [&](LD t) { return rot::nlerp(q0, q1, t); };
  struct Method {
    const char* name;
    std::function<rot::Quaternion<LD>(LD)> q;
  };
  const std::vector<Method> methods{{"euler-lerp", euler_q}, {"slerp", slerp_q}, {"nlerp", nlerp_q}};
  const std::size_t n = config.path_points;
  auto t_at = [&](std::size_t k) { return static_cast<LD>(k) / static_cast<LD>(n - 1); };
  // C2: the path of the rotated axis.
  LD max_separation = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const LD t = t_at(k);
    rot::Vec3<LD> pts[2];
    for (int m = 0; m < 2; ++m) {
      const rot::Vec3<LD> v = rot::rotate(methods[static_cast<std::size_t>(m)].q(t), axis);
      pts[m] = v;
      for (const auto& [metric, value] : {std::pair{"x", v.x}, std::pair{"y", v.y}, std::pair{"z", v.z}})
        r.lecture.push_back({"c2-path", methods[static_cast<std::size_t>(m)].name, dbl(t), metric, dbl(value)});
    }
    using std::atan2;
    const LD sep = atan2(norm(cross(pts[0], pts[1])), dot(pts[0], pts[1]));
    max_separation = std::max(max_separation, sep);
  }
  // C20: angular speed |ω(t)| by central differences of the accurate geodesic distance.
  nlohmann::ordered_json speeds;
  for (const Method& m : methods) {
    LD lo = INFINITY, hi = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const LD t = t_at(k);
      const LD w = rot::angular_distance(m.q(t - speed_step), m.q(t + speed_step)) / (2 * speed_step);
      lo = std::min(lo, w);
      hi = std::max(hi, w);
      r.lecture.push_back({"c20-speed", m.name, dbl(t), "angular_speed", dbl(w)});
    }
    speeds[m.name] = {{"min", dbl(lo)}, {"max", dbl(hi)}, {"max_over_min", dbl(hi / lo)}};
  }
  // C5: element-wise blend of the identity with a half turn (det reaches 0 at t = 1/2: the
  // blend diag(1−2t, 1−2t, 1) loses two dimensions) and with a quarter turn.
  nlohmann::ordered_json blends;
  const rot::Mat3<LD> id = rot::Mat3<LD>::identity();
  const rot::Mat3<LD> half{{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
  const rot::Mat3<LD> quarter{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  for (const auto& [name, m1] : {std::pair{"half-turn", half}, std::pair{"quarter-turn", quarter}}) {
    LD det_min = INFINITY, det_min_t = 0, ortho_max = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const LD t = t_at(k);
      const rot::Mat3<LD> m = rot::lerp_matrix(id, m1, t);
      const LD det = determinant(m), ortho = orthogonality_defect(m);
      if (det < det_min) {
        det_min = det;
        det_min_t = t;
      }
      ortho_max = std::max(ortho_max, ortho);
      const std::string method = std::string("matrix-lerp-") + name;
      r.lecture.push_back({"c5-matrix-lerp", method, dbl(t), "ortho_defect", dbl(ortho)});
      r.lecture.push_back({"c5-matrix-lerp", method, dbl(t), "det", dbl(det)});
    }
    blends[name] = {{"det_min", dbl(det_min)}, {"det_min_at_t", dbl(det_min_t)}, {"ortho_defect_max", dbl(ortho_max)}};
  }
  // C3: singular values of the Euler-angle Jacobian against the middle angle.
  nlohmann::ordered_json gimbal;
  for (const auto& name : config.sequences) {
    const rot::EulerSequence seq = rot::parse_euler_sequence(name);
    const std::array<LD, 2> lock = rot::euler_middle_singular<LD>(seq);
    struct Point {
      LD b, distance;
    };
    std::vector<Point> pts;
    for (std::size_t k = 0; k < config.gimbal_linear_points; ++k) {
      const LD b = lock[0] + (lock[1] - lock[0]) * static_cast<LD>(k) / static_cast<LD>(config.gimbal_linear_points - 1);
      pts.push_back({b, std::min(std::fabs(b - lock[0]), std::fabs(lock[1] - b))});
    }
    std::vector<LD> ds;
    for (int k = 0;; ++k) {
      const LD d = std::pow(10.0L, -static_cast<LD>(k) / config.gimbal_points_per_decade);
      if (d < static_cast<LD>(config.gimbal_min_distance) * 0.999L) break;
      ds.push_back(d);
    }
    for (const LD d : ds) {
      pts.push_back({lock[0] + d, d});
      pts.push_back({lock[1] - d, d});
    }
    std::sort(pts.begin(), pts.end(), [](const Point& x, const Point& y) { return x.b < y.b; });
    pts.erase(std::unique(pts.begin(), pts.end(), [](const Point& x, const Point& y) { return x.b == y.b; }), pts.end());
    double ratio_smallest = 0, sigma_at_lock = -1;
    LD smallest = INFINITY;
    // The true singular values in MPFR: the long double middle angles near π or ±π/2 are off
    // the lock by their rounding too (|π − fl(π)| ≈ 5e-20), which the distance must include.
    const Mp half_pi = Mp(mp_pi() / Mp(2));
    const Mp lock_mp[2] = {rot::is_proper(seq) ? Mp(0) : Mp(-half_pi), rot::is_proper(seq) ? mp_pi() : half_pi};
    for (Point& p : pts) {
      using std::abs;
      const Mp d0 = Mp(abs(Mp(Mp(p.b) - lock_mp[0]))), d1 = Mp(abs(Mp(Mp(p.b) - lock_mp[1])));
      p.distance = static_cast<LD>(d0 < d1 ? d0 : d1);
    }
    for (const Point& p : pts) {
      const std::array<double, 2> sv = euler_jacobian_singular_values(seq, 0.3L, p.b, 0.2L);
      r.gimbal.push_back({name, dbl(p.b), "sigma_min", sv[0]});
      r.gimbal.push_back({name, dbl(p.b), "sigma_max", sv[1]});
      r.gimbal.push_back({name, dbl(p.b), "lock_distance", dbl(p.distance)});
      if (p.b == lock[0]) sigma_at_lock = sv[0];  // the lock itself (exact for b = 0 and b = −π/2 rounded)
      if (p.distance > 0 && p.distance < smallest) {  // the point nearest to a lock
        smallest = p.distance;
        ratio_smallest = sv[0] / dbl(p.distance);
      }
    }
    gimbal[name] = {{"sigma_min_at_lower_lock", sigma_at_lock},
                    {"sigma_min_over_distance_at_smallest_distance", ratio_smallest},
                    {"smallest_distance", dbl(smallest)}};
  }
  r.summary = {{"c2_max_axis_separation_rad", dbl(max_separation)},
               {"c20_angular_speed", speeds},
               {"c5_matrix_lerp", blends},
               {"c3_gimbal", gimbal}};
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

namespace {
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return rot::studies::format_value(v);
}
}  // namespace

std::string lecture_csv(const Result& result) {
  std::string s = "study,figure,method,t,metric,value\n";
  for (const auto& row : result.lecture)
    s += "lecture," + row.figure + "," + row.method + "," + num(row.t) + "," + row.metric + "," + num(row.value) + "\n";
  return s;
}

std::string gimbal_csv(const Result& result) {
  std::string s = "study,sequence,middle_angle,metric,value\n";
  for (const auto& row : result.gimbal)
    s += "lecture," + row.sequence + "," + num(row.middle_angle) + "," + row.metric + "," + num(row.value) + "\n";
  return s;
}

nlohmann::ordered_json sidecar(const Result& result, const Config& config, const std::string& start_time) {
  nlohmann::ordered_json j;
  j["study"] = "lecture";
  j["build"] = rot::studies::build_info_json();
  j["start_time"] = start_time;
  j["run_time_seconds"] = result.seconds;
  j["seeds"] = nlohmann::ordered_json::array();  // nothing random
  j["configuration"] = {{"path_points", config.path_points},
                        {"gimbal_points_per_decade", config.gimbal_points_per_decade},
                        {"gimbal_min_distance", config.gimbal_min_distance},
                        {"gimbal_linear_points", config.gimbal_linear_points},
                        {"sequences", config.sequences}};
  j["c2"] = {{"sequence", "ZXZ (intrinsic: precession, nutation, spin)"},
             {"start_angles_rad", {dbl(c2_start[0]), dbl(c2_start[1]), dbl(c2_start[2])}},
             {"end_angles_rad", {dbl(c2_end[0]), dbl(c2_end[1]), dbl(c2_end[2])}},
             {"rotated_axis", "body z-axis (0, 0, 1)"},
             {"scalar", "long double"}};
  j["c20"] = {{"method", "central difference of rot::angular_distance, h = 2^-20, long double"}};
  j["c5"] = {{"pairs", "identity to the half turn diag(-1,-1,1) about z; identity to the quarter turn about z"}};
  j["c3"] = {{"jacobian", "body frame, columns R_C^T R_B^T e_A, R_C^T e_B, e_C (intrinsic ABC), exact in MPFR 259 bits, "
                          "singular values by Jacobi on J^T J; independent of the first and third angles"},
             {"reference_precision_bits", static_cast<int>(mpfr_get_prec(Mp(0).backend().data()))}};
  j["summary"] = result.summary;
  return j;
}

void write(const Result& result, const Config& config, const std::string& dir, const std::string& start_time) {
  const std::filesystem::path d(dir);
  rot::studies::write_file_atomically(d / "lecture.csv", lecture_csv(result));
  rot::studies::write_file_atomically(d / "gimbal.csv", gimbal_csv(result));
  rot::studies::write_file_atomically(d / "lecture.json", sidecar(result, config, start_time).dump(2) + "\n");
}

}  // namespace rot_study::lecture

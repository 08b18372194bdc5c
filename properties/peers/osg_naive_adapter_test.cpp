// The README's walkthrough ("Checking your own quaternion type"), run: osg::Quat wired up the
// way a first attempt would be — compose(a, b) = a * b and to_matrix / from_matrix reading
// osg::Matrixd's (row, col) as rot's — fails the laws, and the convention hints name both
// mistakes; the adapter of osg_adapter.hpp, which translates them, holds every law but the
// one OSG itself fails (a finding about OSG's slerp, not a convention).
#include <gtest/gtest.h>

#include <algorithm>

#include "../rot_check/run_laws.hpp"
#include "osg_adapter.hpp"

namespace {
struct NaiveOsg {
  osg::Quat q;
};
}  // namespace

template <>
struct rot::check::adapter<NaiveOsg> {
  using scalar = double;
  using Q = NaiveOsg;
  using Right = rot::check::adapter<osg::Quat>;
  static std::string name() { return "osg::Quat, naively"; }
  static Q from_wxyz(double w, double x, double y, double z) { return {osg::Quat(x, y, z, w)}; }
  static std::array<double, 4> to_wxyz(const Q& q) { return Right::to_wxyz(q.q); }
  static Q compose(const Q& a, const Q& b) { return {a.q * b.q}; }  // mistake 1: OSG's a * b applies a first
  static std::array<double, 3> rotate(const Q& q, const std::array<double, 3>& v) { return Right::rotate(q.q, v); }
  static Q inverse(const Q& q) { return {q.q.inverse()}; }
  static std::array<std::array<double, 3>, 3> to_matrix(const Q& q) {
    const osg::Matrixd m(q.q);  // mistake 2: M(r, c) taken as rot's m[r][c]; OSG's M is for row vectors
    return {{{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}}};
  }
  static Q from_matrix(const std::array<std::array<double, 3>, 3>& a) {
    osg::Matrixd m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = a[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    return {m.getRotate()};
  }
  static Q slerp(const Q& a, const Q& b, double t) { return {Right::slerp(a.q, b.q, t)}; }
};

namespace {

bool has(const std::vector<std::string>& hints, const std::string& start) {
  return std::any_of(hints.begin(), hints.end(), [&](const std::string& h) { return h.rfind(start, 0) == 0; });
}

TEST(ReadmeWalkthrough, theNaiveOsgAdapterFailsAndTheHintsNameBothMistakes) {
  const auto results = rot::check::run_laws<NaiveOsg>("NaiveOsg");
  const auto hints = rot::check::convention_hints(results);
  for (const auto& h : hints) std::cout << "  hint: " << h << "\n";
  auto failed = [&](const char* law) {
    for (const auto& r : results)
      if (r.law == law) return !r.passed;
    return false;
  };
  EXPECT_TRUE(failed("compositionMatchesTheHamiltonProduct"));
  EXPECT_TRUE(failed("composedRotationAppliesTheSecondFirst"));
  EXPECT_TRUE(failed("matrixMatchesTheOracle"));
  EXPECT_TRUE(has(hints, "composition order?")) << "the hints do not name the composition order";
  EXPECT_TRUE(has(hints, "matrix layout?")) << "the hints do not name the matrix layout";
}

// Every law on the conventions holds; what may fail is OSG's own finding (peer_osg.cpp: its
// slerp's unnormalised blend of close endpoints, which at these 200 cases also puts the
// constant-speed law 0.1% over its bound), and it suggests no convention.
TEST(ReadmeWalkthrough, theTranslatingOsgAdapterHoldsEveryLawButOsgsSlerpFinding) {
  const auto results = rot::check::run_laws<osg::Quat>("Osg");
  for (const auto& r : results)
    if (r.law != "slerpMatchesTheShortestGeodesic" && r.law != "slerpHasConstantAngularSpeed") {
      EXPECT_TRUE(r.passed) << r.law << ": " << r.failure;
    }
  EXPECT_TRUE(rot::check::convention_hints(results).empty());
}

}  // namespace

// The findings the peers' tests assert (registry.hpp, peer_*.cpp) are fit for the table:
// every known failure is classified — a bug, a documented convention or a documented
// precondition, its first words — and cites the library source it rests on (file:line);
// peer_json.hpp reads both from the text, and so does the report.
#include <gtest/gtest.h>

#include "peer_json.hpp"
#include "registry.hpp"

namespace {

TEST(PeerFindings, everyKnownFailureIsClassifiedAndCitesItsSource) {
  int findings = 0;
  for (const rot_peers::PeerSuite& s : rot_peers::suites())
    for (const auto& [law, why] : s.known) {
      ++findings;
      const rot_peers::Classified c = rot_peers::classify_finding(why);
      EXPECT_NE(c.classification, "unclassified") << s.suite << "." << law << ": '" << why
                                                  << "' does not start with bug:, documented convention: or documented precondition:";
      EXPECT_FALSE(c.source.empty()) << s.suite << "." << law << ": '" << why << "' cites no source file (name.h:line)";
      bool declared = false;
      for (const rot_peers::Law& l : s.laws) declared = declared || (l.name == law && l.body);
      EXPECT_TRUE(declared) << s.suite << ": the known failure names " << law << ", which is not a declared law";
    }
  RecordProperty("findings", findings);
}

TEST(PeerFindings, theClassificationIsTheFindingsFirstWords) {
  EXPECT_EQ(rot_peers::classify_finding("bug: x (a.h:3)").classification, "bug");
  EXPECT_EQ(rot_peers::classify_finding("bug (inaccuracy, marginal): x").classification, "bug");
  EXPECT_EQ(rot_peers::classify_finding("documented convention: y").classification, "documented convention");
  EXPECT_EQ(rot_peers::classify_finding("documented precondition: unit input").classification, "documented precondition");
  EXPECT_EQ(rot_peers::classify_finding("bugfix: z").classification, "unclassified");
  EXPECT_EQ(rot_peers::classify_finding("a convention").classification, "unclassified");
  EXPECT_EQ(rot_peers::classify_finding("bug: a (btMatrix3x3.h:529-531), b (quat_operations.hpp:712) and c.inl").source,
            "btMatrix3x3.h:529-531; quat_operations.hpp:712; c.inl");
}

TEST(PeerFindings, theMeasuredErrorIsReadFromTheFailingBound) {
  const rot_peers::MeasuredError e = rot_peers::measured_error("ZYX Euler (angles (0, 1, 0)): error 1024.32 eps exceeds the bound 19.9682 eps");
  EXPECT_TRUE(e.measured);
  EXPECT_DOUBLE_EQ(e.error_eps, 1024.32);
  EXPECT_DOUBLE_EQ(e.bound_eps, 19.9682);
  EXPECT_FALSE(rot_peers::measured_error("ZYX angle 3 = 6.28 is outside the declared [-1, 1]*pi").measured);
}

}  // namespace

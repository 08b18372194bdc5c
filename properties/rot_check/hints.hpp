// Convention hints: what an adapter probably got wrong, read from WHICH laws fail together
// and from the laws' own diagnoses (laws.hpp appends "the order is swapped", "a passive
// rotation", "it is the transpose", "it took the longer arc" to a failure when the swapped
// convention fits the case). One law failing says what is off; the pattern over all of them
// says why: a lost quaternion sign fails every law that compares components exactly while
// every law on the rotation itself holds; a wrong storage order fails almost everything.
//
// convention_hints(results) takes one suite's outcomes (every law of properties<Q>(), in any
// order) and returns one sentence per suspected convention, most specific first. It is used
// by the GoogleTest listener (gtest.hpp: printed after a suite with failures) and by the
// peers' JSON (properties/peers/peer_json.hpp: "hints").
#pragma once

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace rot::check {

struct law_outcome {
  std::string law;
  bool declared = true;
  bool passed = true;
  std::string failure;         // the failing assertion's description (laws.hpp)
  std::string counterexample;  // RapidCheck's shrunk input, as printed
};

inline std::vector<std::string> convention_hints(const std::vector<law_outcome>& results) {
  std::set<std::string> failed, held;
  std::map<std::string, std::string> text;  // law -> failure + counterexample
  for (const law_outcome& r : results) {
    if (!r.declared) continue;
    (r.passed ? held : failed).insert(r.law);
    text[r.law] = r.failure + "\n" + r.counterexample;
  }
  auto fails = [&](const char* law) { return failed.count(law) > 0; };
  auto holds = [&](const char* law) { return held.count(law) > 0; };
  auto says = [&](const char* law, const char* marker) { return fails(law) && text[law].find(marker) != std::string::npos; };
  std::vector<std::string> h;
  if (failed.empty()) return h;

  // The quaternion's sign: the laws that compare components exactly fail, every law about
  // the rotation (rotate, the matrix, the matrix round trip up to sign) holds.
  const bool rotation_right = holds("rotationMatchesTheOracle") && holds("matrixMatchesTheOracle") &&
                              holds("composedRotationAppliesTheSecondFirst") && holds("matrixRoundTripReturnsTheRotation");
  const bool exact_fail = fails("componentsRoundTripExactly") || fails("compositionMatchesTheHamiltonProduct") ||
                          fails("inverseMatchesTheOracle");
  // A wrong storage order permutes every input: the other laws' failures follow from it, so
  // it is the one hint given.
  if (fails("componentsRoundTripExactly") && !rotation_right)
    return {"storage order? to_wxyz(from_wxyz(q)) is not q and the rotation laws fail too: check that the adapter passes "
            "(w, x, y, z) in the order the type's constructor takes them (x, y, z, w for most game libraries) and reads "
            "them back the same way; the other failures follow from it, fix it first"};
  if (exact_fail && rotation_right)
    h.push_back("the sign of q? the laws on the rotation hold but those comparing components exactly fail: the type does not "
                "keep the quaternion's sign (a matrix-first type picks one; a constructor that makes w >= 0), which the "
                "laws only accept where q and -q mean the same rotation");
  if (says("compositionMatchesTheHamiltonProduct", "the order is swapped") || says("composedRotationAppliesTheSecondFirst", "a is applied first"))
    h.push_back("composition order? compose(a, b) gives b*a: the type's a * b applies a first (as osg::Quat's does) or is "
                "the JPL product; the adapter's compose must return the Hamilton a*b, b applied first");
  if (says("rotationMatchesTheOracle", "a passive rotation"))
    h.push_back("active or passive? rotate(q, v) gives q* v q, the inverse rotation: the type rotates frames (passive) or "
                "its q stands for the inverse; pass the conjugate in the adapter");
  if (says("matrixMatchesTheOracle", "it is the transpose"))
    h.push_back(std::string("matrix layout? to_matrix(q) is the transpose: column-major storage, a matrix for row vectors "
                            "(v M), or a passive matrix") +
                (fails("matrixRoundTripReturnsTheRotation") ? "; from_matrix reads it the same way, so the round trip fails too" : ""));
  // slerp(q, -q, t) moving away from q is the longer arc's signature too: the shorter path
  // between q and -q (the same rotation) is to stay.
  if (says("slerpMatchesTheShortestGeodesic", "it took the longer arc") || says("slerpStartsAtTheFirstAndEndsAtTheSecond", "slerp(q, -q, t)"))
    h.push_back("which arc? slerp took the longer great arc: it does not flip the sign of one end when q0.q1 < 0 (a missing "
                "sign flip, or a documented choice such as a shortestPath flag that defaults to false)");
  if (fails("slerpStartsAtTheFirstAndEndsAtTheSecond") && !says("slerpStartsAtTheFirstAndEndsAtTheSecond", "slerp(q, -q, t)") &&
      !(exact_fail && rotation_right))
    h.push_back("slerp's ends? slerp(a, b, 0) is not a (or slerp(a, b, 1) is not +-b, or slerp(q, +-q, t) leaves q): is t "
                "reversed, is the first end negated to make the path short, or is one end returned unchanged for close ends?");
  if (fails("compositionKeepsTheUnitNorm") && !fails("compositionMatchesTheHamiltonProduct"))
    h.push_back("normalisation? compose changes |q| beyond its rounding");
  if (fails("inverseMatchesTheOracle") && fails("composingWithTheInverseGivesTheIdentity"))
    h.push_back("inverse? q * inverse(q) is not 1: a lost sign in the conjugate, or no division by |q|^2");
  if (fails("matrixRoundTripReturnsTheRotation") && holds("matrixMatchesTheOracle"))
    h.push_back("matrix -> quaternion? from_matrix(to_matrix(q)) is not +-q while to_matrix is right: a branch of the "
                "conversion (Shepperd's pivot, the trace test near a half turn) is wrong");
  // The optional angle operations (rotation angle, axis-angle, angular distance, rotation
  // vector): the laws say when the result is half the rotation angle or the inverse rotation.
  std::string halves, inverses;
  for (const char* law : {"rotationAngleMatchesTheOracle", "axisAngleReproducesTheRotation", "angularDistanceMatchesTheOracle",
                          "rotationVectorMatchesTheOracle"}) {
    if (says(law, "it is half the rotation angle")) halves += (halves.empty() ? "" : ", ") + std::string(law);
    if (says(law, "it is the inverse rotation")) inverses += (inverses.empty() ? "" : ", ") + std::string(law);
  }
  if (!halves.empty())
    h.push_back("half angle? " + halves + ": the result is half the rotation angle, the quaternion's own angle on S3 "
                "(acos(w) for 2 acos(w), log(q) for 2 log(q)); the laws take the rotation's angle theta, q = (cos(theta/2), sin(theta/2) n)");
  if (!inverses.empty())
    h.push_back("axis or angle sign? " + inverses + ": the pair returned is the inverse rotation: the axis or the angle is "
                "negated (a passive convention, or the sign of w not taken into account)");
  if (fails("eulerAnglesReproduceTheRotation")) {
    const std::string& t = text["eulerAnglesReproduceTheRotation"];
    if (t.find("away from gimbal lock") == std::string::npos && t.find("gimbal lock") != std::string::npos)
      h.push_back("Euler extraction near gimbal lock? the failing case is at or near the lock: "
                  "asin/acos of the middle angle's sine, or the outer angles read from O(cos) matrix entries");
    else
      h.push_back("Euler sequence? the angles do not rebuild the rotation even away from gimbal lock: intrinsic or extrinsic, "
                  "(a, b, c) or (c, b, a), the sign of each angle (check the declared sequence against the type's own)");
  }
  if (fails("eulerAnglesAreInTheDeclaredRanges"))
    h.push_back("Euler ranges? an angle lies outside the declared range: the declared ranges are not the type's, or the type "
                "does not wrap an angle (2*atan2 at the singularity lies in (-2pi, 2pi])");
  return h;
}

}  // namespace rot::check

// OGRE's Ogre::Quaternion (float) under the adapter laws. The known failures are findings
// about OGRE, asserted so that a change in OGRE is noticed.
#include "ogre_adapter.hpp"
#include "add_peer.hpp"

namespace {
const std::vector<std::string> conventions = {
    "members w,x,y,z; constructor Quaternion(w,x,y,z) (OgreQuaternion.h:69, :344)",
    "q1*q2: order not in the header (OgreQuaternion.h:185), KAT: Hamilton; q*v active (:225)",
    "Matrix3 m[row][col], M*v on columns, active RX/RY/RZ (OgreMatrix3.h:38-50, :96, :315)",
    "Slerp(t,p,q,shortestPath=false): not the shortest path by default (OgreQuaternion.h:285-300); called with the default",
    "ToEulerAnglesZYX: yaw*pitch*roll = intrinsic ZYX (OgreMatrix3.h:234-247); ranges not stated"};
// Documented convention: Slerp's shortestPath defaults to false (OgreQuaternion.h:299-300,
// "torque-minimal (unless shortestPath=false)"): from q0 = (0,0,0,-1) to q1 = R_z(90°) it takes
// the longer arc (seed 20260001, t = 1/1024: 25736 eps off the shorter one).
// Bug (inaccuracy): ToEulerAnglesZYX (OgreMatrix3.h:247; the code is compiled into libOgreMain)
// returns pitch = -1.57045102 for q = (-h, 0, h, 0) = R_y(-pi/2) exactly: 3.5e-4 rad, 2897 eps
// off, the sqrt(eps) loss of an asin of a matrix entry rounded near -1.
const std::vector<rot::check::known_failure> known = {
    {"slerpMatchesTheShortestGeodesic",
     "documented convention: Slerp(t, p, q, shortestPath = false) by default follows the given signs, not the shorter arc "
     "(OgreQuaternion.h:285-300)"},
    {"slerpHasConstantAngularSpeed",
     "documented convention: with shortestPath = false (OgreQuaternion.h:299-300) s(t) leaves the shorter arc (its speed is "
     "that of the longer one)"},
    {"eulerAnglesReproduceTheRotation",
     "bug: Matrix3::ToEulerAnglesZYX (OgreMatrix3.h:247) at gimbal lock returns pitch 3.5e-4 rad off pi/2 (float), "
     "the sqrt(eps) loss of an asin of a rounded matrix entry"}};
const bool registered = rot_peers::add_peer<Ogre::Quaternion>("OGRE", rot_peers::ogre_version(), conventions, known);
}  // namespace

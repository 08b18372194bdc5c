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
    "ToEulerAngles{ZYX,XYZ,XZY,YXZ,YZX,ZXY}: yaw*pitch*roll = intrinsic, in the letters' order (OgreMatrix3.h:234-248); ranges not stated",
    "ToAngleAxis/FromAngleAxis (OgreQuaternion.h:141-145); nlerp(t,p,q,shortestPath=false) called with the default (:320-335); "
    "normalise() = q/Norm() (:211-218)"};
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
     "the sqrt(eps) loss of an asin of a rounded matrix entry"},
    // Bug (inaccuracy): ToAngleAxis (OgreQuaternion.h:145; compiled into libOgreMain) returns
    // angle 0 for a rotation whose w rounds to 1, the acos(w) loss. Seed 20260001: q = (1,
    // 1.22070312e-4, 0, 0) gives 0 for 2.44140625e-4: 2048 eps, bound 5.7.
    {"rotationAngleMatchesTheOracle",
     "bug: ToAngleAxis (OgreQuaternion.h:145) loses small angles (sqrt(eps), acos of w): a rotation by 2.4e-4 comes back as "
     "angle 0, 2048 eps off"},
    // Bug (inaccuracy): the same. Seed 20260001: q = (1, 7.62939453e-06, 0, 0) gives angle 0: the
    // rotation back is 64 eps off, bound 5.9.
    {"axisAngleReproducesTheRotation",
     "bug: ToAngleAxis (OgreQuaternion.h:145) returns angle 0 for a rotation by 1.5e-5 (64 eps off)"}};
const bool registered = rot_peers::add_peer<Ogre::Quaternion>("OGRE", rot_peers::ogre_version(), conventions, known);
}  // namespace

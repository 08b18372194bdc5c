// rot — the umbrella header: everything in the library. Conventions: conventions.hpp.
#pragma once

#include "conventions.hpp"
#include "scalar.hpp"
#include "error.hpp"
#include "vec3.hpp"
#include "quaternion.hpp"
#include "quaternion_exp.hpp"
#include "matrix.hpp"
#include "axis_angle.hpp"
#include "convert.hpp"
#include "orthonormalize.hpp"
#include "distance.hpp"
#include "slerp.hpp"
#include "random.hpp"
#include "complex2d.hpp"
#include "euler.hpp"
#include "counted.hpp"

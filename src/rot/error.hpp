// Errors raised by rot on bad input. See conventions.hpp for the library's conventions.
#pragma once

#include <stdexcept>
#include <string>

namespace rot {

// Raised for input that has no meaning as a rotation: a zero or non-finite quaternion, a
// matrix that is not a rotation, an unknown Euler sequence, a zero axis. The message names
// what was wrong; nothing silently turns into NaN.
class invalid_rotation : public std::invalid_argument {
 public:
  explicit invalid_rotation(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace rot

// Numbers in messages and descriptions: the shortest form at a precision.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace seiche {

/// `v` with `digits` significant digits, as std::ostream prints it ("1e-05", "0.08").
inline std::string format_number(double v, int digits = 12) {
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

}  // namespace seiche

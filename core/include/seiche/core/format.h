// Numbers in messages and descriptions: the shortest form at a precision.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

#include "seiche/core/types.h"

namespace seiche {

/// `v` with `digits` significant digits, as std::ostream prints it ("1e-05", "0.08").
inline std::string format_number(double v, int digits = 12) {
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

/// A number in a message or a description: `digits` significant digits
/// (6, std::ostream's default, unless said).
inline std::string fmt(double v, int digits = 6) { return format_number(v, digits); }

/// A point in a message: "(x, y)" at `digits` significant digits.
inline std::string fmt(const Vec2& p, int digits = 6) {
  return "(" + format_number(p.x(), digits) + ", " + format_number(p.y(), digits) + ")";
}

/// The shortest form of `v` that reads back as exactly `v` ("0.9", not
/// "0.90000000000000002"): for numbers a reader must get bit for bit.
inline std::string format_exact(double v) {
  for (int digits = 15; digits < 17; ++digits) {
    const std::string s = format_number(v, digits);
    if (std::stod(s) == v) return s;
  }
  return format_number(v, 17);
}

}  // namespace seiche

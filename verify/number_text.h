// Numbers as report text: `digits` significant digits, the shortest form (std::setprecision).
#pragma once
#include <iomanip>
#include <sstream>
#include <string>

namespace rtb {

inline std::string number_text(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

}  // namespace rtb

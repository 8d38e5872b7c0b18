// Numbers in messages and reports: one formatter for the whole project, with significant digits (fmt's general
// format, as printf's %g), so a value far below 1 still shows its digits ("rcond 2.2e-17", not "0.000000").
#pragma once
#include <string>

namespace rtb {

// `v` with `significant` significant digits in the shortest of fixed and exponent notation ("0.0123", "1.23e+08");
// non-finite values as "nan", "inf", "-inf".
std::string format_number(double v, int significant = 3);

}  // namespace rtb

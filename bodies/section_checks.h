// Precondition checks shared by the section builders (shell_section.cpp, beam_section.cpp): a named
// rtb::ConfigError for non-positive or non-finite material and geometry values.
#pragma once
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/number_format.h"

namespace rtb::bodies::detail {

inline void require_positive(double v, const char* what, const char* fn) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw ConfigError(std::string(fn) + ": " + what + " must be a positive finite number (got " + format_number(v, 6) +
                      ")");
}

}  // namespace rtb::bodies::detail

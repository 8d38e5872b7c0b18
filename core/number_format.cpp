// The project's one number formatter (core/number_format.h), on fmt.
#include "core/number_format.h"

#include <fmt/format.h>

namespace rtb {

std::string format_number(double v, int significant) { return fmt::format("{:.{}g}", v, significant); }

}  // namespace rtb

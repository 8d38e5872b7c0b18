// Nice tick values after Heckbert (1990) (see nice_ticks.h).
#include "render/nice_ticks.h"

#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace rtb::render {
namespace {

// Heckbert's rounded nice number: the member of {1, 2, 5, 10} x 10^k nearest to x (thresholds 1.5, 3, 7),
// so that 2/3 x < nice_number(x) <= 5/3 x.
double nice_number(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  const double f = x / p;  // in [1, 10)
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * p;
}

}  // namespace

Ticks nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) {
    throw ConfigError("tick range [" + format_number(lo, 6) + ", " + format_number(hi, 6) +
                      "] is empty or not finite: give a lower bound below the upper bound");
  }
  if (target < 2) target = 2;
  Ticks t;
  // The step is rounded from the exact spacing of `target` ticks over the range (Heckbert also rounds the
  // range first to label a widened axis; a colour bar keeps its range, so that step is skipped).
  t.step = nice_number((hi - lo) / (target - 1));
  // Tolerance of a few ulps of the range so that end points equal to a multiple of step are kept.
  const double eps = 1e-9;
  const long k0 = static_cast<long>(std::ceil(lo / t.step - eps));
  const long k1 = static_cast<long>(std::floor(hi / t.step + eps));
  for (long k = k0; k <= k1; ++k) t.values.push_back(static_cast<double>(k) * t.step);
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(t.step) + 1e-9)));
  return t;
}

std::string tick_label(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  // A tiny negative value prints as "-0", "-0.0", ...: drop the sign when every digit is zero.
  if (!s.empty() && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

double nice_floor(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) {
    throw ConfigError("nice_floor needs a positive finite number, got " + format_number(x, 6));
  }
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  const double f = x / p;
  return (f >= 5.0 ? 5.0 : f >= 2.0 ? 2.0 : 1.0) * p;
}

}  // namespace rtb::render

// Presets and MLI reduction for surface thermo-optical properties (sources in surface_optics.h).
#include "thermal/surface_optics.h"

#include "core/number_format.h"

#include <cmath>

#include "core/error.h"

namespace rtb::thermal {

FaceOptics white_paint_optics() { return {0.26, 0.88}; }

FaceOptics bare_cfrp_optics() { return {0.92, 0.85}; }

FaceOptics mli_covered_optics(double outer_absorptivity, double outer_emissivity, double effective_emittance) {
  check_optics({outer_absorptivity, outer_emissivity}, "MLI outer layer");
  if (!(std::isfinite(effective_emittance) && effective_emittance > 0.0 && effective_emittance <= 1.0)) {
    throw ConfigError("MLI effective emittance = " + format_number(effective_emittance, 6) +
                      " must be in (0, 1]; typical blankets have 0.005-0.05");
  }
  const double sum = outer_emissivity + effective_emittance;
  return {effective_emittance * outer_absorptivity / sum, effective_emittance * outer_emissivity / sum};
}

void check_optics(const FaceOptics& optics, const std::string& item) {
  auto in_range = [](double v) { return std::isfinite(v) && v > 0.0 && v <= 1.0; };
  if (!in_range(optics.absorptivity)) {
    throw ConfigError(item + ": solar absorptivity = " + format_number(optics.absorptivity, 6) +
                      " must be in (0, 1]");
  }
  if (!in_range(optics.emissivity)) {
    throw ConfigError(item + ": infrared emissivity = " + format_number(optics.emissivity, 6) +
                      " must be in (0, 1]");
  }
}

}  // namespace rtb::thermal

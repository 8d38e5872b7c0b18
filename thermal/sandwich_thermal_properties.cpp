// Honeycomb sandwich conductance and face-node heat capacity (formulas and sources in
// sandwich_thermal_properties.h).
#include "thermal/sandwich_thermal_properties.h"

#include "core/number_format.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace rtb::thermal {
namespace {

void check_positive(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw ConfigError(std::string("sandwich thermal properties: ") + what + " = " + format_number(v, 6) +
                      " must be positive and finite (SI units)");
  }
}

}  // namespace

double honeycomb_core_conductance(double foil_conductivity, double core_density, double foil_density,
                                  double core_thickness) {
  check_positive(foil_conductivity, "foil conductivity [W/(m K)]");
  check_positive(core_density, "core density [kg/m^3]");
  check_positive(foil_density, "foil density [kg/m^3]");
  check_positive(core_thickness, "core thickness [m]");
  if (core_density >= foil_density) {
    throw ConfigError("sandwich thermal properties: core density must be below the foil density");
  }
  return foil_conductivity * (core_density / foil_density) / core_thickness;
}

double face_node_heat_capacity(double face_density, double face_thickness, double face_specific_heat,
                               double core_density, double core_thickness, double core_specific_heat) {
  check_positive(face_density, "face density [kg/m^3]");
  check_positive(face_thickness, "face thickness [m]");
  check_positive(face_specific_heat, "face specific heat [J/(kg K)]");
  check_positive(core_density, "core density [kg/m^3]");
  check_positive(core_thickness, "core thickness [m]");
  check_positive(core_specific_heat, "core specific heat [J/(kg K)]");
  return face_density * face_thickness * face_specific_heat +
         0.5 * core_density * core_thickness * core_specific_heat;
}

double default_core_conductance() {
  // 5052 aluminium foil 138 W/(m K), 2680 kg/m^3 (ASM); core 54 kg/m^3, 69 mm thick.
  return honeycomb_core_conductance(138.0, 54.0, 2680.0, 0.069);
}

double default_face_heat_capacity() {
  // T300/epoxy 1550 kg/m^3, 0.5 mm, 900 J/(kg K); aluminium core 54 kg/m^3, 69 mm, 900 J/(kg K).
  return face_node_heat_capacity(1550.0, 0.0005, 900.0, 54.0, 0.069, 900.0);
}

}  // namespace rtb::thermal

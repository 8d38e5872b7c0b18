// Boundary checks of a thermal load case (the rules are listed in thermal_case.h).
#include "thermal/thermal_case.h"

#include "core/number_format.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"

namespace rtb::thermal {
namespace {

void check_positive(double v, const std::string& item, const std::string& what) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw ConfigError(item + ": " + what + " = " + format_number(v, 6) + " must be positive and finite");
  }
}

std::string plate_item(const PlateThermalSpec& p, std::size_t i) {
  return "thermal plate '" + (p.name.empty() ? std::to_string(i) : p.name) + "'";
}

void validate_plate(const PlateThermalSpec& p, std::size_t index) {
  const std::string item = plate_item(p, index);
  if (p.nodes.rows() == 0) throw ConfigError(item + ": has no nodes");
  if (p.normals.rows() != p.nodes.rows()) {
    throw ConfigError(item + ": " + std::to_string(p.normals.rows()) + " normals for " +
                      std::to_string(p.nodes.rows()) + " nodes; give one front-face normal per node");
  }
  if (!p.nodes.allFinite()) throw ConfigError(item + ": a node position is not finite");
  for (Eigen::Index k = 0; k < p.normals.rows(); ++k) {
    const double len = p.normals.row(k).norm();
    if (!std::isfinite(len) || std::abs(len - 1.0) > 1e-6) {
      throw ConfigError(item + ", node " + std::to_string(k) + ": front-face normal has length " +
                        format_number(len, 6) + "; normals must be unit vectors (normalise them)");
    }
  }
  check_optics(p.front, item + " front face");
  check_optics(p.back, item + " back face");
  check_positive(p.core_conductance, item, "core through-thickness conductance [W/(m^2 K)]");
  check_positive(p.front_heat_capacity, item, "front face areal heat capacity [J/(m^2 K)]");
  check_positive(p.back_heat_capacity, item, "back face areal heat capacity [J/(m^2 K)]");
}

void validate_member(const TrussMemberThermalSpec& m, std::size_t index) {
  const std::string item = "thermal truss member '" + (m.name.empty() ? std::to_string(index) : m.name) + "'";
  if (!m.end_a.allFinite() || !m.end_b.allFinite()) throw ConfigError(item + ": an end point is not finite");
  if (!((m.end_b - m.end_a).norm() > 0.0)) throw ConfigError(item + ": end points coincide (zero length)");
  check_optics(m.optics, item);
  check_positive(m.equivalent_diameter, item, "equivalent diameter [m]");
  check_positive(m.heat_capacity_per_length, item, "heat capacity per length [J/(m K)]");
}

}  // namespace

double box_equivalent_diameter(double side) { return 4.0 * side / std::numbers::pi; }

void check_hour(double hour) {
  if (!(std::isfinite(hour) && hour >= 0.0 && hour < 24.0)) {
    throw ConfigError("thermal case: hour = " + format_number(hour, 6) +
                      " must be a local solar time in [0, 24) h");
  }
}

void validate(const ThermalCase& c) {
  const Eigen::Matrix3d& r = c.pointing.orbit_from_antenna;
  if (!r.allFinite() || !(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-9) ||
      std::abs(r.determinant() - 1.0) > 1e-9) {
    throw ConfigError("thermal pointing: orbit_from_antenna must be a proper rotation matrix "
                      "(orthonormal, determinant +1)");
  }
  const Environment& e = c.environment;
  check_positive(e.solar_constant, "thermal environment", "solar constant [W/m^2]");
  check_positive(e.earth_radius, "thermal environment", "Earth radius [m]");
  check_positive(e.orbit_radius, "thermal environment", "orbit radius [m]");
  if (e.orbit_radius <= e.earth_radius) {
    throw ConfigError("thermal environment: orbit radius must exceed the Earth radius");
  }
  if (!(std::isfinite(e.earth_ir_flux) && e.earth_ir_flux >= 0.0)) {
    throw ConfigError("thermal environment: Earth IR flux must be finite and >= 0 W/m^2");
  }
  if (!(std::isfinite(e.earth_albedo) && e.earth_albedo >= 0.0 && e.earth_albedo <= 1.0)) {
    throw ConfigError("thermal environment: Earth albedo must be in [0, 1]");
  }
  if (!(std::isfinite(e.space_temperature) && e.space_temperature >= 0.0)) {
    throw ConfigError("thermal environment: space temperature must be finite and >= 0 K");
  }
  check_positive(c.reference_temperature, "thermal case", "reference (stress-free) temperature [K]");
  sun_declination(c.season);  // checks the day of year
  for (std::size_t i = 0; i < c.plates.size(); ++i) validate_plate(c.plates[i], i);
  for (std::size_t i = 0; i < c.truss.size(); ++i) validate_member(c.truss[i], i);
}

}  // namespace rtb::thermal

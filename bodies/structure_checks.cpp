// The shared validation pass (see structure_checks.h).
#include "bodies/structure_checks.h"

#include "bodies/size_estimate.h"

#include <fmt/core.h>

#include <cmath>
#include <map>
#include <string>

#include "bodies/plate_mesher.h"
#include "core/error.h"

namespace rtb::bodies {

namespace {

std::string item(const std::string& kind, std::size_t i, const std::string& name) {
  return fmt::format("{}[{}] ('{}')", kind, i, name);
}

template <class Vec>
void check_point(const Vec& v, const std::string& path) {
  for (int c = 0; c < int(v.size()); ++c) {
    if (!std::isfinite(v[c]) || std::abs(v[c]) > kMaxCoordinate) {
      throw ConfigError(fmt::format("{}[{}]: coordinate {:.6g} m is outside +-{:.6g} m (the bound on every "
                                    "coordinate of a description); check its unit (metres)",
                                    path, c, v[c], kMaxCoordinate));
    }
  }
}

void check_coordinates(const StructureSpec& s) {
  for (std::size_t k = 0; k < s.plates.size(); ++k) {
    for (int c = 0; c < 4; ++c) check_point(s.plates[k].corners[c], fmt::format("plates[{}].corners_m[{}]", k, c));
  }
  for (std::size_t i = 0; i < s.truss_nodes.size(); ++i) {
    check_point(s.truss_nodes[i].position, fmt::format("truss.nodes[{}].position_m", i));
  }
  for (std::size_t i = 0; i < s.beams.size(); ++i) {
    check_point(s.beams[i].start, fmt::format("beams[{}].start_m", i));
    check_point(s.beams[i].end, fmt::format("beams[{}].end_m", i));
  }
  for (std::size_t i = 0; i < s.supports.size(); ++i) check_point(s.supports[i].point.at, fmt::format("supports[{}].at_m", i));
  for (std::size_t i = 0; i < s.mounts.size(); ++i) check_point(s.mounts[i].point.at, fmt::format("mounts[{}].at_m", i));
  for (std::size_t i = 0; i < s.actuators.size(); ++i) {
    check_point(s.actuators[i].point.at, fmt::format("actuators[{}].at_m", i));
  }
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    if (s.probes[i].point) check_point(s.probes[i].point->at, fmt::format("probes[{}].at_m", i));
  }
  for (std::size_t i = 0; i < s.hinges.size(); ++i) {
    for (int e = 0; e < 2; ++e) check_point(s.hinges[i].line[e], fmt::format("hinges[{}].line_m[{}]", i, e));
  }
  for (std::size_t c = 0; c < s.load_cases.size(); ++c) {
    const auto& lc = s.load_cases[c];
    for (std::size_t f = 0; f < lc.point_forces.size(); ++f) {
      if (!lc.point_forces[f].point.plate.empty()) {
        check_point(lc.point_forces[f].point.at, fmt::format("load_cases[{}].point_forces[{}].at_m", c, f));
      }
    }
    for (std::size_t p = 0; p < lc.pressures.size(); ++p) {
      if (lc.pressures[p].centre) check_point(*lc.pressures[p].centre, fmt::format("load_cases[{}].pressures[{}].centre_m", c, p));
    }
  }
}

void check_range(double v, double limit, const std::string& path, const char* unit, const char* what) {
  if (!(std::abs(v) <= limit)) {
    throw ConfigError(fmt::format("{}: {:.6g} {} is beyond {:.6g} {}, the bound on {} (docs/errors.md); check the "
                                  "value and its unit",
                                  path, v, unit, limit, unit, what));
  }
}

// A value that must lie within [floor, limit] (both positive): outside, the message gives the range.
void check_within(double v, double floor, double limit, const std::string& path, const char* unit, const char* what) {
  if (!(v >= floor && v <= limit)) {
    throw ConfigError(fmt::format("{}: {:.6g} {} is outside [{:.6g}, {:.6g}] {}, the range of {} (docs/errors.md); check "
                                  "the value and its unit",
                                  path, v, unit, floor, limit, unit, what));
  }
}

void check_layer(const IsotropicLayer& l, const std::string& path) {
  check_within(l.E, kMinModulus, kMaxModulus, path + ".E_Pa", "Pa", "a modulus");
  check_within(l.thickness, kMinLayerThickness, kMaxSectionSize, path + ".thickness_m", "m", "a thickness");
  check_range(l.density, kMaxDensity, path + ".density_kg_m3", "kg/m^3", "a density");
  check_range(l.cte, kMaxCte, path + ".cte_per_K", "1/K", "a CTE");
}

void check_materials(const StructureSpec& s) {
  for (const auto& [name, m] : s.plate_materials) {
    const std::string path = "plate_materials." + name;
    check_layer(m.layer, path + (m.kind == PlateMaterial::Kind::Sandwich ? ".face" : ".layer"));
    if (m.kind == PlateMaterial::Kind::Sandwich) {
      check_within(m.core.G_L, kMinModulus, kMaxModulus, path + ".core.G_L_Pa", "Pa", "a modulus");
      check_within(m.core.G_W, kMinModulus, kMaxModulus, path + ".core.G_W_Pa", "Pa", "a modulus");
      check_range(m.core.density, kMaxDensity, path + ".core.density_kg_m3", "kg/m^3", "a density");
      check_within(m.core.thickness, kMinLayerThickness, kMaxSectionSize, path + ".core.thickness_m", "m", "a thickness");
      check_range(m.core.cte, kMaxCte, path + ".core.cte_per_K", "1/K", "a CTE");
    }
  }
  for (const auto& [name, m] : s.beam_materials) {
    const std::string path = "beam_materials." + name;
    check_within(m.E, kMinModulus, kMaxModulus, path + ".E_Pa", "Pa", "a modulus");
    check_within(m.G, kMinModulus, kMaxModulus, path + ".G_Pa", "Pa", "a modulus");
    check_range(m.density, kMaxDensity, path + ".density_kg_m3", "kg/m^3", "a density");
    check_range(m.cte, kMaxCte, path + ".cte_per_K", "1/K", "a CTE");
    check_within(m.height, kMinSectionSize, kMaxSectionSize, path + ".height_m", "m", "a section dimension");
    check_within(m.width, kMinSectionSize, kMaxSectionSize, path + ".width_m", "m", "a section dimension");
    if (m.section == BeamMaterial::Section::Box) {
      check_within(m.wall, kMinWall, kMaxSectionSize, path + ".wall_m", "m", "a box wall");
    }
  }
  for (const auto& [name, p] : s.piezos) {
    const std::string path = "piezo_stacks." + name;
    check_within(p.stiffness, kMinStackStiffness, kMaxStackStiffness, path + ".stiffness_N_per_m", "N/m",
                 "a stack stiffness");
    check_range(p.d33, kMaxD33, path + ".d33_m_per_V", "m/V", "a piezoelectric coefficient");
    check_range(p.voltage_min, kMaxVoltage, path + ".voltage_min_V", "V", "a voltage");
    check_range(p.voltage_max, kMaxVoltage, path + ".voltage_max_V", "V", "a voltage");
    check_range(p.bias, kMaxVoltage, path + ".bias_V", "V", "a voltage");
    check_range(p.length, kMaxSectionSize, path + ".length_m", "m", "a stack length");
  }
  for (std::size_t i = 0; i < s.mounts.size(); ++i) {
    for (std::size_t k = 0; k < s.mounts[i].springs.size(); ++k) {
      check_within(s.mounts[i].springs[k].stiffness, kMinSpringStiffness, kMaxStackStiffness,
                   fmt::format("mounts[{}].springs[{}].stiffness_N_per_m", i, k), "N/m", "a spring stiffness");
    }
  }
}

// Load cases and the thermal environment: values whose products with the structure's stay finite.
void check_loads_and_thermal(const StructureSpec& s) {
  if (!(s.reference_temperature > 0 && s.reference_temperature <= kMaxTemperature)) {
    throw ConfigError(fmt::format("reference_temperature_K: {:.6g} K is outside (0, {:.6g}] K, the range of an absolute "
                                  "temperature (docs/errors.md); check the value and its unit (kelvin)",
                                  s.reference_temperature, kMaxTemperature));
  }
  for (std::size_t c = 0; c < s.load_cases.size(); ++c) {
    const auto& lc = s.load_cases[c];
    const std::string path = fmt::format("load_cases[{}]", c);
    for (const auto& [name, v] : lc.actuator_voltages) check_range(v, kMaxVoltage, path + ".actuator_voltages_V." + name, "V", "a voltage");
    for (const auto& [name, v] : lc.actuator_forces) check_range(v, kMaxForce, path + ".actuator_forces_N." + name, "N", "a force");
    for (std::size_t f = 0; f < lc.point_forces.size(); ++f) {
      for (int i = 0; i < 3; ++i) {
        check_range(lc.point_forces[f].force[i], kMaxForce, fmt::format("{}.point_forces[{}].force_N[{}]", path, f, i), "N", "a force");
        check_range(lc.point_forces[f].moment[i], kMaxForce, fmt::format("{}.point_forces[{}].moment_Nm[{}]", path, f, i), "N m", "a moment");
      }
    }
    for (std::size_t p = 0; p < lc.pressures.size(); ++p) {
      check_range(lc.pressures[p].pressure, kMaxPressure, fmt::format("{}.pressures[{}].pressure_Pa", path, p), "Pa", "a pressure");
    }
    for (std::size_t t = 0; t < lc.temperatures.size(); ++t) {
      const auto& pt = lc.temperatures[t];
      const std::string tp = fmt::format("{}.temperatures[{}]", path, t);
      check_range(pt.soak, kMaxTemperatureRise, tp + ".soak_K", "K", "a temperature rise");
      check_range(pt.through_thickness, kMaxTemperatureRise, tp + ".through_thickness_K", "K", "a temperature rise");
      for (int i = 0; i < 2; ++i) check_range(pt.gradient[i], kMaxGradient, fmt::format("{}.gradient_K_per_m[{}]", tp, i), "K/m", "a gradient");
    }
    check_range(lc.truss_soak, kMaxTemperatureRise, path + ".truss_soak_K", "K", "a temperature rise");
  }
  if (s.thermal) {
    check_range(s.thermal->core_conductance, kMaxConductance, "thermal.core.conductance_W_per_m2K", "W/(m^2 K)", "a conductance");
    check_range(s.thermal->face_heat_capacity, kMaxHeatCapacity, "thermal.core.face_heat_capacity_J_per_m2K", "J/(m^2 K)",
                "a heat capacity");
    check_range(s.thermal->truss_specific_heat, kMaxSpecificHeat, "thermal.truss.specific_heat_J_per_kgK", "J/(kg K)",
                "a specific heat");
  }
}

// A beam needs two distinct ends (its axis and length); a truss member's nodes are compared once they exist.
void check_beam_ends(const StructureSpec& s) {
  for (std::size_t i = 0; i < s.beams.size(); ++i) {
    if (!((s.beams[i].end - s.beams[i].start).norm() > 0)) {
      throw ConfigError(item("beams", i, s.beams[i].name) + ": start_m and end_m coincide; a beam needs a length");
    }
  }
}

}  // namespace

void check_structure_spec(const StructureSpec& s) {
  check_coordinates(s);
  check_materials(s);
  check_beam_ends(s);
  check_loads_and_thermal(s);
  check_model_size(s, available_memory_bytes());
}

void check_structure_model(const StructureModel& m) {
  std::map<int, std::size_t> first_on_node;
  for (std::size_t i = 0; i < m.actuators.size(); ++i) {
    const auto& a = m.actuators[i];
    const auto& node = m.nodes[a.plate_node];
    const std::string who = item("actuators", i, a.name);
    if (node.fix.all()) {
      throw ConfigError(who + ": its reflector node " + node.label +
                        " is fully held by a support, so the stack could not move it; move at_m or the support");
    }
    const auto [it, fresh] = first_on_node.emplace(a.plate_node, i);
    if (!fresh && !m.spec.allow_shared_actuator_nodes) {
      throw ConfigError(fmt::format("{}: acts on reflector node {}, as {} does; give it its own at_m, or set "
                                    "allow_shared_actuator_nodes to true to stack actuators on one node",
                                    who, node.label, item("actuators", it->second, m.actuators[it->second].name)));
    }
  }
}

}  // namespace rtb::bodies

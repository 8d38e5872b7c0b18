// The on-orbit reference state of a thermal deformation (see thermal_reference.h).
#include "verify/thermal/thermal_reference.h"

#include <cmath>
#include <fmt/format.h>

#include "core/error.h"
#include "verify/thermal/thermal_load.h"

namespace rtb::verify {

std::string ThermalReference::label() const {
  switch (kind) {
    case Kind::Assembly: return "assembly";
    case Kind::DayMean: return "day-mean";
    case Kind::Hour: return fmt::format("hour {:g}", hour);
  }
  return "assembly";
}

ThermalReference parse_thermal_reference(const std::string& text) {
  ThermalReference r;
  if (text == "assembly") return r;
  if (text == "day-mean") {
    r.kind = ThermalReference::Kind::DayMean;
    return r;
  }
  std::size_t used = 0;
  double h = 0;
  try {
    h = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !(h >= 0 && h < 24)) {
    throw ConfigError("--reference " + text + ": expected assembly, day-mean or an hour in [0, 24)");
  }
  r.kind = ThermalReference::Kind::Hour;
  r.hour = h;
  return r;
}

Eigen::MatrixX3d reference_displacement(bodies::StaticSolver& solver, const bodies::StructureModel& model,
                                        const thermal::ThermalCase& thermal_case, double stress_free,
                                        thermal::ThermalMethod method, const ThermalReference& reference) {
  Eigen::MatrixX3d u = Eigen::MatrixX3d::Zero(Eigen::Index(model.nodes.size()), 3);
  if (reference.kind == ThermalReference::Kind::Assembly) return u;
  std::vector<double> hours;
  if (reference.kind == ThermalReference::Kind::Hour) hours.push_back(reference.hour);
  else for (int h = 0; h < 24; ++h) hours.push_back(h);
  const auto day = thermal_fields(thermal_case, hours, method);
  for (const auto& f : day.steps) {
    u += solver.solve(thermal_load_case(model, f, stress_free, "reference " + reference.label())).displacement;
  }
  return u / double(day.steps.size());
}

}  // namespace rtb::verify

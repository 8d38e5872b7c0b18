// The on-orbit reference state of a thermal deformation: the shape the surface had when it was calibrated, so
// that the error a flight system sees is the displacement relative to it, u - u_ref. The reference is the
// assembly state (u_ref = 0: the description's stress-free state), the state at a given hour of the same day, or
// the mean over the day's 24 hourly states (a surface calibrated on orbit at its average shape).
#pragma once
#include <Eigen/Core>
#include <string>

#include "bodies/static_solver.h"
#include "thermal/thermal_solver.h"

namespace rtb::verify {

struct ThermalReference {
  enum class Kind { Assembly, Hour, DayMean } kind = Kind::Assembly;
  double hour = 0;             // Kind::Hour: local solar time [h] in [0, 24)
  std::string label() const;   // "assembly", "day-mean" or "hour 6"
};

// "assembly", "day-mean" or an hour in [0, 24); throws ConfigError naming the option otherwise.
ThermalReference parse_thermal_reference(const std::string& text);

// u_ref for every model node (rows as StaticResult::displacement) on the plant of `solver`: zero for the
// assembly state, else the solved thermal state(s) of `season` by `method` (and the same stress-free temperature).
Eigen::MatrixX3d reference_displacement(bodies::StaticSolver& solver, const bodies::StructureModel& model,
                                        const thermal::ThermalCase& thermal_case, double stress_free,
                                        thermal::ThermalMethod method, const ThermalReference& reference);

}  // namespace rtb::verify

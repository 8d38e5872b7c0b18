// The work of `rtb static` (see static_command.h).
#include "verify/commands/static_command.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/description_error.h"
#include "core/error.h"
#include "core/spec_json.h"

namespace rtb::verify {
namespace {

std::vector<const LoadCase*> selected_cases(const StructureSpec& spec, const std::vector<std::string>& names) {
  std::vector<const LoadCase*> cases;
  for (const auto& lc : spec.load_cases) {
    if (names.empty() || std::find(names.begin(), names.end(), lc.name) != names.end()) cases.push_back(&lc);
  }
  for (const auto& name : names) {
    if (std::none_of(spec.load_cases.begin(), spec.load_cases.end(), [&](const auto& lc) { return lc.name == name; })) {
      throw ConfigError("--case " + name + ": the description has no load case of that name");
    }
  }
  if (cases.empty()) throw DescriptionConfigError("load_cases: the description has no load case to solve; add one (docs/configuration.md)");
  return cases;
}

nlohmann::json case_json(const bodies::StructureModel& m, const bodies::StaticResult& r, const bodies::ModelLoadCase& load) {
  nlohmann::json c;
  c["name"] = r.name;
  c["iterations"] = r.iterations;
  c["residual_rel"] = r.residual_rel;
  c["residual_floor_rel"] = r.floor_rel;
  c["at_floor"] = r.at_floor;
  c["load_steps"] = r.load_steps;
  c["tangent_updates"] = r.tangent_updates;
  c["load_scale"] = r.load_scale;
  c["internal_force_scale"] = r.internal_scale;
  c["clamps"] = nlohmann::json::array();
  for (const auto& cl : r.clamps) {
    c["clamps"].push_back({{"actuator", cl.actuator}, {"commanded_v", cl.commanded}, {"applied_v", cl.applied}});
  }
  c["probes"] = nlohmann::json::array();
  for (const auto& p : m.probes) {
    const Eigen::Vector3d u = p.displacement(r.displacement);
    c["probes"].push_back(
        {{"name", p.name}, {"u", {u.x(), u.y(), u.z()}}, {"snapped", p.snapped}, {"snap_distance_m", p.snap_distance}});
  }
  // Where each point force acted: spread over its element (consistent loads) or snapped on request.
  c["point_forces"] = nlohmann::json::array();
  for (const auto& f : load.point_force_locations) {
    c["point_forces"].push_back({{"snapped", f.snapped}, {"snap_distance_m", f.snap_distance}});
  }
  return c;
}

}  // namespace

StaticCommandResult run_static_command(const StaticCommandOptions& o) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto spec = load_spec_or_default(o.config);
  const auto cases = selected_cases(spec, o.cases);
  auto model = bodies::build_structure_model(spec);
  StaticCommandResult out;
  for (const auto* lc : cases) out.loads.push_back(bodies::build_load_case(model, *lc));
  bodies::TruthPlant plant(std::move(model));
  out.setup_s = std::chrono::duration<double>(clock::now() - t0).count();
  std::cerr << "rtb static: " << plant.dof() << " degrees of freedom, factorising...\n";
  bodies::StaticSolver solver(plant);
  for (const auto& l : out.loads) {
    std::cerr << "rtb static: load case " << l.name << "\n";
    out.results.push_back(solver.solve(l));
    out.solve_s += out.results.back().seconds;
    for (const auto& c : out.results.back().clamps) {
      std::cerr << "rtb static: warning: " << l.name << ": actuator " << c.actuator << " voltage " << c.commanded
                << " V clamped to " << c.applied << " V (piezo limits)\n";
    }
  }
  out.factor_s = solver.assemble_seconds() + solver.factor_seconds();
  out.dof = plant.dof();
  out.model = plant.model();
  return out;
}

void print_static_command(std::ostream& os, const StaticCommandResult& r, bool json) {
  const auto& m = r.model;
  if (json) {
    nlohmann::json out;
    out["dof"] = r.dof;
    out["cases"] = nlohmann::json::array();
    for (std::size_t i = 0; i < r.results.size(); ++i) out["cases"].push_back(case_json(m, r.results[i], r.loads[i]));
    out["timing_s"] = {{"setup", r.setup_s}, {"factor", r.factor_s}, {"solve", r.solve_s}};
    os << out.dump(1) << "\n";
    return;
  }
  os << "structure: " << m.spec.name << ", " << r.dof << " degrees of freedom\n";
  for (const auto& res : r.results) {
    os << "\ncase " << res.name << ": " << res.iterations << " Newton iterations, residual " << std::scientific
       << std::setprecision(2) << res.residual_rel << " of max(load, internal forces)"
       << (res.at_floor ? " (at the double-precision floor)" : "");
    if (res.load_steps > 1 || res.tangent_updates > 0) {
      os << "; " << res.load_steps << " load steps, " << res.tangent_updates << " tangent refactorisations";
    }
    os << "\n";
    os << "  probe                      ux [um]        uy [um]        uz [um]\n";
    for (const auto& p : m.probes) {
      const Eigen::Vector3d u = p.displacement(res.displacement) * 1e6;
      os << "  " << std::left << std::setw(20) << p.name << std::right << std::fixed << std::setprecision(4)
         << std::setw(15) << u.x() << std::setw(15) << u.y() << std::setw(15) << u.z() << "\n";
    }
  }
  for (const auto& p : m.probes) {
    if (p.snap_distance > 0) {
      os << "\nprobe " << p.name
         << (p.snapped ? ": snapped to node " + m.nodes[p.node].label : ": outside the mesh, read on its nearest element")
         << ", " << std::scientific << std::setprecision(3) << p.snap_distance << " m from the requested point\n";
    }
  }
  os << std::fixed << std::setprecision(3) << "\ntiming: setup " << r.setup_s << " s, stiffness and factorisation "
     << r.factor_s << " s, solves " << r.solve_s << " s\n";
}

}  // namespace rtb::verify

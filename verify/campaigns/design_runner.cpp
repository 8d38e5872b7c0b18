// The tasks of one design (see design_runner.h).
#include "verify/campaigns/design_runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "bodies/deployment.h"
#include "bodies/static_solver.h"
#include "bodies/truth_plant.h"
#include "core/error.h"
#include "core/spec_json.h"
#include "thermal/season.h"
#include "verify/adjustment/adjustment_campaign.h"
#include "verify/adjustment/adjustment_plant.h"
#include "verify/campaigns/thermal_superposition.h"
#include "verify/surface/ruze_loss.h"
#include "verify/surface/surface_error.h"
#include "verify/thermal/thermal_load.h"

namespace rtb::verify {

namespace {
std::string cell(double v) { return fmt::format("{:.9g}", v); }
}  // namespace

std::vector<std::string> figure_header(const CampaignSpec& c) {
  std::vector<std::string> h = {"rms_um", "rms_best_fit_rigid_um", "rms_best_fit_paraboloid_um", "focal_change_um",
                                "ruze_loss_db"};
  if (c.adjustment.enabled) {
    for (const char* k : {"adj_spectral_radius_truth", "adj_refused", "adj_steps", "adj_rms_nodes_before_um",
                          "adj_rms_nodes_after_um", "adj_rms_panel_before_um", "adj_rms_panel_after_um",
                          "adj_rms_panel_best_fit_before_um", "adj_rms_panel_best_fit_after_um", "adj_max_voltage_v",
                          "adj_saturated", "adj_ruze_loss_after_db"}) {
      h.push_back(k);
    }
  }
  if (c.deployment.enabled) {
    for (const char* k : {"dep_hinges", "dep_latched", "dep_last_lock_s", "dep_max_latch_impulse_nms",
                          "dep_max_peak_latch_force_n", "dep_max_deployed_rms_um", "dep_min_clearance_mm", "dep_contact"}) {
      h.push_back(k);
    }
  }
  return h;
}

struct DesignRunner::Impl {
  const CampaignSpec& c;
  int design = 0;
  bool fast = false;
  std::unique_ptr<bodies::TruthPlant> plant;
  std::unique_ptr<bodies::StaticSolver> solver;
  std::map<std::size_t, std::vector<bodies::ModelLoadCase>> season_loads;  // season index -> one load per campaign hour
  std::optional<ThermalSuperposition> superposed;                  // fast path: every (season, hour) case
  std::unique_ptr<AdjustmentCampaign> adjustment;
  StructureSpec structure;                                          // the design's description
  std::vector<std::string> deployment;                              // its deployment cells, found once

  Impl(const CampaignSpec& spec, int d, bool exact) : c(spec), design(d), structure(design_spec(c, design)) {
    plant = std::make_unique<bodies::TruthPlant>(bodies::build_structure_model(
        c.adjustment.enabled && c.adjustment.unlimited_stroke ? with_unlimited_stroke(structure) : structure));
    solver = std::make_unique<bodies::StaticSolver>(*plant);
    fast = c.fast_path && !exact && !c.adjustment.enabled;
  }

  std::size_t season_index(const std::string& s) const {
    for (std::size_t k = 0; k < c.seasons.size(); ++k) {
      if (c.seasons[k] == s) return k;
    }
    throw InternalError("season " + s + " is not in the campaign");
  }

  // The loads of every campaign hour of a season, computed once (the periodic transient is one integration).
  const std::vector<bodies::ModelLoadCase>& loads(std::size_t s) {
    auto it = season_loads.find(s);
    if (it != season_loads.end()) return it->second;
    const auto& model = plant->model();
    const auto tcase = make_thermal_case(model, thermal::parse_season(c.seasons[s]));
    const double stress_free = stress_free_temperature(model, tcase);
    const auto day = thermal_fields(tcase, c.hours,
                                    c.thermal_steady ? thermal::ThermalMethod::SteadyState : thermal::ThermalMethod::Transient);
    std::vector<bodies::ModelLoadCase> out;
    for (std::size_t h = 0; h < c.hours.size(); ++h) {
      out.push_back(thermal_load_case(model, day.steps[h], stress_free, fmt::format("{}_{:.6g}h", c.seasons[s], c.hours[h])));
    }
    return season_loads.emplace(s, std::move(out)).first->second;
  }

  Eigen::MatrixX3d displacement(std::size_t s, std::size_t h) {
    if (!fast) return solver->solve(loads(s)[h]).displacement;
    if (!superposed) {
      std::vector<bodies::ModelLoadCase> all;
      for (std::size_t k = 0; k < c.seasons.size(); ++k) {
        const auto& l = loads(k);
        all.insert(all.end(), l.begin(), l.end());
      }
      superposed = superpose_thermal_cases(*solver, all, c.fast_path_tolerance);
    }
    return superposed->displacement(Eigen::Index(s * c.hours.size() + h));
  }

  // The deployment sequence of the design (as `rtb deploy`; a contact along the sweep is the dep_contact column,
  // not an error), run on the design's first task: the number of hinges and of those that latched, the last lock
  // time, the largest latch impulse and compliant-latch peak force over the hinges (empty when no hinge has a
  // compliant latch), the largest settled deployed RMS over the wing plates, the closest plate-plate approach.
  const std::vector<std::string>& deployment_cells() {
    if (!deployment.empty()) return deployment;
    bodies::DeploymentOptions o;
    o.sweep_check = c.deployment.sweep_check;
    o.contact_is_error = false;
    const auto r = bodies::DeploymentModel(structure).run(o);
    int latched = 0;
    double last_lock = 0, impulse = 0, force = -1, rms = 0;
    for (const auto& h : r.hinges) {
      if (h.lock_time >= 0) ++latched, last_lock = std::max(last_lock, h.lock_time);
      impulse = std::max(impulse, std::abs(h.latch_impulse));
      if (h.compliant_latch) force = std::max(force, h.peak_latch_force);
    }
    for (const auto& p : r.plates) rms = std::max(rms, p.deployed_rms);
    deployment = {std::to_string(r.hinges.size()), std::to_string(latched), latched > 0 ? cell(last_lock) : "",
                  cell(impulse), force >= 0 ? cell(force) : "", cell(rms * 1e6),
                  // +inf when no pair of plates was checked (fewer than two plates): no clearance, an empty cell
                  c.deployment.sweep_check && std::isfinite(r.clearance.min_clearance) ? cell(r.clearance.min_clearance * 1e3) : "",
                  c.deployment.sweep_check ? (r.clearance.contact ? "1" : "0") : ""};
    return deployment;
  }

  void adjustment_cells(std::size_t s, std::size_t h, std::vector<std::string>& cells) {
    if (!adjustment) {
      // The influence is measured about the design's first case whichever task comes first (a pure function of
      // the design), then reused: it is linear to first order in the deformation.
      adjustment = std::make_unique<AdjustmentCampaign>(*plant, *solver, loads(0)[0]);
    }
    adjustment->set_base(loads(s)[h]);
    AdjustmentCaseOptions o;
    o.loop.max_steps = c.adjustment.steps;
    o.loop.ruze_frequency_hz = c.ruze_frequency_hz;
    o.design.lqr_rho = c.adjustment.rho;
    const auto r = adjustment->run(c.adjustment.plate, parse_controller_kind(c.adjustment.controller), c.adjustment.model, o);
    cells.push_back(cell(r.radius_on_truth));
    cells.push_back(r.refused ? "1" : "0");
    if (r.refused || r.run.steps.empty()) {
      for (int k = 0; k < 10; ++k) cells.push_back("");
      return;
    }
    const auto& b = r.run.before();
    const auto& a = r.run.after();
    bool saturated = false;
    double vmax = 0;
    for (const auto& st : r.run.steps) {
      saturated = saturated || st.saturated;
      vmax = std::max(vmax, st.max_abs_voltage);
    }
    for (double v : {double(r.run.adjustments()), b.rms_nodes * 1e6, a.rms_nodes * 1e6, b.rms_panel * 1e6,
                     a.rms_panel * 1e6, b.rms_panel_best_fit * 1e6, a.rms_panel_best_fit * 1e6, vmax}) {
      cells.push_back(cell(v));
    }
    cells.push_back(saturated ? "1" : "0");
    cells.push_back(cell(a.ruze_loss_db));
  }
};

DesignRunner::DesignRunner(const CampaignSpec& c, int design, bool exact)
    : impl_(std::make_unique<Impl>(c, design, exact)) {}
DesignRunner::~DesignRunner() = default;

bool DesignRunner::fast_path() const { return impl_->fast; }

std::vector<std::string> DesignRunner::figures(const CampaignTask& task) {
  auto& m = *impl_;
  if (task.design != m.design) throw InternalError(fmt::format("task {} is not of design {}", task.id, m.design));
  const std::size_t s = m.season_index(task.season);
  const std::size_t h = std::size_t(task.id % (long long)m.c.hours.size());
  const auto u = m.displacement(s, h);
  const auto e = antenna_surface_error(m.plant->model(), u);
  std::vector<std::string> cells = {cell(e.rms * 1e6), cell(e.rms_best_fit_rigid * 1e6),
                                    cell(e.rms_best_fit_paraboloid * 1e6), cell(e.best_paraboloid.focal_change * 1e6),
                                    cell(ruze_gain_loss_db(e.rms_best_fit_paraboloid, m.c.ruze_frequency_hz))};
  if (m.c.adjustment.enabled) m.adjustment_cells(s, h, cells);
  if (m.c.deployment.enabled) {
    const auto& d = m.deployment_cells();
    cells.insert(cells.end(), d.begin(), d.end());
  }
  return cells;
}

}  // namespace rtb::verify

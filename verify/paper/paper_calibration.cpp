// The calibration table against the source paper's printed figures (see paper_calibration.h).
#include "verify/paper/paper_calibration.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "verify/adjustment/adjustment_campaign.h"
#include "verify/paper/paper_data.h"
#include "verify/paper/plate_models.h"
#include "core/number_format.h"
#include "core/rms.h"
#include "verify/surface/surface_error.h"
#include "verify/thermal/thermal_load.h"

namespace rtb::verify {

namespace {

// The paper's Section 4 figures for the lower-left plate at the vernal equinox (its Figure 7 and text).
constexpr double kPaperNodeRmsUm = 37.5, kPaperNodeRmsAfterUm = 5.9;
constexpr double kPaperPanelRmsUm = 52.7, kPaperPanelRmsAfterUm = 24.2;
constexpr double kPaperLargestNodeUm = 90.0;  // "more than 90 um"
constexpr double kEclipseHour = 0.0;          // local midnight: the middle of the equinox eclipse

double largest_symmetric_eigenvalue(const Eigen::MatrixXd& z) {
  const Eigen::MatrixXd s = 0.5 * (z + z.transpose());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}

void add_z_rows(PaperCalibration& c, const Eigen::MatrixXd& table1_um) {
  const Eigen::MatrixXd z_um = c.z_nodal * 1e6;
  c.rows.push_back({"Table 1 Z: Frobenius norm", "um/N", table1_um.norm(), z_um.norm(), ""});
  c.rows.push_back({"Table 1 Z: largest eigenvalue (symmetric part)", "um/N", largest_symmetric_eigenvalue(table1_um),
                    largest_symmetric_eigenvalue(z_um), ""});
  c.rows.push_back({"Table 1 Z: smallest diagonal entry", "um/N", table1_um.diagonal().minCoeff(),
                    z_um.diagonal().minCoeff(), ""});
  c.rows.push_back({"Table 1 Z: largest diagonal entry", "um/N", table1_um.diagonal().maxCoeff(),
                    z_um.diagonal().maxCoeff(), ""});
  c.rows.push_back({"Table 1 Z: correlation with the printed matrix", "-", 1.0, matrix_correlation(z_um, table1_um),
                    "entrywise Pearson correlation, nodes in the paper's order"});
}

// The adjustment from `base`: LQR on the measured Z with the description's stacks. `primary`: the case whose
// adjustment count and clipping the calibration reports.
void add_adjustment_rows(PaperCalibration& c, bodies::TruthPlant& plant, bodies::StaticSolver& solver, const bodies::ModelLoadCase& base,
                         const bodies::StaticResult& base_equilibrium, const std::string& plate, const std::string& label,
                         int max_adjustments, bool primary, std::shared_ptr<CampaignMeasurements> shared) {
  AdjustmentCampaign campaign(plant, solver, base, std::move(shared));
  campaign.set_base_equilibrium(base_equilibrium);
  AdjustmentCaseOptions options;
  options.loop.max_steps = max_adjustments;
  const auto run = campaign.run(plate, ControllerKind::Lqr, ModelKey::Measured, options);
  if (run.refused) throw ModelError("calibration: the adjustment of " + plate + " was refused: " + run.refusal);
  const auto& before = run.run.before();
  const auto& after = run.run.after();
  bool clipped = false;
  for (const auto& s : run.run.steps) clipped = clipped || s.saturated;
  if (primary) {
    c.adjustments = run.run.adjustments();
    c.clipped = clipped;
  }
  const auto reduction = [](double b, double a) { return 100.0 * (1.0 - a / b); };
  const std::string how = "LQR on the measured Z, " + std::to_string(run.run.adjustments()) + " adjustments, " +
                          (clipped ? "a command clipped to the stacks' range" : "no command clipped");
  c.rows.push_back({label + ": adjustment, RMS reduction at the eight nodes", "%",
                    reduction(kPaperNodeRmsUm, kPaperNodeRmsAfterUm), reduction(before.rms_nodes, after.rms_nodes),
                    how});
  c.rows.push_back({label + ": adjustment, RMS reduction over the panel", "%",
                    reduction(kPaperPanelRmsUm, kPaperPanelRmsAfterUm), reduction(before.rms_panel, after.rms_panel),
                    ""});
}

}  // namespace

const CalibrationRow& PaperCalibration::row(const std::string& figure) const {
  for (const auto& r : rows) {
    if (r.figure == figure) return r;
  }
  throw InternalError("calibration: no row '" + figure + "'");
}

double matrix_correlation(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.size() < 2)
    throw InternalError("matrix_correlation: the matrices differ in shape or have fewer than two entries");
  const Eigen::ArrayXd x = a.reshaped().array() - a.mean(), y = b.reshaped().array() - b.mean();
  return (x * y).sum() / std::sqrt((x * x).sum() * (y * y).sum());
}

PaperCalibration paper_calibration(bodies::TruthPlant& plant, bodies::StaticSolver& solver, const std::string& plate,
                                   int max_adjustments, std::shared_ptr<CampaignMeasurements> shared,
                                   const CalibrationKnown& known) {
  if (!shared) shared = std::make_shared<CampaignMeasurements>();  // one influence measurement for both hours
  const auto& model = plant.model();
  if (!model.spec.find_plate(plate)) throw ConfigError("calibration: the description has no plate '" + plate + "'");
  PaperCalibration c;
  c.plate = plate;
  std::vector<int> acts;
  for (std::size_t a = 0; a < model.actuators.size(); ++a) {
    if (model.spec.plates[model.actuators[a].plate].name == plate) {
      acts.push_back(int(a));
      c.actuators.push_back(model.actuators[a].name);
    }
  }
  const auto& paper = paper_controller_data();
  if (Eigen::Index(acts.size()) != paper.Z.rows())
    throw ConfigError("calibration: plate '" + plate + "' has " + std::to_string(acts.size()) +
                      " actuators; the paper's Table 1 has " + std::to_string(paper.Z.rows()) + " nodes");

  // Table 1: nodal influence, 100 N per node (the measured influence level, plate_models.h).
  constexpr double probe = 100.0;
  const Eigen::MatrixXd unit = probe * Eigen::MatrixXd::Identity(Eigen::Index(acts.size()), Eigen::Index(acts.size()));
  if (known.z_nodal && (known.z_nodal->rows() != Eigen::Index(acts.size()) || known.z_nodal->cols() != Eigen::Index(acts.size())))
    throw InternalError("calibration: the nodal Z handed in is not " + std::to_string(acts.size()) + " x " +
                        std::to_string(acts.size()));
  c.z_nodal = known.z_nodal ? *known.z_nodal : Eigen::MatrixXd(truth_response(solver, model, acts, unit, ActuatorLoad::Nodal) / probe);
  add_z_rows(c, paper.Z);

  // The vernal-equinox deformation at RTB's reference hour (noon) and in the eclipse (the paper's "moment of the
  // vernal equinox" is not stated; GEO eclipses happen only in the equinox seasons), and the adjustment from each.
  for (const auto& [hour, label] : {std::pair{kEquinoxHour, std::string("equinox 12 h")},
                                    std::pair{kEclipseHour, std::string("equinox 0 h (eclipse)")}}) {
    const bool noon = hour == kEquinoxHour && known.noon && known.noon_equilibrium;
    const auto base = noon ? *known.noon : equinox_load_case(model, hour);
    const auto r0 = noon ? *known.noon_equilibrium : solver.solve(base);
    const Eigen::VectorXd w = actuator_node_normal_displacement(model, acts, r0.displacement);
    const auto panel = plate_surface_error(model, r0.displacement, model.plate_index(plate));
    c.rows.push_back({label + ": RMS at the eight nodes", "um", kPaperNodeRmsUm, rms(w) * 1e6, ""});
    c.rows.push_back({label + ": RMS over the panel", "um", kPaperPanelRmsUm, panel.rms * 1e6, ""});
    c.rows.push_back({label + ": largest node displacement", "um", kPaperLargestNodeUm, w.cwiseAbs().maxCoeff() * 1e6,
                      "paper: more than 90"});
    add_adjustment_rows(c, plant, solver, base, r0, plate, label, max_adjustments, hour == kEquinoxHour, shared);
  }
  return c;
}

std::string calibration_markdown(const PaperCalibration& c) {
  std::ostringstream md;
  md << "| figure (" << c.plate << ") | unit | paper | RTB | RTB / paper | note |\n|---|---|---|---|---|---|\n";
  for (const auto& r : c.rows) {
    md << "| " << r.figure << " | " << r.unit << " | " << format_number(r.paper, 3) << " | " << format_number(r.rtb, 3)
       << " | " << format_number(r.ratio(), 3) << " | " << r.note << " |\n";
  }
  md << "\nRTB's nodes 1-8 are " ;
  for (std::size_t i = 0; i < c.actuators.size(); ++i) md << (i ? ", " : "") << c.actuators[i];
  md << " (docs/paper-calibration.md says how the order was derived).\n";
  return md.str();
}

nlohmann::json calibration_json(const PaperCalibration& c) {
  nlohmann::json j = {{"plate", c.plate}, {"actuators", c.actuators}, {"adjustments", c.adjustments},
                      {"clipped", c.clipped}};
  for (const auto& r : c.rows) {
    j["rows"].push_back({{"figure", r.figure}, {"unit", r.unit}, {"paper", r.paper}, {"rtb", r.rtb},
                         {"ratio", r.ratio()}, {"note", r.note}});
  }
  return j;
}

}  // namespace rtb::verify

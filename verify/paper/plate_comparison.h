// The paper's Table 2 procedure on one plate or on every plate with actuators: the documented
// forced cases applied to each model (Y = Z tau, Eq. 12) and to the truth plant, per-node relative errors,
// correlation, the error of Z against the measured influence matrix, and the convergence of Z with the number
// of modes, for both load definitions of verify/paper/plate_models.h (stack pairs, the plant's actuator; nodal
// forces along the normal, the paper's own check). Plain data plus JSON and Markdown renderings, for the CLI
// (`rtb compare`) and the main job.
#pragma once
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "reflector/comparison_metrics.h"
#include "reflector/comparison_table.h"
#include "reflector/fit_degree_sweep.h"
#include "reflector/flat_motion.h"
#include "reflector/forced_cases.h"
#include "reflector/model_convergence.h"
#include "verify/paper/plate_models.h"

namespace rtb::verify {

struct MethodComparison {
  std::string label;                    // paper, modal, modal_pair, modal_residual, modal_stroke, measured
  reflector::ComparisonMetrics metrics; // forced cases against the truth plant
  double z_rel_error = 0;               // |Z - Z_measured|_F / |Z_measured|_F, same load definition
};

struct LoadDefinitionComparison {
  std::string definition;                                // "stack" or "nodal"
  std::vector<reflector::LabelledDisplacements> models;  // outputs x cases, one per method
  reflector::LabelledDisplacements truth;                // truth plant, nonlinear statics
  std::vector<MethodComparison> methods;
  std::vector<reflector::LabelledConvergence> convergence;  // reference: that definition's measured Z
  const MethodComparison& method(const std::string& label) const;  // throws ConfigError if absent
};

// One step of the paper's error budget: a model between the paper's Z and the truth's, with one cause removed.
struct ErrorBudgetStep {
  std::string model;      // label
  std::string removes;    // the cause of error this step removes, relative to the previous one
  std::string reference;  // "measured_nodal" or "measured" (stack)
  double z_rel_error = 0; // |Z - Z_ref|_F / |Z_ref|_F
  double correlation = 0; // Pearson over the entries of Z and Z_ref
};

struct PlateComparison {
  std::string plate;
  int actuators = 0;
  std::vector<int> paper_modes;
  std::vector<double> fit_rms_rel;
  // Per paper mode k(i, i) / omega_i^2: the Eq. 10 (Kirchhoff bending of the plate alone) energy of the
  // mass-normalised mode over its whole strain energy in the truth plant (truss, stacks, core shear, membrane).
  std::vector<double> paper_energy_ratio;
  // From the paper's Z to the truth's: paper; K = diag(omega^2) (Eq. 10's missing energy); node values instead of
  // fitted surfaces (fit); every exported mode (selection); static residual (truncation), all against the nodal
  // truth; then the stack truth against the nodal one (load definition: truss reaction and stack stiffness).
  std::vector<ErrorBudgetStep> paper_error_budget;
  // Where the paper's model fails (reflector/flat_motion.h): how much flat motion the selected modes' fitted
  // surfaces can form and how much of Z it carries, and Z against the fit degree (3..14, the modes fixed, the
  // basis of the chosen fit) against the nodal truth.
  std::string paper_selection, paper_fit;
  reflector::FlatMotionDiagnostics paper_flat;
  reflector::FitDegreeSweep paper_fit_sweep;
  std::vector<reflector::ForcedCase> cases;
  LoadDefinitionComparison stack, nodal;
  // Split of the residual-corrected model, |part|_F / |Z_modal_residual|_F: the retained modes and the residual.
  double stack_modal_share = 0, stack_residual_share = 0;
  double nodal_modal_share = 0, nodal_residual_share = 0;
};

// The comparison of the plate of `pm` (models built by build_plate_models on the same plant and solver).
PlateComparison compare_plate(const PlateModels& pm, bodies::StaticSolver& solver, const bodies::StructureModel& model);

// Every plate of the plant that carries actuators, in description order; `mode_count` and `paper_modes` as
// for build_plate_models. Throws ConfigError when no plate has actuators.
std::vector<PlateComparison> compare_all_plates(bodies::TruthPlant& plant, bodies::StaticSolver& solver, int mode_count,
                                                const std::optional<std::vector<int>>& paper_modes,
                                                const reflector::PaperModelOptions& paper = paper_procedure_options());

// {"plate", "methods": {label: {"rel_error_fro", "max_node_rel_error", "correlation", "z_rel_error"}}, "cases",
//  "load_definition": "stack", "nodal": {"methods", "cases"}, "convergence": {"stack": {label: [...]},
//  "nodal": {...}}, "modal_residual_split": {...}, "paper_modes", "fit_rms_rel",
//  "paper_energy_ratio", "paper_error_budget": [{"model", "removes", "reference", "z_rel_error", "correlation"}],
//  "paper_selection", "paper_fit", "paper_diagnostics": {"flat_motion_share": {"piston", "tilt_x", "tilt_y", "max"},
//  "z_share_flat", "flattest_combination": {...}, "fit_degree_sweep": [{"degree", "z_rel_error", "correlation",
//  "flat_motion_share", "z_share_flat"}], "fit_degree_sweep_basis", "fit_degree_sweep_reference",
//  "fit_degree_sweep_skipped", "error_budget" (= paper_error_budget)}}
nlohmann::json plate_comparison_json(const PlateComparison& c);
// {"plates": [plate_comparison_json ...]}
nlohmann::json all_plates_json(const std::vector<PlateComparison>& all);

// Markdown: metrics tables of both definitions, the first case table, the convergence tables.
std::string plate_comparison_markdown(const PlateComparison& c);
// One row per plate, definition and method: relative Frobenius error, max node error, correlation, Z error.
std::string all_plates_markdown_table(const std::vector<PlateComparison>& all);

}  // namespace rtb::verify

// The shape-adjustment campaign (the paper's Section 4 and Figure 7, on the truth plant) on one description: the base
// deformation, the truth plant's measured influence of every actuator (measured once, sliced per plate), the
// approximate models of each plate (verify/paper/plate_models.h, built once per plate on demand), and one closed loop per
// (actuator set, controller, model). A loop whose spectral radius on the truth is >= 1 is refused unless forced: it
// would diverge.
// The whole antenna ("all") uses the measured Z of all actuators, or the per-plate approximate models side by
// side (block diagonal: the paper models each plate on its own).
// The paper's experiment (Section 4): nodal actuation (external normal forces at the sensor nodes, the truth's
// measured Z then the nodal one), its Q and R (ControllerSettings), a design on its printed Table 1 Z
// (model "table1", um/N converted to m/N here), or its printed Table 3 gain applied as it is (N/um -> N/m here);
// both only for a set of the paper's 8 actuators.
#pragma once
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "verify/adjustment/adjustment_loop.h"
#include "verify/adjustment/model_key.h"
#include "verify/paper/plate_models.h"
#include "verify/adjustment/shape_controller_design.h"

namespace rtb::verify {

struct AdjustmentCaseOptions {
  AdjustmentOptions loop;
  ControllerSettings design;
  bool force = false;             // run a loop that the radius check says diverges
  int mode_count = 40;            // modes exported for the approximate models
  ActuatorLoad actuation = ActuatorLoad::Stack;
  bool table3_gain = false;       // apply the paper's printed K (Table 3) instead of a design (controller lqr)
};

struct AdjustmentCase {
  std::string set, controller;
  ModelKey model = ModelKey::Measured;
  std::string actuation = "stack", weights = "default", gain = "design";
  AdjustmentTarget target = AdjustmentTarget::Zero;
  bool refused = false;
  std::string refusal;            // why it was not run
  double radius_on_model = 0, radius_on_truth = 0;
  std::string design_note;
  AdjustmentRun run;              // empty steps when refused
  LeastSquaresBound bound;        // over the panel of the set
};

// What campaigns measure on the truth plant and keep: the whole antenna's influence per actuation and the plate
// models. Neither depends on the base load (the influence is probed from the unloaded structure at the stacks'
// bias voltages), so every campaign on the same structure (other bases, or the stacks' voltage range lifted,
// with_unlimited_stroke: the range enters neither the stiffness nor an in-range probe) can share one store and
// gets bit for bit what it would have measured itself. The store records the first plant's stiffness and stack
// data; a campaign on a plant that differs in them throws InternalError (sharing would be a bug).
class CampaignMeasurements {
 public:
  // The plate models of `plate` with `mode_count` modes (verify/paper/plate_models.h), built on first use.
  const PlateModels& plate_models(bodies::TruthPlant& plant, bodies::StaticSolver& solver, const std::string& plate, int mode_count);
  // Checks that `solver`'s structure is the one the store measured (the first caller sets it).
  void check_same_structure(const bodies::TruthPlant& plant, const bodies::StaticSolver& solver);

 private:
  friend class AdjustmentCampaign;
  std::map<ActuatorLoad, MeasuredInfluence> influence_;
  std::map<std::pair<std::string, int>, PlateModels> plate_models_;
  std::optional<Eigen::SparseMatrix<double>> stiffness_;
  std::vector<PiezoSpec> stacks_;
};

class AdjustmentCampaign {
 public:
  // `base`: the initial deformation load (the equinox thermal case by default, verify/thermal/thermal_load.h).
  // `shared`: a store of measurements shared with other campaigns on the same structure (a new one if null).
  AdjustmentCampaign(bodies::TruthPlant& plant, bodies::StaticSolver& solver, bodies::ModelLoadCase base,
                     std::shared_ptr<CampaignMeasurements> shared = nullptr);

  AdjustmentCase run(const std::string& set, ControllerKind controller, ModelKey model,
                     const AdjustmentCaseOptions& options);

  // The truth's measured influence of the set (sliced from the whole antenna's, measured on first use) for
  // stack or nodal actuation.
  MeasuredInfluence influence(const AdjustmentSet& set, ActuatorLoad actuation = ActuatorLoad::Stack);
  // Z of `model` for the set's sensors and actuators [m/N]; with nodal actuation Measured and ModalResidual
  // are the nodal ones. Table1 throws ConfigError unless the set has the paper's 8 actuators.
  Eigen::MatrixXd model_z(const AdjustmentSet& set, ModelKey model, int mode_count,
                          ActuatorLoad actuation = ActuatorLoad::Stack);
  const bodies::ModelLoadCase& base() const { return base_; }
  // Later runs start from `base`; the measured influence and plate models already built are kept (a campaign
  // over many thermal cases of one design measures them once, about the first base).
  void set_base(bodies::ModelLoadCase base) {
    base_ = std::move(base);
    base_equilibrium_.reset();
  }
  // The equilibrium under the base load alone, solved once on first use and shared by every loop's first step
  // (and by a refused case's bound); set_base_equilibrium hands in the solver's result for `base()` when the caller
  // already has it (the same numbers: the solver is a pure function of the load).
  const bodies::StaticResult& base_equilibrium();
  void set_base_equilibrium(bodies::StaticResult equilibrium) {
    base_equilibrium_ = std::make_shared<const bodies::StaticResult>(std::move(equilibrium));
  }
  // A stress-free normal displacement per model node on top of the base's response (AdjustmentPlant::
  // set_initial_offset; the deployed shape of a deployment run), for later runs.
  void set_initial_offset(Eigen::VectorXd node_offset) { offset_ = std::move(node_offset); }

 private:
  bodies::TruthPlant& plant_;
  bodies::StaticSolver& solver_;
  bodies::ModelLoadCase base_;
  Eigen::VectorXd offset_;
  std::shared_ptr<const bodies::StaticResult> base_equilibrium_;
  std::optional<AdjustmentSet> all_;
  std::shared_ptr<CampaignMeasurements> measured_;
};

// The JSON of one case (`rtb adjust --json`, docs/adjustment.md): {"plate", "controller", "model", "target",
// "actuation", "weights", "gain",
// "adjustments", "rms_nodes_before_m", "rms_nodes_after_m", "rms_panel_before_m", "rms_panel_after_m",
// "rms_panel_best_fit_before_m", "rms_panel_best_fit_after_m", "max_voltage_v", "steps": [{"k", "rms_nodes_m",
// "rms_panel_m", "rms_panel_best_fit_m", "rms_error_m", "max_voltage_v", "ruze_loss_db", "saturated"}],
// "spectral_radius_truth",
// "least_squares_bound"}.
nlohmann::json adjustment_json(const AdjustmentCase& c);

// Figure 7 as CSV: step k, then the normal displacement [um] of each sensor node (header: actuator names).
std::string sensor_history_csv(const AdjustmentCase& c, const bodies::StructureModel& model, const AdjustmentSet& set);
// Every panel node per step: node label, x, y [m], then the normal displacement [um] at each step.
std::string panel_history_csv(const AdjustmentCase& c, const bodies::StructureModel& model, const AdjustmentSet& set);
// One Markdown table row per case: set, controller, model, radius, adjustments, RMS before/after at the nodes and
// over the panel with reductions, the panel about its best-fit rigid body before and after, max voltage,
// saturation, least-squares panel bound.
std::string adjustment_markdown_table(const std::vector<AdjustmentCase>& cases);

}  // namespace rtb::verify

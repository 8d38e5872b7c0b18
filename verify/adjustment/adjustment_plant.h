// The truth plant as a shape controller sees it: a set of piezo actuators (one plate's, or every
// actuator of the antenna), their reflector nodes as the sensors (the paper's nodes 1-8 of a plate), and the
// surface nodes of the plates they sit on as the panel. A base load (a thermal deformation, or any load case)
// stays applied; the controller's accumulated blocked forces tau are turned into voltages by the paper's
// Eq. 16 about the stack's bias, V = V_b + tau / (K_T n d33) (core/piezo_stack.h), and the static equilibrium of base load plus actuation is solved on the
// truth plant. Displacements are along the design-surface normal (verify/surface/surface_error.h).
// Two actuations (verify/paper/plate_models.h, ActuatorLoad): `Stack` drives the stacks as above; `Nodal` is the paper's
// Section 4 check ("applying the force into the corresponding nodes of the ANSYS model"): the accumulated forces
// tau act as external forces along the design-surface normal at the sensor nodes, no stack is driven (the stacks
// stay at their bias, passive springs K_T), and there is no stroke limit.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/piezo_stack.h"
#include "bodies/static_solver.h"
#include "bodies/structure_model.h"
#include "verify/paper/plate_models.h"

namespace rtb::verify {

struct AdjustmentSet {
  std::string label;               // a plate's name, or "all"
  std::vector<int> actuators;      // model actuator indices, in description order
  std::vector<int> plates;         // plate indices whose surfaces form the panel
  std::vector<int> sensor_nodes;   // model node of each actuator on the reflector
  std::vector<int> panel_nodes;    // every surface node of `plates`, plate by plate in mesh order
};

// The actuators of plate `name`, or of the whole antenna for "all". Throws ConfigError for an unknown plate
// (naming the plates there are) or a plate without actuators.
AdjustmentSet adjustment_set(const bodies::StructureModel& model, const std::string& name);

struct PlantMeasurement {
  Eigen::VectorXd sensors;    // normal displacement at the sensor nodes [m]
  Eigen::VectorXd panel;      // at every panel node [m]
  Eigen::VectorXd voltages;   // applied voltage of each actuator of the set [V]
  int newton_iterations = 0;
};

// Influence of unit blocked forces on the truth plant, linear about the undeformed state [m/N].
struct MeasuredInfluence {
  Eigen::MatrixXd sensors;    // sensor nodes x actuators (the measured Z)
  Eigen::MatrixXd panel;      // panel nodes x actuators
};

// The block of `full` (measured on `full_set`) that belongs to `sub`, whose actuators and panel nodes must all be
// in `full_set` (e.g. one plate of "all"): the influence is linear, so the sub-block is the sub-set's own.
// Throws ModelError if an actuator or node of `sub` is missing.
MeasuredInfluence slice_influence(const MeasuredInfluence& full, const AdjustmentSet& full_set,
                                  const AdjustmentSet& sub);

// The description with every piezo stack's voltage range widened to +-1e9 V: what stacks of unlimited stroke
// would do (the stiffness K_T and Eq. 16 unchanged), to separate the stroke limit from the loop's own error.
StructureSpec with_unlimited_stroke(StructureSpec spec);

class AdjustmentPlant {
 public:
  // `base`: the load that stays applied (the actuators of the set must be at their bias voltage in it).
  // `actuation`: stack (voltages, Eq. 16) or nodal (external normal forces at the sensor nodes).
  AdjustmentPlant(bodies::StaticSolver& solver, const bodies::StructureModel& model, AdjustmentSet set, bodies::ModelLoadCase base,
                  ActuatorLoad actuation = ActuatorLoad::Stack);

  // Equilibrium under the base load and total blocked forces `tau` [N] over the bias (one per actuator of the set).
  // Throws ModelError if a voltage falls outside the stack's range (the controller's limits prevent that).
  PlantMeasurement apply(const Eigen::VectorXd& tau);
  // A stress-free normal displacement [m] per model node added to every measurement of apply() (empty: none): the
  // deployed shape a deployment leaves (latch errors, verify/adjustment/deployment_initial_shape.h), superposed on
  // the static response (the actuation acts on the deployed panel as on the nominal one: small rotations).
  void set_initial_offset(Eigen::VectorXd node_offset) { offset_ = std::move(node_offset); }
  // The equilibrium under the base load alone (the solver's result for `base`), when the caller has it: apply()
  // and equilibrium() with every actuator of the set at its bias (tau = 0, stack actuation) return it instead of
  // solving the same load again (the solver is a pure function of the load, so the numbers are the same).
  void set_base_equilibrium(std::shared_ptr<const bodies::StaticResult> base) { base_equilibrium_ = std::move(base); }
  // The same equilibrium as the solver's full result (every node's displacement, for snapshots).
  bodies::StaticResult equilibrium(const Eigen::VectorXd& tau);

  // One static solve per actuator with `probe` N and no base load, divided by `probe` (linear response); for
  // nodal actuation the probe is a normal force at the sensor node (the nodal Z).
  MeasuredInfluence measure_influence(double probe = 100.0);

  // Blocked-force range of each actuator from its voltage range about its bias (Eq. 16) [N]; nodal actuation
  // has no range (-inf, +inf).
  Eigen::VectorXd force_lower() const { return force_bound(false); }
  Eigen::VectorXd force_upper() const { return force_bound(true); }
  // Volts per newton of blocked force, 1 / (K_T n d33), per actuator of the set.
  Eigen::VectorXd volts_per_newton() const;
  // Absolute voltages for total blocked forces tau over the bias (Eq. 16 inverted), and back [V], [N]; with nodal
  // actuation voltages_for gives the bias voltages (the stacks are not driven).
  Eigen::VectorXd voltages_for(const Eigen::VectorXd& tau) const;
  Eigen::VectorXd forces_for(const Eigen::VectorXd& voltages) const;

  ActuatorLoad actuation() const { return actuation_; }
  const AdjustmentSet& set() const { return set_; }
  const bodies::StructureModel& model() const { return model_; }

 private:
  PlantMeasurement solve(const bodies::ModelLoadCase& load);
  PlantMeasurement measure(const bodies::StaticResult& r) const;
  bodies::ModelLoadCase load_for(const Eigen::VectorXd& tau) const;
  bodies::ModelLoadCase actuate(const bodies::ModelLoadCase& base, const Eigen::VectorXd& tau) const;  // base plus actuation tau
  Eigen::VectorXd force_bound(bool upper) const;
  Eigen::VectorXd per_actuator(const std::function<double(const PiezoStack&, Eigen::Index)>& f) const;
  bodies::StaticSolver& solver_;
  const bodies::StructureModel& model_;
  AdjustmentSet set_;
  bodies::ModelLoadCase base_;
  ActuatorLoad actuation_;
  Eigen::VectorXd offset_;
  std::shared_ptr<const bodies::StaticResult> base_equilibrium_;
};

// "stack" or "nodal"; throws ConfigError naming the accepted keys otherwise.
ActuatorLoad parse_actuation(const std::string& key);
std::string actuation_key(ActuatorLoad actuation);

}  // namespace rtb::verify

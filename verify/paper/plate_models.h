// The paper's procedure on one plate of the truth plant: the plate's mode export (what the paper took
// from ANSYS), the paper's approximate model (Eq. 1-14), modal-flexibility models, and the measured influence
// matrices (unit loads applied to the truth plant one at a time: the references). Outputs are the plate's
// actuator nodes (the paper's nodes 1-8), displacements along the surface normal.
//
// Two load definitions of an actuator action tau [N]:
//  - stack (the plant's actuator): the piezo stack's blocked force tau = K_T n d33 V (Eq. 16) between its truss
//    node and its reflector node, i.e. a force pair +-tau along the stack axis on the structure that contains
//    the stack spring K_T;
//  - nodal (the paper's check, "applying the force into the corresponding nodes of the ANSYS model"): an
//    external force tau along the surface normal at the reflector node, with no reaction on the truss.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "bodies/static_solver.h"
#include "core/mode_set.h"
#include "reflector/fit_choice.h"
#include "reflector/modal_flexibility.h"
#include "reflector/paper_model.h"

namespace rtb::verify {

enum class ActuatorLoad { Stack, Nodal };

// Per-mode factors of a modal flexibility Z = out diag(1/omega^2) in^T over the structure's non-rigid modes.
struct ModalFactors {
  std::vector<int> mode_numbers;  // 1-based global mode numbers, ascending
  Eigen::MatrixXd out;            // outputs x modes: normal displacement of the output node [m/sqrt(kg)]
  Eigen::MatrixXd in;             // actuators x modes: phi^T b of the unit load of each actuator [m/sqrt(kg)]
  Eigen::VectorXd omega2;         // [rad^2/s^2]
  Eigen::MatrixXd leading(int n) const;  // sum over the first n modes [m/N]
};

struct PlateModels {
  std::string plate;
  int plate_index = 0;
  std::vector<int> actuators;              // model actuator indices on the plate
  Eigen::MatrixX2d points;                 // actuator = output points (x, y) [m]
  PlateModeSet modes;                      // the export the approximate models are built from
  reflector::PlateBending bending;         // the plate's D and nu (Eq. 10)
  reflector::PaperModelOptions paper_options;  // selection and fit the paper model was built with
  reflector::PaperModel paper;
  reflector::ModalFlexibilityModel modal;  // every exported mode, no static residual (independent of truth statics)
  // Modal flexibility with the actuator as what it is in the plant: a force pair between its truss node and its
  // reflector node along the stack axis (a free stroke in a spring K_T equals the pair +-K_T n d33 V on the
  // structure that contains the spring). The paper's Eq. 4 and the `modal` model apply tau to the reflector
  // alone, as an external force, and ignore the reaction on the truss.
  Eigen::MatrixXd modal_pair;              // outputs x actuators [m/N], same modes as `modal`
  Eigen::MatrixXd measured;                // truth plant, stack load, outputs x actuators [m/N]

  // Residual (static) correction of modal_pair for the truncated modes: pair_residual = K^-1 b - modal_pair with
  // K the truth plant's tangent and b the unit stack pairs; modal_residual = modal_pair + pair_residual, the
  // linear static response (equal to `measured` up to the geometric nonlinearity at the measuring load).
  Eigen::MatrixXd pair_residual, modal_residual;
  // A residual without the truth stiffness: when the structure a stack pushes on is much softer than K_T, the
  // stack extends by nearly its free stroke tau/K_T, whatever the truncation. modal_stroke rescales modal_pair
  // so that the model's stack elongations match: Z = modal_pair A^-1 diag(1/K_T), with A the pair modal
  // flexibility across the pairs (actuators x actuators), keeping the modes' split between reflector and truss.
  Eigen::MatrixXd modal_stroke;            // empty when A is singular (fewer exported modes than stacks)
  ModalFactors pair_factors;               // the per-mode factors of modal_pair (convergence)

  // The nodal load definition.
  Eigen::MatrixXd measured_nodal;          // truth plant, 100 N along the normal per reflector node [m/N]
  Eigen::MatrixXd nodal_modal;             // modal flexibility of nodal loads over every non-rigid mode [m/N]
  Eigen::MatrixXd nodal_residual, modal_residual_nodal;  // as pair_residual / modal_residual, nodal loads
  ModalFactors nodal_factors;
};

// Normal displacement of the plate's actuator nodes in a static result [m].
Eigen::VectorXd actuator_node_normal_displacement(const bodies::StructureModel& model, const std::vector<int>& actuators,
                                                  const Eigen::MatrixX3d& displacement);

// The model load case of actuator actions (one per actuator of the plate) in the given definition.
bodies::ModelLoadCase actuator_load_case(const bodies::StructureModel& model, const std::vector<int>& actuators,
                                 const Eigen::VectorXd& tau, ActuatorLoad definition, const std::string& name);

// Truth-plant response of the outputs to actuator actions (columns of `forces`, one row per actuator of the
// plate), one nonlinear static solve per column, at `scale` times the forces and divided by `scale` (scale < 1:
// the secant response at a smaller load, for loads whose full size leaves the small-displacement range).
Eigen::MatrixXd truth_response(bodies::StaticSolver& solver, const bodies::StructureModel& model, const std::vector<int>& actuators,
                               const Eigen::MatrixXd& forces, ActuatorLoad definition = ActuatorLoad::Stack,
                               double scale = 1.0);

// Scale of the nodal forced cases on the truth plant: 1000 N at every reflector node without a reaction on the
// truss (the "uniform" case) moves lower_left by millimetres, where the truth plant's Newton iterations on the
// reference tangent stop converging; the paper's ANSYS check was a linear static analysis, so the cases are
// solved at a tenth (at most 100 N per node, the level of the measured influence matrix) and scaled back.
inline constexpr double kNodalCaseScale = 0.1;

// The paper's procedure (Section 2.2): N = S modes by the paper's rule, the degree-5 polynomial fit.
inline reflector::PaperModelOptions paper_procedure_options() {
  reflector::PaperModelOptions o;
  o.selection = reflector::ModeSelectionRule::PaperProcedure;
  o.fit = reflector::parse_fit_choice("paper");
  return o;
}

// Builds the models of `plate`. `mode_count`: lowest modes of the whole structure to export;
// `paper_modes`: explicit selection for the paper's method (empty: by `paper`'s selection rule);
// `paper`: selection rule and surface fit of the paper's method.
PlateModels build_plate_models(bodies::TruthPlant& plant, bodies::StaticSolver& solver, const std::string& plate, int mode_count,
                               const std::optional<std::vector<int>>& paper_modes,
                               const reflector::PaperModelOptions& paper = paper_procedure_options());

}  // namespace rtb::verify

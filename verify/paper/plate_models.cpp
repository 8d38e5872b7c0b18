// The paper's procedure on one plate (see plate_models.h).
#include "verify/paper/plate_models.h"

#include "core/number_format.h"

#include <Eigen/LU>

#include "bodies/linear_response.h"
#include "bodies/modal_analysis.h"
#include "bodies/mode_classifier.h"
#include "bodies/plate_mesher.h"
#include "core/error.h"

namespace rtb::verify {

namespace {

Eigen::Vector3d node_normal(const bodies::StructureModel& model, int node) {
  const Eigen::Vector3d& X = model.nodes[node].position;
  return bodies::surface_normal(model.spec.surface, X.x(), X.y()).transpose();
}

}  // namespace

Eigen::MatrixXd ModalFactors::leading(int n) const {
  if (n < 0 || n > omega2.size()) throw ConfigError("modal factors: " + std::to_string(n) + " modes asked, " +
                                                    std::to_string(omega2.size()) + " available");
  return out.leftCols(n) * omega2.head(n).cwiseInverse().asDiagonal() * in.leftCols(n).transpose();
}

Eigen::VectorXd actuator_node_normal_displacement(const bodies::StructureModel& model, const std::vector<int>& actuators,
                                                  const Eigen::MatrixX3d& displacement) {
  Eigen::VectorXd y(actuators.size());
  for (std::size_t i = 0; i < actuators.size(); ++i) {
    const int n = model.actuators[actuators[i]].plate_node;
    y[Eigen::Index(i)] = displacement.row(n).dot(node_normal(model, n));
  }
  return y;
}

bodies::ModelLoadCase actuator_load_case(const bodies::StructureModel& model, const std::vector<int>& actuators,
                                 const Eigen::VectorXd& tau, ActuatorLoad definition, const std::string& name) {
  if (tau.size() != Eigen::Index(actuators.size())) {
    throw ConfigError("load case '" + name + "': " + std::to_string(tau.size()) + " actuator actions for " +
                      std::to_string(actuators.size()) + " actuators");
  }
  LoadCase lc;
  lc.name = name;
  for (std::size_t i = 0; i < actuators.size(); ++i) {
    const double f = tau[Eigen::Index(i)];
    if (f == 0) continue;
    if (definition == ActuatorLoad::Stack) lc.actuator_forces[model.actuators[actuators[i]].name] = f;
  }
  auto mlc = bodies::build_load_case(model, lc);
  if (definition == ActuatorLoad::Nodal) {
    for (std::size_t i = 0; i < actuators.size(); ++i) {
      const double f = tau[Eigen::Index(i)];
      if (f == 0) continue;
      bodies::NodalLoad l;
      l.node = model.actuators[actuators[i]].plate_node;
      l.force = f * node_normal(model, l.node);
      mlc.loads.push_back(l);
    }
  }
  return mlc;
}

Eigen::MatrixXd truth_response(bodies::StaticSolver& solver, const bodies::StructureModel& model, const std::vector<int>& actuators,
                               const Eigen::MatrixXd& forces, ActuatorLoad definition, double scale) {
  if (!(scale > 0)) throw ConfigError("truth_response: the load scale must be positive");
  Eigen::MatrixXd Y(actuators.size(), forces.cols());
  for (Eigen::Index c = 0; c < forces.cols(); ++c) {
    const auto r = solver.solve(
        actuator_load_case(model, actuators, scale * forces.col(c), definition, "forced case " + std::to_string(c + 1)));
    if (!r.clamps.empty()) {
      throw ModelError("forced case " + std::to_string(c + 1) + ": actuator " + r.clamps[0].actuator +
                       " would need " + format_number(r.clamps[0].commanded, 6) + " V, beyond its limits");
    }
    Y.col(c) = actuator_node_normal_displacement(model, actuators, r.displacement) / scale;
  }
  return Y;
}

PlateModels build_plate_models(bodies::TruthPlant& plant, bodies::StaticSolver& solver, const std::string& plate, int mode_count,
                               const std::optional<std::vector<int>>& paper_modes,
                               const reflector::PaperModelOptions& paper) {
  const auto& model = plant.model();
  PlateModels pm;
  pm.plate = plate;
  pm.plate_index = model.plate_index(plate);
  for (std::size_t a = 0; a < model.actuators.size(); ++a) {
    if (model.actuators[a].plate == pm.plate_index) pm.actuators.push_back(int(a));
  }
  if (pm.actuators.empty()) throw ConfigError("plate '" + plate + "' has no actuators: nothing to model");
  const Eigen::Index S = Eigen::Index(pm.actuators.size());
  pm.points.resize(S, 2);
  for (Eigen::Index i = 0; i < S; ++i) {
    pm.points.row(i) = model.nodes[model.actuators[pm.actuators[std::size_t(i)]].plate_node].position.head<2>().transpose();
  }

  bodies::ModalOptions mo;
  mo.count = mode_count;
  const auto modes = bodies::analyse_modes(plant, mo);
  pm.modes = bodies::plate_mode_set(model, pm.plate_index, modes, bodies::classify_plate_modes(model, pm.plate_index, modes));

  const auto& sec = model.shell_sections[pm.plate_index];
  pm.bending = {sec.D(0, 0), sec.D(0, 1) / sec.D(0, 0)};
  pm.paper_options = paper;
  if (paper_modes) pm.paper_options.modes = paper_modes;
  pm.paper = reflector::build_paper_model(pm.modes, model.plate_meshes[pm.plate_index], pm.bending, pm.points, pm.points,
                                          pm.paper_options);
  pm.modal = reflector::build_modal_model(pm.modes, model.plate_meshes[pm.plate_index], pm.points, pm.points);

  // Unit loads of each actuator in both definitions, as generalized forces b at the reference configuration.
  Eigen::MatrixXd b_stack(plant.dof(), S), b_nodal(plant.dof(), S);
  for (Eigen::Index j = 0; j < S; ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(S, j);
    b_stack.col(j) = bodies::reference_generalized_force(
        plant, actuator_load_case(model, pm.actuators, e, ActuatorLoad::Stack, "unit stack pair"));
    b_nodal.col(j) = bodies::reference_generalized_force(
        plant, actuator_load_case(model, pm.actuators, e, ActuatorLoad::Nodal, "unit nodal force"));
  }
  plant.reset_configuration();

  // Modal factors over the non-rigid modes: out = phi at the output node along the normal, in = phi^T b.
  std::vector<Eigen::Index> kept;
  for (Eigen::Index m = 0; m < modes.eigenvalues.size(); ++m)
    if (modes.eigenvalues[m] > modes.rigid_threshold) kept.push_back(m);
  const Eigen::Index K = Eigen::Index(kept.size());
  auto factors = [&](const Eigen::MatrixXd& b) {
    ModalFactors f;
    f.out.resize(S, K);
    f.in.resize(S, K);
    f.omega2.resize(K);
    for (Eigen::Index k = 0; k < K; ++k) {
      const Eigen::Index m = kept[std::size_t(k)];
      f.mode_numbers.push_back(int(m) + 1);
      f.omega2[k] = modes.eigenvalues[m];
      f.out.col(k) = actuator_node_normal_displacement(model, pm.actuators, modes.translations[std::size_t(m)]);
      f.in.col(k) = b.transpose() * modes.speeds.col(m);
    }
    return f;
  };
  pm.pair_factors = factors(b_stack);
  pm.nodal_factors = factors(b_nodal);
  pm.modal_pair = pm.pair_factors.leading(int(K));
  pm.nodal_modal = pm.nodal_factors.leading(int(K));

  // Linear static responses K^-1 b and the residuals of the truncated modes.
  Eigen::MatrixXd static_stack(S, S), static_nodal(S, S);
  for (Eigen::Index j = 0; j < S; ++j) {
    static_stack.col(j) = actuator_node_normal_displacement(
        model, pm.actuators, plant.node_translations_of(solver.solve_linear(b_stack.col(j))));
    static_nodal.col(j) = actuator_node_normal_displacement(
        model, pm.actuators, plant.node_translations_of(solver.solve_linear(b_nodal.col(j))));
  }
  pm.pair_residual = reflector::static_residual(static_stack, pm.modal_pair);
  pm.modal_residual = pm.modal_pair + pm.pair_residual;
  pm.nodal_residual = reflector::static_residual(static_nodal, pm.nodal_modal);
  pm.modal_residual_nodal = pm.nodal_modal + pm.nodal_residual;

  // Stroke-scaled pair model: the model's stack elongations A tau matched to the free strokes tau / K_T.
  {
    Eigen::MatrixXd across = Eigen::MatrixXd::Zero(S, S);
    Eigen::VectorXd compliance(S);
    for (Eigen::Index k = 0; k < K; ++k)
      across += pm.pair_factors.in.col(k) * pm.pair_factors.in.col(k).transpose() / pm.pair_factors.omega2[k];
    for (Eigen::Index j = 0; j < S; ++j) compliance[j] = 1.0 / model.actuators[pm.actuators[std::size_t(j)]].piezo.stiffness;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(across);
    // Fewer effective modes than stacks leave A singular: the model is then not defined (left empty).
    if (lu.isInvertible()) pm.modal_stroke = pm.modal_pair * lu.solve(Eigen::MatrixXd(compliance.asDiagonal()));
  }

  // Measured influence matrices: 100 N per actuator (about 0.1 mm, linear to ~1e-5), divided by the force.
  const double f = 100.0;
  const Eigen::MatrixXd unit = f * Eigen::MatrixXd::Identity(S, S);
  pm.measured = truth_response(solver, model, pm.actuators, unit, ActuatorLoad::Stack) / f;
  pm.measured_nodal = truth_response(solver, model, pm.actuators, unit, ActuatorLoad::Nodal) / f;
  return pm;
}

}  // namespace rtb::verify

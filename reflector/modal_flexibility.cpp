// Modal flexibility with static residual correction (see modal_flexibility.h).
#include "reflector/modal_flexibility.h"

#include "core/number_format.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "reflector/mode_selection.h"
#include "reflector/transfer_matrix.h"

namespace rtb::reflector {

Eigen::MatrixXd modal_flexibility(const Eigen::MatrixXd& phi_out, const Eigen::MatrixXd& phi_act,
                                  const Eigen::VectorXd& omega2) {
  if (omega2.size() == 0) throw ConfigError("modal flexibility: no modes given; give at least one mode");
  if (phi_out.cols() != omega2.size() || phi_act.cols() != omega2.size())
    throw InternalError("modal flexibility: phi_out has " + std::to_string(phi_out.cols()) + " and phi_act " +
                        std::to_string(phi_act.cols()) + " mode columns for " + std::to_string(omega2.size()) +
                        " eigenvalues; one column per mode expected");
  for (Eigen::Index i = 0; i < omega2.size(); ++i)
    if (!(omega2(i) > 0) || !std::isfinite(omega2(i)))
      throw ModelError("modal flexibility: eigenvalue omega^2 = " + format_number(omega2(i), 6) + " of mode column " +
                       std::to_string(i + 1) + " is not positive; a free rigid-body mode has no flexibility, drop it");
  return phi_out * omega2.cwiseInverse().asDiagonal() * phi_act.transpose();
}

Eigen::MatrixXd static_residual(const Eigen::MatrixXd& static_response, const Eigen::MatrixXd& modal_part) {
  if (static_response.rows() != modal_part.rows() || static_response.cols() != modal_part.cols())
    throw InternalError("static residual: static response is " + std::to_string(static_response.rows()) + "x" +
                        std::to_string(static_response.cols()) + " but the modal part is " +
                        std::to_string(modal_part.rows()) + "x" + std::to_string(modal_part.cols()) +
                        " (outputs x actuators)");
  if (!static_response.allFinite() || !modal_part.allFinite())
    throw ConfigError("static residual: a static response or modal entry is not finite");
  return static_response - modal_part;
}

ModalFlexibilityModel build_modal_model(const PlateModeSet& modes, const SurfaceMesh& mesh,
                                        const Eigen::MatrixX2d& actuators, const Eigen::MatrixX2d& outputs,
                                        const ModalModelOptions& options,
                                        const std::optional<Eigen::MatrixXd>& residual) {
  const ModeSelection sel = options.modes ? select_listed_modes(modes, *options.modes) : select_all_modes(modes);
  if (actuators.rows() == 0 || outputs.rows() == 0)
    throw ConfigError("modal model of plate " + modes.plate + ": give at least one actuator and one output point");
  ModalFlexibilityModel m;
  m.plate = modes.plate;
  m.mode_numbers = sel.mode_numbers;
  if (options.sampling == PointSamplingMethod::MeshInterpolation) {
    if (mesh.nodes.rows() != modes.nodes.rows())
      throw InternalError(
          "modal model of plate " + modes.plate + ": mesh interpolation needs the mode set's nodes, but the mesh has " +
          std::to_string(mesh.nodes.rows()) + " nodes and the mode set " + std::to_string(modes.nodes.rows()));
    m.actuator_sampling = mesh_interpolation_sampling(mesh, actuators);
    m.output_sampling = mesh_interpolation_sampling(mesh, outputs);
  } else {
    m.actuator_sampling = nearest_node_sampling(modes.nodes, actuators, options.max_node_distance);
    m.output_sampling = nearest_node_sampling(modes.nodes, outputs, options.max_node_distance);
  }
  const auto n = static_cast<Eigen::Index>(sel.columns.size());
  Eigen::MatrixXd shapes(modes.shapes.rows(), n);
  m.omega2.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    shapes.col(k) = modes.shapes.col(sel.columns[static_cast<size_t>(k)]);
    m.omega2(k) = modes.eigenvalues(sel.columns[static_cast<size_t>(k)]);
    if (!(m.omega2(k) > 0))
      throw ModelError("modal model of plate " + modes.plate + ": mode " + std::to_string(sel.mode_numbers[static_cast<size_t>(k)]) +
                       " has eigenvalue " + format_number(m.omega2(k), 6) +
                       " <= 0 (a free rigid-body motion); support the structure or drop the mode");
  }
  m.phi_act = m.actuator_sampling.weights * shapes;
  m.phi_out = m.output_sampling.weights * shapes;
  m.Z_modal = modal_flexibility(m.phi_out, m.phi_act, m.omega2);
  m.Z = m.Z_modal;
  if (residual) {
    if (residual->rows() != m.Z.rows() || residual->cols() != m.Z.cols() || !residual->allFinite())
      throw InternalError("modal model of plate " + modes.plate + ": the static residual must be a finite " +
                          std::to_string(m.Z.rows()) + "x" + std::to_string(m.Z.cols()) +
                          " matrix (outputs x actuators), it is " + std::to_string(residual->rows()) + "x" +
                          std::to_string(residual->cols()));
    m.Z += *residual;
    m.residual_corrected = true;
  }
  m.condition_number = condition_number(m.Z);
  return m;
}

Eigen::MatrixXd modal_flexibility_leading(const ModalFlexibilityModel& model, int n) {
  if (n < 1 || n > model.omega2.size())
    throw ConfigError("modal model of plate " + model.plate + ": " + std::to_string(n) + " leading modes requested, it has " +
                      std::to_string(model.omega2.size()));
  return modal_flexibility(model.phi_out.leftCols(n), model.phi_act.leftCols(n), model.omega2.head(n));
}

}  // namespace rtb::reflector

// Designs of the shape controllers on an approximate Z and their loop radius on the truth (see the header).
#include "verify/adjustment/shape_controller_design.h"

#include "core/number_format.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "lqr/dlqr.h"
#include "lqr/least_squares_correction.h"
#include "lqr/loop_radius.h"
#include "lqr/lqr_controller.h"
#include "verify/paper/paper_data.h"

namespace rtb::verify {

ControllerKind parse_controller_kind(const std::string& key) {
  if (key == "lqr") return ControllerKind::Lqr;
  if (key == "pi") return ControllerKind::SingleLoopPi;
  if (key == "mpi") return ControllerKind::MultivariablePi;
  if (key == "lsq") return ControllerKind::LeastSquares;
  throw ConfigError("controller '" + key + "' is not known (use lqr, pi, mpi or lsq)");
}

std::string controller_key(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::Lqr: return "lqr";
    case ControllerKind::SingleLoopPi: return "pi";
    case ControllerKind::MultivariablePi: return "mpi";
    case ControllerKind::LeastSquares: return "lsq";
  }
  return "?";
}

LqrWeights parse_lqr_weights(const std::string& key) {
  if (key == "default") return LqrWeights::Normalised;
  if (key == "paper") return LqrWeights::Paper;
  throw ConfigError("LQR weights '" + key + "' are not known (use default or paper)");
}

std::string lqr_weights_key(LqrWeights weights) { return weights == LqrWeights::Paper ? "paper" : "default"; }

namespace {

void check_size(const Eigen::MatrixXd& Z_model, const Eigen::MatrixXd& Z_truth) {
  if (Z_model.size() == 0 || !Z_model.allFinite()) throw ConfigError("controller design: Z_model is empty or not finite");
  if (Z_truth.rows() != Z_model.rows() || Z_truth.cols() != Z_model.cols() || !Z_truth.allFinite())
    throw ConfigError("controller design: the truth Z (" + std::to_string(Z_truth.rows()) + " x " +
                      std::to_string(Z_truth.cols()) + ") does not match Z_model (" + std::to_string(Z_model.rows()) +
                      " x " + std::to_string(Z_model.cols()) + ") or is not finite");
}

// The paper's LQR (Eq. 19-23) with its Section 4 weights, designed in its units (um, N) and returned in N/m.
Eigen::MatrixXd paper_weights_gain(const Eigen::MatrixXd& Z_model, std::ostringstream& note) {
  const auto& p = paper_controller_data();
  if (Z_model.rows() != p.Q.rows() || Z_model.cols() != p.R.rows())
    throw ConfigError("LQR weights paper: the paper's Q and R are for " + std::to_string(p.Q.rows()) + " nodes and " +
                      std::to_string(p.R.rows()) + " actuators (its lower-left plate); this set has " +
                      std::to_string(Z_model.rows()) + " and " + std::to_string(Z_model.cols()));
  const auto design = lqr::dlqr_adjustment(Z_model * kPaperUmPerM, p.Q, p.R);
  note << "the paper's Q and R on Z in um/N, DARE residual " << design.residual;
  return design.K * kPaperUmPerM;
}

}  // namespace

DesignedController fixed_gain_controller(const Eigen::MatrixXd& K, const Eigen::MatrixXd& Z_model,
                                         const Eigen::MatrixXd& Z_truth, const lqr::ActuatorLimits& limits,
                                         const std::string& note) {
  check_size(Z_model, Z_truth);
  if (K.rows() != Z_model.cols() || K.cols() != Z_model.rows() || !K.allFinite())
    throw ConfigError("fixed gain: K is " + std::to_string(K.rows()) + " x " + std::to_string(K.cols()) +
                      " or not finite for " + std::to_string(Z_model.rows()) + " nodes and " +
                      std::to_string(Z_model.cols()) + " actuators");
  DesignedController d;
  d.radius_on_model = lqr::static_gain_loop_radius(Z_model, K);
  d.radius_on_truth = lqr::static_gain_loop_radius(Z_truth, K);
  d.note = note;
  d.controller = std::make_unique<lqr::LqrController>(K, limits);
  return d;
}

const std::vector<ControllerKind>& all_controller_kinds() {
  static const std::vector<ControllerKind> kinds = {ControllerKind::Lqr, ControllerKind::SingleLoopPi,
                                                    ControllerKind::MultivariablePi, ControllerKind::LeastSquares};
  return kinds;
}

DesignedController design_shape_controller(ControllerKind kind, const Eigen::MatrixXd& Z_model,
                                           const Eigen::MatrixXd& Z_truth, const lqr::ActuatorLimits& limits,
                                           const ControllerSettings& settings) {
  check_size(Z_model, Z_truth);
  DesignedController d;
  std::ostringstream note;
  switch (kind) {
    case ControllerKind::Lqr: {
      if (settings.lqr_weights == LqrWeights::Paper) {
        const Eigen::MatrixXd K = paper_weights_gain(Z_model, note);
        d.radius_on_model = lqr::static_gain_loop_radius(Z_model, K);
        d.radius_on_truth = lqr::static_gain_loop_radius(Z_truth, K);
        d.controller = std::make_unique<lqr::LqrController>(K, limits);
        break;
      }
      if (!(settings.lqr_rho > 0) || !std::isfinite(settings.lqr_rho))
        throw ConfigError("LQR: rho must be positive and finite, got " + format_number(settings.lqr_rho, 6));
      // Design in units where the largest singular value of Z is 1, so Q = I and R = rho I are O(1) and the
      // Riccati pencil is well scaled; u = u_n / s maps the normalised gain back to newtons.
      const double s = Eigen::JacobiSVD<Eigen::MatrixXd>(Z_model).singularValues()(0);
      if (!(s > 0)) throw ConfigError("LQR: Z_model is zero; no actuator moves any node");
      const Eigen::Index n = Z_model.rows(), m = Z_model.cols();
      const auto design = lqr::dlqr_adjustment(Z_model / s, Eigen::MatrixXd::Identity(n, n),
                                               settings.lqr_rho * Eigen::MatrixXd::Identity(m, m));
      const Eigen::MatrixXd K = design.K / s;
      d.radius_on_model = lqr::static_gain_loop_radius(Z_model, K);
      d.radius_on_truth = lqr::static_gain_loop_radius(Z_truth, K);
      note << "Q = I, R = " << settings.lqr_rho << " s^2 I (s = " << s << " m/N), DARE residual " << design.residual;
      d.controller = std::make_unique<lqr::LqrController>(K, limits);
      break;
    }
    case ControllerKind::SingleLoopPi: {
      const auto tuning = lqr::detune_single_loop_pi(Z_model, settings.pi, settings.pi_gain_margin);
      auto pi = lqr::make_single_loop_pi(Z_model, tuning, limits);
      d.radius_on_model = lqr::pi_loop_radius(Z_model, pi.kp(), pi.ki());
      d.radius_on_truth = lqr::pi_loop_radius(Z_truth, pi.kp(), pi.ki());
      note << "a = " << tuning.a << ", b = " << tuning.b << " (detuned from " << settings.pi.a << ", " << settings.pi.b
           << " for gain margin " << settings.pi_gain_margin << ")";
      d.controller = std::make_unique<lqr::PiController>(std::move(pi));
      break;
    }
    case ControllerKind::MultivariablePi: {
      auto pi = lqr::make_multivariable_pi(Z_model, settings.pi, limits);
      d.radius_on_model = lqr::pi_loop_radius(Z_model, pi.kp(), pi.ki());
      d.radius_on_truth = lqr::pi_loop_radius(Z_truth, pi.kp(), pi.ki());
      note << "a = " << settings.pi.a << ", b = " << settings.pi.b << " with Z^+";
      d.controller = std::make_unique<lqr::PiController>(std::move(pi));
      break;
    }
    case ControllerKind::LeastSquares: {
      const Eigen::MatrixXd G = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(Z_model).pseudoInverse();
      d.radius_on_model = lqr::static_gain_loop_radius(Z_model, G);
      d.radius_on_truth = lqr::static_gain_loop_radius(Z_truth, G);
      note << "U = -Z^+ e every step";
      d.controller = std::make_unique<lqr::LeastSquaresCorrection>(Z_model, 0.0, true, limits);
      break;
    }
  }
  d.note = note.str();
  return d;
}

}  // namespace rtb::verify

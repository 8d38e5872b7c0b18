// The shape controllers of the adjustment loop (verify/adjustment/adjustment_loop.h), designed on an approximate influence
// matrix Z_model (paper, modal or measured, verify/paper/plate_models.h) and checked against the truth plant's measured Z
// before they run: the spectral radius of the loop they would close on the truth (lqr/loop_radius.h).
//   lqr  the paper's discrete LQR (Eq. 19-23) on X(k+1) = X(k) + Z U(k), with Q = I and R = rho s^2 I, s the
//        largest singular value of Z_model: rho is the dimensionless price of force (for one decoupled loop
//        of gain z = s the closed-loop pole is rho / (rho + (1 + sqrt(1 + 4 rho)) / 2)); or with the paper's
//        Section 4 weights Q = diag(5000, 2000, 2000, 10000, 10000, 15000, 5000, 50000), R = I on Z in um/N
//        (verify/paper/paper_data.h), the units in which the paper designed them: Z [m/N] x 1e6 -> um/N at this
//        boundary, K [N/um] x 1e6 -> N/m back, so the controller stays in SI;
//   a printed gain (the paper's Table 3, U = -K X) applied as it is, with its radius on the truth;
//   pi   single-loop PI, actuator i on node i, detuned for the coupling (lqr/pi_controller.h);
//   mpi  multivariable PI with the pseudo-inverse of Z_model;
//   lsq  iterated least-squares correction U = -Z_model^+ e every step (lqr/least_squares_correction.h).
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "lqr/controller.h"
#include "lqr/pi_controller.h"

namespace rtb::verify {

enum class ControllerKind { Lqr, SingleLoopPi, MultivariablePi, LeastSquares };

// "lqr", "pi", "mpi", "lsq"; throws ConfigError naming the accepted keys otherwise.
ControllerKind parse_controller_kind(const std::string& key);
std::string controller_key(ControllerKind kind);
const std::vector<ControllerKind>& all_controller_kinds();

// LQR weights: `normalised` (Q = I, R = rho s^2 I, the default) or `paper` (Section 4's Q and R in um and N).
enum class LqrWeights { Normalised, Paper };
// "default" or "paper"; throws ConfigError naming the accepted keys otherwise.
LqrWeights parse_lqr_weights(const std::string& key);
std::string lqr_weights_key(LqrWeights weights);

struct ControllerSettings {
  double lqr_rho = 1e-2;         // one decoupled loop's pole 0.0098: near dead-beat, as the paper's weights
  LqrWeights lqr_weights = LqrWeights::Normalised;
  lqr::PiTuning pi;              // (a, b) = (0.2, 0.5), lqr/pi_controller.h
  double pi_gain_margin = 2.0;   // detuning margin of the single-loop PI
};

struct DesignedController {
  std::unique_ptr<lqr::Controller> controller;
  double radius_on_model = 0;    // loop spectral radius with Z_model (the designer's view)
  double radius_on_truth = 0;    // with the truth plant's measured Z: < 1 converges
  std::string note;              // design detail (detuning factor, rho)
};

// Throws ConfigError for sizes that do not match or non-finite matrices, and passes on the design's own
// errors (an impossible Riccati problem, a single-loop pairing that cannot be stabilised).
DesignedController design_shape_controller(ControllerKind kind, const Eigen::MatrixXd& Z_model,
                                           const Eigen::MatrixXd& Z_truth, const lqr::ActuatorLimits& limits,
                                           const ControllerSettings& settings = {});

// A static gain given as it is (U = -K e, K in N/m): radius on Z_model and on Z_truth, the controller within
// `limits`. Throws ConfigError for sizes that do not match or a non-finite K.
DesignedController fixed_gain_controller(const Eigen::MatrixXd& K, const Eigen::MatrixXd& Z_model,
                                         const Eigen::MatrixXd& Z_truth, const lqr::ActuatorLimits& limits,
                                         const std::string& note);

}  // namespace rtb::verify

// Spectral radius of a shape-adjustment loop closed around a static influence plant Y = Y0 + Z F (F the
// accumulated actuator force), the test of whether a controller designed on one Z converges on another:
//   static-gain laws (LQR U = -K e, iterated least squares U = -G e, paper Eq. 18-21): e(k+1) = (I - Z G) e(k);
//   position-form PI (lqr/pi_controller.h): [e(k+1); e(k)] = [I - Z (Kp + Ki), Z Kp; I, 0] [e(k); e(k-1)].
// The loop converges from every initial error iff the radius is < 1 (no actuator limits).
#pragma once
#include <Eigen/Core>

namespace rtb::lqr {

// Z: n x m (outputs x actuators), G: m x n. Throws rtb::ConfigError on mismatched sizes.
double static_gain_loop_radius(const Eigen::MatrixXd& Z, const Eigen::MatrixXd& G);

// Z: n x m, Kp and Ki: m x n. Throws rtb::ConfigError on mismatched sizes.
double pi_loop_radius(const Eigen::MatrixXd& Z, const Eigen::MatrixXd& Kp, const Eigen::MatrixXd& Ki);

}  // namespace rtb::lqr

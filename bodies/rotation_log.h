// SO(3) helpers for the co-rotational elements: skew matrix, exponential and logarithm maps between rotation
// matrices and rotation vectors, and the inverse left Jacobian that maps a spatial spin increment to the
// increment of the rotation vector. Formulas: Barfoot, "State Estimation for Robotics" (2017), Sec. 7.1.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace rtb::bodies {

// [v]x, so that skew(v) * w == v.cross(w).
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

// exp([theta]x): rotation by |theta| about theta / |theta| (Rodrigues).
Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& theta);

// Rotation vector theta with rotation_exp(theta) == R, |theta| <= pi; computed through the unit quaternion
// (Shepperd's method in Eigen) so that it stays accurate for tiny and for near-pi angles.
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R);

// The same in any floating-point type (the co-rotational elements use long double for deformational rotations).
template <class T>
Eigen::Matrix<T, 3, 1> rotation_log_t(const Eigen::Matrix<T, 3, 3>& R) {
  Eigen::Quaternion<T> q(R);
  if (q.w() < T(0)) q.coeffs() *= T(-1);  // the shorter of the two equivalent rotations
  const T s = q.vec().norm();
  // theta = 2 atan2(s, w) * vec / s; for s -> 0 the factor tends to 2 / w (relative error s^2/(3 w^2) < 1e-16).
  using std::atan2;
  const T factor = s > T(1e-8) ? T(2) * atan2(s, q.w()) / s : T(2) / q.w();
  return factor * q.vec();
}

// J_l^{-1}(theta): if R = exp(theta) and R is perturbed on the left, R' = exp(dphi) R, then
// log(R') = theta + J_l^{-1}(theta) dphi + O(dphi^2). Valid for |theta| < pi.
Eigen::Matrix3d left_jacobian_inverse(const Eigen::Vector3d& theta);

}  // namespace rtb::bodies

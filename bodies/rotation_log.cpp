// SO(3) exponential/logarithm maps and the inverse left Jacobian (Barfoot 2017, Sec. 7.1).
#include "bodies/rotation_log.h"

#include <cmath>

namespace rtb::bodies {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) { return rotation_log_t<double>(R); }

Eigen::Matrix3d left_jacobian_inverse(const Eigen::Vector3d& theta) {
  const double a = theta.norm();
  const Eigen::Matrix3d S = skew(theta);
  // coefficient of [theta]x^2: 1/a^2 - (1 + cos a)/(2 a sin a); its Taylor series 1/12 + a^2/720 + a^4/30240
  // is used below a = 1e-2, where it is exact to round-off.
  const double c = a < 1e-2 ? 1.0 / 12.0 + a * a / 720.0 + a * a * a * a / 30240.0
                            : 1.0 / (a * a) - (1.0 + std::cos(a)) / (2.0 * a * std::sin(a));
  return Eigen::Matrix3d::Identity() - 0.5 * S + c * S * S;
}

}  // namespace rtb::bodies

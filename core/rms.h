// Root mean square of the entries of a vector: the surface-error measure of the paper's Section 4 (RMS of the
// nodal displacements) and of every report table. Zero for an empty vector.
#pragma once
#include <Eigen/Core>
#include <cmath>

namespace rtb {

inline double rms(const Eigen::VectorXd& v) {
  return v.size() ? std::sqrt(v.squaredNorm() / static_cast<double>(v.size())) : 0.0;
}

}  // namespace rtb

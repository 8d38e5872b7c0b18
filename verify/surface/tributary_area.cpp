// Nodal tributary areas of a surface mesh (see tributary_area.h).
#include "verify/surface/tributary_area.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/error.h"

namespace rtb::verify {

Eigen::VectorXd tributary_areas(const SurfaceMesh& mesh) {
  const Eigen::Index n = mesh.nodes.rows();
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n);
  for (Eigen::Index c = 0; c < mesh.quads.rows(); ++c) {
    const auto q = mesh.quads.row(c);
    for (int k = 0; k < 4; ++k) {
      if (q[k] < 0 || q[k] >= n)
        throw ConfigError("mesh " + mesh.name + ": cell " + std::to_string(c) + " refers to node " +
                          std::to_string(q[k]) + " of " + std::to_string(n));
    }
    const Eigen::Vector3d d1 = (mesh.nodes.row(q[2]) - mesh.nodes.row(q[0])).transpose();
    const Eigen::Vector3d d2 = (mesh.nodes.row(q[3]) - mesh.nodes.row(q[1])).transpose();
    const double a = 0.5 * d1.cross(d2).norm();
    const bool triangle = q[3] == q[2];
    const int corners = triangle ? 3 : 4;
    for (int k = 0; k < corners; ++k) area[q[k]] += a / corners;
  }
  if (!(area.sum() > 0)) throw ConfigError("mesh " + mesh.name + ": its cells have no area");
  return area;
}

double area_weighted_rms(const Eigen::VectorXd& w, const Eigen::VectorXd& area) {
  if (w.size() != area.size())
    throw InternalError("area-weighted RMS: " + std::to_string(w.size()) + " values for " + std::to_string(area.size()) +
                      " areas");
  const double total = area.sum();
  if (!(total > 0)) throw ConfigError("area-weighted RMS: the points have no area");
  return std::sqrt(area.dot(w.cwiseAbs2()) / total);
}

}  // namespace rtb::verify

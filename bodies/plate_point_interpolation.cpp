// Shape-function interpolation of a plate point (see plate_point_interpolation.h).
#include "bodies/plate_point_interpolation.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace rtb::bodies {

namespace {

constexpr double kXi[4] = {-1, 1, 1, -1}, kEta[4] = {-1, -1, 1, 1};

std::array<double, 4> shape(double xi, double eta) {
  std::array<double, 4> N{};
  for (int i = 0; i < 4; ++i) N[i] = 0.25 * (1 + kXi[i] * xi) * (1 + kEta[i] * eta);
  return N;
}

// Inverse bilinear map of a convex quadrilateral (corners X) by Newton from the centre; converges
// quadratically (the map is bilinear and its Jacobian is regular on a convex element).
Eigen::Vector2d inverse_map(const std::array<Eigen::Vector2d, 4>& X, const Eigen::Vector2d& x) {
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (int it = 0; it < 30; ++it) {
    const auto N = shape(s.x(), s.y());
    Eigen::Vector2d r = -x;
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
    for (int i = 0; i < 4; ++i) {
      r += N[i] * X[i];
      J.col(0) += 0.25 * kXi[i] * (1 + kEta[i] * s.y()) * X[i];
      J.col(1) += 0.25 * kEta[i] * (1 + kXi[i] * s.x()) * X[i];
    }
    const Eigen::Vector2d ds = J.partialPivLu().solve(-r);
    s += ds;
    if (!s.allFinite()) return Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    if (ds.norm() < 1e-14) break;
  }
  return s;
}

}  // namespace

PlatePointInterpolation interpolate_plate_point(const StructureModel& m, const PlatePoint& p, bool snap,
                                                const std::string& who) {
  PlatePointInterpolation out;
  double nearest = 0;
  int node = -1;
  try {
    node = m.plate_node_near(p, &nearest);  // also refuses a point off the plate
  } catch (const ConfigError& e) {
    throw ConfigError(who + ": " + e.what());
  }
  if (snap) {
    out.nodes = {node};
    out.weights = {1.0};
    out.snap_distance = nearest;
    out.snapped = true;
    return out;
  }
  const int k = m.plate_index(p.plate);
  const auto& mesh = m.plate_meshes[k];
  // The element whose natural coordinates exceed [-1, 1] the least: the containing one (excess 0), or for a
  // point just outside the mesh the nearest, with (xi, eta) clamped onto it.
  double best_excess = std::numeric_limits<double>::infinity();
  int best = -1;
  Eigen::Vector2d best_s = Eigen::Vector2d::Zero();
  for (int e = 0; e < mesh.quads.rows(); ++e) {
    std::array<Eigen::Vector2d, 4> X;
    for (int a = 0; a < 4; ++a) X[a] = mesh.nodes.row(mesh.quads(e, a)).head<2>().transpose();
    const Eigen::Vector2d s = inverse_map(X, p.at);
    const double excess = std::max(0.0, s.cwiseAbs().maxCoeff() - 1);
    if (excess < best_excess) {
      best_excess = excess;
      best = e;
      best_s = s;
      if (excess == 0) break;
    }
  }
  if (best < 0 || !std::isfinite(best_excess)) {
    throw InternalError(fmt::format("{}: no element of plate '{}' maps the point ({:.6g}, {:.6g}) m", who, p.plate,
                                    p.at.x(), p.at.y()));
  }
  const Eigen::Vector2d s = best_s.cwiseMax(-1.0).cwiseMin(1.0);
  const auto N = shape(s.x(), s.y());
  Eigen::Vector2d used = Eigen::Vector2d::Zero();
  for (int a = 0; a < 4; ++a) {
    const int local = mesh.quads(best, a);
    out.nodes.push_back(m.plate_nodes[k][local]);
    out.weights.push_back(N[a]);
    used += N[a] * mesh.nodes.row(local).head<2>().transpose();
  }
  out.snap_distance = best_excess > 0 ? (used - p.at).norm() : 0.0;
  return out;
}

}  // namespace rtb::bodies

// Transfinite plate meshing (see plate_mesher.h).
#include "bodies/plate_mesher.h"

#include <cmath>

namespace rtb::bodies {

namespace {

Eigen::Vector2d edge_point(const PlateSpec& p, int i, double t) {
  const Eigen::Vector2d& a = p.corners[i];
  const Eigen::Vector2d& b = p.corners[(i + 1) % 4];
  if (!p.arc_edges[i]) return a + t * (b - a);
  const double r = a.norm();
  const double ta = std::atan2(a.y(), a.x());
  double d = std::atan2(b.y(), b.x()) - ta;
  while (d > M_PI) d -= 2 * M_PI;
  while (d < -M_PI) d += 2 * M_PI;
  return {r * std::cos(ta + t * d), r * std::sin(ta + t * d)};
}

}  // namespace

Eigen::Vector2d plate_map(const PlateSpec& p, double u, double v) {
  const auto& c = p.corners;
  const Eigen::Vector2d e0 = edge_point(p, 0, u), e1 = edge_point(p, 1, v), e2 = edge_point(p, 2, 1 - u),
                        e3 = edge_point(p, 3, 1 - v);
  return (1 - v) * e0 + v * e2 + (1 - u) * e3 + u * e1 -
         ((1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c[3]);
}

Eigen::Vector3d surface_normal(const SurfaceSpec& s, double x, double y) {
  if (!s.focal_length) return Eigen::Vector3d::UnitZ();
  const double f = *s.focal_length;
  return Eigen::Vector3d(-x / (2 * f), -y / (2 * f), 1.0).normalized();
}

SurfaceMesh mesh_plate(const PlateSpec& p, const SurfaceSpec& s) {
  SurfaceMesh m;
  m.name = p.name;
  const int nu = p.divisions_u, nv = p.divisions_v;
  m.nodes.resize((nu + 1) * (nv + 1), 3);
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const Eigen::Vector2d xy = plate_map(p, double(i) / nu, double(j) / nv);
      m.nodes.row(i + j * (nu + 1)) << xy.x(), xy.y(), s.z(xy.x(), xy.y());
    }
  }
  m.quads.resize(nu * nv, 4);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const int n0 = i + j * (nu + 1);
      m.quads.row(i + j * nu) << n0, n0 + 1, n0 + 1 + (nu + 1), n0 + (nu + 1);
    }
  }
  return m;
}

}  // namespace rtb::bodies

// Rigid plate mass properties by exact integration over the triangulated mesh (see the header).
#include "bodies/rigid_plate_mass.h"

#include <Eigen/Geometry>

#include "core/error.h"

namespace rtb::bodies {

Eigen::Matrix3d RigidMassProperties::inertia_about(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d r = centre - p;
  return inertia + mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}

RigidMassProperties rigid_plate_mass(const SurfaceMesh& mesh, double areal_mass, double thickness) {
  double area = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // int p p^T dA about the origin
  Eigen::Matrix3d slab = Eigen::Matrix3d::Zero();    // int (1 - n n^T) dA
  for (Eigen::Index c = 0; c < mesh.quads.rows(); ++c) {
    const auto q = mesh.quads.row(c);
    const std::array<std::array<int, 3>, 2> tris{{{q(0), q(1), q(2)}, {q(0), q(2), q(3)}}};
    for (const auto& t : tris) {
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      const Eigen::Vector3d a = mesh.nodes.row(t[0]), b = mesh.nodes.row(t[1]), d = mesh.nodes.row(t[2]);
      const Eigen::Vector3d cr = (b - a).cross(d - a);
      const double A = 0.5 * cr.norm();
      if (!(A > 0)) continue;
      const Eigen::Vector3d n = cr.normalized(), s = a + b + d;
      area += A;
      first += A * s / 3.0;
      second += A / 12.0 * (a * a.transpose() + b * b.transpose() + d * d.transpose() + s * s.transpose());
      slab += A * (Eigen::Matrix3d::Identity() - n * n.transpose());
    }
  }
  if (!(area > 0) || !(areal_mass > 0)) {
    throw ModelError("plate mesh " + mesh.name + ": zero area or areal mass, cannot form rigid mass properties");
  }
  RigidMassProperties m;
  m.area = area;
  m.mass = areal_mass * area;
  m.centre = first / area;
  const Eigen::Matrix3d J = areal_mass * second - m.mass * m.centre * m.centre.transpose();  // about the centre
  m.inertia = J.trace() * Eigen::Matrix3d::Identity() - J + areal_mass * thickness * thickness / 12.0 * slab;
  return m;
}

RigidMassProperties combine(const RigidMassProperties& a, const RigidMassProperties& b) {
  RigidMassProperties m;
  m.mass = a.mass + b.mass;
  m.area = a.area + b.area;
  m.centre = (a.mass * a.centre + b.mass * b.centre) / m.mass;
  m.inertia = a.inertia_about(m.centre) + b.inertia_about(m.centre);
  return m;
}

}  // namespace rtb::bodies

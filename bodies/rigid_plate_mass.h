// Mass properties of a rigid plate from its mesh and its section: the surface integrals of mass, first and
// second moments over the triangulated mesh (each quad split into two triangles; exact for the piecewise-flat
// surface: int p p^T dA = A/12 (sum v_i v_i^T + s s^T), s = sum v_i), plus the slab's own thickness term
// m t^2/12 (1 - n n^T). Plain Eigen.
#pragma once
#include <Eigen/Core>

#include "core/surface_mesh.h"

namespace rtb::bodies {

struct RigidMassProperties {
  double mass = 0;                                      // [kg]
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();     // centre of mass [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    // about the centre of mass, mesh axes [kg m^2]
  double area = 0;                                      // [m^2]
  // Inertia about a point: the parallel-axis theorem.
  Eigen::Matrix3d inertia_about(const Eigen::Vector3d& point) const;
};

// areal_mass [kg/m^2], thickness [m]; throws ModelError for a degenerate mesh.
RigidMassProperties rigid_plate_mass(const SurfaceMesh& mesh, double areal_mass, double thickness);

// Sum of two bodies' mass properties.
RigidMassProperties combine(const RigidMassProperties& a, const RigidMassProperties& b);

}  // namespace rtb::bodies

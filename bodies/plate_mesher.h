// Structured quadrilateral meshes of plate outlines: a transfinite (Coons) map of the unit square onto the
// four edges of the outline (straight, or arcs of the aperture circle about the z axis), the nodes lifted
// onto the reflector surface z(x, y).
#pragma once
#include <Eigen/Core>

#include "core/structure_spec.h"
#include "core/surface_mesh.h"

namespace rtb::bodies {

// Point of the outline's map at parametric (u, v) in [0, 1]^2: u along edge 0, v along edge 3 (reversed).
Eigen::Vector2d plate_map(const PlateSpec& plate, double u, double v);

// Mesh with (divisions_u + 1) x (divisions_v + 1) nodes, node index i + j (divisions_u + 1) at (u_i, v_j).
SurfaceMesh mesh_plate(const PlateSpec& plate, const SurfaceSpec& surface);

// Unit normal of the surface at (x, y), pointing to +z (towards the focus).
Eigen::Vector3d surface_normal(const SurfaceSpec& surface, double x, double y);

}  // namespace rtb::bodies

// Tributary area of each node of a surface mesh: the share of the surface that a nodal value stands for when a
// nodal field is averaged over the area. A cell's area is the magnitude of its vector area,
// |(p2 - p0) x (p3 - p1)| / 2 (exact for a planar quadrilateral and for a triangle, whose p3 = p2; the mesh's
// quads lie on the design surface, so this is the area of the surface through their corners); a quadrilateral
// gives a quarter of its area to each of its four nodes, a triangle a third to each of its three. Then
// sum_i A_i = the mesh's area, and an area-weighted mean of w is sum A_i w_i / sum A_i.
#pragma once
#include <Eigen/Core>

#include "core/surface_mesh.h"

namespace rtb::verify {

// One area per mesh node [m^2] (0 for a node in no cell). Throws ConfigError naming the mesh and the cell for
// an index out of range, and naming the mesh when its cells have no area at all.
Eigen::VectorXd tributary_areas(const SurfaceMesh& mesh);

// sqrt(sum A_i w_i^2 / sum A_i) [unit of w]. Throws InternalError for sizes that differ, ConfigError for no area.
double area_weighted_rms(const Eigen::VectorXd& w, const Eigen::VectorXd& area);

}  // namespace rtb::verify

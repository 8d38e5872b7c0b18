// Surface error of a deformed reflector: the displacement normal to the design surface at each node,
// w_n = u . n(x, y) (n from plate_mesher.h surface_normal, towards the focus), as antenna engineers define it:
// area-weighted, RMS = sqrt(sum A_i w_i^2 / sum A_i) with the nodes' tributary areas A_i
// (verify/surface/tributary_area.h), about zero, about each plate's best-fit rigid body (6 DOF about the plate's area
// centroid) and, for the whole antenna, about its best-fit rigid body (about the paraboloid's vertex, the
// antenna frame's origin) and its best-fit paraboloid (rigid body plus a change dF of the focal length: the
// figure Ruze's law takes) -- verify/surface/surface_motion_fit.h. A flat description has no focal length: its
// paraboloid fit is the rigid body alone (`paraboloid` false).
// Kept for earlier users: the node means (no area weights) about zero and about the least-squares plane
// w_n ~ c0 + c1 x + c2 y (piston and tilt only).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "bodies/structure_model.h"
#include "verify/surface/surface_motion_fit.h"

namespace rtb::verify {

struct PlateSurfaceError {
  Eigen::VectorXd normal;           // w_n per mesh node [m]
  Eigen::VectorXd area;             // tributary area per mesh node [m^2]
  double rms = 0;                   // node mean about zero, sqrt(mean w_n^2) [m]
  double rms_best_fit_plane = 0;    // node mean about the best-fit plane [m]
  Eigen::Vector3d plane = Eigen::Vector3d::Zero();  // c0 [m], c1, c2 [-] of the best-fit plane
  double max_abs = 0;               // max |w_n| [m]
  int max_node = 0;                 // mesh node of max |w_n|
  double rms_area = 0;              // area-weighted about zero [m]
  double rms_best_fit_rigid = 0;    // area-weighted about the plate's best-fit rigid body [m]
  SurfaceMotion rigid;              // that rigid body, about `centroid`
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // area centroid of the plate's nodes [m]
  int rigid_rank = 0;               // rigid motions the normals see (5 on a paraboloid: not its spin; 3 flat)
  double rigid_condition = 0;       // of the scaled fit
};

struct AntennaSurfaceError {
  double rms = 0;                   // area-weighted about zero, every plate [m]
  double rms_best_fit_rigid = 0;    // about the antenna's best-fit rigid body [m]
  double rms_best_fit_paraboloid = 0;  // about its best-fit paraboloid (= rigid when flat) [m]
  bool paraboloid = false;          // the surface has a focal length and dF was fitted
  SurfaceMotion rigid;              // the rigid-body fit, about the origin (the paraboloid's vertex)
  SurfaceMotion best_paraboloid;    // the paraboloid fit: rigid body about the origin and dF
  int rigid_rank = 0, paraboloid_rank = 0;
  double rigid_condition = 0, paraboloid_condition = 0;
};

// `displacement`: per model node (StaticResult::displacement). Throw ModelError for a plate index out of
// range or a model without plates, InternalError for a displacement that does not match the model.
PlateSurfaceError plate_surface_error(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement, int plate);
AntennaSurfaceError antenna_surface_error(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement);

// Normal displacement of one model node of a plate [m].
double normal_displacement(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement, int node);

// Reference positions, design-surface normals and tributary areas (within their plate's mesh) of plate nodes
// of the model (model node indices). Throws InternalError for a node that is not a plate node.
SurfacePoints surface_points(const bodies::StructureModel& model, const std::vector<int>& nodes);

// Area centroid of the points [m].
Eigen::Vector3d area_centroid(const SurfacePoints& points);

}  // namespace rtb::verify

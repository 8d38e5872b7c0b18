// Normal displacement and the surface-error figures of a plate and of the whole antenna (see surface_error.h).
#include "verify/surface/surface_error.h"

#include <Eigen/QR>
#include <cmath>
#include <string>

#include "bodies/plate_mesher.h"
#include "core/error.h"
#include "verify/surface/tributary_area.h"

namespace rtb::verify {

namespace {

void check_displacement(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement, const char* who) {
  if (displacement.rows() != Eigen::Index(model.nodes.size())) {
    throw InternalError(std::string(who) + ": displacement has " + std::to_string(displacement.rows()) +
                     " rows for " + std::to_string(model.nodes.size()) + " nodes");
  }
}

Eigen::VectorXd normals_of(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement,
                           const std::vector<int>& nodes) {
  Eigen::VectorXd w(Eigen::Index(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i) w[Eigen::Index(i)] = normal_displacement(model, displacement, nodes[i]);
  return w;
}

std::vector<int> every_plate_node(const bodies::StructureModel& model) {
  std::vector<int> all;
  for (const auto& ids : model.plate_nodes) all.insert(all.end(), ids.begin(), ids.end());
  return all;
}

}  // namespace

double normal_displacement(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement, int node) {
  const Eigen::Vector3d& x = model.nodes[node].position;
  return displacement.row(node).dot(bodies::surface_normal(model.spec.surface, x.x(), x.y()).transpose());
}

SurfacePoints surface_points(const bodies::StructureModel& model, const std::vector<int>& nodes) {
  std::vector<Eigen::VectorXd> plate_area(model.plate_meshes.size());
  std::vector<int> mesh_index(model.nodes.size(), -1);
  for (std::size_t p = 0; p < model.plate_nodes.size(); ++p) {
    for (std::size_t i = 0; i < model.plate_nodes[p].size(); ++i) mesh_index[std::size_t(model.plate_nodes[p][i])] = int(i);
  }
  SurfacePoints s;
  const Eigen::Index n = Eigen::Index(nodes.size());
  s.position.resize(n, 3);
  s.normal.resize(n, 3);
  s.area.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int id = nodes[std::size_t(i)];
    if (id < 0 || id >= int(model.nodes.size()) || model.nodes[std::size_t(id)].kind != bodies::ModelNode::Kind::Plate ||
        mesh_index[std::size_t(id)] < 0)
      throw InternalError("surface points: model node " + std::to_string(id) + " is not a plate node");
    const auto& node = model.nodes[std::size_t(id)];
    const std::size_t plate = std::size_t(node.owner);
    if (plate_area[plate].size() == 0) plate_area[plate] = tributary_areas(model.plate_meshes[plate]);
    s.position.row(i) = node.position.transpose();
    s.normal.row(i) = bodies::surface_normal(model.spec.surface, node.position.x(), node.position.y()).transpose();
    s.area[i] = plate_area[plate][mesh_index[std::size_t(id)]];
  }
  return s;
}

Eigen::Vector3d area_centroid(const SurfacePoints& points) {
  return (points.position.transpose() * points.area) / points.area.sum();
}

PlateSurfaceError plate_surface_error(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement, int plate) {
  if (plate < 0 || plate >= int(model.plate_nodes.size())) {
    throw ModelError("plate_surface_error: no plate " + std::to_string(plate));
  }
  check_displacement(model, displacement, "plate_surface_error");
  const auto& ids = model.plate_nodes[std::size_t(plate)];
  const Eigen::Index n = Eigen::Index(ids.size());
  PlateSurfaceError e;
  e.normal = normals_of(model, displacement, ids);
  Eigen::MatrixXd A(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& x = model.nodes[std::size_t(ids[std::size_t(i)])].position;
    A.row(i) << 1.0, x.x(), x.y();
  }
  e.rms = std::sqrt(e.normal.squaredNorm() / double(n));
  e.max_abs = e.normal.cwiseAbs().maxCoeff(&e.max_node);
  e.plane = A.colPivHouseholderQr().solve(e.normal);
  e.rms_best_fit_plane = std::sqrt((e.normal - A * e.plane).squaredNorm() / double(n));

  auto points = surface_points(model, ids);
  e.area = points.area;
  e.rms_area = area_weighted_rms(e.normal, e.area);
  e.centroid = area_centroid(points);
  const SurfaceMotionFit fit(std::move(points), e.centroid, std::nullopt);
  const auto r = fit.fit(e.normal);
  e.rms_best_fit_rigid = r.rms;
  e.rigid = r.motion;
  e.rigid_rank = fit.rank();
  e.rigid_condition = fit.condition();
  return e;
}

AntennaSurfaceError antenna_surface_error(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement) {
  check_displacement(model, displacement, "antenna_surface_error");
  const auto ids = every_plate_node(model);
  if (ids.empty()) throw ModelError("antenna_surface_error: the model has no plates");
  const Eigen::VectorXd w = normals_of(model, displacement, ids);
  const auto points = surface_points(model, ids);
  AntennaSurfaceError e;
  e.rms = area_weighted_rms(w, points.area);
  const SurfaceMotionFit rigid(points, Eigen::Vector3d::Zero(), std::nullopt);
  const auto r = rigid.fit(w);
  e.rms_best_fit_rigid = r.rms;
  e.rigid = r.motion;
  e.rigid_rank = rigid.rank();
  e.rigid_condition = rigid.condition();
  e.paraboloid = model.spec.surface.focal_length.has_value();
  if (!e.paraboloid) {
    e.rms_best_fit_paraboloid = r.rms;
    e.best_paraboloid = r.motion;
    e.paraboloid_rank = e.rigid_rank;
    e.paraboloid_condition = e.rigid_condition;
    return e;
  }
  const SurfaceMotionFit para(points, Eigen::Vector3d::Zero(), model.spec.surface.focal_length);
  const auto q = para.fit(w);
  e.rms_best_fit_paraboloid = q.rms;
  e.best_paraboloid = q.motion;
  e.paraboloid_rank = para.rank();
  e.paraboloid_condition = para.condition();
  return e;
}

}  // namespace rtb::verify

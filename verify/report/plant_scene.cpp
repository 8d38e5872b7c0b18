// Truth-plant scenes for the renderer (see plant_scene.h).
#include "verify/report/plant_scene.h"

#include "bodies/plate_mesher.h"

namespace rtb::verify {

Eigen::VectorXd plate_normal_displacement(const bodies::StructureModel& model, int k, const Eigen::MatrixX3d& d) {
  const auto& ids = model.plate_nodes[k];
  Eigen::VectorXd w(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Eigen::Vector3d& X = model.nodes[ids[i]].position;
    w[int(i)] = d.row(ids[i]).dot(bodies::surface_normal(model.spec.surface, X.x(), X.y()).transpose());
  }
  return w;
}

render::Scene plant_scene(const bodies::StructureModel& model, const Eigen::MatrixX3d& d, const std::vector<int>& plates) {
  render::Scene scene;
  const bool deformed = d.rows() == int(model.nodes.size());
  std::vector<int> which = plates;
  if (which.empty()) {
    for (int k = 0; k < int(model.plate_meshes.size()); ++k) which.push_back(k);
  }
  for (int k : which) {
    render::SurfaceLayer layer;
    layer.mesh = model.plate_meshes[k];
    if (deformed) {
      layer.field.name = "Normal displacement";
      layer.field.unit = "m";
      layer.field.values = plate_normal_displacement(model, k, d);
      layer.displacement.resize(layer.mesh.nodes.rows(), 3);
      for (int i = 0; i < layer.mesh.nodes.rows(); ++i) layer.displacement.row(i) = d.row(model.plate_nodes[k][i]);
    }
    scene.surfaces.push_back(std::move(layer));
  }
  if (plates.empty()) {
    render::LineLayer truss;
    truss.lines.name = "truss";
    truss.lines.points.resize(2 * model.beams.size(), 3);
    truss.lines.segments.resize(model.beams.size(), 2);
    if (deformed) truss.displacement.resize(2 * model.beams.size(), 3);
    for (std::size_t e = 0; e < model.beams.size(); ++e) {
      for (int a = 0; a < 2; ++a) {
        const int n = model.beams[e].nodes[a];
        truss.lines.points.row(2 * e + a) = model.nodes[n].position.transpose();
        if (deformed) truss.displacement.row(2 * e + a) = d.row(n);
      }
      truss.lines.segments.row(e) << int(2 * e), int(2 * e + 1);
    }
    if (model.beams.size()) scene.lines.push_back(std::move(truss));
  }
  render::LineLayer act;
  act.lines.name = "actuators";
  act.style = render::LineStyle::Lines;
  act.colour = {200, 40, 40};
  act.width_px = 3.0;
  std::vector<int> chosen;
  for (std::size_t a = 0; a < model.actuators.size(); ++a) {
    if (plates.empty() || std::find(plates.begin(), plates.end(), model.actuators[a].plate) != plates.end()) {
      chosen.push_back(int(a));
    }
  }
  act.lines.points.resize(2 * chosen.size(), 3);
  act.lines.segments.resize(chosen.size(), 2);
  if (deformed) act.displacement.resize(2 * chosen.size(), 3);
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const auto& a = model.actuators[chosen[i]];
    const int n[2] = {a.truss_node, a.plate_node};
    for (int j = 0; j < 2; ++j) {
      act.lines.points.row(2 * i + j) = model.nodes[n[j]].position.transpose();
      if (deformed) act.displacement.row(2 * i + j) = d.row(n[j]);
    }
    act.lines.segments.row(i) << int(2 * i), int(2 * i + 1);
  }
  if (!chosen.empty()) scene.lines.push_back(std::move(act));
  return scene;
}

}  // namespace rtb::verify

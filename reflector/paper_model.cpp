// The paper's modal approximate model, Eq. 1-14 (see paper_model.h).
#include "reflector/paper_model.h"

#include "core/number_format.h"

#include <algorithm>

#include "core/error.h"
#include "reflector/area_quadrature.h"
#include "reflector/mode_selection.h"
#include "reflector/transfer_matrix.h"

namespace rtb::reflector {

namespace {

void check_points(const Eigen::MatrixX2d& p, const std::string& what) {
  if (p.rows() == 0) throw ConfigError("paper model: no " + what + " points; give at least one (x, y)");
  if (!p.allFinite()) throw ConfigError("paper model: an " + what + " point coordinate is not finite");
}

// The fitted polynomials are meaningful only on the plate: reject points outside the nodes' bounding box
// (tolerance 1e-6 of its size, so points on edge nodes pass).
void check_inside(const Eigen::MatrixX2d& p, const BoundingBox& b, const std::string& what, const std::string& plate) {
  const double tol = 1e-6 * std::max(b.x_max - b.x_min, b.y_max - b.y_min);
  for (Eigen::Index r = 0; r < p.rows(); ++r)
    if (p(r, 0) < b.x_min - tol || p(r, 0) > b.x_max + tol || p(r, 1) < b.y_min - tol || p(r, 1) > b.y_max + tol)
      throw ConfigError("paper model of plate " + plate + ": " + what + " point " + std::to_string(r + 1) + " (x = " +
                        format_number(p(r, 0), 6) + " m, y = " + format_number(p(r, 1), 6) +
                        " m) lies outside the plate's nodes (x " + format_number(b.x_min, 6) + ".." + format_number(b.x_max, 6) +
                        ", y " + format_number(b.y_min, 6) + ".." + format_number(b.y_max, 6) + " m); place it on the plate");
}

}  // namespace

PaperModel build_paper_model(const PlateModeSet& modes, const SurfaceMesh& area_mesh, const PlateBending& plate,
                             const Eigen::MatrixX2d& actuators, const Eigen::MatrixX2d& outputs,
                             const PaperModelOptions& options) {
  validate_plate_bending(plate);
  check_points(actuators, "actuator");
  check_points(outputs, "output");
  const int n_paper = options.mode_count > 0 ? options.mode_count : static_cast<int>(actuators.rows());
  const ModeSelection sel = options.modes ? select_listed_modes(modes, *options.modes)
                            : options.selection == ModeSelectionRule::PaperProcedure
                                ? select_paper_procedure_modes(modes, n_paper)
                                : select_paper_modes(modes);
  if (options.quadrature_points < 0) throw ConfigError("paper model: quadrature_points must be >= 0 (0 = exact)");

  PaperModel m;
  m.plate = modes.plate;
  m.mode_numbers = sel.mode_numbers;
  Eigen::MatrixXd shapes(modes.shapes.rows(), static_cast<Eigen::Index>(sel.columns.size()));
  for (size_t k = 0; k < sel.columns.size(); ++k) shapes.col(static_cast<Eigen::Index>(k)) = modes.shapes.col(sel.columns[k]);
  m.surfaces = fit_surfaces(modes.nodes.leftCols<2>(), shapes, options.fit);
  for (const auto& s : m.surfaces.surfaces) {
    m.fit_degrees.push_back(s.degree);
    m.fit_rms_rel.push_back(s.rms_rel_error);
  }
  m.quadrature_points =
      options.quadrature_points > 0 ? options.quadrature_points : exact_points_for_degree(m.surfaces.max_degree());
  const AreaQuadrature area = mesh_area_quadrature(area_mesh, m.quadrature_points);
  m.area = area.weights.sum();
  m.K = hamilton_stiffness(m.surfaces, area, plate);
  check_inside(actuators, m.surfaces.box, "actuator", modes.plate);
  check_inside(outputs, m.surfaces.box, "output", modes.plate);
  m.B = m.surfaces.values(actuators).transpose();
  m.C = m.surfaces.values(outputs);
  m.Z = transfer_matrix(m.K, m.B, m.C, "paper model of plate " + modes.plate, m.mode_numbers);
  m.condition_number = condition_number(m.Z);
  return m;
}

Eigen::MatrixXd paper_transfer_matrix_leading(const PaperModel& model, int n) {
  if (n < 1 || n > model.K.rows())
    throw ConfigError("paper model of plate " + model.plate + ": " + std::to_string(n) + " leading modes requested, it has " +
                      std::to_string(model.K.rows()));
  const std::vector<int> used(model.mode_numbers.begin(), model.mode_numbers.begin() + n);
  return transfer_matrix(model.K.topLeftCorner(n, n), model.B.topRows(n), model.C.leftCols(n),
                         "paper model of plate " + model.plate, used);
}

}  // namespace rtb::reflector

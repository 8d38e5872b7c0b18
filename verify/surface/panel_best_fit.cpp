// Best-fit rigid body of an adjustment set's panel (see panel_best_fit.h).
#include "verify/surface/panel_best_fit.h"

#include <string>

#include "core/error.h"
#include "verify/surface/surface_error.h"

namespace rtb::verify {

namespace {

SurfaceMotionFit panel_fit(const bodies::StructureModel& model, const AdjustmentSet& set) {
  auto points = surface_points(model, set.panel_nodes);
  const Eigen::Vector3d centroid = area_centroid(points);
  return SurfaceMotionFit(std::move(points), centroid, std::nullopt);
}

}  // namespace

PanelBestFit::PanelBestFit(const bodies::StructureModel& model, const AdjustmentSet& set) : fit_(panel_fit(model, set)) {
  const auto sensors = surface_points(model, set.sensor_nodes);
  at_sensors_ = fit_.fitted_at(sensors.position, sensors.normal);
}

double PanelBestFit::rms_about_best_fit(const Eigen::VectorXd& panel) const { return fit_.fit(panel).rms; }

Eigen::VectorXd PanelBestFit::at_sensors(const Eigen::VectorXd& panel) const {
  if (panel.size() != at_sensors_.cols())
    throw InternalError("panel best fit: " + std::to_string(panel.size()) + " panel displacements for a panel of " +
                     std::to_string(at_sensors_.cols()) + " nodes");
  return at_sensors_ * panel;
}

}  // namespace rtb::verify

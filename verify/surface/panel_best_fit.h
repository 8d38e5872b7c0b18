// The best-fit rigid body of an adjustment set's panel: one rigid body (6 DOF, about the panel's
// area centroid) fitted, area-weighted, to the normal displacements of every surface node of the set's plates
// (verify/surface/surface_motion_fit.h): the plate's own for a plate's set, the whole antenna's for "all" -- the motion
// a re-pointing of what the set covers removes at no cost. With it
//   rms_about_best_fit(panel) = sqrt(sum A_i (w_i - g_i . p*)^2 / sum A_i),  p* = P w (the fit's linear map),
// and at_sensors(panel) = F w, F = G_s P: the fitted rigid body's normal component at the sensor nodes (the
// reference of the adjustment target "best-fit", verify/adjustment/adjustment_loop.h).
#pragma once
#include <Eigen/Core>
#include <optional>

#include "verify/adjustment/adjustment_plant.h"
#include "verify/surface/surface_motion_fit.h"

namespace rtb::verify {

class PanelBestFit {
 public:
  // Throws InternalError when a panel or sensor node is not a plate node of the model.
  PanelBestFit(const bodies::StructureModel& model, const AdjustmentSet& set);

  // Area-weighted RMS of the panel's normal displacements (one per panel node, in set order) about their
  // best-fit rigid body [m].
  double rms_about_best_fit(const Eigen::VectorXd& panel) const;
  // The normal displacement of the panel's best-fit rigid body at the sensor nodes, F w [m]. Throws
  // InternalError for a panel of the wrong size.
  Eigen::VectorXd at_sensors(const Eigen::VectorXd& panel) const;

 private:
  SurfaceMotionFit fit_;
  Eigen::MatrixXd at_sensors_;  // F: sensors x panel nodes
};

}  // namespace rtb::verify

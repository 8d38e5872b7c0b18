// The calibration table: every figure the source paper prints about the lower-left plate beside RTB's on the
// description's antenna, with the ratio. Table 1 (the nodal influence matrix Z in um/N: Frobenius norm, largest
// eigenvalue of its symmetric part, diagonal range, correlation with the printed matrix), the vernal-equinox
// thermal deformation (RMS at the eight nodes 37.5 um, over the panel 52.7 um, largest node > 90 um) and the
// closed-loop adjustment (84.3 % at the nodes, 54 % over the panel, in 5-8 adjustments; paper Section 4). The
// paper does not say which moment of the equinox day it took: RTB gives noon (its reference hour) and the eclipse.
// RTB's Z: 100 N along the surface normal at each actuator node, one truth-plant solve each (the paper's
// "force applied into the corresponding nodes"); the adjustment: LQR on the measured Z with the description's
// stacks (verify/adjustment/adjustment_campaign.h).
#pragma once
#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bodies/static_solver.h"
#include "verify/adjustment/adjustment_campaign.h"

namespace rtb::verify {

struct CalibrationRow {
  std::string figure;
  std::string unit;
  double paper = 0;
  double rtb = 0;
  std::string note;             // e.g. "paper: more than 90"
  double ratio() const { return rtb / paper; }
};

struct PaperCalibration {
  std::string plate;            // "lower_left"
  std::vector<std::string> actuators;  // RTB's actuators in the paper's node order 1..8
  Eigen::MatrixXd z_nodal;      // RTB's nodal Z in that order [m/N]
  std::vector<CalibrationRow> rows;
  int adjustments = 0;          // adjustments run from the noon case
  bool clipped = false;         // any of them clipped to the stacks' range
  const CalibrationRow& row(const std::string& figure) const;  // throws ModelError if absent
};

// Pearson correlation of the entries of two equal-sized matrices.
double matrix_correlation(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// The table on `plate` (which must have eight actuators, in the paper's order as named). Throws ConfigError
// when the plate is missing or has another number of actuators.
// `shared`: measurements shared with other adjustment campaigns on this plant (verify/adjustment/adjustment_campaign.h).
// What the caller may have computed already on the same plant (the main job's context), used instead of computing
// it again (null: computed here): the equinox load case at RTB's reference hour (equinox_load_case(model)) and the
// solver's equilibrium under it, and the plate's nodal Z (PlateModels::measured_nodal of `plate`: the same probe
// and solves as the calibration's own).
struct CalibrationKnown {
  const bodies::ModelLoadCase* noon = nullptr;
  const bodies::StaticResult* noon_equilibrium = nullptr;
  const Eigen::MatrixXd* z_nodal = nullptr;
};
PaperCalibration paper_calibration(bodies::TruthPlant& plant, bodies::StaticSolver& solver, const std::string& plate = "lower_left",
                                   int max_adjustments = 5, std::shared_ptr<CampaignMeasurements> shared = nullptr,
                                   const CalibrationKnown& known = {});

std::string calibration_markdown(const PaperCalibration& c);
nlohmann::json calibration_json(const PaperCalibration& c);

}  // namespace rtb::verify

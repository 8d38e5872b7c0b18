// Markdown tables of the model-versus-truth comparison: one per forced case laid out like the paper's Table 2
// (node, force, model and truth displacement in mm) with extra columns for every model and its per-node
// relative error; a summary of the metrics per model; and the convergence of Z with the number of modes.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "reflector/comparison_metrics.h"
#include "reflector/forced_cases.h"
#include "reflector/model_convergence.h"

namespace rtb::reflector {

struct LabelledDisplacements {
  std::string label;  // "paper", "modal", "measured", "truth", ...
  Eigen::MatrixXd Y;  // outputs x cases [m]
};

// Table for case `case_index` of `cases`. The force column shows the force at the actuator of the same
// number as the output node when outputs and actuators coincide in count (as in the paper), else "-".
std::string markdown_case_table(const std::vector<ForcedCase>& cases, Eigen::Index case_index,
                                const std::vector<LabelledDisplacements>& models, const LabelledDisplacements& truth);

struct LabelledMetrics {
  std::string label;
  ComparisonMetrics metrics;
};
std::string markdown_metrics_table(const std::vector<LabelledMetrics>& rows);

// Rows n = 1..max, two columns per series (mode added, relative error); blank where a series has fewer modes.
std::string markdown_convergence_table(const std::vector<LabelledConvergence>& series);

}  // namespace rtb::reflector

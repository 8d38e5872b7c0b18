// The report's plots as PLplot specifications (render/line_plot.h, render/bar_chart.h) built from plain data:
// the paper's Figure 6 (one node's adjustment curve under single-loop PI, multivariable PI and LQR), a Table 2
// style grouped bar chart of per-node displacement of models against the truth plant, and the Z error of the
// approximate models against the number of modes.
#pragma once
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "lqr/linear_simulator.h"
#include "reflector/model_convergence.h"
#include "render/bar_chart.h"
#include "render/line_plot.h"

namespace rtb::verify {

// Figure 6: y(k) of output `node` (0-based) of every trajectory against the adjustment step, in the unit of
// the trajectories' y (`unit`, e.g. "µm"). ConfigError for no trajectories or a node out of range.
render::LinePlotSpec figure6_plot(const std::vector<lqr::Trajectory>& runs, int node, const std::string& unit);

// Table 2 style: `displacement` is nodes x series [m] (for instance column 0 the truth plant, the others the
// models, one forced case), shown in micrometres (millimetres when a value reaches 1 mm), one group of bars per
// node. ConfigError when the label counts do not match the matrix or a value is not finite.
render::BarChartSpec model_truth_bar_chart(const std::string& title, const std::vector<std::string>& nodes,
                                           const std::vector<std::string>& series, const Eigen::MatrixXd& displacement);

// The columns of `displacement` whose largest |value| is within `factor` of column `reference`'s (the
// reference included), to draw models near the truth on a scale where the truth is visible.
std::vector<int> columns_near(const Eigen::MatrixXd& displacement, int reference, double factor);

// Relative Frobenius error of Z against the number of modes used, one series per model, logarithmic y.
// Points with a zero error (exact) cannot be drawn on a log axis and are left out; ConfigError when a series
// has no drawable point.
render::LinePlotSpec convergence_plot(
    const std::string& title, const std::vector<std::pair<std::string, std::vector<reflector::ConvergencePoint>>>& series);

}  // namespace rtb::verify

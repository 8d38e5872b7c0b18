// The report's plots from plain data (see report_plots.h).
#include "verify/report/report_plots.h"

#include <cmath>

#include "core/error.h"

namespace rtb::verify {

render::LinePlotSpec figure6_plot(const std::vector<lqr::Trajectory>& runs, int node, const std::string& unit) {
  if (runs.empty()) throw ConfigError("figure6_plot: no controller trajectories to plot");
  render::LinePlotSpec p;
  p.title = "Adjustment of node " + std::to_string(node + 1) + ": PI against LQR (paper Figure 6)";
  p.x_label = "Adjustment step";
  p.y_label = "Node " + std::to_string(node + 1) + " displacement [" + unit + "]";
  for (const auto& r : runs) {
    if (node < 0 || node >= r.y.cols()) {
      throw ConfigError("figure6_plot: node " + std::to_string(node + 1) + " is outside the " +
                        std::to_string(r.y.cols()) + " outputs of " + r.controller);
    }
    render::PlotSeries s;
    s.name = r.controller == "single_loop_pi"     ? "single-loop PI (detuned)"
             : r.controller == "multivariable_pi" ? "multivariable PI"
             : r.controller == "lqr"              ? "LQR"
                                                  : r.controller;
    s.x = Eigen::VectorXd::LinSpaced(r.y.rows(), 0.0, double(r.y.rows() - 1));
    s.y = r.y.col(node);
    s.markers = true;
    p.series.push_back(std::move(s));
  }
  return p;
}

render::BarChartSpec model_truth_bar_chart(const std::string& title, const std::vector<std::string>& nodes,
                                           const std::vector<std::string>& series, const Eigen::MatrixXd& d) {
  if (d.rows() != Eigen::Index(nodes.size()) || d.cols() != Eigen::Index(series.size())) {
    throw ConfigError("model_truth_bar_chart: " + std::to_string(d.rows()) + " x " + std::to_string(d.cols()) +
                      " displacements for " + std::to_string(nodes.size()) + " node and " +
                      std::to_string(series.size()) + " series labels");
  }
  if (!d.allFinite()) throw ConfigError("model_truth_bar_chart: a displacement is not finite");
  render::BarChartSpec b;
  b.title = title;
  b.x_label = "Node";
  // Micrometres, or millimetres once values reach 1000 um (so the axis labels keep at most four digits and
  // PLplot draws no separate exponent).
  const bool mm = d.size() && d.cwiseAbs().maxCoeff() >= 1e-3;
  b.y_label = mm ? "Normal displacement [mm]" : "Normal displacement [µm]";
  b.groups = nodes;
  b.series = series;
  b.values = d * (mm ? 1e3 : 1e6);
  return b;
}

std::vector<int> columns_near(const Eigen::MatrixXd& d, int reference, double factor) {
  if (reference < 0 || reference >= d.cols()) throw ConfigError("columns_near: reference column out of range");
  const double ref = d.col(reference).cwiseAbs().maxCoeff();
  std::vector<int> out;
  for (int c = 0; c < int(d.cols()); ++c) {
    if (c == reference || d.col(c).cwiseAbs().maxCoeff() <= factor * ref) out.push_back(c);
  }
  return out;
}

render::LinePlotSpec convergence_plot(
    const std::string& title, const std::vector<std::pair<std::string, std::vector<reflector::ConvergencePoint>>>& series) {
  render::LinePlotSpec p;
  p.title = title;
  p.x_label = "Number of modes";
  p.y_label = "Relative Frobenius error of Z";
  p.log_y = true;
  for (const auto& [name, points] : series) {
    std::vector<double> x, y;
    for (const auto& c : points) {
      if (c.rel_error > 0 && std::isfinite(c.rel_error)) {
        x.push_back(c.modes_used);
        y.push_back(c.rel_error);
      }
    }
    if (x.empty()) throw ConfigError("convergence_plot: series " + name + " has no positive error to draw");
    render::PlotSeries s;
    s.name = name;
    s.x = Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size()));
    s.y = Eigen::Map<const Eigen::VectorXd>(y.data(), Eigen::Index(y.size()));
    s.markers = true;
    p.series.push_back(std::move(s));
  }
  return p;
}

}  // namespace rtb::verify

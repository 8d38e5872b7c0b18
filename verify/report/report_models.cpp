// Report sections on the approximate models and the controllers: the paper's Table 2 procedure on one plate of
// the truth plant with its bar chart and the Z error against the number of modes, and the paper's Figure 6
// (PI against LQR on Table 1's data). See report_sections.h.
#include <algorithm>

#include "core/atomic_file.h"
#include "lqr/controller_comparison.h"
#include "reflector/comparison_metrics.h"
#include "reflector/comparison_table.h"
#include "reflector/forced_cases.h"
#include "reflector/model_json.h"
#include "render/bar_chart.h"
#include "render/line_plot.h"
#include "verify/paper/paper_data.h"
#include "verify/paper/plate_comparison.h"
#include "core/number_format.h"
#include "core/rms.h"
#include "verify/report/report_plots.h"
#include "verify/report/report_sections.h"

namespace rtb::verify {


namespace {

// The comparison's own "## " headings become subsections of this section.
std::string demote_headings(std::string md) {
  for (std::size_t at = 0; (at = md.find("## ", at)) != std::string::npos; at += 4) {
    if (at == 0 || md[at - 1] == '\n') md.insert(at, "#");
  }
  return md;
}

}  // namespace

void plate_models_section(Report& rep, ReportContext& ctx, const std::string& plate) {
  if (!ctx.spec.find_plate(plate)) {
    rep.md << "## Approximate models\n\nThe description has no plate " << plate << "; section skipped.\n\n";
    return;
  }
  Report::progress("approximate models of " + plate + " (modes, paper model, measured influence matrix)");
  ctx.plate_models = ctx.measurements->plate_models(ctx.plant, ctx.solver, plate, kPlateModelModes);
  const PlateModels& pm = *ctx.plate_models;
  const int S = int(pm.actuators.size());
  Report::progress("Table 2 procedure on " + plate + ": forced cases on the truth plant, both load definitions");
  const PlateComparison cmp = compare_plate(pm, ctx.solver, ctx.model());
  const auto& cases = cmp.cases;
  const auto& models = cmp.stack.models;
  const auto& truth = cmp.stack.truth;
  rep.json["approximate_models"] = plate_comparison_json(cmp);
  rep.md << "## Approximate models of " << plate << " against the truth plant\n\n"
         << "The paper's model (Eq. 1-14, modes";
  for (int m : pm.paper.mode_numbers) rep.md << " " << m;
  rep.md << "), modal flexibility (" << pm.modal.mode_numbers.size() << " modes, force on the reflector), the same "
         << "with the actuator as a force pair (modal_pair), with the static residual (modal_residual, from the truth's "
            "tangent stiffness) and the measured influence matrix, against static solves of the truth plant (the "
            "paper's Table 2 procedure, docs/approximate-model.md); the stack load definition is the plant's actuator, "
            "the nodal one the paper's own check (an external force at the reflector node).\n\n"
         << demote_headings(plate_comparison_markdown(cmp)) << "\n";
  if (!ctx.renderer) return;
  std::vector<std::string> nodes, series = {"truth"};
  for (int i = 0; i < S; ++i) nodes.push_back(std::to_string(i + 1));
  Eigen::MatrixXd d(S, 1 + Eigen::Index(models.size()));
  d.col(0) = truth.Y.col(0);
  for (std::size_t m = 0; m < models.size(); ++m) {
    series.push_back(models[m].label);
    d.col(Eigen::Index(m) + 1) = models[m].Y.col(0);
  }
  const std::string title = plate + ", " + cases[0].name;
  render::write_bar_chart(rep.dir / "table2_models.png",
                          model_truth_bar_chart(title + ": models and truth", nodes, series, d));
  rep.file("table2_models.png", "models against truth, case " + cases[0].name);
  // A model far off the truth flattens the truth's bars: the same chart with only the models within 10 x the
  // truth's largest displacement, when some are not.
  const auto near = columns_near(d, 0, 10.0);
  if (near.size() < series.size() && near.size() > 1) {
    Eigen::MatrixXd dn(d.rows(), Eigen::Index(near.size()));
    std::vector<std::string> sn;
    std::string left_out;
    for (std::size_t i = 0; i < near.size(); ++i) {
      dn.col(Eigen::Index(i)) = d.col(near[i]);
      sn.push_back(series[std::size_t(near[i])]);
    }
    for (std::size_t c = 0; c < series.size(); ++c) {
      if (std::find(near.begin(), near.end(), int(c)) == near.end()) left_out += (left_out.empty() ? "" : ", ") + series[c];
    }
    render::write_bar_chart(rep.dir / "table2_models_near_truth.png",
                            model_truth_bar_chart(title + ": models near the truth", nodes, sn, dn));
    rep.md << "Models within 10 x the truth's largest displacement (left out: " << left_out << "):\n\n";
    rep.file("table2_models_near_truth.png", "models near the truth, case " + cases[0].name + " (left out: " + left_out + ")");
    rep.json["approximate_models"]["bar_chart_left_out"] = left_out;
  }
  std::vector<std::pair<std::string, std::vector<reflector::ConvergencePoint>>> conv;
  for (const auto& c : cmp.stack.convergence) conv.push_back({c.label + " (stack)", c.points});
  for (const auto& c : cmp.nodal.convergence) conv.push_back({c.label + " (nodal)", c.points});
  render::write_line_plot(rep.dir / "z_convergence.png", convergence_plot(plate + ": Z error against the number of modes", conv));
  rep.file("z_convergence.png", "Z error against the number of modes");
}

void controllers_section(Report& rep, ReportContext& ctx) {
  Report::progress("controllers on the paper's Table 1 data (Figure 6)");
  const auto& p = paper_controller_data();
  const int steps = 30;
  const auto runs = lqr::compare_pi_and_lqr(p.Z, p.Q, p.R, p.y0, steps, lqr::PiTuning{},
                                            lqr::ActuatorLimits::unlimited(p.Z.cols()));
  lqr::write_trajectories_csv(rep.dir / "figure6_trajectories.csv", runs);
  rep.md << "## Controllers on the paper's data (Figure 6)\n\nSingle-loop PI (detuned for the coupling, gain "
            "margin 2), multivariable PI and LQR (Q, R of Section 4) on the linear adjustment model Y(k+1) = Y(k) + "
            "Z U(k) with Table 1's Z, from the illustrative initial displacement y0 = (";
  for (Eigen::Index i = 0; i < p.y0.size(); ++i) rep.md << (i ? ", " : "") << p.y0(i);
  rep.md << ") um (docs/lqr.md). Node 1:\n\n| step |";
  for (const auto& r : runs) rep.md << " " << r.controller << " [um] |";
  rep.md << "\n|---|";
  for (std::size_t i = 0; i < runs.size(); ++i) rep.md << "---|";
  rep.md << "\n";
  auto& js = rep.json["figure6"];
  js["y0_um"] = std::vector<double>(p.y0.data(), p.y0.data() + p.y0.size());
  for (const auto& r : runs) {
    js["node1_um"][r.controller] = std::vector<double>(r.y.col(0).data(), r.y.col(0).data() + r.y.rows());
  }
  for (int k : {0, 1, 2, 3, 6, 12, 30}) {
    rep.md << "| " << k << " |";
    for (const auto& r : runs) rep.md << " " << format_number(r.y(k, 0)) << " |";
    rep.md << "\n";
  }
  rep.md << "\nEvery step of every controller: `figure6_trajectories.csv`.\n\n";
  rep.file("figure6_trajectories.csv", "Figure 6 trajectories");
  if (!ctx.renderer) return;
  render::write_line_plot(rep.dir / "figure6.png", figure6_plot(runs, 0, "µm"));
  rep.file("figure6.png", "Figure 6: node 1 under PI and LQR");
}

}  // namespace rtb::verify

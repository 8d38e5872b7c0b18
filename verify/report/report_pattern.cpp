// The main job's far-field pattern section (docs/pattern.md): the pattern of the whole antenna from the
// equinox thermal deformation before adjustment and after LQR adjustment of every actuator (with the
// description's stacks, and with the stroke limit lifted), at the sounding frequencies of a geostationary
// microwave sounder (verify/surface/pattern_from_plant.h): peak gain and its loss against the ideal surface, HPBW,
// first sidelobe level, pointing error; the cuts at the highest frequency before and after as PNG.
#include <fmt/format.h>

#include "verify/adjustment/adjustment_campaign.h"
#include "verify/surface/pattern_from_plant.h"
#include "core/number_format.h"
#include "core/rms.h"
#include "verify/report/report_sections.h"

namespace rtb::verify {

void pattern_section(Report& rep, ReportContext& ctx) {
  const bodies::StructureModel& model = ctx.model();
  const auto& states = ctx.pattern_states;
  const bool images = ctx.renderer != nullptr;
  if (states.empty() || !model.spec.surface.focal_length) return;
  // 2 x 2 sub-cells per mesh cell: against 4 x 4 the peak gain differs by 0.001 dB and the loss by 1e-4 dB at
  // 183.31 GHz (docs/pattern.md), at a quarter of the cost.
  const int subdivisions = 2;
  auto& js = rep.json["pattern"];
  js["edge_taper_db"] = kDefaultEdgeTaperDb;
  rep.md << "## Far-field pattern before and after adjustment\n\n"
         << "The whole antenna's pattern from the normal displacement of every plate node (docs/pattern.md: "
            "geometrical-optics aperture field of the paraboloid, cos^q feed with "
         << format_number(kDefaultEdgeTaperDb) << " dB edge illumination, gaps between plates not radiating, no "
            "blockage), against the same aperture with the ideal surface. States: the equinox thermal deformation "
            "(12 h) and after "
         << (ctx.pattern_states.size() > 1 ? "the adjustment of every actuator by LQR on the measured model (lqr "
                                             "all; docs/adjustment.md) with the description's stacks and with the "
                                             "stroke limit lifted"
                                           : "no adjustment")
         << ". Pointing error in millidegrees.\n\n"
         << "| state | f [GHz] | peak gain [dBi] | gain loss [dB] | HPBW E / H [mdeg] | first sidelobe [dB] "
            "(ideal) | pointing error u / v [mdeg] |\n|---|---|---|---|---|---|---|\n";
  std::vector<std::pair<std::string, std::string>> images_written;  // listed after the table
  for (const auto& st : states) {
    Report::progress("far-field pattern: " + st.label);
    auto& jstate = js["states"].emplace_back(nlohmann::json{{"state", st.label}});
    std::optional<PatternAtFrequency> last;
    for (double ghz : kSounderFrequenciesGhz) {
      auto p = pattern_at_frequency_from_normals(model, st.normal, ghz * 1e9, kDefaultEdgeTaperDb, subdivisions);
      jstate["frequencies"].push_back(pattern_json(p));
      const auto& d = p.pattern.deformed;
      rep.md << fmt::format("| {} | {:.6g} | {:.3f} | {:.4f} | {:.2f} / {:.2f} | {:.2f} ({:.2f}) | {:.3g} / {:.3g} |\n",
                            st.label, ghz, d.peak_gain_dbi, p.pattern.gain_loss_db, d.hpbw_u_deg * 1e3,
                            d.hpbw_v_deg * 1e3, d.first_sidelobe_db, p.pattern.ideal.first_sidelobe_db,
                            p.pattern.pointing_error_deg.x() * 1e3, p.pattern.pointing_error_deg.y() * 1e3);
      last = std::move(p);
    }
    if (images && last) {
      const std::string name = "pattern_" + st.key + ".png";
      write_pattern_cuts(rep.dir / name, *last, st.label);
      images_written.emplace_back(name, fmt::format("Pattern cuts at {:.6g} GHz, {}", last->frequency_hz * 1e-9,
                                                    st.label));
    }
  }
  rep.md << "\n";
  for (const auto& [name, caption] : images_written) rep.file(name, caption);
}

std::vector<PatternState> adjustment_pattern_states(const bodies::StructureModel& model,
                                                    const std::vector<const AdjustmentCase*>& cases) {
  std::vector<PatternState> out;
  for (const AdjustmentCase* c : cases) {
    if (!c || c->refused || c->run.steps.empty()) continue;
    const auto set = adjustment_set(model, c->set);
    auto scatter = [&](const Eigen::VectorXd& panel) {
      Eigen::VectorXd w = Eigen::VectorXd::Zero(Eigen::Index(model.nodes.size()));
      for (std::size_t i = 0; i < set.panel_nodes.size(); ++i) w[set.panel_nodes[i]] = panel[Eigen::Index(i)];
      return w;
    };
    if (out.empty()) out.push_back({"thermal", "equinox thermal", scatter(c->run.before().panel)});
    // Short labels: they title the plots. The table's text says the number of adjustments.
    const bool stacks = c == cases.front();
    out.push_back({"adjusted_" + c->set + "_" + c->controller + (stacks ? "_stacks" : "_unlimited"),
                   fmt::format("{} {} {}", c->controller, c->set, stacks ? "stacks" : "unlimited"),
                   scatter(c->run.after().panel)});
  }
  return out;
}

}  // namespace rtb::verify

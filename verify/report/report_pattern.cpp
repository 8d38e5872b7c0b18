// The main job's far-field pattern section (docs/pattern.md): the pattern of the whole antenna at the sounding
// frequencies of a geostationary microwave sounder (verify/surface/pattern_from_plant.h): peak gain and its loss
// against the ideal surface, HPBW, first sidelobe level, pointing error, for
// - the equinox thermal deformation (12 h) and after LQR adjustment of every actuator on the measured model with
//   the description's stacks towards three targets: the paper's (sensors to zero), the uniformly weighted path
//   error (surface) and the illumination-weighted path error (pattern; verify/surface/path_error_weights.h), each
//   adjustment step of the three, and after the adjustment with the stroke limit lifted (the adjustment section's);
// - the deployed state: the wings rotated by their final latch errors (verify/surface/deployed_surface.h);
// images: the cuts of each state and the (u, v) map before and after at the highest frequency, the gain loss
// against the adjustment step.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <optional>
#include <thread>

#include "bodies/deployment.h"
#include "core/number_format.h"
#include "lqr/weighted_correction.h"
#include "render/line_plot.h"
#include "verify/adjustment/adjustment_campaign.h"
#include "verify/report/report_sections.h"
#include "verify/surface/deployed_surface.h"
#include "verify/surface/path_error_weights.h"
#include "verify/surface/pattern_from_plant.h"
#include "verify/thermal/thermal_load.h"

namespace rtb::verify {

namespace {

// 2 x 2 sub-cells per mesh cell: against 4 x 4 the peak gain differs by 0.001 dB and the loss by 1e-4 dB at
// 183.31 GHz (docs/pattern.md), at a quarter of the cost.
constexpr int kSubdivisions = 2;

Eigen::VectorXd scatter_panel(const bodies::StructureModel& model, const AdjustmentSet& set, const Eigen::VectorXd& panel) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(Eigen::Index(model.nodes.size()));
  for (std::size_t i = 0; i < set.panel_nodes.size(); ++i) w[set.panel_nodes[i]] = panel[Eigen::Index(i)];
  return w;
}

// One adjustment of the whole antenna towards a target, with the description's stacks or unlimited stroke.
struct TargetRun {
  AdjustmentTarget target;
  std::string stroke;  // "stacks" or "unlimited"
  AdjustmentCase c;
  int saturated = 0;
  std::string key() const {
    return "adjusted_all_lqr_" + stroke + (target == AdjustmentTarget::Zero ? "" : "_" + adjustment_target_key(target));
  }
  std::string label() const { return "lqr all " + stroke + " " + adjustment_target_key(target); }
};

std::string target_label(AdjustmentTarget t) {
  switch (t) {
    case AdjustmentTarget::Zero: return "sensors to zero (paper)";
    case AdjustmentTarget::Surface: return "path error, uniform weights (surface)";
    case AdjustmentTarget::Pattern: return "path error, illumination-weighted (pattern)";
    case AdjustmentTarget::BestFit: break;
  }
  return "best-fit";
}

// The three targets with the description's stacks or with the stroke limit lifted (the zero target's runs are the
// adjustment section's: shared through the context).
void target_runs(ReportContext& ctx, Stroke stroke, std::vector<TargetRun>& out) {
  const std::string name = stroke == Stroke::Stacks ? "stacks" : "unlimited";
  for (auto t : {AdjustmentTarget::Zero, AdjustmentTarget::Surface, AdjustmentTarget::Pattern}) {
    Report::progress("far-field pattern: LQR on the whole antenna, " + name + ", target " + adjustment_target_key(t));
    TargetRun r{t, name, ctx.adjustment(stroke, "all", ControllerKind::Lqr, ModelKey::Measured, t)};
    if (r.c.refused || r.c.run.steps.empty()) continue;
    for (const auto& s : r.c.run.steps) r.saturated += s.saturated ? 1 : 0;
    out.push_back(std::move(r));
  }
}

// Evaluates fn(i) for i = 0 .. n-1 on the machine's cores (at most two threads: the main job's machine has two),
// each result in its own slot, so the order in which the threads take the tasks changes no number. The first
// task's exception (by index) is rethrown after every thread has finished.
template <class T, class F>
std::vector<T> evaluate_on_cores(std::size_t n, const F& fn) {
  std::vector<std::optional<T>> out(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        out[i] = fn(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const unsigned threads = std::min(2u, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  std::vector<T> values;
  values.reserve(n);
  for (auto& v : out) values.push_back(std::move(*v));
  return values;
}

// One pattern to find: a state's normal displacements at a frequency, with or without the cuts.
struct PatternTask {
  const Eigen::VectorXd* normal;
  std::size_t frequency;  // index into kSounderFrequenciesGhz
  bool cuts;
};

// Every task's pattern, on the cores. The ideal surface's figures per frequency are found once, by the first
// task at that frequency, and handed to the others (the same aperture, so the same figures).
std::vector<PatternAtFrequency> patterns_of(const bodies::StructureModel& model, const std::vector<PatternTask>& tasks) {
  auto one = [&](const PatternTask& t, const rf::PatternFigures* ideal) {
    return pattern_at_frequency_from_normals(model, *t.normal, kSounderFrequenciesGhz[t.frequency] * 1e9,
                                             kDefaultEdgeTaperDb, kSubdivisions, {t.cuts, ideal});
  };
  std::vector<std::size_t> first(kSounderFrequenciesGhz.size(), tasks.size());
  for (std::size_t i = tasks.size(); i-- > 0;) first[tasks[i].frequency] = i;
  std::vector<std::size_t> leaders;
  for (std::size_t f : first)
    if (f < tasks.size()) leaders.push_back(f);
  auto lead = evaluate_on_cores<PatternAtFrequency>(leaders.size(), [&](std::size_t i) {
    return one(tasks[leaders[i]], nullptr);
  });
  std::vector<const rf::PatternFigures*> ideal(kSounderFrequenciesGhz.size(), nullptr);
  for (std::size_t i = 0; i < leaders.size(); ++i) ideal[tasks[leaders[i]].frequency] = &lead[i].pattern.ideal;
  // The leaders' slots stay empty while the others read their ideal patterns; they are moved in afterwards.
  auto rest = evaluate_on_cores<PatternAtFrequency>(tasks.size(), [&](std::size_t i) -> PatternAtFrequency {
    if (std::find(leaders.begin(), leaders.end(), i) != leaders.end()) return {};
    return one(tasks[i], ideal[tasks[i].frequency]);
  });
  for (std::size_t i = 0; i < leaders.size(); ++i) rest[leaders[i]] = std::move(lead[i]);
  return rest;
}

std::string figures_row(const std::string& label, double ghz, const PatternAtFrequency& p) {
  const auto& d = p.pattern.deformed;
  return fmt::format("| {} | {:.6g} | {:.3f} | {:.4f} | {:.2f} / {:.2f} | {} ({}) | {:.3g} / {:.3g} |\n", label, ghz,
                     d.peak_gain_dbi, p.pattern.gain_loss_db, d.hpbw_u_deg * 1e3, d.hpbw_v_deg * 1e3,
                     d.sidelobe_found ? fmt::format("{:.2f}", d.first_sidelobe_db) : std::string("none"),
                     p.pattern.ideal.sidelobe_found ? fmt::format("{:.2f}", p.pattern.ideal.first_sidelobe_db) : "none",
                     p.pattern.pointing_error_deg.x() * 1e3, p.pattern.pointing_error_deg.y() * 1e3);
}

void gain_loss_plot(Report& rep, const std::vector<TargetRun>& runs, const std::vector<std::vector<double>>& loss,
                    double ghz) {
  render::LinePlotSpec plot;
  plot.title = fmt::format("Gain loss at {:.6g} GHz, LQR on every actuator", ghz);
  plot.x_label = "Adjustment step";
  plot.y_label = "Gain loss against the ideal surface [dB]";
  bool positive = true;
  for (const auto& l : loss)
    for (double x : l) positive = positive && x > 0;
  plot.log_y = positive;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Eigen::Index n = Eigen::Index(loss[i].size());
    plot.series.push_back({runs[i].stroke + ", target " + adjustment_target_key(runs[i].target),
                           Eigen::VectorXd::LinSpaced(n, 0.0, double(n - 1)), Eigen::Map<const Eigen::VectorXd>(loss[i].data(), n),
                           true});
  }
  render::write_line_plot(rep.dir / "pattern_gain_loss_steps.png", plot);
  rep.file("pattern_gain_loss_steps.png",
           fmt::format("Gain loss at {:.6g} GHz against the adjustment step, the three targets with the stacks and "
                       "with unlimited stroke", ghz));
}

}  // namespace

void pattern_section(Report& rep, ReportContext& ctx) {
  const bodies::StructureModel& model = ctx.model();
  if (!model.spec.surface.focal_length || model.spec.plates.empty()) return;
  const bool images = ctx.renderer != nullptr;
  const double image_ghz = kSounderFrequenciesGhz.back();
  auto& js = rep.json["pattern"];
  js["edge_taper_db"] = kDefaultEdgeTaperDb;
  // The states: thermal, the adjustment towards each target with the stacks, the adjustment section's with the
  // stroke limit lifted, the deployed state.
  std::vector<TargetRun> runs;
  if (!model.actuators.empty()) {
    // The loops with the stroke limit lifted on their own thread, beside those with the stacks.
    std::vector<ReportContext::AdjustmentKey> keys;
    for (auto t : {AdjustmentTarget::Zero, AdjustmentTarget::Surface, AdjustmentTarget::Pattern})
      keys.push_back({"all", ControllerKind::Lqr, ModelKey::Measured, t});
    ctx.run_beside(Stroke::Unlimited, keys);
    target_runs(ctx, Stroke::Stacks, runs);
    target_runs(ctx, Stroke::Unlimited, runs);
  }
  std::vector<PatternState> states;
  std::optional<AdjustmentSet> all;
  if (!runs.empty()) {
    all = adjustment_set(model, "all");
    states.push_back({"thermal", "equinox thermal", scatter_panel(model, *all, runs.front().c.run.before().panel)});
    for (const auto& r : runs) states.push_back({r.key(), r.label(), scatter_panel(model, *all, r.c.run.after().panel)});
  } else if (!ctx.pattern_states.empty()) {
    states.push_back(ctx.pattern_states.front());
  }
  if (model.spec.deployment) {
    Report::progress("far-field pattern: the deployed state (latch errors)");
    states.push_back({"deployed", "deployed (latch errors)", deployed_normal_displacements(model, ctx.deployment().misalignment)});
  }
  if (states.empty()) return;

  rep.md << "## Far-field pattern before and after adjustment\n\n"
         << "The whole antenna's pattern from the normal displacement of every plate node (docs/pattern.md: "
            "geometrical-optics aperture field of the paraboloid, cos^q feed with "
         << format_number(kDefaultEdgeTaperDb) << " dB edge illumination, gaps between plates not radiating, no "
            "blockage), against the same aperture with the ideal surface. States: the equinox thermal deformation "
            "(12 h); after LQR adjustment of every actuator on the measured model (docs/adjustment.md), with the "
            "description's stacks and with the stroke limit lifted, towards the paper's target (zero: sensors to zero), "
            "the path error with uniform weights (surface) and the path error weighted by the feed's illumination "
            "(pattern, the gain loss to second order); the deployed state (each wing rotated by its final latch error, "
            "offset plus half the play). Pointing error in millidegrees.\n\n"
         << "| state | f [GHz] | peak gain [dBi] | gain loss [dB] | HPBW E / H [mdeg] | first sidelobe [dB] "
            "(ideal) | pointing error u / v [mdeg] |\n|---|---|---|---|---|---|---|\n";
  // Every pattern the section reports, found first on the cores: each state at every frequency (with the cuts
  // at the image frequency), then every intermediate adjustment step at the image frequency.
  const std::size_t n_freq = kSounderFrequenciesGhz.size(), image_f = n_freq - 1;
  std::vector<Eigen::VectorXd> step_normals;
  for (const auto& r : runs)
    for (const auto& s : r.c.run.steps)
      if (s.k != 0 && s.k != r.c.run.steps.back().k) step_normals.push_back(scatter_panel(model, *all, s.panel));
  std::vector<PatternTask> tasks;
  for (const auto& st : states)
    for (std::size_t f = 0; f < n_freq; ++f) tasks.push_back({&st.normal, f, images && f == image_f});
  for (const auto& n : step_normals) tasks.push_back({&n, image_f, false});
  Report::progress(fmt::format("far-field pattern: {} patterns of {} states and {} adjustment steps", tasks.size(),
                               states.size(), step_normals.size()));
  auto patterns = patterns_of(model, tasks);
  std::size_t next_pattern = 0;

  std::vector<std::pair<std::string, std::string>> images_written;  // listed after the tables
  std::map<std::string, std::vector<PatternAtFrequency>> found;     // per state key, per frequency
  for (const auto& st : states) {
    auto& jstate = js["states"].emplace_back(nlohmann::json{{"state", st.label}});
    std::optional<PatternAtFrequency> last;
    for (double ghz : kSounderFrequenciesGhz) {
      auto p = std::move(patterns[next_pattern++]);
      jstate["frequencies"].push_back(pattern_json(p));
      rep.md << figures_row(st.label, ghz, p);
      found[st.key].push_back(p);
      if (ghz == image_ghz) last = std::move(p);
    }
    if (images && last) {
      const std::string name = "pattern_" + st.key + ".png";
      write_pattern_cuts(rep.dir / name, *last, st.label);
      images_written.emplace_back(name, fmt::format("Pattern cuts at {:.6g} GHz, {}", image_ghz, st.label));
    }
  }
  rep.md << "\n";
  if (runs.empty()) {
    for (const auto& [name, caption] : images_written) rep.file(name, caption);
    return;
  }

  // The three targets: what each minimises, and every step's figures.
  const auto feed = path_error_metric(model, all->panel_nodes, kDefaultEdgeTaperDb, Illumination::Feed);
  const auto uniform = path_error_metric(model, all->panel_nodes, kDefaultEdgeTaperDb, Illumination::Uniform);
  rep.md << "### Adjustment aimed at the pattern\n\n"
         << "The target of the loop (docs/adjustment.md, docs/pattern.md): the paper's drives the actuators' nodes "
            "to zero; the other two drive them to where they are when the actuators minimise the variance of the "
            "path-length error 2 dn cos(psi/2) over the panel, weighted by the aperture area alone (surface) or by the "
            "feed's aperture field amplitude times the area (pattern). The second-order loss of boresight gain is "
            "10 log10(e) k^2 times the illumination-weighted variance (Marechal's approximation, Ruze's "
            "illumination-weighted effective error). Path RMS = the square root of each variance, before -> after "
            "adjustment; the figures of every step at " << format_number(image_ghz) << " GHz (and at every frequency "
            "before and after) in report.json (`pattern.targets[].steps`). With the description's stacks every step "
            "saturates: neither set point is reached, and the clipped loops are compared; with the stroke limit "
            "lifted the loops reach their set points, where the pattern target's boresight loss is the smallest by "
            "construction (tests/verify/pattern_target_test.cpp).\n\n"
         << "| stroke | target | adjustments (saturated) | illumination-weighted path RMS [um] | uniform path RMS [um] |"
         << " second-order boresight loss at " << format_number(image_ghz) << " GHz [dB] |\n|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    const auto& before = r.c.run.before().panel;
    const auto& after = r.c.run.after().panel;
    const double jf0 = lqr::weighted_variance(feed, before), jf1 = lqr::weighted_variance(feed, after);
    rep.md << fmt::format("| {} | {} | {} ({}) | {:.3g} -> {:.3g} | {:.3g} -> {:.3g} | {:.4f} -> {:.4f} |\n",
                          r.stroke, target_label(r.target), r.c.run.adjustments(), r.saturated, std::sqrt(jf0) * 1e6,
                          std::sqrt(jf1) * 1e6, std::sqrt(lqr::weighted_variance(uniform, before)) * 1e6,
                          std::sqrt(lqr::weighted_variance(uniform, after)) * 1e6,
                          path_variance_gain_loss_db(jf0, image_ghz * 1e9), path_variance_gain_loss_db(jf1, image_ghz * 1e9));
  }
  rep.md << "\n| stroke | target | f [GHz] | gain loss before -> after [dB] | first sidelobe before -> after [dB] | "
            "pointing error u / v before -> after [mdeg] |\n|---|---|---|---|---|---|\n";
  std::vector<std::vector<double>> image_loss(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    auto& jt = js["targets"].emplace_back(nlohmann::json{{"target", adjustment_target_key(r.target)},
                                                         {"stroke", r.stroke},
                                                         {"adjustments", r.c.run.adjustments()},
                                                         {"saturated_steps", r.saturated}});
    std::vector<std::vector<PatternAtFrequency>> per_step;
    for (const auto& s : r.c.run.steps) {
      auto& jstep = jt["steps"].emplace_back(nlohmann::json{
          {"k", s.k}, {"path_rms_illuminated_m", std::sqrt(lqr::weighted_variance(feed, s.panel))},
          {"path_rms_uniform_m", std::sqrt(lqr::weighted_variance(uniform, s.panel))}});
      // Every frequency before and after (the tables), the highest one (the most sensitive) at every step.
      per_step.emplace_back();
      const bool ends = s.k == 0 || s.k == r.c.run.steps.back().k;
      // The first and last steps are the thermal state and the run's own, found above.
      const std::string known = s.k == 0 ? "thermal" : r.key();
      for (std::size_t f = 0; f < kSounderFrequenciesGhz.size(); ++f) {
        const double ghz = kSounderFrequenciesGhz[f];
        if (!ends && ghz != image_ghz) continue;
        per_step.back().push_back(ends ? found.at(known)[f] : std::move(patterns[next_pattern++]));
        jstep["frequencies"].push_back(pattern_json(per_step.back().back()));
        if (ghz == image_ghz) image_loss[i].push_back(per_step.back().back().pattern.gain_loss_db);
      }
    }
    for (std::size_t f = 0; f < kSounderFrequenciesGhz.size(); ++f) {
      const auto &b = per_step.front()[f].pattern, &a = per_step.back()[f].pattern;
      auto sl = [](const rf::PatternFigures& x) {
        return x.sidelobe_found ? fmt::format("{:.2f}", x.first_sidelobe_db) : std::string("none");
      };
      rep.md << fmt::format("| {} | {} | {:.6g} | {:.4f} -> {:.4f} | {} -> {} | {:.3g} / {:.3g} -> {:.3g} / {:.3g} |\n",
                            r.stroke, adjustment_target_key(r.target), kSounderFrequenciesGhz[f], b.gain_loss_db, a.gain_loss_db,
                            sl(b.deformed), sl(a.deformed), b.pointing_error_deg.x() * 1e3, b.pointing_error_deg.y() * 1e3,
                            a.pointing_error_deg.x() * 1e3, a.pointing_error_deg.y() * 1e3);
    }
  }
  rep.md << "\n";
  if (!images) return;
  for (const auto& [name, caption] : images_written) rep.file(name, caption);
  gain_loss_plot(rep, runs, image_loss, image_ghz);
  // The (u, v) maps before and after the adjustment aimed at the pattern.
  for (const auto& st : states) {
    if (st.key != "thermal" && st.key.find("_pattern") == std::string::npos) continue;
    Report::progress("far-field pattern: (u, v) map, " + st.label);
    const std::string name = "pattern_map_" + st.key + ".png";
    write_pattern_map(rep.dir / name,
                      pattern_map_from_normals(model, st.normal, image_ghz * 1e9, kDefaultEdgeTaperDb, kSubdivisions,
                                               &found.at(st.key)[image_f].pattern),
                      st.label);
    rep.file(name, fmt::format("Pattern over (u, v) at {:.6g} GHz, {}", image_ghz, st.label));
  }
}

std::vector<PatternState> adjustment_pattern_states(const bodies::StructureModel& model,
                                                    const std::vector<const AdjustmentCase*>& cases) {
  std::vector<PatternState> out;
  for (const AdjustmentCase* c : cases) {
    if (!c || c->refused || c->run.steps.empty()) continue;
    const auto set = adjustment_set(model, c->set);
    if (out.empty()) out.push_back({"thermal", "equinox thermal", scatter_panel(model, set, c->run.before().panel)});
    // Short labels: they title the plots. The table's text says the number of adjustments.
    const bool stacks = c == cases.front();
    out.push_back({"adjusted_" + c->set + "_" + c->controller + (stacks ? "_stacks" : "_unlimited"),
                   fmt::format("{} {} {}", c->controller, c->set, stacks ? "stacks" : "unlimited"),
                   scatter_panel(model, set, c->run.after().panel)});
  }
  return out;
}

}  // namespace rtb::verify

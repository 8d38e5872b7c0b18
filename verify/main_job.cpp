// The main job (see main_job.h): each campaign appends its section to the report.
#include "verify/main_job.h"

#include "verify/report_adjustment.h"

#include <chrono>
#include <cmath>
#include <iomanip>

#include "bodies/deployment.h"
#include "bodies/modal_analysis.h"
#include "bodies/mode_classifier.h"
#include "bodies/static_solver.h"
#include "core/mode_set_io.h"
#include "core/atomic_file.h"
#include "render/line_plot.h"
#include "render/snapshot_renderer.h"
#include "render/vtk_file.h"
#include "verify/plant_scene.h"
#include "verify/report.h"
#include "verify/surface_error.h"
#include "verify/thermal_load.h"
#include "verify/validation_suite.h"

namespace rtb {

namespace {

double rms(const Eigen::VectorXd& v) { return v.size() ? std::sqrt(v.squaredNorm() / double(v.size())) : 0.0; }

std::string fmt(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

void validation_section(Report& rep) {
  Report::progress("validation summary (textbook plates and beams)");
  const auto cases = run_validation_suite();
  rep.md << "## Truth-plant validation\n\nTextbook cases at the default validation resolution (16 x 16 plate "
            "elements, 10 beam elements); the same cases are asserted in `tests/bodies/`.\n\n"
         << "| case | reference | computed [um] | exact [um] | error | bound | DOF |\n|---|---|---|---|---|---|---|\n";
  auto& js = rep.json["validation"] = nlohmann::json::array();
  for (const auto& c : cases) {
    rep.md << "| " << c.name << " | " << c.reference << " | " << fmt(c.computed * 1e6, 6) << " | "
           << fmt(c.exact * 1e6, 6) << " | " << fmt(100 * c.rel_error, 3) << " % | " << fmt(100 * c.tolerance, 3)
           << " % | " << c.dof << " |\n";
    js.push_back({{"name", c.name}, {"reference", c.reference}, {"computed_m", c.computed}, {"exact_m", c.exact},
                  {"rel_error", c.rel_error}, {"tolerance", c.tolerance}, {"passed", c.passed()}, {"dof", c.dof}});
  }
  rep.md << "\n";
}

void static_section(Report& rep, const StructureModel& model, TruthPlant& plant, StaticSolver& solver,
                    render::SnapshotRenderer* renderer) {
  rep.md << "## Statics of the description's load cases\n\n" << plant.dof() << " degrees of freedom; stiffness "
         << "assembly and factorisation " << fmt(solver.assemble_seconds() + solver.factor_seconds()) << " s.\n\n"
         << "| load case | Newton iterations | residual | ";
  for (const auto& p : model.spec.plates) rep.md << p.name << " RMS / max normal [um] | ";
  rep.md << "solve [s] |\n|---|---|---|";
  for (std::size_t k = 0; k < model.spec.plates.size(); ++k) rep.md << "---|";
  rep.md << "---|\n";
  auto& js = rep.json["statics"] = nlohmann::json::array();
  std::vector<std::string> images;
  for (const auto& lc : model.spec.load_cases) {
    Report::progress("static load case " + lc.name);
    const auto load = build_load_case(model, lc);
    const auto r = solver.solve(load);
    nlohmann::json c = {{"name", lc.name}, {"iterations", r.iterations}, {"residual_rel", r.residual_rel},
                        {"at_floor", r.at_floor}, {"solve_s", r.seconds}};
    rep.md << "| " << lc.name << " | " << r.iterations << " | " << fmt(r.residual_rel, 2) << " | ";
    for (std::size_t k = 0; k < model.spec.plates.size(); ++k) {
      const Eigen::VectorXd w = plate_normal_displacement(model, int(k), r.displacement);
      c["plates"][model.spec.plates[k].name] = {{"rms_normal_m", rms(w)}, {"max_abs_normal_m", w.cwiseAbs().maxCoeff()}};
      rep.md << fmt(rms(w) * 1e6) << " / " << fmt(w.cwiseAbs().maxCoeff() * 1e6) << " | ";
    }
    rep.md << fmt(r.seconds) << " |\n";
    for (const auto& cl : r.clamps) {
      c["voltage_clamps"].push_back({{"actuator", cl.actuator}, {"commanded_V", cl.commanded}, {"applied_V", cl.applied}});
    }
    js.push_back(c);
    if (renderer) {
      auto scene = plant_scene(model, r.displacement);
      render::SnapshotOptions o;
      o.deformation_scale = render::auto_deformation_scale(scene);
      o.range = render::RangeMode::symmetric;
      o.title = "Static load case " + lc.name;
      o.field_label = "Normal displacement";
      const std::string file = "static_" + lc.name + ".png";
      renderer->render_to_png(scene, o, rep.dir / file);
      images.push_back(file);
      render::write_vtu(rep.dir / ("static_" + lc.name + ".vtu"), render::surface_grid(scene.surfaces));
    }
  }
  rep.md << "\n";
  for (const auto& f : images) rep.md << "![" << f << "](" << f << ")\n\n";
}

void modes_section(Report& rep, const StructureModel& model, TruthPlant& plant, render::SnapshotRenderer* renderer) {
  Report::progress("modal analysis (lowest 12 modes)");
  ModalOptions opt;
  opt.count = 12;
  const auto modes = analyse_modes(plant, opt);
  rep.md << "## Natural modes of the truth plant\n\nLowest " << modes.frequencies_hz.size()
         << " modes (Spectra shift-invert on Simbody's mass matrix and the tangent stiffness; "
         << modes.rigid_body_modes << " rigid-body modes). Classes per plate as in `docs/modes.md`.\n\n| mode | f [Hz] |";
  for (const auto& p : model.spec.plates) rep.md << " " << p.name << " |";
  rep.md << "\n|---|---|";
  for (std::size_t k = 0; k < model.spec.plates.size(); ++k) rep.md << "---|";
  rep.md << "\n";
  std::vector<std::vector<PlateModeMeasures>> classes;
  for (int k = 0; k < int(model.spec.plates.size()); ++k) classes.push_back(classify_plate_modes(model, k, modes));
  auto& js = rep.json["modes"] = nlohmann::json::array();
  for (int i = 0; i < modes.frequencies_hz.size(); ++i) {
    nlohmann::json m = {{"index", i + 1}, {"frequency_hz", modes.frequencies_hz[i]}};
    rep.md << "| " << i + 1 << " | " << fmt(modes.frequencies_hz[i], 5) << " |";
    for (std::size_t k = 0; k < model.spec.plates.size(); ++k) {
      const auto name = mode_class_name(classes[k][i].cls);
      m["class"][model.spec.plates[k].name] = name;
      rep.md << " " << name << (classes[k][i].repeats ? " of " + std::to_string(classes[k][i].repeats) : "") << " |";
    }
    rep.md << "\n";
    js.push_back(m);
  }
  rep.md << "\n";
  if (renderer && modes.translations.size()) {
    // The shape scaled to a 1 mm peak translation, so that the colour bar reads in micrometres.
    const Eigen::MatrixX3d& t = modes.translations[0];
    const double peak = t.rowwise().norm().maxCoeff();
    auto scene = plant_scene(model, peak > 0 ? Eigen::MatrixX3d(t * (1e-3 / peak)) : t);
    render::SnapshotOptions o;
    o.deformation_scale = render::auto_deformation_scale(scene);
    o.range = render::RangeMode::symmetric;
    o.title = "Mode 1, " + fmt(modes.frequencies_hz[0], 4) + " Hz";
    o.field_label = "Normal displacement, 1 mm peak";
    renderer->render_to_png(scene, o, rep.dir / "mode_1.png");
    rep.md << "![mode 1](mode_1.png)\n\n";
  }
}

void thermal_section(Report& rep, const StructureModel& model, StaticSolver& solver,
                     render::SnapshotRenderer* renderer) {
  Report::progress("thermal deformation at the vernal equinox");
  const auto load = equinox_load_case(model);
  const auto r = solver.solve(load);
  rep.md << "## Thermal deformation at the vernal equinox\n\nPeriodic transient orbit temperatures (docs/thermal.md) "
         << "at " << fmt(kEquinoxHour) << " h local time, solved on the truth plant in " << r.iterations
         << " Newton iterations (residual " << fmt(r.residual_rel, 2) << ").\n\n"
         << "| plate | RMS normal [um] | RMS after best-fit plane [um] | max abs [um] |\n|---|---|---|---|\n";
  auto& js = rep.json["thermal_equinox"];
  js["hour"] = kEquinoxHour;
  for (int k = 0; k < int(model.spec.plates.size()); ++k) {
    const auto e = plate_surface_error(model, r.displacement, k);
    rep.md << "| " << model.spec.plates[k].name << " | " << fmt(e.rms * 1e6) << " | " << fmt(e.rms_best_fit * 1e6)
           << " | " << fmt(e.max_abs * 1e6) << " |\n";
    js["plates"][model.spec.plates[k].name] = {{"rms_m", e.rms}, {"rms_best_fit_m", e.rms_best_fit}, {"max_abs_m", e.max_abs}};
  }
  rep.md << "\n";
  if (renderer) {
    auto scene = plant_scene(model, r.displacement);
    render::SnapshotOptions o;
    o.deformation_scale = render::auto_deformation_scale(scene);
    o.range = render::RangeMode::symmetric;
    o.title = "Thermal deformation, vernal equinox";
    o.field_label = "Normal displacement";
    renderer->render_to_png(scene, o, rep.dir / "thermal_equinox.png");
    rep.md << "![thermal deformation](thermal_equinox.png)\n\n";
  }
}

void deployment_section(Report& rep, const StructureSpec& spec, bool images) {
  Report::progress("deployment and locking sequence");
  const DeploymentModel model(spec);
  const auto r = model.run();
  rep.md << "## Deployment and locking\n\nRigid plates on pin hinges with preloaded torsion springs, dampers, hard "
            "stops and latches; free-floating bus (docs/deployment.md). " << fmt(r.simulated) << " s simulated in "
         << fmt(r.wall) << " s (" << fmt(r.simulated / r.wall) << " x real time); energy balance error "
         << fmt(r.energy_error_rel, 2) << ", angular momentum error " << fmt(r.momentum_error_rel, 2)
         << ", bus attitude change " << fmt(r.bus_attitude_change, 4) << " rad.\n\n"
         << "| hinge | release [s] | lock [s] | final angle [rad] | target [rad] | peak torque [N m] | latch impulse [N m s] |\n"
            "|---|---|---|---|---|---|---|\n";
  auto& js = rep.json["deployment"];
  js = {{"bus_attitude_change_rad", r.bus_attitude_change}, {"energy_error_rel", r.energy_error_rel},
        {"momentum_error_rel", r.momentum_error_rel}, {"simulated_s", r.simulated}, {"wall_s", r.wall}};
  render::LinePlotSpec plot;
  plot.title = "Deployment: hinge angles";
  plot.x_label = "Time [s]";
  plot.y_label = "Hinge angle [rad]";
  const Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(r.time.data(), Eigen::Index(r.time.size()));
  for (const auto& h : r.hinges) {
    rep.md << "| " << h.name << " | " << fmt(h.release_time) << " | " << fmt(h.lock_time, 5) << " | "
           << fmt(h.final_angle, 7) << " | " << fmt(h.target_angle, 7) << " | " << fmt(h.peak_torque) << " | "
           << fmt(h.latch_impulse) << " |\n";
    js["hinges"].push_back({{"name", h.name}, {"lock_time_s", h.lock_time}, {"final_angle_rad", h.final_angle},
                            {"target_angle_rad", h.target_angle}, {"peak_torque_nm", h.peak_torque}});
    plot.series.push_back({h.name, t, Eigen::Map<const Eigen::VectorXd>(h.angle.data(), Eigen::Index(h.angle.size()))});
  }
  rep.md << "\n";
  if (images && !r.time.empty()) {
    render::write_line_plot(rep.dir / "deployment_angles.png", plot);
    rep.md << "![hinge angles](deployment_angles.png)\n\n";
  }
}

}  // namespace

void run_main_job(const StructureSpec& spec, const std::filesystem::path& out_dir, const MainJobOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ensure_output_dir(out_dir);
  Report rep;
  rep.dir = out_dir;
  rep.md << "# RTB report: " << spec.name << "\n\n" << spec.description << "\n\n";
  rep.json["structure"] = spec.name;

  std::unique_ptr<render::SnapshotRenderer> renderer;
  if (options.images) renderer = std::make_unique<render::SnapshotRenderer>();

  Report::progress("building the truth plant");
  auto model = build_structure_model(spec);
  const StructureModel& m = model;
  TruthPlant plant(model);
  rep.json["dof"] = plant.dof();
  rep.md << "## Structure\n\n" << spec.plates.size() << " plates, " << m.shells.size() << " shell elements, "
         << m.beams.size() << " beam elements, " << m.actuators.size() << " piezo actuators, " << plant.dof()
         << " degrees of freedom.\n\n";
  if (renderer) {
    render::SnapshotOptions o;
    o.title = spec.name;
    o.colour_bar = false;
    renderer->render_to_png(plant_scene(m, Eigen::MatrixX3d()), o, out_dir / "structure.png");
    rep.md << "![structure](structure.png)\n\n";
  }
  if (options.validation) validation_section(rep);
  Report::progress("factorising the tangent stiffness");
  StaticSolver solver(plant);
  if (!spec.load_cases.empty()) static_section(rep, m, plant, solver, renderer.get());
  if (!spec.plates.empty()) {
    modes_section(rep, m, plant, renderer.get());
    thermal_section(rep, m, solver, renderer.get());
    adjustment_section(rep, spec, plant, solver, renderer.get());
  }
  if (spec.deployment) deployment_section(rep, spec, options.images);

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.json["wall_s"] = wall;
  rep.md << "---\nWritten by `rtb run` in " << fmt(wall) << " s.\n";
  write_file_atomic(out_dir / "report.json", rep.json.dump(1) + "\n");
  write_file_atomic(out_dir / "report.md", rep.md.str());
  Report::progress("wrote " + (out_dir / "report.md").string());
}

}  // namespace rtb

// Report section on the deployment and latching sequence: the hinge table, the hinge-angle plot, and the
// deployment frames (contact sheet, animated GIF, ParaView series; verify/report/deployment_frames.h).
#include "bodies/deployment.h"
#include "render/line_plot.h"
#include "verify/report/deployment_frames.h"
#include "verify/report/deployment_summary.h"
#include "core/number_format.h"
#include "core/rms.h"
#include "verify/report/report_sections.h"

namespace rtb::verify {


namespace {

// Latch shock and settling per hinge, the settled shape per plate, the closest approach, and the reduction's error.
void latch_shock_table(Report& rep, const bodies::DeploymentModel& model, const bodies::DeploymentResult& r) {
  auto& js = rep.json["deployment"];
  const auto summary = deployment_json(r);
  js["latch_shock"] = summary["hinges"];
  js["plates"] = summary["plates"];
  js["min_clearance_m"] = r.clearance.min_clearance;
  rep.md << "Latch shock and settling (settling: the RMS over the plate's stacks of the vibration amplitude below the threshold; "
            "strain: largest outer-fibre principal strain in the plate's hinge region):\n\n"
            "| hinge | peak latch force [N] | latch energy [J] | settling [s] | peak strain | deployed RMS [um] |\n"
            "|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < r.hinges.size(); ++i) {
    const auto& h = r.hinges[i];
    rep.md << "| " << h.name << " | " << (h.peak_latch_force < 0 ? "impulse" : format_number(h.peak_latch_force, 4))
           << " | " << format_number(h.latch_energy_loss, 4) << " | "
           << (h.settling_time < 0 ? "not settled" : format_number(h.settling_time, 4)) << " | "
           << format_number(h.peak_strain, 3) << " | " << format_number(r.plates[i].deployed_rms * 1e6, 4) << " |\n";
  }
  rep.md << "\nClosest approach of two plates along the trajectory: " << format_number(r.clearance.min_clearance, 4)
         << " m (" << r.clearance.plate_a << " and " << r.clearance.plate_b << ", t = " << format_number(r.clearance.time, 4)
         << " s).\n\n";
  if (!r.flexible) return;
  rep.md << "| wing | modes | first fixed-interface [Hz] | first pinned [Hz] | pinned error (max) | static error |\n"
            "|---|---|---|---|---|---|\n";
  for (int i = 0; i < model.hinge_count(); ++i) {
    const auto* w = model.wing(i);
    rep.md << "| " << w->plate << " | " << w->omega.size() << " | " << format_number(w->omega(0) / (2 * M_PI), 4) << " | "
           << format_number(w->pinned_full_hz(0), 4) << " | " << format_number(w->pinned_max_error, 2) << " | "
           << format_number(w->static_error, 2) << " |\n";
    js["wings"].push_back({{"plate", w->plate}, {"modes", w->omega.size()}, {"pinned_max_error", w->pinned_max_error},
                           {"static_error", w->static_error}, {"first_fixed_interface_hz", w->omega(0) / (2 * M_PI)}});
  }
  rep.md << "\n";
}

}  // namespace

void deployment_section(Report& rep, ReportContext& ctx) {
  const bodies::DeploymentModel& model = ctx.deployment_model();
  const auto& r = ctx.deployment();
  rep.md << "## Deployment and locking\n\n"
         << (r.flexible ? "Flexible wings (each plate with its truss portion and stacks a Craig-Bampton body of the truth "
                          "plant's elements)"
                        : "Rigid plates")
         << " on pin hinges with preloaded torsion springs, dampers, hard "
            "stops and latches; free-floating bus (docs/deployment.md). " << format_number(r.simulated) << " s simulated in "
         << format_number(r.wall) << " s (" << format_number(r.simulated / r.wall) << " x real time); energy balance error "
         << format_number(r.energy_error_rel, 2) << ", angular momentum error " << format_number(r.momentum_error_rel, 2)
         << ", bus attitude change " << format_number(r.bus_attitude_change, 4) << " rad.\n\n"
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
    rep.md << "| " << h.name << " | " << format_number(h.release_time) << " | " << format_number(h.lock_time, 5) << " | "
           << format_number(h.final_angle, 7) << " | " << format_number(h.target_angle, 7) << " | " << format_number(h.peak_torque) << " | "
           << format_number(h.latch_impulse) << " |\n";
    js["hinges"].push_back({{"name", h.name}, {"release_time_s", h.release_time}, {"lock_time_s", h.lock_time},
                            {"final_angle_rad", h.final_angle}, {"target_angle_rad", h.target_angle},
                            {"peak_torque_nm", h.peak_torque}, {"latch_impulse_nms", h.latch_impulse}});
    plot.series.push_back({h.name, t, Eigen::Map<const Eigen::VectorXd>(h.angle.data(), Eigen::Index(h.angle.size()))});
  }
  rep.md << "\n";
  latch_shock_table(rep, model, r);
  if (!ctx.renderer || r.time.empty()) return;
  render::write_line_plot(rep.dir / "deployment_angles.png", plot);
  rep.file("deployment_angles.png", "hinge angles");
  const auto load = latch_load_plot(r);
  if (!load.series.empty()) {
    render::write_line_plot(rep.dir / "deployment_latch_load.png", load);
    rep.file("deployment_latch_load.png", "latch contact force after each lock");
  }
  const double threshold = ctx.spec.deployment->flexible ? ctx.spec.deployment->flexible->settle_threshold : 1e-6;
  const auto decay = vibration_decay_plot(r, threshold);
  if (!decay.series.empty()) {
    render::write_line_plot(rep.dir / "deployment_vibration.png", decay);
    rep.file("deployment_vibration.png", "vibration decay at the stacks after each latch");
  }
  Report::progress("deployment frames (contact sheet, GIF, ParaView series)");
  const auto f = write_deployment_frames(model.deployed_meshes(), r, rep.dir, *ctx.renderer);
  js["sheet_times_s"] = f.sheet_times;
  js["series_times_s"] = f.series_times;
  rep.md << "Frames of the plates (rigid bodies) from release to one second after the last latch; the GIF and the "
            "ParaView series `" << f.pvd << "` (" << f.vtu_files << " `.vtu` files) have "
         << f.series_times.size() << " frames at the same fixed view.\n\n";
  rep.file(f.sheet, "deployment frames");
  rep.file(f.gif, "deployment animation");
  rep.file(f.pvd, "deployment time series (ParaView)");
}

}  // namespace rtb::verify

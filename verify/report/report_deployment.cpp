// Report section on the deployment and latching sequence: the hinge table, the hinge-angle plot, and the
// deployment frames (contact sheet, animated GIF, ParaView series; verify/report/deployment_frames.h).
#include "bodies/deployment.h"
#include "render/line_plot.h"
#include "verify/report/deployment_frames.h"
#include "core/number_format.h"
#include "core/rms.h"
#include "verify/report/report_sections.h"

namespace rtb::verify {


void deployment_section(Report& rep, ReportContext& ctx) {
  Report::progress("deployment and locking sequence");
  const bodies::DeploymentModel model(ctx.spec);
  bodies::DeploymentOptions opt;
  opt.progress = [](double t) {
    if (std::fmod(t, 5.0) < 1.0) Report::progress("deployment t = " + format_number(t) + " s");
  };
  const auto r = model.run(opt);
  rep.md << "## Deployment and locking\n\nRigid plates on pin hinges with preloaded torsion springs, dampers, hard "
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
  if (!ctx.renderer || r.time.empty()) return;
  render::write_line_plot(rep.dir / "deployment_angles.png", plot);
  rep.file("deployment_angles.png", "hinge angles");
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

// Latch shock and settling as JSON and plots (see deployment_summary.h).
#include "verify/report/deployment_summary.h"

#include <cmath>

#include "core/number_format.h"

namespace rtb::verify {
namespace {

// The samples from the lock of hinge h to `span` seconds after it (or to the end).
std::pair<size_t, size_t> after_lock(const bodies::DeploymentResult& r, const bodies::DeployedHinge& h, double span) {
  size_t a = 0, b = 0;
  for (size_t k = 0; k < r.time.size(); ++k) {
    if (r.time[k] < h.lock_time) a = k + 1;
    if (r.time[k] <= h.lock_time + span) b = k + 1;
  }
  return {a, b};
}

}  // namespace

nlohmann::json deployment_hinge_json(const bodies::DeployedHinge& h) {
  return {{"name", h.name},
          {"lock_time_s", h.lock_time},
          {"final_angle_rad", h.final_angle},
          {"target_angle_rad", h.target_angle},
          {"peak_torque_nm", h.peak_torque},
          {"peak_latch_force_n", h.peak_latch_force},
          {"settling_time_s", h.settling_time},
          {"peak_strain", h.peak_strain},
          {"latch_energy_j", h.latch_energy_loss}};
}

nlohmann::json deployment_json(const bodies::DeploymentResult& r) {
  nlohmann::json j;
  j["hinges"] = nlohmann::json::array();
  for (const auto& h : r.hinges) j["hinges"].push_back(deployment_hinge_json(h));
  j["plates"] = nlohmann::json::array();
  for (const auto& p : r.plates) j["plates"].push_back({{"name", p.plate}, {"deployed_rms_m", p.deployed_rms}});
  j["min_clearance_m"] = r.clearance.min_clearance;
  j["min_clearance_time_s"] = r.clearance.time;
  j["min_clearance_plates"] = {r.clearance.plate_a, r.clearance.plate_b};
  j["flexible"] = r.flexible;
  j["bus_attitude_change_rad"] = r.bus_attitude_change;
  j["energy_error_rel"] = r.energy_error_rel;
  j["simulated_s"] = r.simulated;
  j["wall_s"] = r.wall;
  return j;
}

void print_latch_shock(std::ostream& os, const bodies::DeploymentResult& r) {
  os << (r.flexible ? "flexible wings (Craig-Bampton)" : "rigid plates")
     << "\nhinge                 peak latch force [N]  latch energy [J]  settling [s]  peak strain  deployed RMS [um]\n";
  for (size_t i = 0; i < r.hinges.size(); ++i) {
    const auto& h = r.hinges[i];
    const std::string force = h.peak_latch_force < 0 ? "impulse" : format_number(h.peak_latch_force, 4);
    const std::string settle = h.settling_time < 0 ? "not settled" : format_number(h.settling_time, 4);
    os << h.name << std::string(h.name.size() < 22 ? 22 - h.name.size() : 1, ' ') << force << "  "
       << format_number(h.latch_energy_loss, 4) << "  " << settle << "  " << format_number(h.peak_strain, 3) << "  "
       << format_number(i < r.plates.size() ? r.plates[i].deployed_rms * 1e6 : 0.0, 4) << "\n";
  }
  os << "closest approach of two plates " << format_number(r.clearance.min_clearance, 4) << " m (" << r.clearance.plate_a
     << ", " << r.clearance.plate_b << ", t = " << format_number(r.clearance.time, 4) << " s)\n";
}

render::LinePlotSpec latch_load_plot(const bodies::DeploymentResult& r) {
  render::LinePlotSpec plot;
  plot.title = "Latch load after each lock";
  plot.x_label = "Time since the lock [s]";
  plot.y_label = "Latch contact force, peak per output step [N]";
  for (const auto& h : r.hinges) {
    if (!h.compliant_latch || h.lock_time < 0) continue;
    const auto [a, b] = after_lock(r, h, 1.0);
    if (b <= a) continue;
    Eigen::VectorXd t(b - a), f(b - a);
    for (size_t k = a; k < b; ++k) {
      t(k - a) = r.time[k] - h.lock_time;
      f(k - a) = h.latch_torque_peak[k] / h.latch_arm;
    }
    plot.series.push_back({h.name, t, f});
  }
  return plot;
}

render::LinePlotSpec vibration_decay_plot(const bodies::DeploymentResult& r, double threshold_m) {
  render::LinePlotSpec plot;
  plot.title = "Vibration at the stacks after each latch";
  plot.x_label = "Time since the lock [s]";
  plot.y_label = "Vibration amplitude at the stacks, RMS [um]";
  plot.log_y = true;
  double longest = 0;
  for (const auto& h : r.hinges) {
    if (h.lock_time < 0) continue;
    const auto [a, b] = after_lock(r, h, 1e300);
    std::vector<double> t, v;
    for (size_t k = a; k < b; ++k) {
      if (!(h.vibration_rms[k] > 1e-12)) continue;  // a log axis: exact zeros are not drawn
      t.push_back(r.time[k] - h.lock_time);
      v.push_back(h.vibration_rms[k] * 1e6);
    }
    if (t.empty()) continue;
    longest = std::max(longest, t.back());
    plot.series.push_back({h.name, Eigen::Map<Eigen::VectorXd>(t.data(), Eigen::Index(t.size())),
                           Eigen::Map<Eigen::VectorXd>(v.data(), Eigen::Index(v.size()))});
  }
  if (!plot.series.empty()) {
    plot.series.push_back({"settled (" + format_number(threshold_m * 1e6) + " um)",
                           Eigen::Vector2d(0, longest), Eigen::Vector2d::Constant(threshold_m * 1e6)});
  }
  return plot;
}

}  // namespace rtb::verify

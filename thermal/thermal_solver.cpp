// Steady-state and periodic transient temperature fields of the reflector (models in thermal_solver.h).
#include "thermal/thermal_solver.h"

#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "thermal/external_flux.h"
#include "thermal/reflector_network.h"
#include "thermal/season.h"
#include "thermal/tr_bdf2_step.h"

namespace rtb::thermal {
namespace {

ThermalField assemble_field(const ThermalCase& c, const ReflectorNetwork& rn, const Eigen::ArrayXd& t, double hour) {
  if (!t.allFinite()) {
    throw SolverError("thermal solver: a temperature is not finite at hour " + format_number(hour, 6));
  }
  const Irradiance irr = irradiance_at(c, hour);
  ThermalField f;
  f.hour = hour;
  f.in_eclipse = irr.in_eclipse;
  f.sun_direction = irr.sun;
  f.reference_temperature = c.reference_temperature;
  for (std::size_t pi = 0; pi < c.plates.size(); ++pi) {
    const Eigen::Index n = c.plates[pi].nodes.rows();
    PlateTemperatureField p;
    p.name = c.plates[pi].name;
    p.front.resize(n);
    p.back.resize(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      p.front(k) = t(rn.front_node(pi, k));
      p.back(k) = t(rn.back_node(pi, k));
    }
    complete_plate_field(p, c.reference_temperature);
    f.plates.push_back(std::move(p));
  }
  f.truss_temperature.resize(static_cast<Eigen::Index>(c.truss.size()));
  for (std::size_t m = 0; m < c.truss.size(); ++m) {
    f.truss_names.push_back(c.truss[m].name);
    f.truss_temperature(static_cast<Eigen::Index>(m)) = t(rn.member_node(m));
  }
  f.truss_rise = f.truss_temperature.array() - c.reference_temperature;
  return f;
}

// Interval ends of one day [h]: 0, 24, the sample hours and the shadow entry and exit.
std::vector<double> breakpoints(const std::vector<double>& samples, const EclipseWindow& w) {
  std::vector<double> b = {0.0, 24.0};
  b.insert(b.end(), samples.begin(), samples.end());
  if (w.exists) {
    b.push_back(std::fmod(w.entry_hour, 24.0));
    b.push_back(std::fmod(w.exit_hour, 24.0));
  }
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end(), [](double x, double y) { return std::abs(x - y) < 1e-12; }), b.end());
  return b;
}

void check_options(const TransientOptions& o) {
  if (!(std::isfinite(o.max_time_step) && o.max_time_step > 0.0 && o.max_time_step <= 3600.0)) {
    throw ConfigError("thermal transient: max_time_step must be in (0, 3600] s");
  }
  if (!(std::isfinite(o.periodic_tolerance) && o.periodic_tolerance > 0.0)) {
    throw ConfigError("thermal transient: periodic_tolerance must be positive [K]");
  }
  if (o.max_periods < 1) throw ConfigError("thermal transient: max_periods must be at least 1");
}

}  // namespace

EclipseWindow eclipse_of(const ThermalCase& c) {
  return eclipse_window(sun_declination(c.season), c.environment.earth_radius, c.environment.orbit_radius);
}

ThermalField steady_state_field(const ThermalCase& c, double hour) {
  validate(c);
  check_hour(hour);
  const ReflectorNetwork rn(c);
  const Eigen::ArrayXd t = steady_temperatures(rn.network(), rn.loads(irradiance_at(c, hour)));
  return assemble_field(c, rn, t, hour);
}

ThermalDay transient_day(const ThermalCase& c, const std::vector<double>& sample_hours, const TransientOptions& o) {
  validate(c);
  check_options(o);
  for (double h : sample_hours) check_hour(h);
  const ReflectorNetwork rn(c);
  const LumpedNetwork& net = rn.network();

  ThermalDay day;
  day.method = ThermalMethod::Transient;
  day.eclipse = eclipse_of(c);
  const std::vector<double> ends = breakpoints(sample_hours, day.eclipse);

  Eigen::ArrayXd t0 = steady_temperatures(net, rn.loads(irradiance_at(c, 0.0)));
  std::vector<Eigen::ArrayXd> at_sample(sample_hours.size());
  Eigen::ArrayXd absorbed, emitted;
  TrBdf2Workspace work;
  work.resize(net.size());
  bool periodic = false;
  for (day.periods = 1; day.periods <= o.max_periods; ++day.periods) {
    Eigen::ArrayXd t = t0;
    absorbed = Eigen::ArrayXd::Zero(net.size());
    emitted = Eigen::ArrayXd::Zero(net.size());
    auto record = [&](double hour) {
      for (std::size_t s = 0; s < sample_hours.size(); ++s) {
        if (std::abs(sample_hours[s] - hour) < 1e-12) at_sample[s] = t;
      }
    };
    record(0.0);
    for (std::size_t iv = 0; iv + 1 < ends.size(); ++iv) {
      const double a = ends[iv], b = ends[iv + 1];
      const bool dark = day.eclipse.contains(0.5 * (a + b));
      const int n = std::max(1, static_cast<int>(std::ceil((b - a) * 3600.0 / o.max_time_step - 1e-9)));
      const double h = (b - a) * 3600.0 / n;  // [s]
      day.time_step = std::max(day.time_step, h);
      const LoadFunction loads = [&](double time, Eigen::ArrayXd& q) {
        rn.loads(irradiance_at(c, time / 3600.0, dark), q);
      };
      for (int step = 0; step < n; ++step) {
        tr_bdf2_step(net, loads, (a * 3600.0) + step * h, h, t, absorbed, emitted, work);
      }
      if (b < 24.0) record(b);
    }
    const double change = (t - t0).abs().maxCoeff();
    const Eigen::ArrayXd start = t0;
    t0 = t;
    if (change <= o.periodic_tolerance) {
      periodic = true;
      // Budget of this last period: stored = C (T(24 h) - T(0)).
      const Eigen::ArrayXd stored = net.capacity * (t - start);
      for (std::size_t pi = 0; pi < c.plates.size(); ++pi) {
        const Eigen::Index nn = c.plates[pi].nodes.rows();
        Eigen::VectorXd ab(nn), em(nn), st(nn);
        for (Eigen::Index k = 0; k < nn; ++k) {
          const Eigen::Index f = rn.front_node(pi, k), bk = rn.back_node(pi, k);
          ab(k) = absorbed(f) + absorbed(bk);
          em(k) = emitted(f) + emitted(bk);
          st(k) = stored(f) + stored(bk);
        }
        day.energy.plate_absorbed.push_back(ab);
        day.energy.plate_emitted.push_back(em);
        day.energy.plate_stored.push_back(st);
      }
      const Eigen::Index nm = static_cast<Eigen::Index>(c.truss.size());
      day.energy.truss_absorbed.resize(nm);
      day.energy.truss_emitted.resize(nm);
      day.energy.truss_stored.resize(nm);
      for (std::size_t m = 0; m < c.truss.size(); ++m) {
        const Eigen::Index i = rn.member_node(m), mi = static_cast<Eigen::Index>(m);
        day.energy.truss_absorbed(mi) = absorbed(i);
        day.energy.truss_emitted(mi) = emitted(i);
        day.energy.truss_stored(mi) = stored(i);
      }
      break;
    }
  }
  if (!periodic) {
    throw SolverError("thermal transient: not periodic to " + format_number(o.periodic_tolerance, 6) + " K after " +
                      std::to_string(o.max_periods) + " days; raise max_periods or the tolerance");
  }
  for (std::size_t s = 0; s < sample_hours.size(); ++s) {
    day.steps.push_back(assemble_field(c, rn, at_sample[s], sample_hours[s]));
  }
  return day;
}

ThermalDay day_sweep(const ThermalCase& c, int steps_per_day, ThermalMethod method, const TransientOptions& o) {
  if (steps_per_day < 1 || steps_per_day > 24 * 60) {
    throw ConfigError("thermal day sweep: steps_per_day = " + std::to_string(steps_per_day) +
                      " must be in [1, 1440]");
  }
  std::vector<double> hours;
  for (int i = 0; i < steps_per_day; ++i) hours.push_back(24.0 * i / steps_per_day);
  if (method == ThermalMethod::Transient) return transient_day(c, hours, o);
  ThermalDay day;
  day.method = ThermalMethod::SteadyState;
  day.eclipse = eclipse_of(c);
  for (double h : hours) day.steps.push_back(steady_state_field(c, h));
  return day;
}

}  // namespace rtb::thermal

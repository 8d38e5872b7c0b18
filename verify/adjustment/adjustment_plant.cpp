// The truth plant seen by a shape controller (see adjustment_plant.h).
#include "verify/adjustment/adjustment_plant.h"

#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/description_error.h"
#include "core/error.h"
#include "verify/surface/surface_error.h"

namespace rtb::verify {

AdjustmentSet adjustment_set(const bodies::StructureModel& model, const std::string& name) {
  AdjustmentSet s;
  s.label = name;
  if (name == "all") {
    for (int p = 0; p < int(model.spec.plates.size()); ++p) s.plates.push_back(p);
  } else {
    const auto& plates = model.spec.plates;
    int found = -1;
    for (int p = 0; p < int(plates.size()); ++p) {
      if (plates[p].name == name) found = p;
    }
    if (found < 0) {
      std::string names;
      for (const auto& p : plates) names += (names.empty() ? "" : ", ") + p.name;
      throw ConfigError("plate '" + name + "' is not in the description (plates: " + names + ", or all)");
    }
    s.plates.push_back(found);
  }
  for (int p : s.plates) {
    for (int a = 0; a < int(model.actuators.size()); ++a) {
      if (model.actuators[a].plate == p) {
        s.actuators.push_back(a);
        s.sensor_nodes.push_back(model.actuators[a].plate_node);
      }
    }
    s.panel_nodes.insert(s.panel_nodes.end(), model.plate_nodes[p].begin(), model.plate_nodes[p].end());
  }
  if (s.actuators.empty()) throw ConfigError("'" + name + "' has no actuators: there is nothing to adjust");
  return s;
}

StructureSpec with_unlimited_stroke(StructureSpec spec) {
  for (auto& [name, p] : spec.piezos) {
    p.voltage_min = -1e9;
    p.voltage_max = 1e9;
    p.source += " [voltage range lifted to +-1e9 V: unlimited stroke]";
  }
  return spec;
}

MeasuredInfluence slice_influence(const MeasuredInfluence& full, const AdjustmentSet& full_set,
                                  const AdjustmentSet& sub) {
  const auto positions = [](const std::vector<int>& all, const std::vector<int>& part, const char* what) {
    std::map<int, Eigen::Index> at;
    for (std::size_t i = 0; i < all.size(); ++i) at.emplace(all[i], Eigen::Index(i));
    std::vector<Eigen::Index> idx;
    for (int v : part) {
      const auto it = at.find(v);
      if (it == at.end()) throw ModelError(std::string("slice_influence: ") + what + " " + std::to_string(v) + " is not in the measured set");
      idx.push_back(it->second);
    }
    return idx;
  };
  const auto cols = positions(full_set.actuators, sub.actuators, "actuator");
  const auto srows = positions(full_set.sensor_nodes, sub.sensor_nodes, "sensor node");
  const auto prows = positions(full_set.panel_nodes, sub.panel_nodes, "panel node");
  MeasuredInfluence out;
  out.sensors = full.sensors(srows, cols);
  out.panel = full.panel(prows, cols);
  return out;
}

AdjustmentPlant::AdjustmentPlant(bodies::StaticSolver& solver, const bodies::StructureModel& model, AdjustmentSet set,
                                 bodies::ModelLoadCase base, ActuatorLoad actuation)
    : solver_(solver), model_(model), set_(std::move(set)), base_(std::move(base)), actuation_(actuation) {
  if (base_.actuator_voltage.size() != Eigen::Index(model_.actuators.size()))
    throw ModelError("adjustment: the base load '" + base_.name + "' has " +
                     std::to_string(base_.actuator_voltage.size()) + " actuator voltages for " +
                     std::to_string(model_.actuators.size()) + " actuators");
  // What the controller needs of the description's stacks and load: errors name its file.
  in_description([this] {
    for (int a : set_.actuators) {
      const PiezoStack stack(model_.actuators[a].piezo);
      if (base_.actuator_voltage[a] != stack.bias())
        throw ConfigError("adjustment: the base load '" + base_.name + "' already drives actuator " +
                          model_.actuators[a].name + "; the controller needs it at its bias voltage to start from");
      if (!stack.invertible())
        throw ConfigError("actuator " + model_.actuators[a].name + ": K_T n d33 must be positive for Eq. 16");
    }
  });
}

Eigen::VectorXd AdjustmentPlant::per_actuator(const std::function<double(const PiezoStack&, Eigen::Index)>& f) const {
  Eigen::VectorXd v(Eigen::Index(set_.actuators.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = f(PiezoStack(model_.actuators[set_.actuators[std::size_t(i)]].piezo), i);
  return v;
}

Eigen::VectorXd AdjustmentPlant::volts_per_newton() const {
  return per_actuator([](const PiezoStack& s, Eigen::Index) { return 1.0 / s.force_per_volt(); });
}

Eigen::VectorXd AdjustmentPlant::voltages_for(const Eigen::VectorXd& tau) const {
  if (actuation_ == ActuatorLoad::Nodal) return per_actuator([](const PiezoStack& s, Eigen::Index) { return s.bias(); });
  return per_actuator([&](const PiezoStack& s, Eigen::Index i) { return s.voltage_for_blocked_force(tau[i]); });
}

Eigen::VectorXd AdjustmentPlant::forces_for(const Eigen::VectorXd& voltages) const {
  return per_actuator([&](const PiezoStack& s, Eigen::Index i) { return s.blocked_force(voltages[i]); });
}

Eigen::VectorXd AdjustmentPlant::force_bound(bool upper) const {
  const double inf = std::numeric_limits<double>::infinity();
  return per_actuator([&](const PiezoStack& s, Eigen::Index) {
    if (actuation_ == ActuatorLoad::Nodal) return upper ? inf : -inf;
    return upper ? s.max_blocked_force() : s.min_blocked_force();
  });
}

namespace {

void check_no_clamps(const bodies::StaticResult& r) {
  if (!r.clamps.empty()) {
    throw ModelError("adjustment: actuator " + r.clamps[0].actuator + " was commanded " +
                     format_number(r.clamps[0].commanded, 6) + " V, outside its range; the controller's limits "
                     "should have prevented this");
  }
}

}  // namespace

bodies::StaticResult AdjustmentPlant::equilibrium(const Eigen::VectorXd& tau) {
  const auto load = load_for(tau);
  // Stack actuation adds no load, only voltages: with every voltage the base's, the load is the base itself.
  if (base_equilibrium_ && actuation_ == ActuatorLoad::Stack && load.actuator_voltage.size() == base_.actuator_voltage.size() &&
      (load.actuator_voltage.array() == base_.actuator_voltage.array()).all()) {
    check_no_clamps(*base_equilibrium_);
    return *base_equilibrium_;
  }
  auto r = solver_.solve(load);
  check_no_clamps(r);
  return r;
}

PlantMeasurement AdjustmentPlant::solve(const bodies::ModelLoadCase& load) {
  const auto r = solver_.solve(load);
  check_no_clamps(r);
  return measure(r);
}

PlantMeasurement AdjustmentPlant::measure(const bodies::StaticResult& r) const {
  PlantMeasurement m;
  m.newton_iterations = r.iterations;
  m.sensors.resize(Eigen::Index(set_.sensor_nodes.size()));
  for (std::size_t i = 0; i < set_.sensor_nodes.size(); ++i)
    m.sensors[Eigen::Index(i)] = normal_displacement(model_, r.displacement, set_.sensor_nodes[i]);
  m.panel.resize(Eigen::Index(set_.panel_nodes.size()));
  for (std::size_t i = 0; i < set_.panel_nodes.size(); ++i)
    m.panel[Eigen::Index(i)] = normal_displacement(model_, r.displacement, set_.panel_nodes[i]);
  m.voltages.resize(Eigen::Index(set_.actuators.size()));
  for (std::size_t i = 0; i < set_.actuators.size(); ++i)
    m.voltages[Eigen::Index(i)] = r.actuator_voltage[set_.actuators[i]];
  return m;
}

bodies::ModelLoadCase AdjustmentPlant::load_for(const Eigen::VectorXd& tau) const { return actuate(base_, tau); }

bodies::ModelLoadCase AdjustmentPlant::actuate(const bodies::ModelLoadCase& base, const Eigen::VectorXd& tau) const {
  if (tau.size() != Eigen::Index(set_.actuators.size()))
    throw ModelError("adjustment: " + std::to_string(tau.size()) + " actuator forces for " +
                     std::to_string(set_.actuators.size()) + " actuators of " + set_.label);
  if (!tau.allFinite()) throw SolverError("adjustment: the controller commanded a non-finite force on " + set_.label);
  bodies::ModelLoadCase load = base;
  if (actuation_ == ActuatorLoad::Nodal) {
    const auto nodal = actuator_load_case(model_, set_.actuators, tau, ActuatorLoad::Nodal, base.name);
    load.loads.insert(load.loads.end(), nodal.loads.begin(), nodal.loads.end());
    return load;
  }
  const auto volts = voltages_for(tau);
  for (std::size_t i = 0; i < set_.actuators.size(); ++i) {
    // A force at the end of the range (the controller clamps to it) may come back a rounding error beyond the
    // voltage limit through V_b + tau / (K_T n d33); within 1e-12 of the range that is the limit itself.
    const auto& p = model_.actuators[set_.actuators[i]].piezo;
    const double v = volts[Eigen::Index(i)];
    const double slack = 1e-12 * std::max(std::abs(p.voltage_min), std::abs(p.voltage_max));
    load.actuator_voltage[set_.actuators[i]] =
        (v > p.voltage_max && v <= p.voltage_max + slack) ? p.voltage_max
        : (v < p.voltage_min && v >= p.voltage_min - slack) ? p.voltage_min
                                                            : v;
  }
  return load;
}

PlantMeasurement AdjustmentPlant::apply(const Eigen::VectorXd& tau) {
  PlantMeasurement m = measure(equilibrium(tau));
  if (offset_.size() == 0) return m;
  if (offset_.size() != Eigen::Index(model_.nodes.size()))
    throw InternalError("adjustment: the initial offset has " + std::to_string(offset_.size()) + " entries for " +
                        std::to_string(model_.nodes.size()) + " model nodes");
  for (std::size_t i = 0; i < set_.sensor_nodes.size(); ++i) m.sensors[Eigen::Index(i)] += offset_[set_.sensor_nodes[i]];
  for (std::size_t i = 0; i < set_.panel_nodes.size(); ++i) m.panel[Eigen::Index(i)] += offset_[set_.panel_nodes[i]];
  return m;
}

MeasuredInfluence AdjustmentPlant::measure_influence(double probe) {
  if (!(probe > 0) || !std::isfinite(probe)) throw ConfigError("influence probe force must be positive");
  const Eigen::Index S = Eigen::Index(set_.actuators.size());
  MeasuredInfluence inf;
  inf.sensors.resize(Eigen::Index(set_.sensor_nodes.size()), S);
  inf.panel.resize(Eigen::Index(set_.panel_nodes.size()), S);
  bodies::ModelLoadCase zero = base_;
  zero.loads.clear();
  zero.node_dT_mean.setZero();
  zero.node_dT_diff.setZero();
  zero.beam_dT.setZero();
  zero.actuator_voltage = bodies::bias_voltages(model_);
  for (Eigen::Index j = 0; j < S; ++j) {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(S);
    tau[j] = probe;
    bodies::ModelLoadCase load = actuate(zero, tau);
    load.name = "influence of " + model_.actuators[set_.actuators[std::size_t(j)]].name;
    const auto m = solve(load);
    inf.sensors.col(j) = m.sensors / probe;
    inf.panel.col(j) = m.panel / probe;
  }
  return inf;
}

ActuatorLoad parse_actuation(const std::string& key) {
  if (key == "stack") return ActuatorLoad::Stack;
  if (key == "nodal") return ActuatorLoad::Nodal;
  throw ConfigError("actuation '" + key + "' is not known (use stack or nodal)");
}

std::string actuation_key(ActuatorLoad actuation) { return actuation == ActuatorLoad::Nodal ? "nodal" : "stack"; }

}  // namespace rtb::verify

// The adjustment campaign: influence, models, designs and loops per actuator set (see adjustment_campaign.h).
#include "verify/adjustment/adjustment_campaign.h"

#include "verify/adjustment/model_key.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "lqr/loop_radius.h"
#include "verify/paper/paper_data.h"
#include "core/number_format.h"
#include "core/rms.h"

namespace rtb::verify {

namespace {

std::string pct(double before, double after) {
  if (!(before > 0)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * (1.0 - after / before) << " %";
  return s.str();
}

void check_paper_set(const AdjustmentSet& set, const std::string& what) {
  const auto n = paper_controller_data().Z.rows();
  if (Eigen::Index(set.actuators.size()) != n)
    throw ConfigError(what + " is the paper's lower-left plate with " + std::to_string(n) + " actuators; " + set.label +
                      " has " + std::to_string(set.actuators.size()));
}

}  // namespace

void CampaignMeasurements::check_same_structure(const bodies::TruthPlant& plant, const bodies::StaticSolver& solver) {
  std::vector<PiezoSpec> stacks;
  for (const auto& a : plant.model().actuators) stacks.push_back(a.piezo);
  const auto& K = solver.stiffness();
  if (!stiffness_) {
    stiffness_ = K;
    stacks_ = stacks;
    return;
  }
  bool same = stiffness_->rows() == K.rows() && stiffness_->nonZeros() == K.nonZeros() && stacks_.size() == stacks.size();
  if (same) {
    const Eigen::SparseMatrix<double> d = *stiffness_ - K;
    for (Eigen::Index i = 0; i < d.nonZeros() && same; ++i) same = d.valuePtr()[i] == 0.0;
  }
  for (std::size_t a = 0; same && a < stacks.size(); ++a) {
    const auto &p = stacks_[a], &q = stacks[a];
    same = p.layers == q.layers && p.d33 == q.d33 && p.stiffness == q.stiffness && p.bias == q.bias;
  }
  if (!same) throw InternalError("adjustment: measurements shared between campaigns on different structures");
}

const PlateModels& CampaignMeasurements::plate_models(bodies::TruthPlant& plant, bodies::StaticSolver& solver, const std::string& plate,
                                                      int mode_count) {
  check_same_structure(plant, solver);
  const auto key = std::make_pair(plate, mode_count);
  auto it = plate_models_.find(key);
  if (it == plate_models_.end()) {
    it = plate_models_.emplace(key, build_plate_models(plant, solver, plate, mode_count, std::nullopt)).first;
  }
  return it->second;
}

AdjustmentCampaign::AdjustmentCampaign(bodies::TruthPlant& plant, bodies::StaticSolver& solver, bodies::ModelLoadCase base,
                                       std::shared_ptr<CampaignMeasurements> shared)
    : plant_(plant), solver_(solver), base_(std::move(base)),
      measured_(shared ? std::move(shared) : std::make_shared<CampaignMeasurements>()) {
  measured_->check_same_structure(plant_, solver_);
}

const bodies::StaticResult& AdjustmentCampaign::base_equilibrium() {
  if (!base_equilibrium_) base_equilibrium_ = std::make_shared<const bodies::StaticResult>(solver_.solve(base_));
  return *base_equilibrium_;
}

MeasuredInfluence AdjustmentCampaign::influence(const AdjustmentSet& set, ActuatorLoad actuation) {
  if (!all_) all_ = adjustment_set(plant_.model(), "all");
  auto& store = measured_->influence_;
  auto it = store.find(actuation);
  if (it == store.end()) {
    AdjustmentPlant all_plant(solver_, plant_.model(), *all_, base_, actuation);
    it = store.emplace(actuation, all_plant.measure_influence()).first;
  }
  return slice_influence(it->second, *all_, set);
}

Eigen::MatrixXd AdjustmentCampaign::model_z(const AdjustmentSet& set, ModelKey key, int mode_count,
                                            ActuatorLoad actuation) {
  if (key == ModelKey::Measured) return influence(set, actuation).sensors;
  if (key == ModelKey::Table1) {
    check_paper_set(set, "model table1 (Table 1's printed Z, um/N)");
    return paper_controller_data().Z / kPaperUmPerM;
  }
  const bool nodal = actuation == ActuatorLoad::Nodal;
  const auto& m = plant_.model();
  const Eigen::Index S = Eigen::Index(set.actuators.size());
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(S, S);
  Eigen::Index at = 0;
  for (int p : set.plates) {
    const std::string& name = m.spec.plates[p].name;
    const auto& pm = measured_->plate_models(plant_, solver_, name, mode_count);
    const Eigen::MatrixXd& Zp = key == ModelKey::Paper       ? pm.paper.Z
                                : key == ModelKey::Modal     ? pm.modal.Z
                                : key == ModelKey::ModalPair ? pm.modal_pair
                                : nodal                      ? pm.modal_residual_nodal
                                                             : pm.modal_residual;
    const Eigen::Index n = Zp.rows();
    if (at + n > S) throw ModelError("adjustment: plate models of " + set.label + " have more actuators than the set");
    Z.block(at, at, n, n) = Zp;
    at += n;
  }
  if (at != S) throw ModelError("adjustment: plate models of " + set.label + " cover " + std::to_string(at) +
                                " of its " + std::to_string(S) + " actuators");
  return Z;
}

AdjustmentCase AdjustmentCampaign::run(const std::string& set_name, ControllerKind kind, ModelKey model,
                                       const AdjustmentCaseOptions& o) {
  const auto set = adjustment_set(plant_.model(), set_name);
  AdjustmentCase c;
  c.set = set.label;
  c.controller = controller_key(kind);
  c.model = model;
  c.actuation = actuation_key(o.actuation);
  c.weights = lqr_weights_key(o.design.lqr_weights);
  c.gain = o.table3_gain ? "table3" : "design";
  c.target = o.loop.target;
  if (o.table3_gain && kind != ControllerKind::Lqr)
    throw ConfigError("gain table3 is the paper's LQR gain: it needs controller lqr, not " + c.controller);
  if (o.table3_gain) check_paper_set(set, "gain table3 (Table 3's printed K, N/um)");
  const Eigen::MatrixXd Zm = model_z(set, model, o.mode_count, o.actuation);
  const auto inf = influence(set, o.actuation);
  AdjustmentPlant plant(solver_, plant_.model(), set, base_, o.actuation);
  plant.set_initial_offset(offset_);
  if (o.actuation == ActuatorLoad::Stack) {
    base_equilibrium();
    plant.set_base_equilibrium(base_equilibrium_);
  }
  const auto limits = plant_force_limits(plant);
  const auto& paper = paper_controller_data();
  // The printed gain's own loop, on the printed Z it was designed for (Table 1, both in the paper's units).
  const std::string table3_note = o.table3_gain ? "Table 3's printed K [N/um] as U = -K X (X in um); radius " +
                                                      format_number(lqr::static_gain_loop_radius(paper.Z, paper.K), 4) +
                                                      " on Table 1's Z"
                                                : "";
  auto design = o.table3_gain ? fixed_gain_controller(paper.K * kPaperUmPerM, Zm, inf.sensors, limits, table3_note)
                              : design_shape_controller(kind, Zm, inf.sensors, limits, o.design);
  c.radius_on_model = design.radius_on_model;
  c.radius_on_truth = design.radius_on_truth;
  c.design_note = design.note;
  if (!(design.radius_on_truth < 1.0) && !o.force) {
    c.refused = true;
    c.refusal = "the loop of " + c.controller + (o.table3_gain ? " with Table 3's printed gain" : " designed on the " + std::string(model_key_name(model)) + " model") +
                " (" + c.actuation + " actuation) has spectral radius " +
                format_number(design.radius_on_truth, 4) + " >= 1 with the truth plant's measured Z of " + set.label +
                ": it would diverge (pass --force to run it anyway)";
    c.bound = least_squares_bound(plant, inf, plant.apply(Eigen::VectorXd::Zero(Eigen::Index(set.actuators.size()))));
    return c;
  }
  c.run = run_adjustment(plant, *design.controller, o.loop, &inf);
  c.run.radius_on_truth = design.radius_on_truth;
  PlantMeasurement initial;
  initial.sensors = c.run.before().sensors;
  initial.panel = c.run.before().panel;
  c.bound = least_squares_bound(plant, inf, initial);
  return c;
}

nlohmann::json adjustment_json(const AdjustmentCase& c) {
  nlohmann::json j;
  j["plate"] = c.set;
  j["controller"] = c.controller;
  j["model"] = std::string(model_key_name(c.model));
  j["target"] = adjustment_target_key(c.target);
  j["actuation"] = c.actuation;
  j["weights"] = c.weights;
  j["gain"] = c.gain;
  j["spectral_radius_model"] = c.radius_on_model;
  j["spectral_radius_truth"] = c.radius_on_truth;
  j["design"] = c.design_note;
  j["refused"] = c.refused;
  if (c.refused) j["refusal"] = c.refusal;
  j["least_squares_bound"] = {{"rms_panel_m", c.bound.rms_panel},
                              {"rms_nodes_m", c.bound.rms_nodes},
                              {"max_voltage_v", c.bound.voltages.size() ? c.bound.voltages.maxCoeff() : 0.0},
                              {"min_voltage_v", c.bound.voltages.size() ? c.bound.voltages.minCoeff() : 0.0},
                              {"within_voltage_limits", c.bound.within_voltage_limits}};
  if (c.refused) return j;
  const auto& r = c.run;
  j["adjustments"] = r.adjustments();
  j["rms_nodes_before_m"] = r.before().rms_nodes;
  j["rms_nodes_after_m"] = r.after().rms_nodes;
  j["rms_panel_before_m"] = r.before().rms_panel;
  j["rms_panel_after_m"] = r.after().rms_panel;
  j["rms_panel_best_fit_before_m"] = r.before().rms_panel_best_fit;
  j["rms_panel_best_fit_after_m"] = r.after().rms_panel_best_fit;
  double vmax = 0;
  for (const auto& s : r.steps) vmax = std::max(vmax, s.max_abs_voltage);
  j["max_voltage_v"] = vmax;
  j["ruze_loss_before_db"] = r.before().ruze_loss_db;
  j["ruze_loss_after_db"] = r.after().ruze_loss_db;
  j["steps"] = nlohmann::json::array();
  for (const auto& s : r.steps) {
    j["steps"].push_back({{"k", s.k}, {"rms_nodes_m", s.rms_nodes}, {"rms_panel_m", s.rms_panel},
                          {"rms_panel_best_fit_m", s.rms_panel_best_fit}, {"rms_error_m", s.rms_error},
                          {"max_voltage_v", s.max_abs_voltage}, {"ruze_loss_db", s.ruze_loss_db},
                          {"saturated", s.saturated}});
  }
  return j;
}

std::string sensor_history_csv(const AdjustmentCase& c, const bodies::StructureModel& model, const AdjustmentSet& set) {
  std::ostringstream s;
  s << "k";
  for (int a : set.actuators) s << "," << model.actuators[a].name << "_um";
  for (int a : set.actuators) s << "," << model.actuators[a].name << "_V";
  s << "\n" << std::setprecision(10);
  for (const auto& st : c.run.steps) {
    s << st.k;
    for (Eigen::Index i = 0; i < st.sensors.size(); ++i) s << "," << st.sensors[i] * 1e6;
    for (Eigen::Index i = 0; i < st.voltages.size(); ++i) s << "," << st.voltages[i];
    s << "\n";
  }
  return s.str();
}

std::string panel_history_csv(const AdjustmentCase& c, const bodies::StructureModel& model, const AdjustmentSet& set) {
  std::ostringstream s;
  s << "node,x_m,y_m";
  for (const auto& st : c.run.steps) s << ",k" << st.k << "_um";
  s << "\n" << std::setprecision(10);
  for (std::size_t i = 0; i < set.panel_nodes.size(); ++i) {
    const auto& n = model.nodes[set.panel_nodes[i]];
    s << n.label << "," << n.position.x() << "," << n.position.y();
    for (const auto& st : c.run.steps) s << "," << st.panel[Eigen::Index(i)] * 1e6;
    s << "\n";
  }
  return s.str();
}

std::string adjustment_markdown_table(const std::vector<AdjustmentCase>& cases) {
  std::ostringstream s;
  s << "| set | controller | model | radius on truth | adjustments | nodes before [um] | nodes after [um] | "
       "reduction | panel before [um] | panel after [um] | reduction | panel about best-fit rigid body before -> "
       "after [um] | LSQ panel bound [um] | max V | saturated |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : cases) {
    s << "| " << c.set << " | " << c.controller << " | " << model_key_name(c.model) << " | " << format_number(c.radius_on_truth, 6) << " | ";
    if (c.refused) {
      s << "refused (diverges) | | | | | | | | " << format_number(c.bound.rms_panel * 1e6) << " | | |\n";
      continue;
    }
    const auto& r = c.run;
    double vmax = 0;
    int saturated = 0;
    for (const auto& st : r.steps) {
      vmax = std::max(vmax, st.max_abs_voltage);
      saturated += st.saturated ? 1 : 0;
    }
    s << r.adjustments() << " | " << format_number(r.before().rms_nodes * 1e6) << " | " << format_number(r.after().rms_nodes * 1e6)
      << " | " << pct(r.before().rms_nodes, r.after().rms_nodes) << " | " << format_number(r.before().rms_panel * 1e6) << " | "
      << format_number(r.after().rms_panel * 1e6) << " | " << pct(r.before().rms_panel, r.after().rms_panel) << " | "
      << format_number(r.before().rms_panel_best_fit * 1e6) << " -> " << format_number(r.after().rms_panel_best_fit * 1e6)
      << " | " << format_number(c.bound.rms_panel * 1e6) << " | " << format_number(vmax) << " | " << saturated << " of " << r.adjustments()
      << " |\n";
  }
  return s.str();
}

}  // namespace rtb::verify

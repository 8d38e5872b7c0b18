// What the main job's sections share, each computed on first use (see report_context.h).
#include "verify/report/report_context.h"

#include <cmath>

#include "core/error.h"
#include "core/number_format.h"
#include "verify/report/report.h"
#include "verify/thermal/thermal_load.h"

namespace rtb::verify {

ReportContext::ReportContext(const StructureSpec& s, bodies::TruthPlant& p, bodies::StaticSolver& so,
                             render::SnapshotRenderer* r)
    : spec(s), plant(p), solver(so), renderer(r) {}

ReportContext::~ReportContext() {
  for (auto& f : beside_)
    if (f.valid()) f.wait();
  if (deployment_run_.valid()) deployment_run_.wait();
}

const bodies::ModalAnalysis& ReportContext::modes() {
  if (!modes_) {
    Report::progress("modal analysis (lowest 12 modes)");
    bodies::ModalOptions opt;
    opt.count = 12;
    modes_ = bodies::analyse_modes(plant, opt);
  }
  return *modes_;
}

const bodies::ModelLoadCase& ReportContext::equinox() {
  if (!equinox_) equinox_ = equinox_load_case(model());
  return *equinox_;
}

const bodies::StaticResult& ReportContext::thermal() {
  if (!thermal_) {
    Report::progress("thermal deformation at the vernal equinox");
    thermal_ = solver.solve(equinox());
  }
  return *thermal_;
}

bodies::TruthPlant& ReportContext::plant_of(Stroke stroke) {
  if (stroke == Stroke::Stacks) return plant;
  if (!plant_unlimited_) {
    Report::progress("the truth plant with the stroke limit lifted");
    plant_unlimited_ = std::make_unique<bodies::TruthPlant>(bodies::build_structure_model(with_unlimited_stroke(spec)));
    solver_unlimited_ = std::make_unique<bodies::StaticSolver>(*plant_unlimited_);
  }
  return *plant_unlimited_;
}

bodies::StaticSolver& ReportContext::solver_of(Stroke stroke) {
  if (stroke == Stroke::Stacks) return solver;
  plant_of(stroke);
  return *solver_unlimited_;
}

AdjustmentCampaign& ReportContext::campaign(Stroke stroke) {
  auto& c = campaign_[stroke == Stroke::Stacks ? 0 : 1];
  // The same structure either way (the stroke limit enters neither the stiffness nor an in-range probe): one
  // store of measurements.
  if (!c) {
    c = std::make_unique<AdjustmentCampaign>(plant_of(stroke), solver_of(stroke), equinox(), measurements);
    // Every loop's first step is the base equilibrium: the description's plant has it already (the thermal
    // section's); the plant with the stroke limit lifted solves it once, on first use.
    if (stroke == Stroke::Stacks) c->set_base_equilibrium(thermal());
  }
  return *c;
}

namespace {

std::string case_key(Stroke stroke, const ReportContext::AdjustmentKey& k) {
  return std::string(stroke == Stroke::Stacks ? "stacks" : "unlimited") + "|" + k.set + "|" + controller_key(k.controller) +
         "|" + std::string(model_key_name(k.model)) + "|" + adjustment_target_key(k.target);
}

AdjustmentCase run_case(AdjustmentCampaign& campaign, const ReportContext::AdjustmentKey& k) {
  AdjustmentCaseOptions co;
  co.loop.target = k.target;
  return campaign.run(k.set, k.controller, k.model, co);
}

}  // namespace

void ReportContext::collect(Stroke stroke) {
  auto& f = beside_[stroke == Stroke::Stacks ? 0 : 1];
  if (!f.valid()) return;
  for (auto& [key, c] : f.get()) adjustments_.emplace(key, std::move(c));
}

const AdjustmentCase& ReportContext::adjustment(Stroke stroke, const std::string& set, ControllerKind controller,
                                                ModelKey m, AdjustmentTarget target) {
  const std::string key = case_key(stroke, {set, controller, m, target});
  collect(stroke);
  auto it = adjustments_.find(key);
  if (it == adjustments_.end()) it = adjustments_.emplace(key, run_case(campaign(stroke), {set, controller, m, target})).first;
  return it->second;
}

void ReportContext::run_beside(Stroke stroke, const std::vector<AdjustmentKey>& keys) {
  collect(stroke);
  AdjustmentCampaign& c = campaign(stroke);
  std::vector<AdjustmentKey> todo;
  for (const auto& k : keys) {
    if (adjustments_.count(case_key(stroke, k))) continue;
    // What the loop reads of the shared store, measured now on this thread.
    const auto set = adjustment_set(model(), k.set);
    c.model_z(set, k.model, AdjustmentCaseOptions{}.mode_count);
    c.influence(set);
    todo.push_back(k);
  }
  if (todo.empty()) return;
  beside_[stroke == Stroke::Stacks ? 0 : 1] = std::async(std::launch::async, [&c, stroke, todo] {
    std::vector<std::pair<std::string, AdjustmentCase>> out;
    for (const auto& k : todo) out.emplace_back(case_key(stroke, k), run_case(c, k));
    return out;
  });
}

void ReportContext::start_deployment() {
  if (!spec.deployment || deployment_ || deployment_run_.valid()) return;
  Report::progress("deployment and locking sequence (beside the other sections)");
  deployment_run_ = std::async(std::launch::async, [this] {
    deployment_model_ = std::make_unique<bodies::DeploymentModel>(spec);
    deployment_ = deployment_model_->run();
  });
}

void ReportContext::collect_deployment() {
  if (deployment_run_.valid()) deployment_run_.get();  // rethrows the run's error
}

const bodies::DeploymentModel& ReportContext::deployment_model() {
  if (!spec.deployment) throw InternalError("report: the deployment was asked of a description without one");
  collect_deployment();
  if (!deployment_model_) deployment_model_ = std::make_unique<bodies::DeploymentModel>(spec);
  return *deployment_model_;
}

const bodies::DeploymentResult& ReportContext::deployment() {
  collect_deployment();
  if (!deployment_) {
    Report::progress("deployment and locking sequence");
    bodies::DeploymentOptions opt;
    opt.progress = [](double t) {
      if (std::fmod(t, 5.0) < 1.0) Report::progress("deployment t = " + format_number(t) + " s");
    };
    deployment_ = deployment_model().run(opt);
  }
  return *deployment_;
}

}  // namespace rtb::verify

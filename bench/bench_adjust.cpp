// Shape adjustment on the default antenna's truth plant (docs/adjustment.md): one adjustment step (LQR command,
// voltages, equilibrium under the equinox thermal load plus actuation, measurement), the measured influence of the
// lower-left plate's eight actuators, and the controller designs with their loop radius on the truth.
#include <benchmark/benchmark.h>

#include "core/spec_json.h"
#include "verify/adjustment/adjustment_loop.h"
#include "verify/adjustment/shape_controller_design.h"
#include "verify/thermal/thermal_load.h"

namespace {

using namespace rtb;
using namespace rtb::verify;

struct Rig {
  bodies::TruthPlant plant{bodies::build_structure_model(with_unlimited_stroke(default_antenna_spec()))};
  bodies::StaticSolver solver{plant};
  AdjustmentPlant adj{solver, plant.model(), adjustment_set(plant.model(), "lower_left"),
                      equinox_load_case(plant.model())};
  MeasuredInfluence influence = adj.measure_influence();
};

Rig& rig() {
  static Rig r;
  return r;
}

void BM_AdjustmentStep(benchmark::State& state) {
  auto& r = rig();
  const Eigen::MatrixXd& Z = r.influence.sensors;
  auto d = design_shape_controller(ControllerKind::Lqr, Z, Z, plant_force_limits(r.adj));
  auto m = r.adj.apply(Eigen::VectorXd::Zero(8));
  for (auto _ : state) {
    d.controller->step(m.sensors);
    m = r.adj.apply(d.controller->applied_total());
    benchmark::DoNotOptimize(m.sensors.data());
  }
  state.counters["newton_iterations"] = m.newton_iterations;
}
BENCHMARK(BM_AdjustmentStep)->Unit(benchmark::kMillisecond);

void BM_MeasureInfluence8(benchmark::State& state) {
  auto& r = rig();
  for (auto _ : state) benchmark::DoNotOptimize(r.adj.measure_influence().sensors.data());
}
BENCHMARK(BM_MeasureInfluence8)->Unit(benchmark::kMillisecond);

void BM_DesignAllControllers(benchmark::State& state) {
  auto& r = rig();
  const Eigen::MatrixXd& Z = r.influence.sensors;
  const auto limits = plant_force_limits(r.adj);
  for (auto _ : state) {
    for (auto k : all_controller_kinds()) benchmark::DoNotOptimize(design_shape_controller(k, Z, Z, limits).radius_on_truth);
  }
}
BENCHMARK(BM_DesignAllControllers)->Unit(benchmark::kMillisecond);

}  // namespace

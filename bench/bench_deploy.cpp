// Deployment benchmark: the default four-plate sequence of the embedded antenna (rigid plates, free-floating
// bus, 26 s simulated). Reports the real-time factor (simulated / wall seconds) as a counter; target >= 10.
#include <benchmark/benchmark.h>

#include "bodies/deployment.h"
#include "core/spec_json.h"

namespace {

void BM_DefaultSequence(benchmark::State& state) {
  const auto spec = rtb::default_antenna_spec();
  const rtb::bodies::DeploymentModel model(spec);
  double simulated = 0, wall = 0;
  for (auto _ : state) {
    const auto r = model.run();
    simulated += r.simulated;
    wall += r.wall;
    benchmark::DoNotOptimize(r.bus_attitude_change);
  }
  state.counters["realtime_factor"] = simulated / wall;
  state.counters["simulated_s"] = simulated / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DefaultSequence)->Unit(benchmark::kMillisecond);

void BM_BuildModel(benchmark::State& state) {
  const auto spec = rtb::default_antenna_spec();
  for (auto _ : state) benchmark::DoNotOptimize(rtb::bodies::DeploymentModel(spec).stowed_clearance());
}
BENCHMARK(BM_BuildModel)->Unit(benchmark::kMillisecond);

}  // namespace

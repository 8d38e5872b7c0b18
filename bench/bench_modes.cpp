// Modal analysis of the default antenna (7984 DOF): the lowest 20 modes (stiffness and mass assembly,
// shift-invert factorisation, Lanczos iterations) with the plant already built, and the per-plate
// classification of those modes. Budget: 20 modes in at most 3 s.
#include <benchmark/benchmark.h>

#include "bodies/mode_classifier.h"
#include "core/spec_json.h"

namespace {

using namespace rtb;

void BM_LowestTwentyModes(benchmark::State& state) {
  bodies::TruthPlant plant(bodies::build_structure_model(default_antenna_spec()));
  bodies::ModalOptions o;
  o.count = 20;
  double f1 = 0;
  for (auto _ : state) {
    const auto modes = bodies::analyse_modes(plant, o);
    f1 = modes.frequencies_hz[0];
    state.counters["assemble_s"] = modes.assemble_seconds;
    state.counters["solve_s"] = modes.solve_seconds;
  }
  state.counters["dof"] = plant.dof();
  state.counters["f1_hz"] = f1;
}
BENCHMARK(BM_LowestTwentyModes)->Unit(benchmark::kMillisecond);

void BM_ClassifyPlates(benchmark::State& state) {
  bodies::TruthPlant plant(bodies::build_structure_model(default_antenna_spec()));
  bodies::ModalOptions o;
  o.count = 20;
  const auto modes = bodies::analyse_modes(plant, o);
  for (auto _ : state) {
    for (int k = 0; k < int(plant.model().plate_nodes.size()); ++k) {
      benchmark::DoNotOptimize(bodies::classify_plate_modes(plant.model(), k, modes).size());
    }
  }
}
BENCHMARK(BM_ClassifyPlates)->Unit(benchmark::kMillisecond);

}  // namespace

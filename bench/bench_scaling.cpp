// Cost growth of the truth plant with the mesh: the default antenna with every plate's divisions scaled by
// s = arg / 100 (about 2 000 DOF at s = 0.5, 8 000 at s = 1, 100 000 at s = 3.6; the truss is unchanged), timing
// the first solve (tangent stiffness assembly, SimplicialLDLT with AMD ordering, one load case), a further load
// case with the factor reused, and the lowest 20 modes (shift-invert Lanczos, bodies/modal_analysis.h), with the
// process's peak resident memory after each size (sizes run in increasing order, so it is that size's peak).
// The fitted exponents (time ~ n^p over the sizes) are in docs/performance.md.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bodies/modal_analysis.h"
#include "bodies/static_solver.h"
#include "core/spec_json.h"

namespace {

using namespace rtb;

double seconds_of(const std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // ru_maxrss is in kB on Linux
}

StructureSpec refined_antenna(double s) {
  auto spec = default_antenna_spec();
  for (auto& p : spec.plates) {
    p.divisions_u = std::max(2, int(std::lround(s * p.divisions_u)));
    p.divisions_v = std::max(2, int(std::lround(s * p.divisions_v)));
  }
  return spec;
}

void BM_Scaling(benchmark::State& state) {
  const double s = double(state.range(0)) / 100.0;
  const StructureModel model = build_structure_model(refined_antenna(s));
  const ModelLoadCase load = build_load_case(model, model.spec.load_cases[0]);  // LL4 at 100 V
  TruthPlant plant(model);
  double first = 0, per_case = 0, modes = 0;
  int iterations = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    StaticSolver solver(plant);
    solver.solve(load);
    first = seconds_of(t0);
    t0 = std::chrono::steady_clock::now();
    iterations = solver.solve(load).iterations;
    per_case = seconds_of(t0);
    ModalOptions o;
    o.count = 20;
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(analyse_modes(plant, o).frequencies_hz.data());
    modes = seconds_of(t0);
  }
  state.counters["dof"] = plant.dof();
  state.counters["first_solve_s"] = first;
  state.counters["per_case_s"] = per_case;
  state.counters["modes20_s"] = modes;
  state.counters["newton_iterations"] = iterations;
  state.counters["peak_rss_mb"] = peak_rss_mb();
}
BENCHMARK(BM_Scaling)->Arg(50)->Arg(71)->Arg(100)->Arg(141)->Arg(200)->Arg(283)->Arg(360)->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

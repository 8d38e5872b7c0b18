// Cost growth of the truth plant with the mesh: the default antenna with every plate's divisions scaled by
// s = arg / 100 (3 100 DOF at s = 0.5, the coarsest that still has a node in the retainer's clamped circle; 8 000 at s = 1, 100 000 at s = 4; the truss is unchanged), timing
// (CPU time of the process) the first solve (tangent stiffness assembly, SimplicialLDLT with AMD ordering, one load case), a further load
// case with the factor reused, and the lowest 20 modes (shift-invert Lanczos, bodies/modal_analysis.h), with the
// process's peak resident memory after each size (sizes run in increasing order, so it is that size's peak).
// The fitted exponents (time ~ n^p over the sizes) are in docs/performance.md.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <ctime>

#include "bodies/modal_analysis.h"
#include "bodies/static_solver.h"
#include "core/spec_json.h"

namespace {

using namespace rtb;

// CPU time of the process [s]: on a shared machine the wall time mostly measures the other processes.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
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
  bodies::StructureModel model;
  try {
    model = bodies::build_structure_model(refined_antenna(s));
  } catch (const std::exception& e) {  // too coarse for a support (the retainer's clamped circle)
    state.SkipWithError(e.what());
    for (auto _ : state) {
    }
    return;
  }
  const bodies::ModelLoadCase load = bodies::build_load_case(model, model.spec.load_cases[0]);  // LL4 at 100 V
  bodies::TruthPlant plant(model);
  double first = 0, per_case = 0, modes = 0;
  int iterations = 0;
  for (auto _ : state) {
    double t0 = cpu_seconds();
    bodies::StaticSolver solver(plant);
    solver.solve(load);
    first = cpu_seconds() - t0;
    t0 = cpu_seconds();
    iterations = solver.solve(load).iterations;
    per_case = cpu_seconds() - t0;
    bodies::ModalOptions o;
    o.count = 20;
    t0 = cpu_seconds();
    benchmark::DoNotOptimize(bodies::analyse_modes(plant, o).frequencies_hz.data());
    modes = cpu_seconds() - t0;
  }
  state.counters["dof"] = plant.dof();
  state.counters["first_solve_s"] = first;
  state.counters["per_case_s"] = per_case;
  state.counters["modes20_s"] = modes;
  state.counters["newton_iterations"] = iterations;
  state.counters["peak_rss_mb"] = peak_rss_mb();
}
BENCHMARK(BM_Scaling)->Arg(50)->Arg(71)->Arg(100)->Arg(141)->Arg(200)->Arg(283)->Arg(400)->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

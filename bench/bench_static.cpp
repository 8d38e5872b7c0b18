// Truth-plant statics on the default antenna: building the Simbody system, the first solve (tangent stiffness
// assembly and factorisation), one further load case with the factorisation reused, and Simbody's
// LocalEnergyMinimizer on the same model and load for comparison (time and error against Newton).
#include <benchmark/benchmark.h>

#include "bodies/static_solver.h"
#include "core/spec_json.h"

namespace {

using namespace rtb;

struct Antenna {
  bodies::StructureModel model = bodies::build_structure_model(default_antenna_spec());
  bodies::ModelLoadCase load = bodies::build_load_case(model, model.spec.load_cases[0]);  // LL4 at 100 V
};

void BM_BuildPlant(benchmark::State& state) {
  const Antenna a;
  for (auto _ : state) {
    bodies::TruthPlant plant(a.model);
    benchmark::DoNotOptimize(plant.dof());
  }
}
BENCHMARK(BM_BuildPlant)->Unit(benchmark::kMillisecond);

void BM_FirstSolve(benchmark::State& state) {
  const Antenna a;
  bodies::TruthPlant plant(a.model);
  for (auto _ : state) {
    bodies::StaticSolver solver(plant);
    benchmark::DoNotOptimize(solver.solve(a.load).iterations);
  }
  state.counters["dof"] = plant.dof();
}
BENCHMARK(BM_FirstSolve)->Unit(benchmark::kMillisecond);

void BM_LoadCaseAfterFactorisation(benchmark::State& state) {
  const Antenna a;
  bodies::TruthPlant plant(a.model);
  bodies::StaticSolver solver(plant);
  int iterations = 0;
  for (auto _ : state) iterations = solver.solve(a.load).iterations;
  state.counters["newton_iterations"] = iterations;
  state.counters["dof"] = plant.dof();
}
BENCHMARK(BM_LoadCaseAfterFactorisation)->Unit(benchmark::kMillisecond);

// The floor of a load case: one forward and back substitution with the cached factor, on the right-hand side
// the load case starts from (the generalized force of the reference configuration under the same load).
void BM_BareSolve(benchmark::State& state) {
  const Antenna a;
  bodies::TruthPlant plant(a.model);
  bodies::StaticSolver solver(plant);
  plant.reset_configuration();
  plant.set_load(a.load);
  const Eigen::VectorXd f = plant.generalized_force();
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve_linear(f).data());
  state.counters["dof"] = plant.dof();
}
BENCHMARK(BM_BareSolve)->Unit(benchmark::kMillisecond);

void BM_LocalEnergyMinimizer(benchmark::State& state) {
  const Antenna a;
  bodies::TruthPlant plant(a.model);
  bodies::StaticSolver solver(plant);
  const auto newton = solver.solve(a.load);
  const double tol = 1e-3;  // Simbody's tolerance on the generalized-force norm (its default scale)
  double error = -1;
  for (auto _ : state) {
    plant.reset_configuration();
    plant.set_load(a.load);
    try {
      plant.minimize_energy_with_simbody(tol);
      error = (plant.node_displacements() - newton.displacement).norm() / newton.displacement.norm();
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  state.counters["rel_error_vs_newton"] = error;
}
BENCHMARK(BM_LocalEnergyMinimizer)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

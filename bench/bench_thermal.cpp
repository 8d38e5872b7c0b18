// Cost of the reflector's thermal day: steady-state fields at one hour and the periodic transient day sweep
// (24 hourly fields, 60 s TR-BDF2 steps) for five paraboloid plates of n x n nodes and 200 truss members.
#include <benchmark/benchmark.h>

#include <cmath>

#include "thermal/thermal_solver.h"

namespace {

using namespace rtb::thermal;

ThermalCase antenna_like(int n) {
  ThermalCase c;
  const double f = 2.0, half = 1.25;
  for (int p = 0; p < 5; ++p) {
    PlateThermalSpec plate;
    plate.name = "plate" + std::to_string(p);
    plate.nodes.resize(n * n, 3);
    plate.normals.resize(n * n, 3);
    const double cx = p == 0 ? 0.0 : (p % 2 ? 1.0 : -1.0) * 1.25, cy = p == 0 ? 0.0 : (p < 3 ? 1.0 : -1.0) * 1.25;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double x = cx + half * (2.0 * i / (n - 1.0) - 1.0), y = cy + half * (2.0 * j / (n - 1.0) - 1.0);
        plate.nodes.row(i * n + j) << x, y, (x * x + y * y) / (4.0 * f);
        plate.normals.row(i * n + j) = Eigen::RowVector3d(-x / (2.0 * f), -y / (2.0 * f), 1.0).normalized();
      }
    }
    c.plates.push_back(plate);
  }
  for (int m = 0; m < 200; ++m) {
    TrussMemberThermalSpec member;
    member.end_a = Eigen::Vector3d(std::cos(0.1 * m), std::sin(0.1 * m), -0.3);
    member.end_b = Eigen::Vector3d(std::cos(0.1 * m + 0.5), std::sin(0.1 * m + 0.5), -0.6);
    c.truss.push_back(member);
  }
  return c;
}

void BM_SteadyStateHour(benchmark::State& state) {
  const ThermalCase c = antenna_like(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(steady_state_field(c, 9.0));
  state.counters["nodes"] = 5.0 * state.range(0) * state.range(0);
}
BENCHMARK(BM_SteadyStateHour)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_TransientDaySweep(benchmark::State& state) {
  const ThermalCase c = antenna_like(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(day_sweep(c, 24, ThermalMethod::Transient));
  state.counters["nodes"] = 5.0 * state.range(0) * state.range(0);
}
BENCHMARK(BM_TransientDaySweep)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace

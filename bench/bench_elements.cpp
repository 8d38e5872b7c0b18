// Cost of one evaluation (force, tangent, energy) of the co-rotational MITC4 shell and Timoshenko beam
// elements, as the truth plant's Force::Custom elements call them once per element per residual.
#include <benchmark/benchmark.h>

#include "bodies/beam_timoshenko.h"
#include "bodies/rotation_log.h"
#include "bodies/shell_mitc4.h"
#include "bodies/shell_mitc4_local.h"

namespace {

void BM_ShellMitc4(benchmark::State& state) {
  const rtb::bodies::ShellSection s =
      rtb::bodies::sandwich_shell_section(50e9, 0.3, 0.5e-3, 1550.0, 2e-6, 195e6, 150e6, 60.0, 69e-3);
  rtb::bodies::ShellElementInput in;
  in.X = {Eigen::Vector3d(1.0, 2.0, 0.1), Eigen::Vector3d(1.2, 2.01, 0.11), Eigen::Vector3d(1.21, 2.2, 0.12),
          Eigen::Vector3d(0.99, 2.19, 0.11)};
  const Eigen::Matrix3d R = rtb::bodies::rotation_exp(Eigen::Vector3d(1e-5, -2e-5, 3e-6));
  std::array<Eigen::Vector3d, 4> u;
  for (int i = 0; i < 4; ++i) {
    u[i] = Eigen::Vector3d(1e-6 * i, -2e-6, 3e-6 * (i % 2));
    in.x[i] = in.X[i] + u[i];
    in.R[i] = R;
    in.dT_mean[i] = 2.0;
    in.dT_diff[i] = 0.5;
  }
  for (auto _ : state) benchmark::DoNotOptimize(rtb::bodies::shell_mitc4_from_displacements(s, in, u));
}
BENCHMARK(BM_ShellMitc4);

// The local flat element alone (depends only on reference geometry, section and temperatures: cacheable).
void BM_ShellMitc4Local(benchmark::State& state) {
  const rtb::bodies::ShellSection s =
      rtb::bodies::sandwich_shell_section(50e9, 0.3, 0.5e-3, 1550.0, 2e-6, 195e6, 150e6, 60.0, 69e-3);
  const std::array<Eigen::Vector2d, 4> p{Eigen::Vector2d(-0.1, -0.1), Eigen::Vector2d(0.1, -0.09),
                                         Eigen::Vector2d(0.11, 0.1), Eigen::Vector2d(-0.11, 0.09)};
  const std::array<double, 4> T{2.0, 2.0, 2.0, 2.0}, Td{0.5, 0.5, 0.5, 0.5};
  for (auto _ : state) benchmark::DoNotOptimize(rtb::bodies::shell_mitc4_local(s, p, T, Td));
}
BENCHMARK(BM_ShellMitc4Local);

void BM_BeamTimoshenko(benchmark::State& state) {
  const rtb::bodies::BeamSection s = rtb::bodies::box_beam_section(115e9, 5e9, 1640.0, -0.3e-6, 0.15, 0.15, 3e-3);
  rtb::bodies::BeamElementInput in;
  in.X = {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.8, 0.6, 0.3)};
  const std::array<Eigen::Vector3d, 2> u{Eigen::Vector3d(1e-6, 0, 0), Eigen::Vector3d(0, 2e-6, -1e-6)};
  in.x = {in.X[0] + u[0], in.X[1] + u[1]};
  in.R = {rtb::bodies::rotation_exp(Eigen::Vector3d(1e-5, 0, 0)), rtb::bodies::rotation_exp(Eigen::Vector3d(0, 2e-5, 0))};
  in.up = Eigen::Vector3d(0, 0, 1);
  in.dT = 1.0;
  for (auto _ : state) benchmark::DoNotOptimize(rtb::bodies::beam_timoshenko_from_displacements(s, in, u));
}
BENCHMARK(BM_BeamTimoshenko);

}  // namespace

// Cost and accuracy of the paper's approximate model (reflector/) on the analytic simply supported plate of
// tests/reflector/synthetic_plates.h: surface fits at a fixed degree, the automatic (PRESS) degree search, and
// Eq. 10 by exact Gauss quadrature over a fine cell mesh. Counters report the worst relative RMS fit error
// and the worst relative error of k(i, i) against D pi^4 (m^2/a^2 + n^2/b^2)^2 a b / 4.
#include <benchmark/benchmark.h>

#include <cmath>

#include "reflector/area_quadrature.h"
#include "reflector/hamilton_stiffness.h"
#include "reflector/surface_fit.h"
#include "tests/reflector/synthetic_plates.h"

namespace {

using rtb::reflector::testing::rectangle_mesh;
using rtb::reflector::testing::SimplySupportedPlate;

void report(benchmark::State& state, const SimplySupportedPlate& ss, const rtb::reflector::SurfaceFits& f,
            const Eigen::MatrixXd& k) {
  double fit = 0, energy = 0;
  for (Eigen::Index i = 0; i < k.rows(); ++i) {
    fit = std::max(fit, f.surfaces[static_cast<size_t>(i)].rms_rel_error);
    energy = std::max(energy, std::abs(k(i, i) / ss.diagonal_energy(static_cast<size_t>(i)) - 1));
  }
  state.counters["fit_rms_rel"] = fit;
  state.counters["k_diag_rel_err"] = energy;
}

// Fit five modes at degree p (argument) on 41 x 31 nodes.
void BM_FitFixedDegree(benchmark::State& state) {
  const SimplySupportedPlate ss;
  const auto nodes = rectangle_mesh(ss.a, ss.b, 40, 30);
  const auto modes = ss.mode_set(nodes, false);
  rtb::reflector::SurfaceFitOptions o;
  o.degree = static_cast<int>(state.range(0));
  rtb::reflector::SurfaceFits f;
  for (auto _ : state) benchmark::DoNotOptimize(f = rtb::reflector::fit_surfaces(nodes.nodes.leftCols<2>(), modes.shapes, o));
  const auto k = rtb::reflector::hamilton_stiffness(
      f, rtb::reflector::mesh_area_quadrature(rectangle_mesh(ss.a, ss.b, 4, 3), rtb::reflector::exact_points_for_degree(o.degree)),
      {ss.D, ss.nu});
  report(state, ss, f, k);
}
BENCHMARK(BM_FitFixedDegree)->Arg(10)->Arg(14)->Arg(16)->Unit(benchmark::kMillisecond);

// Automatic degree (PRESS over 1..14) for five modes on 41 x 31 nodes.
void BM_FitAutomaticDegree(benchmark::State& state) {
  const SimplySupportedPlate ss;
  const auto nodes = rectangle_mesh(ss.a, ss.b, 40, 30);
  const auto modes = ss.mode_set(nodes, false);
  rtb::reflector::SurfaceFits f;
  for (auto _ : state) benchmark::DoNotOptimize(f = rtb::reflector::fit_surfaces(nodes.nodes.leftCols<2>(), modes.shapes, {}));
  state.counters["max_degree_chosen"] = f.max_degree();
}
BENCHMARK(BM_FitAutomaticDegree)->Unit(benchmark::kMillisecond);

// Eq. 10 at degree 14 (27 x 27 points per cell) over a 40 x 30 cell mesh, the plate's own mesh.
void BM_StiffnessFineMesh(benchmark::State& state) {
  const SimplySupportedPlate ss;
  const auto nodes = rectangle_mesh(ss.a, ss.b, 40, 30);
  const auto modes = ss.mode_set(nodes, false);
  rtb::reflector::SurfaceFitOptions o;
  o.degree = 14;
  const auto f = rtb::reflector::fit_surfaces(nodes.nodes.leftCols<2>(), modes.shapes, o);
  Eigen::MatrixXd k;
  for (auto _ : state) {
    const auto q = rtb::reflector::mesh_area_quadrature(nodes, rtb::reflector::exact_points_for_degree(14));
    benchmark::DoNotOptimize(k = rtb::reflector::hamilton_stiffness(f, q, {ss.D, ss.nu}));
  }
  report(state, ss, f, k);
}
BENCHMARK(BM_StiffnessFineMesh)->Unit(benchmark::kMillisecond);

}  // namespace

// One far-field pattern of a 5 m paraboloid at 183.31 GHz (rf/): the aperture of a centred F = 4 m reflector
// sampled by a 16 128-point product quadrature (the size of the default antenna's surface with 4 x 4 sub-cells),
// on a 512 x 512 (u, v) grid by FFT (FFTW3; cells of D / 32, so the grid spans +-16 lambda/D in u and v) and by
// direct summation over +-8 lambda/D (a blocked complex matrix product), and the pattern figures (peak, HPBW,
// sidelobes) of the deformed and the ideal surface by direct summation, and one cut by the phase recurrence against
// direct summation.
#include <benchmark/benchmark.h>

#include <cmath>

#include "rf/pattern_figures.h"
#include "rf/reflector_aperture.h"
#include "tests/rf/disc_quadrature.h"

namespace {

rtb::rf::ReflectorAperture aperture() {
  const double d = 5.0, f = 4.0;
  const auto disc = rtb::rf::test::disc_aperture(d, 1.0, [](double) { return 1.0; }, 126, 128);
  rtb::rf::ReflectorSurface s;
  const Eigen::Index n = disc.x.size();
  s.position.resize(n, 3);
  s.area.resize(n);
  s.normal_displacement.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = disc.x[i], y = disc.y[i], r2 = x * x + y * y;
    s.position.row(i) << x, y, r2 / (4 * f);
    s.area[i] = disc.area[i] * std::sqrt(1 + r2 / (4 * f * f));
    s.normal_displacement[i] = 40e-6 * (r2 / 6.25 - 0.5) + 10e-6 * x / 2.5;  // focus error and tilt, 40 um scale
  }
  s.focal_length = f;
  s.aperture_diameter = d;
  s.frequency = 183.31e9;
  return rtb::rf::reflector_aperture(s);
}

void BM_PatternFft512(benchmark::State& state) {
  const auto a = aperture();
  // Cells of D / 32: u spacing lambda / (512 h) = (lambda / D) / 16, the grid spans +-16 lambda / D.
  const double cell = 5.0 / 32;
  for (auto _ : state) benchmark::DoNotOptimize(rtb::rf::gain_grid_fft(a.field, cell, 512).gain.data());
}
BENCHMARK(BM_PatternFft512)->Unit(benchmark::kMillisecond);

void BM_PatternDirect512(benchmark::State& state) {
  const auto a = aperture();
  const double bw = a.field.wavelength / 5.0;
  Eigen::VectorXd u(512);
  for (int i = 0; i < 512; ++i) u[i] = (i - 256) * (8.0 * bw / 256);
  for (auto _ : state) benchmark::DoNotOptimize(rtb::rf::gain_grid_direct(a.field, u, u).data());
}
BENCHMARK(BM_PatternDirect512)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_PatternFigures(benchmark::State& state) {
  const auto a = aperture();
  const double bw = a.field.wavelength / 5.0;
  rtb::rf::PatternComparison c;
  for (auto _ : state) c = rtb::rf::compare_with_ideal(a.field, bw);
  state.counters["gain_loss_db"] = c.gain_loss_db;
  state.counters["points"] = double(a.field.x.size());
}
BENCHMARK(BM_PatternFigures)->Unit(benchmark::kMillisecond);

// One 321-direction cut over +-4 lambda/D (the main job's E-plane cut), by the phase recurrence
// (gain_along_line, one complex multiply per sample and direction, a reseed every 64) and by direct summation at
// each direction (gain_at, a sine and cosine per sample and direction): compare the two in the same run.
constexpr int kCutPoints = 321;

void BM_CutRecurrence(benchmark::State& state) {
  const auto a = aperture();
  const double bw = a.field.wavelength / 5.0;
  for (auto _ : state)
    benchmark::DoNotOptimize(rtb::rf::gain_along_line(a.field, Eigen::Vector2d::Zero(), Eigen::Vector2d(1, 0), -4 * bw,
                                                      8 * bw / (kCutPoints - 1), kCutPoints).data());
}
BENCHMARK(BM_CutRecurrence)->Unit(benchmark::kMillisecond);

void BM_CutDirect(benchmark::State& state) {
  const auto a = aperture();
  const double bw = a.field.wavelength / 5.0;
  Eigen::VectorXd g(kCutPoints);
  for (auto _ : state) {
    for (int k = 0; k < kCutPoints; ++k) g[k] = rtb::rf::gain_at(a.field, -4 * bw + k * (8 * bw / (kCutPoints - 1)), 0);
    benchmark::DoNotOptimize(g.data());
  }
}
BENCHMARK(BM_CutDirect)->Unit(benchmark::kMillisecond);

}  // namespace

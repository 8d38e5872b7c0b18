// Peak, beamwidth, sidelobes and pointing of a far-field pattern by direct summation (rf/pattern_figures.h).
#include "rf/pattern_figures.h"

#include <cmath>
#include <fmt/format.h>
#include <functional>

#include "core/error.h"

namespace rtb::rf {
namespace {

double to_db(double ratio) { return 10.0 * std::log10(ratio); }

// Maximum of g on [a, b] by golden section to `tol`.
double golden_max(const std::function<double(double)>& g, double a, double b, double tol) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a), gc = g(c), gd = g(d);
  while (b - a > tol) {
    if (gc > gd) {
      b = d; d = c; gd = gc; c = b - r * (b - a); gc = g(c);
    } else {
      a = c; c = d; gc = gd; d = a + r * (b - a); gd = g(d);
    }
  }
  return 0.5 * (a + b);
}

// Walks t = 0, step, 2 step, ... along a half-cut g(t) (t = offset from the peak) and fills the first null and
// sidelobe. `start`: the half-power offset, where g is already falling.
HalfCut walk_half_cut(const std::function<double(double)>& g, double start, double step, double limit, double peak,
                      double tol) {
  HalfCut h;
  double t = start, prev = g(t);
  // Down to the first local minimum.
  for (;;) {
    const double next = g(t + step);
    if (next > prev) break;
    t += step;
    prev = next;
    if (t > limit) return h;
  }
  h.null_offset = golden_max([&](double s) { return -g(s); }, std::max(start, t - step), t + step, tol);
  t = h.null_offset;
  prev = g(t);
  for (;;) {
    const double next = g(t + step);
    if (next < prev) break;
    t += step;
    prev = next;
    if (t > limit) return h;
  }
  h.sidelobe_offset = golden_max(g, std::max(h.null_offset, t - step), t + step, tol);
  h.sidelobe_db = to_db(g(h.sidelobe_offset) / peak);
  h.found = true;
  return h;
}

}  // namespace

PatternFigures pattern_figures(const ApertureField& a, double bw) {
  check_aperture(a);
  if (!(bw > 0) || !std::isfinite(bw) || 6.0 * bw >= 1.0)
    throw ConfigError(fmt::format("pattern figures: beamwidth lambda/D = {:.6g} must be in (0, 1/6)", bw));
  auto gain = [&](double u, double v) { return gain_at(a, u, v); };
  PatternFigures p;
  // Coarse scan on the 13 x 13 grid (one separable evaluation: a sine and cosine per sample and grid line, not per
  // grid point), then the compass search from the best grid point, its gain summed directly.
  Eigen::VectorXd line(13);
  for (int i = -6; i <= 6; ++i) line[i + 6] = 0.25 * bw * i;
  const Eigen::MatrixXd coarse = gain_grid_direct(a, line, line);
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  double gscan = -1;
  for (int i = 0; i < 13; ++i)
    for (int j = 0; j < 13; ++j)
      if (coarse(i, j) > gscan) { gscan = coarse(i, j); best = {line[i], line[j]}; }
  double gbest = gain(best.x(), best.y());
  for (double h = 0.125 * bw; h > 1e-7 * bw;) {
    bool moved = false;
    for (const auto& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)}) {
      const Eigen::Vector2d c = best + h * d;
      const double g = gain(c.x(), c.y());
      if (g > gbest) { gbest = g; best = c; moved = true; }
    }
    if (!moved) h *= 0.5;
  }
  p.peak_gain = gbest;
  p.peak_gain_dbi = to_db(gbest);
  p.peak_uv = best;
  const double limit = 6.0 * bw, tol = 1e-9 * bw;
  // Half-cuts: direction (du, dv) from the peak.
  const std::array<Eigen::Vector2d, 4> dirs{Eigen::Vector2d(-1, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, -1),
                                            Eigen::Vector2d(0, 1)};
  std::array<double, 4> half{};
  for (int c = 0; c < 4; ++c) {
    auto g = [&, c](double t) { const Eigen::Vector2d x = best + t * dirs[c]; return gain(x.x(), x.y()); };
    double lo = 0, hi = bw / 16;
    while (g(hi) > 0.5 * gbest) {
      lo = hi;
      hi += bw / 16;
      if (hi > limit)
        throw SolverError(fmt::format("pattern figures: the gain stays above half its peak {:.6g} dBi within 6 "
                                      "lambda/D of the peak; the pattern has no main beam", p.peak_gain_dbi));
    }
    while (hi - lo > 1e-12 * bw) {
      const double m = 0.5 * (lo + hi);
      (g(m) > 0.5 * gbest ? lo : hi) = m;
    }
    half[std::size_t(c)] = 0.5 * (lo + hi);
    p.cuts[std::size_t(c)] = walk_half_cut(g, half[std::size_t(c)], bw / 32, limit, gbest, tol);
  }
  p.hpbw_u = half[0] + half[1];
  p.hpbw_v = half[2] + half[3];
  const double deg = 180.0 / M_PI;
  p.hpbw_u_deg = (std::asin(best.x() + half[1]) - std::asin(best.x() - half[0])) * deg;
  p.hpbw_v_deg = (std::asin(best.y() + half[3]) - std::asin(best.y() - half[2])) * deg;
  for (const auto& c : p.cuts) {
    if (!c.found) continue;
    if (!p.sidelobe_found || c.sidelobe_db > p.first_sidelobe_db) p.first_sidelobe_db = c.sidelobe_db;
    p.sidelobe_found = true;
  }
  return p;
}

PatternComparison compare_with_ideal(const ApertureField& a, double bw) {
  return compare_with_ideal(a, bw, pattern_figures(ideal_aperture(a), bw));
}

PatternComparison compare_with_ideal(const ApertureField& a, double bw, const PatternFigures& ideal) {
  PatternComparison c;
  c.deformed = pattern_figures(a, bw);
  c.ideal = ideal;
  c.gain_loss_db = c.ideal.peak_gain_dbi - c.deformed.peak_gain_dbi;
  const double deg = 180.0 / M_PI;
  c.pointing_error_deg = {(std::asin(c.deformed.peak_uv.x()) - std::asin(c.ideal.peak_uv.x())) * deg,
                          (std::asin(c.deformed.peak_uv.y()) - std::asin(c.ideal.peak_uv.y())) * deg};
  return c;
}

}  // namespace rtb::rf

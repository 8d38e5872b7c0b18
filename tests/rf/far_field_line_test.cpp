// The far field along a line by the phase recurrence (rf/far_field.h far_field_along_line) against direct
// summation at every direction (far_field_at): equal at each seed (the same terms in the same order), and within
// the recurrence's drift bound in between, stated in rf/far_field.h.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "rf/far_field.h"
#include "tests/rf/disc_quadrature.h"

namespace rtb::rf {
namespace {

constexpr double kU = std::numeric_limits<double>::epsilon() / 2;  // unit round-off 2^-53

// The bound of rf/far_field.h for the line (origin + t direction) over `a`, plus the rounding per term of the two
// exact evaluations the recurrence is compared through, the seed's (whose terms it carries) and the direct one at
// the direction: each term's phase k (u x + v y - delta), of modulus <= phi_max, is rounded to within 4 u phi_max,
// and sincos adds 2 sqrt(2) u, so twice that; both summations of N terms add at most N u sum |w| each (recursive summation, Higham,
// "Accuracy and Stability of Numerical Algorithms", 2nd ed., 2002, Sec. 4.2).
double line_bound(const ApertureField& a, const Eigen::Vector2d& origin, const Eigen::Vector2d& d, double t0, double dt,
                  int n, double ob) {
  const double k = 2.0 * M_PI / a.wavelength;
  double step = 0, phase = 0, sum_w = 0;
  for (Eigen::Index i = 0; i < a.x.size(); ++i) {
    step = std::max(step, std::abs(k * dt * (d.x() * a.x[i] + d.y() * a.y[i])));
    for (double t : {t0, t0 + (n - 1) * dt}) {
      const Eigen::Vector2d uv = origin + t * d;
      phase = std::max(phase, std::abs(k * (uv.x() * a.x[i] + uv.y() * a.y[i] - a.path_error[i])));
    }
    sum_w += std::abs(a.amplitude[i] * a.area[i]);
  }
  const double drift = (kLineReseed - 1) * (std::sqrt(5.0) + 2 * std::sqrt(2.0) + 4 * step);
  const double direct = 2 * (4 * phase + 2 * std::sqrt(2.0));  // the seed's terms and the direct one's
  return ob * (drift + direct + 2.0 * double(a.x.size())) * kU * sum_w;
}

// Three samples far apart (large phase steps): the summation round-off is negligible, so the bound is tested on
// the drift itself, over 1000 directions (15 reseeds).
TEST(RfFarFieldLine, RecurrenceDriftWithinItsBound) {
  ApertureField a;
  a.x = Eigen::Vector3d(2.4, -1.7, 0.3);
  a.y = Eigen::Vector3d(-0.9, 2.2, 1.1);
  a.amplitude = Eigen::Vector3d(1.0, 0.6, 0.8);
  a.area = Eigen::Vector3d(0.01, 0.02, 0.015);
  a.path_error = Eigen::Vector3d(3e-5, -1e-5, 2e-6);
  a.wavelength = 1.6e-3;
  const Eigen::Vector2d origin(-0.01, 0.004), d(0.6, 0.8);
  const double t0 = -0.002, dt = 2.3e-5;
  const int n = 1000;
  const Eigen::VectorXcd f = far_field_along_line(a, origin, d, t0, dt, n);
  ASSERT_EQ(f.size(), n);
  for (int m = 0; m < n; ++m) {
    const Eigen::Vector2d uv = origin + (t0 + m * dt) * d;
    const std::complex<double> direct = far_field_at(a, uv.x(), uv.y());
    if (m % kLineReseed == 0) {
      EXPECT_EQ(f[m], direct) << "seed " << m;  // the same terms, the same order
    } else {
      const double ob = 0.5 * (1 + std::sqrt(1 - uv.squaredNorm()));
      EXPECT_LE(std::abs(f[m] - direct), line_bound(a, origin, d, t0, dt, n, ob)) << "direction " << m;
    }
  }
}

// A tapered disc with a surface error, a 321-point cut over +-4 lambda/D (the main job's cuts): gain within the
// bound on F (|G1 - G2| <= scale (2 |F| e + e^2) for |F1 - F2| <= e) and equal at the seeds.
TEST(RfFarFieldLine, CutGainMatchesDirectSummation) {
  const double lambda = 1.6e-3, diameter = 5.0, bw = lambda / diameter;
  auto a = test::disc_aperture(diameter, lambda, [](double r) { return 1.0 - 0.5 * r * r / 6.25; });
  a.path_error = 3e-5 * (a.x.array() * a.y.array() / 6.25).sin().matrix() + 1e-5 * a.x / 2.5;
  const Eigen::Vector2d origin(0.1 * bw, -0.05 * bw);
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)}) {
    const int n = 321;
    const double t0 = -4 * bw, dt = 8 * bw / (n - 1);
    const Eigen::VectorXd g = gain_along_line(a, origin, d, t0, dt, n);
    const double scale = gain_at(a, 0, 0) / std::norm(far_field_at(a, 0, 0));
    for (int m = 0; m < n; ++m) {
      const Eigen::Vector2d uv = origin + (t0 + m * dt) * d;
      const double direct = gain_at(a, uv.x(), uv.y());
      if (m % kLineReseed == 0) {
        EXPECT_EQ(g[m], direct);
        continue;
      }
      const double ob = 0.5 * (1 + std::sqrt(1 - uv.squaredNorm()));
      const double e = line_bound(a, origin, d, t0, dt, n, ob), f = std::sqrt(direct / scale);
      // The scale's own ratio is exact to a few u: 1e-14 relative covers it.
      EXPECT_NEAR(g[m], direct, scale * (2 * f * e + e * e) + 1e-14 * direct) << "direction " << m;
    }
  }
}

TEST(RfFarFieldLine, DirectionOutsideTheHemisphereIsConfigError) {
  auto a = test::disc_aperture(1.0, 1e-3, [](double) { return 1.0; }, 4, 8);
  EXPECT_THROW(far_field_along_line(a, Eigen::Vector2d(0.9, 0), Eigen::Vector2d(1, 0), 0, 0.05, 4), ConfigError);
}

}  // namespace
}  // namespace rtb::rf

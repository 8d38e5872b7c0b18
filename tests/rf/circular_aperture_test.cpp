// Circular apertures against their closed-form patterns: the uniform disc (Airy pattern 2 J1(x) / x,
// x = pi D u / lambda: first null at j_{1,1} / pi = 1.2197 lambda/D, first sidelobe -17.57 dB at x = j_{2,1},
// HPBW 1.029 lambda/D; C. A. Balanis, "Antenna Theory", 4th ed., 2016, Sec. 12.7 and Table 12.2), the
// parabolic taper 1 - (r/a)^2 (-24.6 dB sidelobe, HPBW 1.27 lambda/D, taper efficiency 0.75) and the
// parabolic taper on a pedestal C + (1 - C)(1 - (r/a)^2)^n (W. L. Stutzman and G. A. Thiele, "Antenna Theory and
// Design", 3rd ed., 2012, Sec. 7.5: pattern C Lambda_1(x) + (1 - C) Lambda_{n+1}(x) / (n + 1) with
// Lambda_nu(x) = Gamma(nu + 1) (2/x)^nu J_nu(x), taper efficiency
// (C + (1 - C)/(n + 1))^2 / (C^2 + 2C(1 - C)/(n + 1) + (1 - C)^2/(2n + 1))); and the FFT against direct summation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "rf/far_field.h"
#include "rf/pattern_figures.h"
#include "tests/rf/disc_quadrature.h"

namespace rtb::rf {
namespace {

// D = 1000 lambda: the obliquity factor (1 + cos theta)/2 = 1 - u^2/4 + O(u^4) then changes the pattern within
// 6 lambda/D (u <= 0.006) by at most 9e-6 relative (8e-5 dB), and its slope moves the peak and the nulls by
// less than 1e-9 lambda/D; these bounds enter the tolerances below.
constexpr double kLambda = 0.001, kD = 1.0, kBw = kLambda / kD;

double lambda_fn(int nu, double x) {  // Gamma(nu + 1) (2/x)^nu J_nu(x)
  return std::tgamma(nu + 1.0) * std::pow(2.0 / x, nu) * std::cyl_bessel_j(double(nu), x);
}

TEST(RfCircularAperture, UniformDiscMatchesTheAiryPattern) {
  const auto a = test::disc_aperture(kD, kLambda, [](double) { return 1.0; });
  const auto p = pattern_figures(a, kBw);
  // Directivity of a uniform aperture 4 pi A / lambda^2 = (pi D / lambda)^2; the quadrature integrates the
  // constant exactly, so only round-off of the 2560-term sum remains (< 1e-12 relative).
  EXPECT_NEAR(p.peak_gain / std::pow(M_PI * kD / kLambda, 2), 1.0, 1e-12);
  // Peak on boresight by symmetry; the compass search stops at a step of 1e-7 lambda/D, and round-off of the
  // gain (1e-13 relative) against its curvature (~2.8 per (lambda/D)^2) resolves the peak to 2e-7 lambda/D.
  EXPECT_NEAR(p.peak_uv.x() / kBw, 0.0, 1e-6);
  EXPECT_NEAR(p.peak_uv.y() / kBw, 0.0, 1e-6);
  const double j11 = 3.8317059702075123, j21 = 5.1356223018406826;  // zeros of J1, J2 (Abramowitz-Stegun 9.5)
  const double sidelobe_exact = 20.0 * std::log10(std::fabs(2.0 * std::cyl_bessel_j(1.0, j21) / j21));
  for (const auto& c : p.cuts) {
    ASSERT_TRUE(c.found);
    // The textbook figures, quoted to their last digit: +-half a unit of it (plus the obliquity, 8e-5 dB).
    EXPECT_NEAR(c.null_offset / kBw, 1.2197, 0.5e-4);
    EXPECT_NEAR(c.sidelobe_db, -17.57, 0.005 + 8e-5);
    // The exact values: the null and the sidelobe are located to 1e-9 lambda/D by golden section; the sidelobe
    // level (a maximum: first-order insensitive to its position) to round-off and the obliquity.
    EXPECT_NEAR(c.null_offset / kBw, j11 / M_PI, 1e-8);
    EXPECT_NEAR(c.sidelobe_offset / kBw, j21 / M_PI, 1e-5);  // a maximum: located to sqrt(1e-13 / curvature)
    EXPECT_NEAR(c.sidelobe_db, sidelobe_exact, 1e-4);
  }
  EXPECT_NEAR(p.hpbw_u / kBw, 1.029, 0.5e-3);  // quoted to 4 digits
  EXPECT_NEAR(p.hpbw_v / kBw, 1.029, 0.5e-3);
  EXPECT_NEAR(p.first_sidelobe_db, sidelobe_exact, 1e-4);
}

TEST(RfCircularAperture, ParabolicTaperMatchesTheTextbook) {
  const double a = 0.5 * kD;
  const auto f = test::disc_aperture(kD, kLambda, [a](double r) { return 1.0 - (r / a) * (r / a); });
  const auto p = pattern_figures(f, kBw);
  // Taper efficiency 0.75 exactly (the quadrature integrates the polynomials exactly): round-off only.
  EXPECT_NEAR(p.peak_gain / std::pow(M_PI * kD / kLambda, 2), 0.75, 1e-12);
  // Balanis Table 12.2 / Stutzman and Thiele: -24.6 dB and 1.27 lambda/D, quoted to 3 digits.
  EXPECT_NEAR(p.first_sidelobe_db, -24.6, 0.05);
  EXPECT_NEAR(p.hpbw_u / kBw, 1.27, 0.005);
  EXPECT_NEAR(p.hpbw_v / kBw, 1.27, 0.005);
}

TEST(RfCircularAperture, ParabolicOnPedestalMatchesItsClosedForm) {
  const double a = 0.5 * kD, c = std::pow(10.0, -10.0 / 20.0);  // -10 dB edge
  for (int n : {1, 2}) {
    const auto f = test::disc_aperture(kD, kLambda, [a, c, n](double r) {
      return c + (1.0 - c) * std::pow(1.0 - (r / a) * (r / a), n);
    });
    const auto p = pattern_figures(f, kBw);
    const double eta = std::pow(c + (1 - c) / (n + 1), 2) /
                       (c * c + 2 * c * (1 - c) / (n + 1) + (1 - c) * (1 - c) / (2 * n + 1));
    EXPECT_NEAR(p.peak_gain / std::pow(M_PI * kD / kLambda, 2), eta, 1e-12) << "n = " << n;  // exact quadrature
    // The closed-form pattern's first sidelobe, found here independently: scan x in steps of 0.01 past the first
    // null, refine the maximum by 60 golden-section steps (x to 1e-12).
    auto pat = [c, n](double x) { return c * lambda_fn(1, x) + (1 - c) * lambda_fn(n + 1, x) / (n + 1); };
    const double p0 = c + (1 - c) / (n + 1);
    double x = 0.01;
    while (pat(x + 0.01) < pat(x)) x += 0.01;  // down to the first null (sign change of the derivative of |F|)
    while (std::fabs(pat(x + 0.01)) > std::fabs(pat(x))) x += 0.01;
    double lo = x - 0.01, hi = x + 0.01;
    for (int i = 0; i < 60; ++i) {
      const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      if (std::fabs(pat(m1)) > std::fabs(pat(m2))) hi = m2;
      else lo = m1;
    }
    const double sll = 20.0 * std::log10(std::fabs(pat(0.5 * (lo + hi))) / p0);
    // RTB's sidelobe to round-off of the gain (1e-13 relative, 1e-12 dB) plus the obliquity (8e-5 dB).
    EXPECT_NEAR(p.first_sidelobe_db, sll, 1e-4) << "n = " << n;
  }
}

TEST(RfCircularAperture, FftEqualsDirectSummationOnCellCentres) {
  // Samples on the centres of a 64 x 64 grid of cells (a staircase disc, amplitude tapered): the FFT then sums
  // exactly the same terms as direct summation, so the two agree to the round-off of a 4096-term sum.
  const double lambda = 0.01, cell = 0.05;
  ApertureField f;
  std::vector<double> xs, ys, as;
  for (int i = -24; i <= 24; ++i)
    for (int j = -24; j <= 24; ++j) {
      const double x = i * cell, y = j * cell, r2 = x * x + y * y;
      if (r2 > 1.2 * 1.2) continue;
      xs.push_back(x); ys.push_back(y); as.push_back(1.0 - 0.5 * r2 / 1.44 + 0.1 * x);
    }
  const Eigen::Index n = Eigen::Index(xs.size());
  f.x = Eigen::Map<Eigen::VectorXd>(xs.data(), n);
  f.y = Eigen::Map<Eigen::VectorXd>(ys.data(), n);
  f.amplitude = Eigen::Map<Eigen::VectorXd>(as.data(), n);
  f.area = Eigen::VectorXd::Constant(n, cell * cell);
  f.path_error = 0.002 * f.x.array().square();  // a phase error, to make the pattern asymmetric in neither way
  f.wavelength = lambda;
  const auto fft = gain_grid_fft(f, cell, 64);
  const auto direct = gain_grid_direct(f, fft.u, fft.v);
  EXPECT_LT((fft.gain - direct).cwiseAbs().maxCoeff(), 1e-10 * direct.maxCoeff());
  EXPECT_THROW(gain_grid_fft(f, cell, 48), ConfigError);  // 48 cells of 5 cm cover +-1.15 m < 1.2 m
}

TEST(RfCircularAperture, BadApertureIsAConfigError) {
  auto f = test::disc_aperture(kD, kLambda, [](double) { return 1.0; }, 4, 8);
  f.area[3] = -1;
  EXPECT_THROW(pattern_figures(f, kBw), ConfigError);
  f.area[3] = 1;
  f.path_error[2] = std::nan("");
  EXPECT_THROW(check_aperture(f), ConfigError);
}

}  // namespace
}  // namespace rtb::rf

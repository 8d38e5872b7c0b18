// A path error linear across the aperture, delta = alpha x + beta y, multiplies the aperture field by
// exp(-j k (alpha x + beta y)): by the shift theorem of the radiation integral the pattern is the ideal one
// moved to (u, v) = (alpha, beta), so the beam points exactly there with the same peak gain (Stutzman and
// Thiele, "Antenna Theory and Design", 3rd ed., 2012, Sec. 3.3, the phased aperture).
#include <gtest/gtest.h>

#include <cmath>

#include "rf/pattern_figures.h"
#include "tests/rf/disc_quadrature.h"

namespace rtb::rf {
namespace {

TEST(RfBeamSteering, LinearPathErrorSteersTheBeamByItsSlope) {
  const double lambda = 0.001, d = 1.0, bw = lambda / d, a = 0.5 * d;
  auto f = test::disc_aperture(d, lambda, [a](double r) { return 1.0 - 0.7 * (r / a) * (r / a); });
  const double alpha = 0.7 * bw, beta = -0.3 * bw;
  f.path_error = alpha * f.x + beta * f.y;
  const auto c = compare_with_ideal(f, bw);
  // Peak at (alpha, beta): the compass search resolves a peak to 2e-7 lambda/D (round-off 1e-13 of the gain
  // against its curvature ~2.5 per (lambda/D)^2), and the obliquity factor 1 - u^2/4 pulls the peak towards
  // boresight by u (lambda/D)^2 / (4 x 2.5) < 1e-7 lambda/D at D = 1000 lambda: 1e-6 lambda/D covers both.
  EXPECT_NEAR(c.deformed.peak_uv.x(), alpha, 1e-6 * bw);
  EXPECT_NEAR(c.deformed.peak_uv.y(), beta, 1e-6 * bw);
  EXPECT_NEAR(c.ideal.peak_uv.norm(), 0.0, 1e-6 * bw);
  // The pointing error in degrees is asin(alpha), asin(beta): to the same 1e-6 lambda/D, in degrees.
  const double deg = 180 / M_PI;
  EXPECT_NEAR(c.pointing_error_deg.x(), std::asin(alpha) * deg, 1e-6 * bw * deg);
  EXPECT_NEAR(c.pointing_error_deg.y(), std::asin(beta) * deg, 1e-6 * bw * deg);
  // Same peak gain, up to the obliquity at |u| = 0.76e-3: (1 - u^2/4)^2 = 1 - 2.9e-7, i.e. 1.3e-6 dB.
  EXPECT_NEAR(c.gain_loss_db, 0.0, 2e-6);
  // Same beam shape: in u the half-power width is that of the ideal pattern (a shift), to the bisection
  // (1e-12 lambda/D) and the obliquity's distortion (relative u^2/4 ~ 1e-7).
  EXPECT_NEAR(c.deformed.hpbw_u, c.ideal.hpbw_u, 1e-6 * bw);
  EXPECT_NEAR(c.deformed.first_sidelobe_db, c.ideal.first_sidelobe_db, 1e-4);
}

}  // namespace
}  // namespace rtb::rf

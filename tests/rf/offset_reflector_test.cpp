// The offset paraboloid (rf/reflector_aperture.h with the aperture centre off the axis): its rim, the cut of the
// paraboloid by a circular cylinder parallel to the axis, is seen from the focus as a circular cone about the
// bisector of the rim's extreme angles theta_L = 2 atan((h - D/2) / 2F) and theta_U = 2 atan((h + D/2) / 2F), with
// half-angle (theta_U - theta_L) / 2 (the map from a ray's direction to its aperture point, r = 2F tan(psi/2), is a
// stereographic projection, which maps circles to circles: A. W. Rudge and N. A. Adatia, "Offset-parabolic-reflector
// antennas: a review", Proc. IEEE 66(12), 1978). So the spillover efficiency is the share of the feed's power
// inside that cone, an integral over the focal sphere independent of the surface sampling the code sums over.
// Also: the path error of a uniform axial shift is -dz (1 + cos psi) with psi from the paraboloid's axis (not the
// feed's), and the ideal offset surface radiates its peak exactly on the axis however asymmetric its illumination.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "rf/feed_illumination.h"
#include "rf/pattern_figures.h"
#include "rf/reflector_aperture.h"
#include "tests/rf/disc_quadrature.h"

namespace rtb::rf {
namespace {

// An offset geometry in the style of a satellite reflector: F = 2 m, a 2 m aperture centred h = 1.6 m off the
// axis (lower rim 0.6 m from it) in the direction 30 deg from x.
constexpr double kF = 2.0, kD = 2.0, kH = 1.6, kBeta = M_PI / 6;

// The offset aperture disc sampled by disc_quadrature.h's product rule, lifted onto the paraboloid (surface area
// = aperture area / cos(psi/2) = area sqrt(1 + R^2 / 4F^2), R the distance from the axis), plus `rim` points of
// zero area on the rim circle at the angles the code averages the edge illumination over.
ReflectorSurface offset_paraboloid(double frequency, double taper, int n_r, int n_phi, int rim = 0) {
  const auto disc = test::disc_aperture(kD, 1.0, [](double) { return 1.0; }, n_r, n_phi);
  const Eigen::Vector2d c(kH * std::cos(kBeta), kH * std::sin(kBeta));
  ReflectorSurface s;
  const Eigen::Index n = disc.x.size();
  s.position.resize(n + rim, 3);
  s.area.resize(n + rim);
  for (Eigen::Index i = 0; i < n + rim; ++i) {
    const double phi = 2.0 * M_PI * (double(i - n) + 0.5) / rim;
    const double x = c.x() + (i < n ? disc.x[i] : 0.5 * kD * std::cos(phi));
    const double y = c.y() + (i < n ? disc.y[i] : 0.5 * kD * std::sin(phi));
    const double r2 = x * x + y * y;
    s.position.row(i) << x, y, r2 / (4 * kF);
    s.area[i] = i < n ? disc.area[i] * std::sqrt(1 + r2 / (4 * kF * kF)) : 0.0;
  }
  s.normal_displacement = Eigen::VectorXd::Zero(n + rim);
  s.focal_length = kF;
  s.aperture_centre = c;
  s.aperture_diameter = kD;
  s.frequency = frequency;
  s.edge_taper_db = taper;
  return s;
}

// The direction from the focus at angle psi from the paraboloid's axis (towards the vertex, -z), tilted towards the
// offset direction.
Eigen::Vector3d ray(double psi) { return {std::sin(psi) * std::cos(kBeta), std::sin(psi) * std::sin(kBeta), -std::cos(psi)}; }

// The feed's power in the rim's cone: (1 / 4 pi) int G_f dOmega in the cone's own polar coordinates (t from its axis,
// s about it), Gauss-Legendre in t times the uniform rule in s (periodic). The integrand is analytic on the cone (the
// feed axis is 2 deg from the cone's axis, so cos(gamma) > 0 there).
double power_in_rim_cone(double q, const Eigen::Vector3d& feed_axis) {
  const double tl = 2 * std::atan((kH - 0.5 * kD) / (2 * kF)), tu = 2 * std::atan((kH + 0.5 * kD) / (2 * kF));
  const Eigen::Vector3d w = ray(0.5 * (tl + tu));
  const Eigen::Vector3d a1 = ray(0.5 * (tl + tu) + 0.5 * M_PI), a2 = w.cross(a1);
  Eigen::VectorXd t, wt;
  test::gauss_legendre(48, 0.5 * (tu - tl), t, wt);
  const int ns = 256;
  double p = 0;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    for (int k = 0; k < ns; ++k) {
      const double s = 2 * M_PI * k / ns;
      const Eigen::Vector3d d = std::cos(t[i]) * w + std::sin(t[i]) * (std::cos(s) * a1 + std::sin(s) * a2);
      const double gamma = std::atan2(d.cross(feed_axis).norm(), d.dot(feed_axis));
      p += feed_power_gain(CosQFeed{q}, gamma) / (4 * M_PI) * std::sin(t[i]) * wt[i] * 2 * M_PI / ns;
    }
  }
  return p;
}

TEST(RfOffsetReflector, SpilloverIsTheFeedPowerInTheRimCone) {
  // The feed points at the surface point above the aperture centre (rf/reflector_aperture.h).
  const Eigen::Vector3d feed_axis = ray(2 * std::atan(kH / (2 * kF)));
  for (double taper : {-8.0, -12.0, -18.0}) {
    const auto coarse = reflector_aperture(offset_paraboloid(54e9, taper, 40, 64));
    const auto fine = reflector_aperture(offset_paraboloid(54e9, taper, 80, 128));
    EXPECT_EQ(coarse.feed_q, fine.feed_q);  // set by the rim alone, not by the sampling
    const double reference = power_in_rim_cone(fine.feed_q, feed_axis);
    // Both sides are product rules on analytic integrands (the surface side: G_f / rho^2 over the disc, rho >= F;
    // the sphere side: G_f over the cone), which converge geometrically: the 40 x 64 rule already agrees with the
    // 80 x 128 one to round-off of the 2560-term sum (~1e-14), and the cone's 48 x 256 rule likewise. 1e-12 is the
    // round-off of both sums with a factor 100 of margin; a wrong solid angle per point (the surface area instead
    // of the projected one, larger by 1 / cos(psi/2) = 1.01 .. 1.2 over this aperture) would miss by per cent.
    EXPECT_NEAR(coarse.spillover_efficiency, fine.spillover_efficiency, 1e-12) << taper;
    EXPECT_NEAR(fine.spillover_efficiency, reference, 1e-12) << taper;
    EXPECT_GT(fine.spillover_efficiency, 0.5);
    EXPECT_LT(fine.spillover_efficiency, 1.0);
  }
}

TEST(RfOffsetReflector, EdgeIlluminationIsTheRimMeanInDb) {
  // 360 rim points at the angles of the code's rim mean: their field relative to the feed's peak field at the
  // aperture centre's surface point, sqrt(G_f(0) / 4 pi) / rho_c, averaged in dB, is the asked edge illumination.
  const int rim = 360;
  for (double taper : {-10.0, -14.0}) {
    const auto s = offset_paraboloid(54e9, taper, 8, 16, rim);
    const auto r = reflector_aperture(s);
    const Eigen::Vector3d c(s.aperture_centre.x(), s.aperture_centre.y(), s.aperture_centre.squaredNorm() / (4 * kF));
    const double centre = std::sqrt(2 * (2 * r.feed_q + 1) / (4 * M_PI)) / (c - Eigen::Vector3d(0, 0, kF)).norm();
    const auto& a = r.field.amplitude;
    double mean_db = 0, spread = 0;
    for (Eigen::Index i = a.size() - rim; i < a.size(); ++i) mean_db += 20 * std::log10(a[i] / centre) / rim;
    for (Eigen::Index i = a.size() - rim; i < a.size(); ++i) spread = std::max(spread, std::abs(20 * std::log10(a[i] / centre) - mean_db));
    EXPECT_NEAR(mean_db, taper, 1e-10) << taper;  // round-off of a 360-term mean of logs
    // Offset, the rim is not uniformly illuminated (the feed axis is not the rim cone's axis): a real spread.
    EXPECT_GT(spread, 0.1) << taper;
  }
}

TEST(RfOffsetReflector, AxialShiftPathIsMeasuredFromTheParaboloidAxis) {
  auto s = offset_paraboloid(54e9, -12, 12, 24);
  const double dz = 1e-5;
  for (Eigen::Index i = 0; i < s.position.rows(); ++i) {
    const double r2 = s.position(i, 0) * s.position(i, 0) + s.position(i, 1) * s.position(i, 1);
    s.normal_displacement[i] = dz / std::sqrt(1 + r2 / (4 * kF * kF));  // dz n_z, n_z = cos(psi/2)
  }
  const auto r = reflector_aperture(s);
  for (Eigen::Index i = 0; i < s.position.rows(); ++i) {
    const Eigen::Vector3d p = s.position.row(i).transpose() - Eigen::Vector3d(0, 0, kF);
    const double cos_psi = -p.z() / p.norm();
    EXPECT_NEAR(r.field.path_error[i], -dz * (1 + cos_psi), 1e-15);  // round-off of a few operations on 1e-5
  }
}

TEST(RfOffsetReflector, IdealSurfacePeaksOnTheAxisAndALinearPathSteersIt) {
  // 150 GHz: D = 1000 lambda, as in beam_steering_test.cpp. With zero phase and positive amplitudes |F(u, v)| <=
  // F(0, 0) (triangle inequality; the obliquity factor is largest at boresight), so the peak is on the axis
  // however asymmetric the offset illumination; a linear path error moves it by its slope (shift theorem). The
  // peak search resolves 2e-7 lambda/D and the obliquity pulls a steered peak by < 1e-7 lambda/D: 1e-6 lambda/D.
  const double lambda = kSpeedOfLight / 150e9, bw = lambda / kD;
  auto f = reflector_aperture(offset_paraboloid(150e9, -12, 40, 64)).field;
  const double alpha = -0.6 * bw, beta = 0.4 * bw;
  f.path_error = alpha * f.x + beta * f.y;
  const auto c = compare_with_ideal(f, bw);
  EXPECT_NEAR(c.ideal.peak_uv.norm(), 0.0, 1e-6 * bw);
  EXPECT_NEAR(c.deformed.peak_uv.x(), alpha, 1e-6 * bw);
  EXPECT_NEAR(c.deformed.peak_uv.y(), beta, 1e-6 * bw);
  // The same peak gain to the obliquity at |u| = 0.72e-3 rad: (1 - u^2/4)^2 = 1 - 2.6e-7, 1.2e-6 dB.
  EXPECT_NEAR(c.gain_loss_db, 0.0, 2e-6);
}

}  // namespace
}  // namespace rtb::rf

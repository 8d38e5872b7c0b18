// The paraboloid's geometrical-optics aperture field with a cos^q feed (Stutzman and Thiele, "Antenna Theory
// and Design", 3rd ed., 2012, Sec. 7.5): the spillover efficiency of a centred paraboloid is
// 1 - cos^(2q+1)(theta_e), theta_e = 2 atan(D / (4F)) the rim angle (the feed's power beyond the rim); the edge
// illumination is what was asked; a uniform axial shift dz of the surface (normal component dz cos(psi/2))
// changes the path by -2 dz cos^2(psi/2) = -dz (1 + cos psi) (Ruze 1966).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "rf/feed_illumination.h"
#include "rf/reflector_aperture.h"
#include "tests/rf/disc_quadrature.h"

namespace rtb::rf {
namespace {

// Points of the design paraboloid over the aperture disc by the product quadrature of disc_quadrature.h; the
// surface area of a point is its aperture area / cos(psi/2). The rim itself is added as one point of zero area.
ReflectorSurface centred_paraboloid(double d, double f, double frequency, double taper) {
  const auto disc = test::disc_aperture(d, 1.0, [](double) { return 1.0; });
  ReflectorSurface s;
  const Eigen::Index n = disc.x.size();
  s.position.resize(n + 1, 3);
  s.area.resize(n + 1);
  for (Eigen::Index i = 0; i <= n; ++i) {
    const double x = i < n ? disc.x[i] : 0.5 * d, y = i < n ? disc.y[i] : 0.0, r2 = x * x + y * y;
    s.position.row(i) << x, y, r2 / (4 * f);
    s.area[i] = i < n ? disc.area[i] * std::sqrt(1 + r2 / (4 * f * f)) : 0.0;  // 1 / cos(psi/2)
  }
  s.normal_displacement = Eigen::VectorXd::Zero(n + 1);
  s.focal_length = f;
  s.aperture_diameter = d;
  s.frequency = frequency;
  s.edge_taper_db = taper;
  return s;
}

TEST(RfReflectorFeed, SpilloverAndEdgeIlluminationOfACentredParaboloid) {
  const double d = 5.0, f = 4.0;  // the default antenna's D and F
  const double theta_e = 2 * std::atan(d / (4 * f));
  for (double taper : {-8.0, -12.0, -18.0}) {
    const auto r = reflector_aperture(centred_paraboloid(d, f, 54e9, taper));
    // Spillover: the quadrature of a smooth rational function of r (poles at r = +-2jF, far from [0, D/2])
    // converges geometrically; 40 Gauss points leave round-off (1e-13).
    EXPECT_NEAR(r.spillover_efficiency, 1 - std::pow(std::cos(theta_e), 2 * r.feed_q + 1), 1e-12) << taper;
    // Edge illumination of the rim point (the last) against the vertex's field 1 / F sqrt(G_f(0) / 4 pi):
    // centred, every rim point has the same angle, so the rim mean is exact: round-off.
    const auto& a = r.field.amplitude;
    const double centre = std::sqrt(2 * (2 * r.feed_q + 1) / (4 * M_PI)) / f;
    EXPECT_NEAR(20 * std::log10(a[a.size() - 1] / centre), taper, 1e-10) << taper;
  }
}

TEST(RfReflectorFeed, AxialShiftChangesThePathByOnePlusCosPsi) {
  auto s = centred_paraboloid(5.0, 4.0, 54e9, -12);
  const double dz = 1e-5;
  for (Eigen::Index i = 0; i < s.position.rows(); ++i) {
    const double r2 = s.position(i, 0) * s.position(i, 0) + s.position(i, 1) * s.position(i, 1);
    s.normal_displacement[i] = dz / std::sqrt(1 + r2 / 64.0);  // dz n_z, n_z = cos(psi/2)
  }
  const auto r = reflector_aperture(s);
  for (Eigen::Index i = 0; i < s.position.rows(); i += 97) {
    const Eigen::Vector3d p = s.position.row(i).transpose() - Eigen::Vector3d(0, 0, 4.0);
    const double cos_psi = -p.z() / p.norm();
    EXPECT_NEAR(r.field.path_error[i], -dz * (1 + cos_psi), 1e-15);  // round-off of a few operations on 1e-5
  }
}

TEST(RfReflectorFeed, BadInputIsAConfigErrorNamingTheKey) {
  auto s = centred_paraboloid(5.0, 4.0, 54e9, -12);
  s.edge_taper_db = -0.5;  // weaker than the spreading loss alone (-0.68 dB at F/D = 0.8)
  try {
    reflector_aperture(s);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("edge_taper_db"), std::string::npos);
  }
  s.edge_taper_db = -12;
  s.frequency = 0;
  EXPECT_THROW(reflector_aperture(s), ConfigError);
  s.frequency = 54e9;
  s.area.resize(3);
  EXPECT_THROW(reflector_aperture(s), ConfigError);
  EXPECT_EQ(feed_power_gain(CosQFeed{3}, 0.5 * M_PI + 0.1), 0.0);  // nothing behind the feed
}

}  // namespace
}  // namespace rtb::rf

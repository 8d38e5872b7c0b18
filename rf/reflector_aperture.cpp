// Geometrical-optics aperture field of a paraboloid fed from its focus (rf/reflector_aperture.h).
#include "rf/reflector_aperture.h"

#include <Eigen/Geometry>
#include <cmath>
#include <fmt/format.h>

#include "core/error.h"
#include "rf/feed_illumination.h"

namespace rtb::rf {
namespace {

void check_positive(double v, const char* key, const char* unit) {
  if (!(v > 0) || !std::isfinite(v))
    throw ConfigError(fmt::format("reflector: {} = {:.6g} {} must be a finite number > 0", key, v, unit));
}

Eigen::Vector3d on_paraboloid(double x, double y, double f) { return {x, y, (x * x + y * y) / (4.0 * f)}; }

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

ReflectorAperture reflector_aperture(const ReflectorSurface& s) {
  check_positive(s.focal_length, "focal_length", "m");
  check_positive(s.aperture_diameter, "aperture_diameter", "m");
  check_positive(s.frequency, "frequency", "Hz");
  const Eigen::Index n = s.position.rows();
  if (n == 0) throw ConfigError("reflector: no surface points");
  if (s.normal_displacement.size() != n || s.area.size() != n)
    throw ConfigError(fmt::format("reflector: {} points but {} normal displacements and {} areas; give one of each "
                                  "per point", n, s.normal_displacement.size(), s.area.size()));
  if (!s.position.allFinite() || !s.normal_displacement.allFinite() || !s.area.allFinite() ||
      !s.aperture_centre.allFinite())
    throw ConfigError("reflector: a position, normal displacement, area or the aperture centre is not finite");
  const double f = s.focal_length;
  const Eigen::Vector3d focus(0, 0, f);
  const Eigen::Vector3d centre = on_paraboloid(s.aperture_centre.x(), s.aperture_centre.y(), f);
  const Eigen::Vector3d axis = (centre - focus).normalized();  // the feed's axis
  const double rho_c = (centre - focus).norm();
  // Edge illumination over the rim (360 points): the mean of 20 log10 cos(theta) and of the spreading loss.
  const int rim = 360;
  double log_cos = 0, spreading = 0;
  for (int j = 0; j < rim; ++j) {
    const double phi = 2.0 * M_PI * (j + 0.5) / rim;
    const Eigen::Vector3d p = on_paraboloid(s.aperture_centre.x() + 0.5 * s.aperture_diameter * std::cos(phi),
                                            s.aperture_centre.y() + 0.5 * s.aperture_diameter * std::sin(phi), f);
    const double theta = angle_between(p - focus, axis);
    if (!(theta < 0.5 * M_PI))
      throw ConfigError(fmt::format("reflector: the rim is seen {:.6g} deg off the feed axis, behind the feed; "
                                    "reduce aperture_diameter or increase focal_length", theta * 180 / M_PI));
    log_cos += 20.0 * std::log10(std::cos(theta)) / rim;
    spreading += 20.0 * std::log10(rho_c / (p - focus).norm()) / rim;
  }
  ReflectorAperture out;
  out.feed_q = feed_exponent_for_edge_taper(s.edge_taper_db, log_cos, spreading);
  const CosQFeed feed{out.feed_q};
  const double lambda = kSpeedOfLight / s.frequency;
  ApertureField& a = out.field;
  a.wavelength = lambda;
  a.power = 1.0;
  a.x = s.position.col(0);
  a.y = s.position.col(1);
  a.amplitude.resize(n);
  a.path_error.resize(n);
  a.area.resize(n);
  double intercepted = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (s.area[i] < 0)
      throw ConfigError(fmt::format("reflector: area[{}] = {:.6g} m^2 is negative", i, s.area[i]));
    const Eigen::Vector3d r = s.position.row(i).transpose() - focus;
    const double rho = r.norm();
    const double psi = angle_between(r, -Eigen::Vector3d::UnitZ());  // from the axis, towards the vertex
    const double c2 = std::cos(0.5 * psi);
    const double g = feed_power_gain(feed, angle_between(r, axis));
    a.amplitude[i] = std::sqrt(g / (4.0 * M_PI)) / rho;
    a.area[i] = s.area[i] * c2;
    a.path_error[i] = -2.0 * s.normal_displacement[i] * c2;
    intercepted += g / (4.0 * M_PI) * a.area[i] / (rho * rho);  // the solid angle of the point: A cos(psi/2) / rho^2
  }
  out.spillover_efficiency = intercepted;
  out.ideal_gain = std::pow(M_PI * s.aperture_diameter / lambda, 2);
  check_aperture(a);
  return out;
}

}  // namespace rtb::rf

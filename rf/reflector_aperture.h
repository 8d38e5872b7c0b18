// The aperture field of a paraboloidal reflector fed from its focus, by geometrical optics (W. L. Stutzman and
// G. A. Thiele, "Antenna Theory and Design", 3rd ed., 2012, Sec. 7.5; C. A. Balanis, "Antenna Theory", 4th ed.,
// 2016, Sec. 15.4): a ray from the focus to a surface point at distance rho, seen at angle psi from the axis,
// reflects parallel to the axis and reaches the aperture plane with power density P G_f / (4 pi rho^2)
// (ray-tube conservation), over the projected area A cos(psi/2) (the paraboloid's normal makes the angle psi/2
// with its axis). A surface displaced by dn along its normal (towards the focus) shortens the path by
// 2 dn cos(psi/2) (J. Ruze, "Antenna tolerance theory - a review", Proc. IEEE 54(4), 1966).
// The geometry may be centred (the aperture circle about the axis) or offset (its centre at (x_c, y_c)): the
// feed points at the surface point above the aperture centre, and its cos^q exponent is set from the edge
// illumination averaged in dB over the rim (rf/feed_illumination.h).
// Assumptions: only the given points radiate (gaps between plates and anything outside them carry no field),
// no blockage by the feed or its struts, co-polar scalar field (no cross-polarisation, no depolarisation by the
// surface curvature), geometrical optics (the surface is many wavelengths across), the lateral shift of the
// reflected ray by a displaced point neglected (second order in dn / F).
#pragma once
#include <Eigen/Core>

#include "rf/far_field.h"

namespace rtb::rf {

struct ReflectorSurface {
  Eigen::MatrixX3d position;            // points on the design paraboloid z = (x^2 + y^2) / (4F) [m]
  Eigen::VectorXd normal_displacement;  // dn per point [m], positive towards the focus
  Eigen::VectorXd area;                 // tributary area on the surface per point [m^2]
  double focal_length = 0;              // F [m], > 0; the focus is (0, 0, F)
  Eigen::Vector2d aperture_centre = Eigen::Vector2d::Zero();  // (x_c, y_c) [m]; zero: centred geometry
  double aperture_diameter = 0;         // D [m] of the rim circle about the aperture centre
  double frequency = 0;                 // [Hz]
  double edge_taper_db = -12.0;         // edge illumination [dB], <= the spreading loss
};

struct ReflectorAperture {
  ApertureField field;        // power = 1 (the feed's): gains are absolute, spillover included
  double feed_q = 0;          // the cos^q exponent found for the edge taper
  double spillover_efficiency = 0;  // share of the feed's power the points intercept
  double ideal_gain = 0;      // 4 pi (pi D^2 / 4) / lambda^2, the uniform aperture's directivity [-]
};

inline constexpr double kSpeedOfLight = 299792458.0;  // [m/s], exact (SI definition)

// Throws ConfigError naming the offending item (sizes, non-finite values, F, D, frequency, edge taper).
ReflectorAperture reflector_aperture(const ReflectorSurface& surface);

}  // namespace rtb::rf

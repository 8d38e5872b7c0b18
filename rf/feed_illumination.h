// The feed of the reflector: a rotationally symmetric cos^q(theta) field pattern (power cos^2q), the standard
// model of a horn feed (W. L. Stutzman and G. A. Thiele, "Antenna Theory and Design", 3rd ed., 2012, Sec. 7.5:
// "cos^q feed"), normalised to unit radiated power: power gain G_f(theta) = 2 (2q + 1) cos^2q(theta) for
// theta < 90 deg and 0 behind the feed (the integral of cos^2q over the front hemisphere is 2 pi / (2q + 1)).
// Its parameter is the edge illumination: the aperture field at the rim relative to its centre, feed taper and
// spherical spreading loss (rho_centre / rho_rim) together, in dB (Stutzman and Thiele's "edge illumination",
// EI = FT + SL).
#pragma once

namespace rtb::rf {

struct CosQFeed {
  double q = 0;  // field exponent [-], >= 0
};

// Feed power gain G_f(theta) [-] relative to an isotropic radiator of the same power; theta [rad] from the feed
// axis. 0 for theta >= pi/2.
double feed_power_gain(const CosQFeed& feed, double theta);

// The exponent q that gives the edge illumination `edge_taper_db` (< 0, e.g. -12 dB) when the feed-taper part
// at the rim is `feed_log_cos` = mean over the rim of 20 log10 cos(theta_rim) [dB per unit q] and the spherical
// spreading part is `spreading_db` = mean over the rim of 20 log10(rho_centre / rho_rim) [dB]: edge illumination
// = q feed_log_cos + spreading_db, linear in q. Throws ConfigError naming "edge_taper_db" when the taper asked
// is weaker than the spreading loss alone (q would be negative) or not finite.
double feed_exponent_for_edge_taper(double edge_taper_db, double feed_log_cos, double spreading_db);

}  // namespace rtb::rf

// Antenna gain loss from surface error by Ruze's formula (J. Ruze, "Antenna tolerance theory - a review",
// Proc. IEEE 54(4), 1966): G / G0 = exp(-(4 pi eps / lambda)^2) for a random surface error of RMS eps
// (normal to the surface; for this shallow reflector, F/D = 0.8, the normal and half-path errors differ by at
// most cos(theta/2) >= 0.96 at the rim, neglected). Loss in dB = 10 log10(e) (4 pi eps f / c)^2.
#pragma once
#include <cmath>

namespace rtb::verify {

inline constexpr double kSpeedOfLight = 299792458.0;  // [m/s], exact (SI definition)

// Gain loss [dB, >= 0] of a surface with RMS error `rms` [m] at frequency `frequency` [Hz].
inline double ruze_gain_loss_db(double rms, double frequency) {
  const double phase = 4.0 * M_PI * rms * frequency / kSpeedOfLight;
  return 10.0 * std::log10(std::exp(1.0)) * phase * phase;
}

}  // namespace rtb::verify

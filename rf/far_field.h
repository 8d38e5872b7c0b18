// Far-field pattern of an aperture field by the aperture-field method (W. L. Stutzman and G. A. Thiele,
// "Antenna Theory and Design", 3rd ed., 2012, Sec. 7.2 and 9.6; C. A. Balanis, "Antenna Theory", 4th ed., 2016,
// Sec. 12.3): the radiation integral of a planar aperture field, here as a quadrature over samples i with
// real amplitude a_i, extra path length delta_i and projected area A_i,
//   F(u, v) = (1 + cos theta) / 2 * sum_i a_i A_i exp(-j k delta_i) exp(j k (u x_i + v y_i)),
// u = sin theta cos phi, v = sin theta sin phi, k = 2 pi / lambda, with the Huygens-source obliquity factor
// (1 + cos theta) / 2 (a linearly polarised aperture field; co-polar only, no cross-polarisation), and the gain
//   G(u, v) = 4 pi / lambda^2 |F(u, v)|^2 / P
// for a total power P (the feed's power for a reflector: gain including spillover; sum a_i^2 A_i: the
// aperture's directivity). The aperture plane is z = const, the pattern is about +z.
// Two evaluations: direct summation at any (u, v) or on a tensor grid (exact up to round-off, cost n_u n_v N),
// and FFT (FFTW3) on the grid u_m = m lambda / (n h), |m| <= n/2, after depositing each sample on the nearest
// centre of a square cell of side h (exact when the samples lie on the cell centres; otherwise each sample's
// phase is off by at most k (|u| + |v|) h / 2).
#pragma once
#include <Eigen/Core>
#include <complex>

namespace rtb::rf {

struct ApertureField {
  Eigen::VectorXd x, y;        // aperture coordinates of the samples [m]
  Eigen::VectorXd amplitude;   // real field amplitude a_i, power density a_i^2 [W/m^2 per unit power]
  Eigen::VectorXd path_error;  // extra path length delta_i [m] (a surface error; 0 for the ideal surface)
  Eigen::VectorXd area;        // projected (aperture-plane) area A_i [m^2], >= 0
  double wavelength = 0;       // lambda [m], > 0
  double power = 0;            // P [W]; 0: the aperture's own power sum a_i^2 A_i (gain = directivity)
};

// Throws ConfigError naming the first bad item (sizes that differ, a non-finite value, a negative area, no
// radiating area, a wavelength <= 0).
void check_aperture(const ApertureField& aperture);

// The same aperture with the path errors removed (the ideal surface).
ApertureField ideal_aperture(const ApertureField& aperture);

// F(u, v) and G(u, v) [-, linear] at one direction (u^2 + v^2 <= 1, else ConfigError).
std::complex<double> far_field_at(const ApertureField& aperture, double u, double v);
double gain_at(const ApertureField& aperture, double u, double v);

// F and G [-, linear] at the n equally spaced directions (u, v)_m = origin + (t0 + m dt) direction, m = 0 .. n-1 (a
// cut), by the phase recurrence: the phase of sample i advances by the constant k dt (d_u x_i + d_v y_i) per step,
// so its term is the previous one times r_i = exp(j k dt (d_u x_i + d_v y_i)) (one complex multiply per sample and
// step instead of a sine and cosine). Every kLineReseed-th direction (m = 0, kLineReseed, ...) is summed exactly as
// far_field_at sums it (the same terms in the same order, so the same number), which bounds the drift. Drift bound
// (u = 2^-53 the unit round-off): a rounded complex product is within sqrt(5) u of the exact one (Brent, Percival
// and Zimmermann, Math. Comp. 76, 2007), r_i from sincos is within 2 sqrt(2) u of its modulus-1 value, and the rounding
// of its phase k dt (d.x_i) adds 4 u |k dt (d.x_i)|; m steps from a seed therefore move each term by at most
// m (sqrt(5) + 2 sqrt(2) + 4 max_i |k dt (d.x_i)|) u |w_i| to first order, so
//   |F_recurrence - F_direct| <= (1 + cos theta) / 2 * (kLineReseed - 1) (5.1 + 4 max_i |k dt (d.x_i)|) u sum_i |w_i|
// beyond the two summations' own round-off and the rounding of the seed's terms, which the recurrence carries, and
// of the direct evaluation's (w_i = a_i A_i, tests/rf/far_field_line_test.cpp). `direction` need
// not be a unit vector; every direction must have u^2 + v^2 <= 1 (ConfigError otherwise).
inline constexpr int kLineReseed = 64;
Eigen::VectorXcd far_field_along_line(const ApertureField& aperture, const Eigen::Vector2d& origin,
                                      const Eigen::Vector2d& direction, double t0, double dt, int n);
Eigen::VectorXd gain_along_line(const ApertureField& aperture, const Eigen::Vector2d& origin,
                                const Eigen::Vector2d& direction, double t0, double dt, int n);

// Gain on the tensor grid (u_a, v_b) by direct summation [-, linear]: rows u, columns v.
Eigen::MatrixXd gain_grid_direct(const ApertureField& aperture, const Eigen::VectorXd& u, const Eigen::VectorXd& v);

struct FftPattern {
  Eigen::VectorXd u, v;   // the grid: m lambda / (n h), m = -n/2 .. n/2 - 1
  Eigen::MatrixXd gain;   // rows u, columns v [-, linear]
};

// Gain by FFT on an n x n grid (n even, >= 8) with cells of side `cell` [m]; the cells must cover the
// aperture: n cell >= the extent of the samples (ConfigError otherwise, naming the size needed).
FftPattern gain_grid_fft(const ApertureField& aperture, double cell, int n);

}  // namespace rtb::rf

// Test helper: a circular aperture of radius a sampled by a product quadrature, Gauss-Legendre in r (Golub and
// Welsch, "Calculation of Gauss quadrature rules", Math. Comp. 23, 1969) times the uniform rule in phi. For a
// pattern within 6 lambda/D of boresight, k u a <= 6 pi ~ 19: the phi rule with 64 points integrates
// exp(j k u r cos phi) to J0 up to the aliased term 2 J_64(19) ~ 1e-26, and 40 radial points integrate the
// entire function r J0(k u r) a(r) to ~1e-17 (its Taylor series is exhausted by degree 79). The quadrature is
// therefore the exact radiation integral to round-off.
#pragma once
#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>

#include "rf/far_field.h"

namespace rtb::rf::test {

// Gauss-Legendre nodes and weights on [0, a].
inline void gauss_legendre(int n, double a, Eigen::VectorXd& x, Eigen::VectorXd& w) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) j(i, i - 1) = j(i - 1, i) = i / std::sqrt(4.0 * i * i - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(j);
  x = (es.eigenvalues().array() + 1.0) * 0.5 * a;
  w = 2.0 * es.eigenvectors().row(0).transpose().array().square() * 0.5 * a;
}

// The aperture field a(r) on the disc of diameter `diameter` at wavelength `lambda`, path error 0.
inline ApertureField disc_aperture(double diameter, double lambda, const std::function<double(double)>& amplitude,
                                   int n_r = 40, int n_phi = 64) {
  Eigen::VectorXd r, wr;
  gauss_legendre(n_r, 0.5 * diameter, r, wr);
  ApertureField f;
  const int n = n_r * n_phi;
  f.x.resize(n); f.y.resize(n); f.amplitude.resize(n); f.area.resize(n);
  f.path_error = Eigen::VectorXd::Zero(n);
  f.wavelength = lambda;
  for (int i = 0; i < n_r; ++i)
    for (int k = 0; k < n_phi; ++k) {
      const int s = i * n_phi + k;
      const double phi = 2.0 * M_PI * k / n_phi;
      f.x[s] = r[i] * std::cos(phi);
      f.y[s] = r[i] * std::sin(phi);
      f.amplitude[s] = amplitude(r[i]);
      f.area[s] = wr[i] * r[i] * 2.0 * M_PI / n_phi;
    }
  return f;
}

}  // namespace rtb::rf::test

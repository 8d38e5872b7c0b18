// Ruze's law over random surfaces (J. Ruze, "Antenna tolerance theory - a review", Proc. IEEE 54(4), 1966): a
// surface error that is Gaussian with RMS eps and correlation length c << D gives the boresight gain
// G / G0 = exp(-sigma^2) + (1 - exp(-sigma^2)) sum_j w_j^2, sigma = 4 pi eps / lambda, where w_j is the share of
// the ideal boresight field sum in correlation cell j (Ruze's Eq. for the uncorrelated case: the second term,
// the scattered power, is his (2c / D)^2 correction, here exact for the cells of the test).
// Derivation of the scatter over seeds: with phases phi_j ~ N(0, sigma^2) independent per cell,
// S = sum_j w_j exp(j phi_j) = mu + X, mu = E exp(j phi) = exp(-sigma^2 / 2), E X = 0,
// E |S|^2 = mu^2 + (1 - mu^2) sum w_j^2; to first order |S|^2 - E|S|^2 = 2 mu Re X with
// Var(Re X) = sum w_j^2 Var(cos phi), Var(cos phi) = (1 + exp(-2 sigma^2)) / 2 - exp(-sigma^2); the second-order
// term |X|^2 - E|X|^2 has a standard deviation <= (1 - mu^2) sum w_j^2 (an exponential variable's), added.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "rf/far_field.h"

namespace rtb::rf {
namespace {

TEST(RfRuzeStatistics, RandomSurfaceReproducesRuzeWithinTheScatterOverSeeds) {
  const double lambda = 0.01, d = 1.0, h = d / 200;  // correlation cells of c = 10 h = D / 20: ~314 of them
  ApertureField f;
  std::vector<double> xs, ys;
  std::vector<int> patch;
  for (int i = -100; i < 100; ++i)
    for (int j = -100; j < 100; ++j) {
      const double x = (i + 0.5) * h, y = (j + 0.5) * h;
      if (x * x + y * y > 0.25 * d * d) continue;
      xs.push_back(x); ys.push_back(y);
      patch.push_back(((i + 100) / 10) * 20 + (j + 100) / 10);
    }
  const Eigen::Index n = Eigen::Index(xs.size());
  f.x = Eigen::Map<Eigen::VectorXd>(xs.data(), n);
  f.y = Eigen::Map<Eigen::VectorXd>(ys.data(), n);
  f.amplitude = Eigen::VectorXd::Ones(n);
  f.area = Eigen::VectorXd::Constant(n, h * h);
  f.path_error = Eigen::VectorXd::Zero(n);
  f.wavelength = lambda;
  const double g0 = gain_at(f, 0, 0);
  // w_j: share of the boresight sum per cell (uniform amplitude: the share of the area).
  std::vector<double> w(400, 0.0);
  for (Eigen::Index s = 0; s < n; ++s) w[std::size_t(patch[std::size_t(s)])] += 1.0 / double(n);
  double sum_w2 = 0;
  for (double x : w) sum_w2 += x * x;
  const double sigma2 = 0.5;                            // (4 pi eps / lambda)^2: a 2.17 dB Ruze loss
  const double eps = std::sqrt(sigma2) * lambda / (4 * M_PI);  // RMS normal error [m]; path error 2 eps g
  const double mu2 = std::exp(-sigma2);
  const double expected = mu2 + (1 - mu2) * sum_w2;
  const double var_cos = 0.5 * (1 + std::exp(-2 * sigma2)) - mu2;
  const double sd = 2 * std::sqrt(mu2) * std::sqrt(sum_w2 * var_cos) + (1 - mu2) * sum_w2;
  const int seeds = 40;
  std::vector<double> ratio;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng{std::uint64_t(seed)};
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<double> value(400);
    for (double& v : value) v = g(rng);
    for (Eigen::Index s = 0; s < n; ++s) f.path_error[s] = 2.0 * eps * value[std::size_t(patch[std::size_t(s)])];
    ratio.push_back(gain_at(f, 0, 0) / g0);
  }
  double mean = 0, var = 0;
  for (double r : ratio) mean += r / seeds;
  for (double r : ratio) var += (r - mean) * (r - mean) / (seeds - 1);
  // The mean over 40 seeds within 4 standard errors of its expectation (false alarm 6e-5 for a normal mean).
  EXPECT_NEAR(mean, expected, 4 * sd / std::sqrt(double(seeds)));
  // Ruze's exp(-sigma^2) itself: the same bound plus the scattered-power term his formula leaves out.
  EXPECT_NEAR(mean, std::exp(-sigma2), 4 * sd / std::sqrt(double(seeds)) + (1 - mu2) * sum_w2);
  // The scatter itself: the sample variance of 40 draws over the predicted one is chi-square(39) / 39, within
  // [0.46, 1.81] with probability 0.999; the first-order sd is an approximation, so [0.4, 2.0].
  EXPECT_GT(var / (sd * sd), 0.4);
  EXPECT_LT(var / (sd * sd), 2.0);
}

}  // namespace
}  // namespace rtb::rf

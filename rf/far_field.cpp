// Aperture-field far-field pattern by direct summation and by FFT (rf/far_field.h).
#include "rf/far_field.h"

#include <fftw3.h>

#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <vector>

#include "core/error.h"

namespace rtb::rf {
namespace {

using cd = std::complex<double>;

double total_power(const ApertureField& a) {
  return a.power > 0 ? a.power : (a.amplitude.array().square() * a.area.array()).sum();
}

// 4 pi / lambda^2 / P: gain per |F|^2.
double gain_scale(const ApertureField& a) { return 4.0 * M_PI / (a.wavelength * a.wavelength) / total_power(a); }

double obliquity(double u, double v) {
  const double s2 = u * u + v * v;
  if (!(s2 <= 1.0))
    throw ConfigError(fmt::format("direction (u, v) = ({:.6g}, {:.6g}): u^2 + v^2 must be <= 1", u, v));
  return 0.5 * (1.0 + std::sqrt(1.0 - s2));
}

// a_i A_i exp(-j k delta_i).
Eigen::VectorXcd weights(const ApertureField& a) {
  const double k = 2.0 * M_PI / a.wavelength;
  Eigen::VectorXcd w(a.x.size());
  for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = a.amplitude[i] * a.area[i] * std::polar(1.0, -k * a.path_error[i]);
  return w;
}

void check_finite(const Eigen::VectorXd& v, const char* what) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) throw ConfigError(fmt::format("aperture field: {}[{}] is not a finite number", what, i));
}

}  // namespace

void check_aperture(const ApertureField& a) {
  const Eigen::Index n = a.x.size();
  if (n == 0) throw ConfigError("aperture field: no samples; give at least one surface point");
  if (a.y.size() != n || a.amplitude.size() != n || a.path_error.size() != n || a.area.size() != n)
    throw ConfigError(fmt::format("aperture field: x has {} samples but y, amplitude, path_error, area have {}, "
                                  "{}, {}, {}; give one value of each per sample",
                                  n, a.y.size(), a.amplitude.size(), a.path_error.size(), a.area.size()));
  check_finite(a.x, "x");
  check_finite(a.y, "y");
  check_finite(a.amplitude, "amplitude");
  check_finite(a.path_error, "path_error");
  check_finite(a.area, "area");
  for (Eigen::Index i = 0; i < n; ++i)
    if (a.area[i] < 0) throw ConfigError(fmt::format("aperture field: area[{}] = {:.6g} m^2 is negative", i, a.area[i]));
  if (!(a.wavelength > 0) || !std::isfinite(a.wavelength))
    throw ConfigError(fmt::format("aperture field: wavelength {:.6g} m must be a finite number > 0", a.wavelength));
  if (!(a.power >= 0) || !std::isfinite(a.power))
    throw ConfigError(fmt::format("aperture field: power {:.6g} W must be >= 0 (0: the aperture's own)", a.power));
  if (!(total_power(a) > 0)) throw ConfigError("aperture field: no radiating area (every amplitude or area is 0)");
}

ApertureField ideal_aperture(const ApertureField& aperture) {
  ApertureField a = aperture;
  a.path_error.setZero();
  return a;
}

cd far_field_at(const ApertureField& a, double u, double v) {
  const double k = 2.0 * M_PI / a.wavelength, ob = obliquity(u, v);
  cd sum = 0;
  for (Eigen::Index i = 0; i < a.x.size(); ++i) {
    sum += a.amplitude[i] * a.area[i] * std::polar(1.0, k * (u * a.x[i] + v * a.y[i] - a.path_error[i]));
  }
  return ob * sum;
}

double gain_at(const ApertureField& a, double u, double v) { return std::norm(far_field_at(a, u, v)) * gain_scale(a); }

Eigen::VectorXcd far_field_along_line(const ApertureField& a, const Eigen::Vector2d& origin, const Eigen::Vector2d& d,
                                      double t0, double dt, int n) {
  if (n < 0) throw InternalError(fmt::format("far_field_along_line: {} directions", n));
  check_aperture(a);  // O(N) beside the O(n N) sum: arrays of unequal size would be read out of bounds
  const double k = 2.0 * M_PI / a.wavelength;
  const Eigen::Index N = a.x.size();
  // The terms of the current direction (re, im) and each sample's step factor r_i.
  const std::size_t ns = static_cast<std::size_t>(N);
  std::vector<double> zr(ns, 0.0), zi(ns, 0.0), rr(ns, 0.0), ri(ns, 0.0);
  for (Eigen::Index i = 0; i < N; ++i) {
    const cd r = std::polar(1.0, k * dt * (d.x() * a.x[i] + d.y() * a.y[i]));
    rr[std::size_t(i)] = r.real();
    ri[std::size_t(i)] = r.imag();
  }
  Eigen::VectorXcd out(n);
  for (int m = 0; m < n; ++m) {
    const double t = t0 + m * dt, u = origin.x() + t * d.x(), v = origin.y() + t * d.y(), ob = obliquity(u, v);
    if (m % kLineReseed == 0) {
      // A seed: far_field_at's own terms and sum.
      cd sum = 0;
      for (Eigen::Index i = 0; i < N; ++i) {
        const cd z = a.amplitude[i] * a.area[i] * std::polar(1.0, k * (u * a.x[i] + v * a.y[i] - a.path_error[i]));
        sum += z;
        zr[std::size_t(i)] = z.real();
        zi[std::size_t(i)] = z.imag();
      }
      out[m] = ob * sum;
    } else {
      double sr = 0, si = 0;
      for (std::size_t i = 0; i < ns; ++i) {
        const double xr = zr[i] * rr[i] - zi[i] * ri[i], xi = zr[i] * ri[i] + zi[i] * rr[i];
        zr[i] = xr;
        zi[i] = xi;
        sr += xr;
        si += xi;
      }
      out[m] = ob * cd(sr, si);
    }
  }
  return out;
}

Eigen::VectorXd gain_along_line(const ApertureField& a, const Eigen::Vector2d& origin, const Eigen::Vector2d& d,
                                double t0, double dt, int n) {
  const Eigen::VectorXcd f = far_field_along_line(a, origin, d, t0, dt, n);
  const double scale = gain_scale(a);
  Eigen::VectorXd g(n);
  for (int m = 0; m < n; ++m) g[m] = std::norm(f[m]) * scale;  // as gain_at: the same number at a seed
  return g;
}

Eigen::MatrixXd gain_grid_direct(const ApertureField& a, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  check_aperture(a);
  const double k = 2.0 * M_PI / a.wavelength;
  const Eigen::VectorXcd w = weights(a);
  Eigen::MatrixXcd f = Eigen::MatrixXcd::Zero(u.size(), v.size());
  // F = Ex diag(w) Ey^T in blocks of samples (Ex: n_u x block, Ey: n_v x block), so memory stays bounded.
  const Eigen::Index block = 2048, n = a.x.size();
  for (Eigen::Index s = 0; s < n; s += block) {
    const Eigen::Index m = std::min(block, n - s);
    Eigen::MatrixXcd ex(u.size(), m), ey(v.size(), m);
    for (Eigen::Index j = 0; j < m; ++j) {
      for (Eigen::Index r = 0; r < u.size(); ++r) ex(r, j) = w[s + j] * std::polar(1.0, k * u[r] * a.x[s + j]);
      for (Eigen::Index r = 0; r < v.size(); ++r) ey(r, j) = std::polar(1.0, k * v[r] * a.y[s + j]);
    }
    f.noalias() += ex * ey.transpose();
  }
  const double scale = gain_scale(a);
  Eigen::MatrixXd g(u.size(), v.size());
  for (Eigen::Index r = 0; r < u.size(); ++r)
    for (Eigen::Index c = 0; c < v.size(); ++c) {
      const double ob = obliquity(u[r], v[c]);
      g(r, c) = std::norm(f(r, c)) * ob * ob * scale;
    }
  return g;
}

FftPattern gain_grid_fft(const ApertureField& a, double cell, int n) {
  check_aperture(a);
  if (n < 8 || n % 2 != 0) throw ConfigError(fmt::format("FFT grid: n = {} must be even and >= 8", n));
  if (!(cell > 0) || !std::isfinite(cell)) throw ConfigError(fmt::format("FFT grid: cell {:.6g} m must be > 0", cell));
  // Cell index of each sample about the origin: x = (i - n/2) h, i = 0 .. n-1.
  const double extent = std::max(a.x.cwiseAbs().maxCoeff(), a.y.cwiseAbs().maxCoeff());
  if (extent + 0.5 * cell > 0.5 * n * cell - cell)
    throw ConfigError(fmt::format("FFT grid: {} cells of {:.6g} m cover +-{:.6g} m but the aperture reaches {:.6g} m; "
                                  "give n >= {}", n, cell, 0.5 * (n - 2) * cell, extent,
                                  2 * int(std::ceil(extent / cell + 1.5))));
  const Eigen::VectorXcd w = weights(a);
  struct Free {
    void operator()(void* p) const { fftw_free(p); }
  };
  const std::size_t nn = std::size_t(n) * std::size_t(n);
  std::unique_ptr<fftw_complex, Free> buf(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * nn)));
  if (!buf) throw std::bad_alloc();
  auto* data = reinterpret_cast<cd*>(buf.get());  // fftw_complex is layout-compatible with std::complex<double>
  for (std::size_t i = 0; i < nn; ++i) data[i] = 0;
  for (Eigen::Index s = 0; s < w.size(); ++s) {
    const long ix = std::lround(a.x[s] / cell) + n / 2, iy = std::lround(a.y[s] / cell) + n / 2;
    data[std::size_t(ix) * std::size_t(n) + std::size_t(iy)] += w[s];
  }
  // F(u_p, v_q) = sum_{ix,iy} w exp(+j 2 pi (p (ix - n/2) + q (iy - n/2)) / n): FFTW's backward transform.
  // FFTW_ESTIMATE: plans once without overwriting the data (no measurement runs).
  fftw_plan plan = fftw_plan_dft_2d(n, n, buf.get(), buf.get(), FFTW_BACKWARD, FFTW_ESTIMATE);
  if (!plan) throw InternalError("gain_grid_fft: FFTW could not plan the transform");
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  FftPattern out;
  out.u.resize(n);
  for (int m = 0; m < n; ++m) out.u[m] = double(m - n / 2) * a.wavelength / (double(n) * cell);
  out.v = out.u;
  out.gain.resize(n, n);
  const double scale = gain_scale(a);
  for (int p = 0; p < n; ++p) {
    for (int q = 0; q < n; ++q) {
      // Grid row p holds u_{p - n/2}: FFT bin (p - n/2) mod n. The origin shift (i - n/2) gives the factor
      // exp(-j pi (p' + q')) of modulus 1, so the gain needs no phase correction.
      const int bp = (p - n / 2 + n) % n, bq = (q - n / 2 + n) % n;
      const double u = out.u[p], v = out.v[q];
      const double ob = (u * u + v * v <= 1.0) ? obliquity(u, v) : 0.0;
      out.gain(p, q) = std::norm(data[std::size_t(bp) * std::size_t(n) + std::size_t(bq)]) * ob * ob * scale;
    }
  }
  return out;
}

}  // namespace rtb::rf

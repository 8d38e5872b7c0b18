// Levy's double Fourier series for the von Karman plate (see von_karman_series.h).
#include "verify/validation/von_karman_series.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/number_format.h"

namespace rtb::verify {

namespace {

// Units a = h = E = 1 (the solution depends on Q, b/a and nu only): the plate [0, 1] x [0, b], extended to the
// period [0, 2) x [0, 2b), w odd about every edge, F even.
class Galerkin {
 public:
  Galerkin(double b, double nu, InPlaneEdge edges, int terms)
      : b_(b), nu_(nu), edges_(edges), N_(terms), K_(8 * terms), D_(1.0 / (12 * (1 - nu * nu))) {
    const int M = 2 * N_ - 1;  // highest sine order of w
    const int P = 2 * M;       // highest cosine order of F
    alpha_.resize(N_);
    beta_.resize(N_);
    for (int k = 0; k < N_; ++k) {
      alpha_[k] = (2 * k + 1) * M_PI;
      beta_[k] = (2 * k + 1) * M_PI / b_;
    }
    Sx_.resize(K_, N_), Cx_.resize(K_, N_), Sy_.resize(K_, N_), Cy_.resize(K_, N_);
    for (int i = 0; i < K_; ++i) {
      const double x = 2.0 * i / K_, y = 2.0 * b_ * i / K_;
      for (int k = 0; k < N_; ++k) {
        Sx_(i, k) = std::sin(alpha_[k] * x), Cx_(i, k) = std::cos(alpha_[k] * x);
        Sy_(i, k) = std::sin(beta_[k] * y), Cy_(i, k) = std::cos(beta_[k] * y);
      }
    }
    // cosines and sines of F's orders p, q = 0..P (only even orders are excited; all are kept for simplicity)
    Fcx_.resize(K_, P + 1), Fcy_.resize(K_, P + 1), Fsx_.resize(K_, P + 1), Fsy_.resize(K_, P + 1);
    for (int i = 0; i < K_; ++i) {
      const double x = 2.0 * i / K_, y = 2.0 * b_ * i / K_;
      for (int p = 0; p <= P; ++p) {
        Fcx_(i, p) = std::cos(p * M_PI * x), Fsx_(i, p) = std::sin(p * M_PI * x);
        Fcy_(i, p) = std::cos(p * M_PI * y / b_), Fsy_(i, p) = std::sin(p * M_PI * y / b_);
      }
    }
    orders_ = Eigen::VectorXd::LinSpaced(P + 1, 0, P) * M_PI;
  }

  int unknowns() const { return N_ * N_; }
  double D() const { return D_; }
  double alpha(int k) const { return alpha_[k]; }
  double beta(int k) const { return beta_[k]; }

  // Membrane resultant terms h (F_yy w_xx + F_xx w_yy - 2 F_xy w_xy) projected on sin(alpha_m x) sin(beta_n y).
  Eigen::MatrixXd membrane_load(const Eigen::MatrixXd& W, double* Px_out = nullptr) const {
    const Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(alpha_.data(), N_);
    const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(beta_.data(), N_);
    const Eigen::MatrixXd wxx = -Sx_ * a.cwiseAbs2().asDiagonal() * W * Sy_.transpose();
    const Eigen::MatrixXd wyy = -Sx_ * W * c.cwiseAbs2().asDiagonal() * Sy_.transpose();
    const Eigen::MatrixXd wxy = Cx_ * a.asDiagonal() * W * c.asDiagonal() * Cy_.transpose();
    const Eigen::MatrixXd G = wxy.cwiseAbs2() - wxx.cwiseProduct(wyy);
    // cosine coefficients of G (exact: G has orders <= 2M, the grid resolves up to K - 1 = 8N - 1 > 4M)
    Eigen::MatrixXd Gpq = Fcx_.transpose() * G * Fcy_ / (double(K_) * K_);
    Gpq.row(0) *= 0.5;  // the mean (order 0) enters once, the others as pairs e^{+-i p x}
    Gpq.col(0) *= 0.5;
    Gpq *= 4;
    const Eigen::VectorXd ox = orders_, oy = orders_ / b_;
    Eigen::MatrixXd Bpq = Eigen::MatrixXd::Zero(Gpq.rows(), Gpq.cols());
    for (int p = 0; p < Gpq.rows(); ++p)
      for (int q = 0; q < Gpq.cols(); ++q) {
        const double k2 = ox[p] * ox[p] + oy[q] * oy[q];
        if (k2 > 0) Bpq(p, q) = Gpq(p, q) / (k2 * k2);  // the mean of G vanishes (Gauss: periodic curvature)
      }
    double Px = 0, Py = 0;
    if (edges_ == InPlaneEdge::Immovable) {
      // zero mean of u_x and v_y: P_x - nu P_y = <w_x^2> / 2, P_y - nu P_x = <w_y^2> / 2
      const Eigen::MatrixXd wx = Cx_ * a.asDiagonal() * W * Sy_.transpose();
      const Eigen::MatrixXd wy = Sx_ * W * c.asDiagonal() * Cy_.transpose();
      const double ex = 0.5 * wx.cwiseAbs2().mean(), ey = 0.5 * wy.cwiseAbs2().mean();
      Px = (ex + nu_ * ey) / (1 - nu_ * nu_);
      Py = (ey + nu_ * ex) / (1 - nu_ * nu_);
    }
    if (Px_out) *Px_out = Px;
    const Eigen::MatrixXd Fyy = Px * Eigen::MatrixXd::Ones(K_, K_) - Fcx_ * Bpq * oy.cwiseAbs2().asDiagonal() * Fcy_.transpose();
    const Eigen::MatrixXd Fxx = Py * Eigen::MatrixXd::Ones(K_, K_) - Fcx_ * ox.cwiseAbs2().asDiagonal() * Bpq * Fcy_.transpose();
    const Eigen::MatrixXd Fxy = Fsx_ * ox.asDiagonal() * Bpq * oy.asDiagonal() * Fsy_.transpose();
    const Eigen::MatrixXd H = Fyy.cwiseProduct(wxx) + Fxx.cwiseProduct(wyy) - 2 * Fxy.cwiseProduct(wxy);
    // sine coefficients over the period: 4 <H sin sin> (exact: orders <= 3M + M < K)
    return 4 * Sx_.transpose() * H * Sy_ / (double(K_) * K_);
  }

 private:
  double b_, nu_;
  InPlaneEdge edges_;
  int N_, K_;
  double D_;
  std::vector<double> alpha_, beta_;
  Eigen::MatrixXd Sx_, Cx_, Sy_, Cy_, Fcx_, Fcy_, Fsx_, Fsy_;
  Eigen::VectorXd orders_;
};

}  // namespace

VonKarmanSolution von_karman_simply_supported(double Q, double aspect, double nu, InPlaneEdge edges, int terms) {
  if (terms < 1 || !(aspect > 0) || !(nu > -1 && nu < 0.5) || !std::isfinite(Q))
    throw InternalError("von_karman_simply_supported: needs terms >= 1, aspect > 0, -1 < nu < 0.5, finite Q");
  const Galerkin g(aspect, nu, edges, terms);
  const int N = terms, n = g.unknowns();
  // bending stiffness D k^4 and the load's sine coefficients 16 q / (pi^2 m n) per term
  Eigen::MatrixXd bending(N, N), load(N, N);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      const double k2 = g.alpha(i) * g.alpha(i) + g.beta(j) * g.beta(j);
      bending(i, j) = g.D() * k2 * k2;
      load(i, j) = 16.0 / (M_PI * M_PI * (2 * i + 1) * (2 * j + 1));
    }
  auto residual = [&](const Eigen::VectorXd& w, double q) {
    const Eigen::Map<const Eigen::MatrixXd> W(w.data(), N, N);
    const Eigen::MatrixXd R = bending.cwiseProduct(W) - q * load - g.membrane_load(W);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(R.data(), n));
  };
  // Load continuation in 10 equal steps; at each, Newton's iteration with a central-difference Jacobian,
  // formed at the step's start and again only when an iteration contracts the residual by less than 10 times
  // (the chord method: its contraction rate is the Jacobian's change over the step). The residual is a cubic
  // polynomial of W, so the differences err by step^2 / 6 times its third derivative (1e-9 of the membrane term
  // at step 1e-4), which only slows the convergence.
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  const int steps = 10;
  double rel = 0;
  const double load_norm = Eigen::Map<const Eigen::VectorXd>(load.data(), n).norm() * std::abs(Q);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  auto jacobian = [&](double q) {
    Eigen::MatrixXd J(n, n);
    const double step = 1e-4;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd wp = w, wm = w;
      wp[k] += step, wm[k] -= step;
      J.col(k) = (residual(wp, q) - residual(wm, q)) / (2 * step);
    }
    lu.compute(J);
  };
  for (int s = 1; s <= steps; ++s) {
    const double q = Q * s / steps;
    double previous = std::numeric_limits<double>::infinity();
    for (int it = 0;; ++it) {
      const Eigen::VectorXd r = residual(w, q);
      rel = load_norm > 0 ? r.norm() / load_norm : r.norm();
      if (rel < 1e-12) break;
      if (it == 40)
        throw SolverError("von Karman series: Newton did not converge at Q = " + format_number(q, 6) +
                          " (residual " + format_number(rel) + " of the load)");
      if (it == 0 || rel > 0.1 * previous) jacobian(q);
      previous = rel;
      w -= lu.solve(r);
    }
  }
  VonKarmanSolution out;
  const Eigen::Map<const Eigen::MatrixXd> W(w.data(), N, N);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) out.centre_w_over_h += W(i, j) * ((i % 2) ? -1.0 : 1.0) * ((j % 2) ? -1.0 : 1.0);
  g.membrane_load(W, &out.mean_edge_stress_x);
  out.newton_residual = rel;
  return out;
}

}  // namespace rtb::verify

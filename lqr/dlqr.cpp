// Discrete LQR gain and closed-loop spectrum from the stabilising Riccati solution.
#include "lqr/dlqr.h"

#include "core/number_format.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <string>
#include <vector>

#include "core/error.h"
#include "lqr/dare.h"

namespace rtb::lqr {

LqrDesign dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
               const Eigen::MatrixXd& R) {
  const DareSolution dare = solve_dare(A, B, Q, R);
  LqrDesign d;
  d.S = dare.S;
  d.residual = dare.residual;
  d.riccati_path = dare.path;
  const Eigen::MatrixXd G = B.transpose() * d.S * B + 0.5 * (R + R.transpose());
  d.K = G.llt().solve(B.transpose() * d.S * A);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A - B * d.K, false);
  if (es.info() != Eigen::Success) throw SolverError("eigenvalues of A - BK did not converge");
  std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + es.eigenvalues().size());
  std::stable_sort(ev.begin(), ev.end(), [](auto a, auto b) { return std::abs(a) > std::abs(b); });
  d.closed_loop_eigenvalues = Eigen::Map<Eigen::VectorXcd>(ev.data(), static_cast<Eigen::Index>(ev.size()));
  if (!(std::abs(ev.front()) < 1.0))
    throw SolverError("the LQR closed loop A - BK is not stable (spectral radius " +
                      format_number(std::abs(ev.front()), 6) + "); the Riccati problem is too ill-conditioned");
  return d;
}

LqrDesign dlqr_adjustment(const Eigen::MatrixXd& Z, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  return dlqr(Eigen::MatrixXd::Identity(Z.rows(), Z.rows()), Z, Q, R);
}

}  // namespace rtb::lqr

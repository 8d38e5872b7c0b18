// Z = C K^-1 B with positive-definiteness check and condition number (see transfer_matrix.h).
#include "reflector/transfer_matrix.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <limits>

#include "core/error.h"
#include "core/number_format.h"

namespace rtb::reflector {

namespace {

std::string join(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s.push_back(',');
    s.append(std::to_string(v[i]));
  }
  return s;
}

}  // namespace

Eigen::MatrixXd transfer_matrix(const Eigen::MatrixXd& K, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                const std::string& what, const std::vector<int>& mode_numbers) {
  const Eigen::Index n = K.rows();
  if (n == 0 || K.cols() != n || B.rows() != n || C.cols() != n)
    throw InternalError(what + ": K is " + std::to_string(K.rows()) + "x" + std::to_string(K.cols()) + ", B has " +
                        std::to_string(B.rows()) + " rows, C has " + std::to_string(C.cols()) +
                        " columns; all must equal the number of modes");
  if (!K.allFinite() || !B.allFinite() || !C.allFinite()) throw ModelError(what + ": K, B or C has a non-finite entry");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (K + K.transpose()));
  const double lmin = eig.eigenvalues()(0), lmax = eig.eigenvalues()(n - 1);
  if (!(lmax > 0) || !(lmin > 1e-12 * lmax)) {
    Eigen::Index dominant = 0;
    eig.eigenvectors().col(0).cwiseAbs().maxCoeff(&dominant);
    const std::string mode = static_cast<size_t>(dominant) < mode_numbers.size()
                                 ? std::to_string(mode_numbers[static_cast<size_t>(dominant)])
                                 : std::to_string(dominant + 1);
    throw ModelError(what + ": stiffness K of modes " + join(mode_numbers) +
                     " is not positive definite: smallest eigenvalue " + format_number(lmin, 6) + " (largest " + format_number(lmax, 6) +
                     "), dominated by mode " + mode +
                     "; that mode has (almost) no bending curvature on the plate (rigid or translation): drop it "
                     "from the mode list");
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(K);
  return C * llt.solve(B);
}

double condition_number(const Eigen::MatrixXd& Z) {
  if (Z.size() == 0) throw ConfigError("condition number of an empty matrix");
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Z);
  const Eigen::VectorXd s = svd.singularValues();
  const double smax = s(0), smin = s(s.size() - 1);
  if (!(smax > 0) || !(smin > 1e-15 * smax)) return std::numeric_limits<double>::infinity();
  return smax / smin;
}

}  // namespace rtb::reflector

// Preconditions of the discrete algebraic Riccati equation A'SA - S - A'SB (B'SB + R)^-1 B'SA + Q = 0
// (paper Eq. 22 with A general): it has a unique symmetric stabilising solution S >= 0 when R > 0,
// Q >= 0, (A, B) is stabilisable and (A, Q^(1/2)) is detectable (Lancaster & Rodman, "Algebraic Riccati
// Equations", 1995, Thm. 13.1.3). Each check throws with a message naming the offending matrix and mode.
#pragma once
#include <Eigen/Core>

namespace rtb::lqr {

// Modes with |lambda| >= 1 - kMarginalMargin are treated as unstable or marginal by the PBH tests.
inline constexpr double kMarginalMargin = 1e-8;

// Dimensions and finiteness: A n x n, B n x m, Q n x n, R m x m, n >= 1, m >= 1, all entries finite.
// Throws rtb::ConfigError.
void check_riccati_dimensions(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R);

// What the weight check learnt about Q: its extreme eigenvalues and whether it is positive definite to the
// PBH rank threshold (lambda_min > sqrt(eps) lambda_max, the threshold of the A = I detectability test).
// A positive definite Q makes (A, Q) detectable for every A, so the PBH detectability test can be skipped.
struct WeightSpectrum {
  double q_min = 0.0;
  double q_max = 0.0;
  bool q_positive_definite = false;
};

// R symmetric positive definite, Q symmetric positive semidefinite. Throws rtb::ModelError. Costs two
// symmetric eigenvalue computations (no eigenvectors).
WeightSpectrum check_riccati_weights(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// PBH tests: rank [A - lambda I, B] = n and rank [A - lambda I; Q^(1/2)] = n for every eigenvalue lambda
// of A with |lambda| >= 1 (Hautus 1969). Throws rtb::ModelError; for A = I (the adjustment model
// X(k+1) = X(k) + Z U(k)) the message says that every mode is marginal.
void check_stabilisable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
void check_detectable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

// All four checks in order.
void check_riccati_problem(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

}  // namespace rtb::lqr

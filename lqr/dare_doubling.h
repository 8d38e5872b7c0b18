// The doubling path of the discrete Riccati solver: the stabilising solution of
// A'SA - S - A'SB (B'SB + R)^-1 B'SA + Q = 0 for any square A, any B, Q = Q' >= 0, R = R' > 0 whose
// symplectic pencil has no eigenvalue on the unit circle, by the structure-preserving doubling algorithm
// (SDA) of E. K.-W. Chu, H.-Y. Fan, W.-W. Lin and C.-S. Wang, "Structure-preserving algorithms for periodic
// discrete-time algebraic Riccati equations", Int. J. Control 77(8), 2004, Sec. 3 (the non-periodic case):
//     A_0 = A,  G_0 = B R^-1 B',  H_0 = Q,  W_k = I + G_k H_k,
//     A_k+1 = A_k W_k^-1 A_k,
//     G_k+1 = G_k + A_k W_k^-1 G_k A_k',
//     H_k+1 = H_k + A_k' H_k W_k^-1 A_k.
// H_k increases monotonically to S and A_k tends to 0; the error of H_k falls like rho^(2^k), rho the
// spectral radius of the closed loop A - BK (W.-W. Lin and S.-F. Xu, "Convergence analysis of
// structure-preserving doubling algorithms for Riccati-type matrix equations", SIAM J. Matrix Anal. Appl.
// 28(1), 2006, Thm. 3.1), so ten steps reach rounding level at rho = 0.9. W_k is invertible because G_k, H_k
// >= 0 make the eigenvalues of G_k H_k real and >= 0. Each step is one n x n LU and six n x n products
// (about 17 n^3 flops), against about 46 (2n)^3 = 368 n^3 flops for QZ with one set of Schur vectors on
// the 2n x 2n pencil of the Schur method (Golub & Van Loan, "Matrix Computations", 4th ed., 2013, Sec. 7.7.7).
#pragma once
#include <Eigen/Core>
#include <optional>

#include "lqr/dare.h"

namespace rtb::lqr {

// Runs SDA until the relative change of H_k is below 1e-13 (the error of the step before is then about the
// square of it, far below rounding), at most 64 steps. Q and R must already be checked and symmetric.
// Returns no solution (the caller falls back to the Schur path) when it does not converge, when an iterate
// is not finite, or when the closed loop A - BK is not strictly stable (|lambda| < 1 - kMarginalMargin).
// Fills S, stable_eigenvalues = eig(A - BK), residual, iterations; path = doubling, subspace_rcond = 1.
std::optional<DareSolution> solve_dare_doubling(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

}  // namespace rtb::lqr

// The Schur path of the discrete Riccati solver: the stabilising solution of
// A'SA - S - A'SB (B'SB + R)^-1 B'SA + Q = 0 for any A, B, Q = Q' >= 0, R = R' > 0 with (A, B)
// stabilisable and no unobservable mode of (A, Q) on the unit circle, by the deflating-subspace method of
// Van Dooren ("A generalized eigenvalue approach for solving Riccati equations", SIAM J. Sci. Stat.
// Comput. 2, 1981), the method of SLICOT SB02OD: the extended (2n+m) symplectic pencil is compressed to
// 2n x 2n, reduced to ordered generalized real Schur form with LAPACK dgges (QZ, eigenvalues inside the unit
// circle first) and S = U2 U1^-1 from the stable deflating subspace. R is never inverted.
#pragma once
#include <Eigen/Core>

#include "lqr/dare.h"

namespace rtb::lqr {

// Q and R must already be checked and symmetric (lqr/dare.h solve_dare does this). The weights are scaled
// by ||Q||_F (||R||_F when Q = 0) and, when the residual is still above 1e-13, once more by the computed
// ||S||_F, keeping the better solution. Throws rtb::ModelError when the pencil does not have n stable
// eigenvalues and rtb::SolverError when QZ fails or U1 is numerically singular. path = schur.
DareSolution solve_dare_schur(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R);

}  // namespace rtb::lqr

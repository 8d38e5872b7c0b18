// Closed-form stabilising solution of the discrete Riccati equation of the paper's adjustment plant
// x(k+1) = x(k) + Z u(k) (Eq. 19, A = I, B = Z square): with A = I the DARE (Eq. 22) reads
//     S B (B'SB + R)^-1 B'S = Q,                                                      (1)
// and for B square and invertible it has the solution
//     S = Y diag(x) Y',  Y = F^-T V,  x_i = (mu_i + sqrt(mu_i^2 + 4 mu_i)) / 2,        (2)
// where R = L L' (Cholesky), F = B L^-T and F'QF = V diag(mu) V' (symmetric eigendecomposition).
// Derivation (one congruence, then a scalar quadratic per eigenvalue): with W = B^-T R B^-1 = F^-T F^-1,
// B (B'SB + R)^-1 B' = (S + W)^-1, so (1) is S (S + W)^-1 S = Q. Substituting S = F^-T X F^-1 gives
// S + W = F^-T (X + I) F^-1 and F^-T X (X + I)^-1 X F^-1 = Q, i.e. X^2 (X + I)^-1 = M := F'QF. The left side
// is a function of X alone, so X = V diag(x) V' shares M's eigenvectors and x_i^2 / (x_i + 1) = mu_i, whose
// roots are x = (mu +- sqrt(mu^2 + 4 mu)) / 2. The closed loop is A - BK = I - B (B'SB + R)^-1 B'S
// = (S + W)^-1 W = F (X + I)^-1 F^-1, with eigenvalues 1 / (1 + x_i): it is strictly stable iff every
// x_i > 0, i.e. the + root with mu_i > 0 (M > 0, equivalently Q > 0 by Sylvester's law of inertia, the
// detectability condition for A = I). This is the stabilising solution, unique by Lancaster & Rodman,
// "Algebraic Riccati Equations" (1995), Thm. 13.1.3; the eigendecomposition is backward stable (Golub &
// Van Loan, "Matrix Computations", 4th ed., 2013, Sec. 8.1). The closed-loop eigenvalues 1/(1 + x_i) come
// for free, real and in (0, 1).
// Cost: Cholesky of R (m^3/3), two triangular solves and two products for M, the eigendecomposition (about
// 9 n^3), one LU of F and its solve with V, one product for S: no 2n x 2n pencil.
#pragma once
#include <Eigen/Core>
#include <optional>

#include "lqr/dare.h"

namespace rtb::lqr {

// The closed form (2) for A = I. Q = Q' >= 0 and R = R' > 0 must already be checked and symmetric (solve_dare
// does this). Returns no solution, so that the caller falls back to a general method, when B is not square,
// when F is numerically singular (reciprocal condition below n eps: B does not reach every state, or not to
// working precision) or when M has an eigenvalue <= 0 (Q singular: not detectable for A = I). The residual is
// that of dare_relative_residual with A = I; path = identity_closed_form, subspace_rcond = rcond(F).
std::optional<DareSolution> solve_dare_identity_closed_form(const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                                           const Eigen::MatrixXd& R);

}  // namespace rtb::lqr

// Modal analysis of the truth plant: the lowest natural frequencies and mass-normalised mode shapes of the
// undamped linear structure, the generalized symmetric eigenproblem K phi = omega^2 M phi (Bathe, Finite
// Element Procedures, 1996, Sec. 10.1) in the plant's generalized speeds, with K the tangent stiffness at the
// reference configuration and M Simbody's mass matrix. Solved with Spectra's Lanczos method in shift-invert
// mode about a small negative shift sigma, so that K - sigma M is positive definite and factorises even when
// K is singular (an under-constrained structure); its zero-frequency (rigid-body) modes are counted, not
// refused. Criteria in docs/modes.md. Pure Eigen interface.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "bodies/truth_plant.h"

namespace rtb::bodies {

struct ModalOptions {
  int count = 20;               // number of lowest modes wanted, rigid-body modes included
  double tolerance = 1e-10;     // Spectra's relative convergence tolerance on the shift-inverted eigenvalues
  int max_iterations = 1000;    // Spectra's restart limit
};

// The eigenproblem alone (pure linear algebra).
struct ModalSolution {
  Eigen::VectorXd eigenvalues;  // omega^2 [rad^2/s^2], ascending (rigid-body modes: round-off around 0)
  Eigen::MatrixXd vectors;      // columns phi_i with phi_i^T M phi_j = delta_ij
  double eigenvalue_scale = 0;  // lambda_ref = max_i K_ii / M_ii, a lower bound of the largest eigenvalue
  double shift = 0;             // sigma used (negative)
  double rigid_threshold = 0;   // eigenvalues below this are rigid-body modes
  int rigid_body_modes = 0;
  double max_residual = 0;      // max_i |K phi_i - lambda_i M phi_i| / (lambda_ref |M phi_i|)
  int iterations = 0;           // Spectra restarts
};

// Lowest `options.count` eigenpairs of K phi = lambda M phi; K symmetric positive semi-definite, M symmetric
// positive definite, both full (not triangular) storage. Throws ConfigError for a bad count, ModelError for
// a non-positive mass, SolverError when Spectra does not converge.
ModalSolution solve_lowest_modes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                                 const ModalOptions& options);

// Modes of a truth plant with their node motions.
struct ModalAnalysis {
  int dof = 0;
  Eigen::VectorXd eigenvalues;                 // omega^2 [rad^2/s^2]
  Eigen::VectorXd frequencies_hz;              // sqrt(max(omega^2, 0)) / (2 pi): rigid-body modes give 0
  Eigen::MatrixXd speeds;                      // M-orthonormal modes in generalized speeds (columns)
  std::vector<Eigen::MatrixX3d> translations;  // per mode: translation of every model node (rows) [m/sqrt(kg)]
  int rigid_body_modes = 0;
  double rigid_threshold = 0;                  // [rad^2/s^2]
  double max_residual = 0;
  double assemble_seconds = 0, solve_seconds = 0;
};

ModalAnalysis analyse_modes(TruthPlant& plant, const ModalOptions& options = {});

// Normal displacement of the nodes of plate `plate` (rows: plate mesh nodes) in every mode (columns):
// translation . surface normal (bodies/plate_mesher.h surface_normal).
Eigen::MatrixXd plate_normal_shapes(const StructureModel& model, int plate, const ModalAnalysis& modes);

}  // namespace rtb::bodies

// Lowest modes of the truth plant by shift-invert Lanczos (see modal_analysis.h; criteria in docs/modes.md).
#include "bodies/modal_analysis.h"

#include "core/number_format.h"

#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "bodies/plate_mesher.h"
#include "core/error.h"

namespace rtb::bodies {

namespace {

using SpMat = Eigen::SparseMatrix<double>;

// Spectra's shift-invert operator y = (K - sigma M)^-1 x, with a sparse Cholesky (LDL^T, AMD ordering) in
// place of Spectra's default SparseLU: K - sigma M is symmetric positive definite for sigma < 0.
class ShiftedCholesky {
 public:
  using Scalar = double;
  ShiftedCholesky(const SpMat& K, const SpMat& M) : K_(K), M_(M) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    const SpMat A = K_ - sigma * M_;
    ldlt_.compute(A);
    if (ldlt_.info() != Eigen::Success || (ldlt_.vectorD().array() <= 0).any()) {
      throw SolverError("modal analysis: K - sigma M (sigma = " + format_number(sigma, 6) +
                        ") is not positive definite; the stiffness has a negative direction (an unstable "
                        "configuration) or the mass matrix is singular");
    }
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, K_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, K_.rows());
    y = ldlt_.solve(x);
  }

 private:
  const SpMat& K_;
  const SpMat& M_;
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
};

// Shift as a fraction of lambda_ref: far above the round-off of K along rigid motions (measured: the rigid
// modes of a free plate at |lambda| <= 6e-19 lambda_ref, docs/modes.md) so that K - sigma M is safely
// definite, and below the lowest elastic eigenvalues met (9e-8 lambda_ref for the default antenna, 2.8e-7
// for a free plate), so that the lowest modes stay separated after the shift.
constexpr double kShiftFraction = 1e-10;
// Rigid-body threshold as a fraction of lambda_ref: seven decades above the measured round-off of rigid
// modes and four below the lowest elastic modes met.
constexpr double kRigidFraction = 1e-11;

}  // namespace

ModalSolution solve_lowest_modes(const SpMat& K, const SpMat& M, const ModalOptions& options) {
  const int n = int(K.rows());
  if (K.cols() != n || M.rows() != n || M.cols() != n) {
    throw ConfigError("modal analysis: K and M must be square and of the same size");
  }
  if (options.count < 1 || options.count >= n) {
    throw ConfigError("modal analysis: --count " + std::to_string(options.count) + " must lie in [1, " +
                      std::to_string(n - 1) + "] for a structure with " + std::to_string(n) + " degrees of freedom");
  }
  ModalSolution s;
  const Eigen::VectorXd kd = K.diagonal(), md = M.diagonal();
  for (int i = 0; i < n; ++i) {
    if (!(md[i] > 0)) {
      throw ModelError("modal analysis: mobility " + std::to_string(i) + " has no mass (M_ii = " +
                       format_number(md[i], 6) + "); give every node a mass and rotary inertia");
    }
    s.eigenvalue_scale = std::max(s.eigenvalue_scale, kd[i] / md[i]);
  }
  if (!(s.eigenvalue_scale > 0)) throw ModelError("modal analysis: the stiffness matrix is zero");
  s.shift = -kShiftFraction * s.eigenvalue_scale;
  s.rigid_threshold = kRigidFraction * s.eigenvalue_scale;

  ShiftedCholesky op(K, M);
  Spectra::SparseSymMatProd<double> bop(M);
  const int nev = options.count;
  const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  Spectra::SymGEigsShiftSolver<ShiftedCholesky, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      eigs(op, bop, nev, ncv, s.shift);
  // Deterministic starting vector: std::mt19937's output sequence is fixed by the C++ standard.
  std::mt19937 gen(20261214u);
  Eigen::VectorXd v0(n);
  for (int i = 0; i < n; ++i) v0[i] = double(gen()) / 4294967296.0 - 0.5;
  eigs.init(v0.data());
  int nconv = 0;
  try {  // Spectra reports a failed inner (tridiagonal) decomposition, on a non-finite Krylov basis, by an exception
    nconv = int(eigs.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                             Spectra::SortRule::SmallestAlge));
  } catch (const std::runtime_error& e) {
    throw SolverError(std::string("modal analysis: the eigensolver failed (") + e.what() +
                      "): the stiffness or mass matrix lost every digit; check the description's material and section "
                      "values");
  }
  s.iterations = int(eigs.num_iterations());
  if (eigs.info() != Spectra::CompInfo::Successful || nconv < nev) {
    throw SolverError("modal analysis: Spectra converged " + std::to_string(nconv) + " of " + std::to_string(nev) +
                      " modes in " + std::to_string(s.iterations) + " restarts; ask for fewer modes (--count)");
  }
  s.eigenvalues = eigs.eigenvalues();
  s.vectors = eigs.eigenvectors();
  // Unit modal mass and a fixed sign (largest component positive), then the residuals; the sparse products
  // with all modes at once (one pass over K and M for the block) rather than one product per mode.
  Eigen::MatrixXd MV = M * s.vectors;
  for (int i = 0; i < nev; ++i) {
    auto phi = s.vectors.col(i);
    double scale = 1.0 / std::sqrt(phi.dot(MV.col(i)));
    Eigen::Index k = 0;
    phi.cwiseAbs().maxCoeff(&k);
    if (phi[k] < 0) scale = -scale;
    phi *= scale;
    MV.col(i) *= scale;
  }
  const Eigen::MatrixXd KV = K * s.vectors;
  for (int i = 0; i < nev; ++i) {
    s.max_residual = std::max(s.max_residual, (KV.col(i) - s.eigenvalues[i] * MV.col(i)).norm() /
                                                  (s.eigenvalue_scale * MV.col(i).norm()));
    if (std::abs(s.eigenvalues[i]) < s.rigid_threshold) ++s.rigid_body_modes;
    if (!std::isfinite(s.eigenvalues[i]) || !s.vectors.col(i).allFinite()) {
      throw SolverError("modal analysis: mode " + std::to_string(i + 1) + " is not finite");
    }
  }
  return s;
}

ModalAnalysis analyse_modes(TruthPlant& plant, const ModalOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  plant.reset_configuration();
  const SpMat& K = plant.tangent_stiffness();
  const SpMat M = plant.mass_matrix();
  const auto t1 = clock::now();
  const ModalSolution s = solve_lowest_modes(K, M, options);
  ModalAnalysis a;
  a.dof = plant.dof();
  a.eigenvalues = s.eigenvalues;
  a.frequencies_hz = s.eigenvalues.cwiseMax(0.0).cwiseSqrt() / (2 * M_PI);
  for (int i = 0; i < int(a.frequencies_hz.size()); ++i) {
    if (std::abs(s.eigenvalues[i]) < s.rigid_threshold) a.frequencies_hz[i] = 0;
  }
  a.speeds = s.vectors;
  for (int i = 0; i < int(s.vectors.cols()); ++i) a.translations.push_back(plant.node_translations_of(s.vectors.col(i)));
  a.rigid_body_modes = s.rigid_body_modes;
  a.rigid_threshold = s.rigid_threshold;
  a.max_residual = s.max_residual;
  const auto t2 = clock::now();
  a.assemble_seconds = std::chrono::duration<double>(t1 - t0).count();
  a.solve_seconds = std::chrono::duration<double>(t2 - t1).count();
  return a;
}

Eigen::MatrixXd plate_normal_shapes(const StructureModel& model, int plate, const ModalAnalysis& modes) {
  if (plate < 0 || plate >= int(model.plate_nodes.size())) {
    throw ConfigError("plate index " + std::to_string(plate) + " is out of range");
  }
  const auto& ids = model.plate_nodes[plate];
  Eigen::MatrixXd w(ids.size(), modes.translations.size());
  for (int i = 0; i < int(ids.size()); ++i) {
    const Eigen::Vector3d& x = model.nodes[ids[i]].position;
    const Eigen::Vector3d nrm = surface_normal(model.spec.surface, x.x(), x.y());
    for (int j = 0; j < int(modes.translations.size()); ++j) w(i, j) = modes.translations[j].row(ids[i]).dot(nrm);
  }
  return w;
}

}  // namespace rtb::bodies

// The fast path of a campaign: the thermal deformations of many hours and seasons of one design from a few
// solves. A thermal load case is linear in its temperature rises ell = (node mean rises, node front-back
// differences, beam rises) (verify/thermal/thermal_load.h), and with linear elasticity the displacement is linear in
// the load: u(ell) = G ell. The loads of all the design's cases, the columns of L = [ell_1 .. ell_m], span a
// space of small dimension (the day's temperatures are a few smooth patterns): the thin SVD L = U S V^T
// truncated where s_k <= rel_tol s_1 gives r basis loads b_k = gamma_k U_k (gamma_k = s_k / sqrt(m): the RMS
// amplitude of that pattern over the cases); each is solved once on the truth plant (u_k), and then
// u_j = sum_k (U_k . ell_j / gamma_k) u_k (Eckart and Young, "The approximation of one matrix by another of lower
// rank", Psychometrika 1, 1936: the truncation leaves |ell_j - P ell_j| <= s_{r+1} <= rel_tol s_1). On the default
// antenna's equinox day rel_tol 1e-4 keeps 15 of 24 patterns with a largest displacement error of 2.7e-3 of the
// case's; 1e-6 keeps 23 with 3.4e-4, the superposition's own linearisation error (docs/campaigns.md).
// The truth plant is co-rotational, so superposition is exact only to first order in the rotations: the error
// is of the order of the quadratic response (docs/campaigns.md, "Fast path", gives the measured figure).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "bodies/static_solver.h"
#include "bodies/structure_model.h"

namespace rtb::verify {

struct ThermalSuperposition {
  int rank = 0;                          // basis solves used
  double rel_tol = 0;                    // the truncation threshold s_{r+1} / s_1 < rel_tol
  double largest_projection_residual = 0;  // max_j |ell_j - P ell_j| / |ell_j|
  Eigen::VectorXd singular_values;       // of L, all of them
  std::vector<bodies::ModelLoadCase> basis;      // the r basis loads b_k solved
  std::vector<Eigen::MatrixX3d> basis_displacement;  // u(b_k) per model node [m]
  Eigen::MatrixXd coefficients;          // r x cases: u_j = sum_k coefficients(k, j) u(b_k)

  // The superposed displacement of case j, per model node [m] (formed on demand: a year of cases would not fit
  // in memory as displacement fields).
  Eigen::MatrixX3d displacement(Eigen::Index j) const;
};

// The temperature-rise vector ell of a thermal load case.
Eigen::VectorXd thermal_load_vector(const bodies::ModelLoadCase& load);

// Superposed displacements of every case of `loads` (thermal load cases of `solver`'s plant, all with the same
// actuator voltages and no nodal loads; InternalError otherwise).
ThermalSuperposition superpose_thermal_cases(bodies::StaticSolver& solver, const std::vector<bodies::ModelLoadCase>& loads,
                                             double rel_tol = 1e-4);

}  // namespace rtb::verify

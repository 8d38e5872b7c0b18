// Thermal superposition (see thermal_superposition.h).
#include "verify/campaigns/thermal_superposition.h"

#include <Eigen/SVD>
#include <fmt/format.h>

#include <cmath>

#include "core/error.h"

namespace rtb::verify {

Eigen::VectorXd thermal_load_vector(const bodies::ModelLoadCase& load) {
  Eigen::VectorXd ell(load.node_dT_mean.size() + load.node_dT_diff.size() + load.beam_dT.size());
  ell << load.node_dT_mean, load.node_dT_diff, load.beam_dT;
  return ell;
}

ThermalSuperposition superpose_thermal_cases(bodies::StaticSolver& solver, const std::vector<bodies::ModelLoadCase>& loads,
                                             double rel_tol) {
  ThermalSuperposition out;
  out.rel_tol = rel_tol;
  if (loads.empty()) return out;
  const bodies::ModelLoadCase& first = loads.front();
  const Eigen::Index n = thermal_load_vector(first).size();
  Eigen::MatrixXd L(n, Eigen::Index(loads.size()));
  for (std::size_t j = 0; j < loads.size(); ++j) {
    const auto& lc = loads[j];
    if (!lc.loads.empty() || lc.node_dT_mean.size() != first.node_dT_mean.size() ||
        lc.node_dT_diff.size() != first.node_dT_diff.size() || lc.beam_dT.size() != first.beam_dT.size() ||
        lc.actuator_voltage.size() != first.actuator_voltage.size() ||
        (lc.actuator_voltage.size() > 0 && lc.actuator_voltage != first.actuator_voltage)) {
      throw InternalError(fmt::format("superpose_thermal_cases: case {} is not a thermal case of the same plant", j));
    }
    L.col(Eigen::Index(j)) = thermal_load_vector(lc);
  }
  Eigen::BDCSVD<Eigen::MatrixXd> svd(L, Eigen::ComputeThinU);
  const auto& s = svd.singularValues();
  int r = 0;
  while (r < s.size() && s(r) > rel_tol * s(0)) ++r;
  out.rank = r;
  out.singular_values = s;
  const Eigen::MatrixXd U = svd.matrixU().leftCols(r);
  // Basis load k at the RMS amplitude of its component over the cases, gamma_k = s_k / sqrt(m): a pattern that
  // contributes little is solved at a small amplitude, where the plant is linear.
  const Eigen::VectorXd gamma = s.head(r) / std::sqrt(double(L.cols()));
  const Eigen::MatrixXd C = gamma.cwiseInverse().asDiagonal() * (U.transpose() * L);  // r x m coefficients
  for (Eigen::Index j = 0; j < L.cols(); ++j) {
    const double norm = L.col(j).norm();
    if (norm > 0) {
      out.largest_projection_residual =
          std::max(out.largest_projection_residual, (L.col(j) - U * (U.transpose() * L.col(j))).norm() / norm);
    }
  }
  const Eigen::Index nn = first.node_dT_mean.size(), nd = first.node_dT_diff.size();
  for (int k = 0; k < r; ++k) {
    bodies::ModelLoadCase b = first;
    b.name = fmt::format("thermal_basis_{}", k);
    const Eigen::VectorXd bk = gamma(k) * U.col(k);
    b.node_dT_mean = bk.head(nn);
    b.node_dT_diff = bk.segment(nn, nd);
    b.beam_dT = bk.tail(first.beam_dT.size());
    out.basis_displacement.push_back(solver.solve(b).displacement);
    out.basis.push_back(std::move(b));
  }
  out.coefficients = C;
  return out;
}

Eigen::MatrixX3d ThermalSuperposition::displacement(Eigen::Index j) const {
  if (j < 0 || j >= coefficients.cols()) throw InternalError(fmt::format("superposed case {} out of range", j));
  const Eigen::Index nodes = basis_displacement.empty() ? 0 : basis_displacement.front().rows();
  Eigen::MatrixX3d u = Eigen::MatrixX3d::Zero(nodes, 3);
  for (int k = 0; k < rank; ++k) u += coefficients(k, j) * basis_displacement[std::size_t(k)];
  return u;
}

}  // namespace rtb::verify

// Test-only assembler for co-rotational MITC4 meshes (pure Eigen).
#include "shell_test_assembler.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <stdexcept>

#include "bodies/rotation_log.h"

namespace rtb::bodies::testing {

ShellMesh rectangular_mesh(double a, double b, int nx, int ny) {
  ShellMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.emplace_back(a * i / nx, b * j / ny, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n0 = j * (nx + 1) + i;
      m.quads.push_back({n0, n0 + 1, n0 + nx + 2, n0 + nx + 1});
    }
  return m;
}

ShellMesh macneal_harder_patch() {
  ShellMesh m;
  m.nodes = {{0.0, 0.0, 0.0},   {0.24, 0.0, 0.0},  {0.24, 0.12, 0.0}, {0.0, 0.12, 0.0},
             {0.04, 0.02, 0.0}, {0.18, 0.03, 0.0}, {0.16, 0.08, 0.0}, {0.08, 0.08, 0.0}};
  m.quads = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  return m;
}

NodeState rest_state(const ShellMesh& mesh) {
  NodeState s;
  s.u.assign(mesh.nodes.size(), Eigen::Vector3d::Zero());
  s.R.assign(mesh.nodes.size(), Eigen::Matrix3d::Identity());
  return s;
}

Assembled assemble(const ShellMesh& mesh, const ShellSection& s, const NodeState& state,
                   const std::vector<double>& dT_mean, const std::vector<double>& dT_diff) {
  const int n = 6 * static_cast<int>(mesh.nodes.size());
  Assembled out;
  out.f = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(mesh.quads.size() * 576);
  for (const auto& q : mesh.quads) {
    ShellElementInput in;
    std::array<Eigen::Vector3d, 4> u;
    for (int a = 0; a < 4; ++a) {
      in.X[a] = mesh.nodes[q[a]];
      u[a] = state.u[q[a]];
      in.R[a] = state.R[q[a]];
      in.dT_mean[a] = dT_mean.empty() ? 0.0 : dT_mean[q[a]];
      in.dT_diff[a] = dT_diff.empty() ? 0.0 : dT_diff[q[a]];
    }
    const ElementResult24 r = shell_mitc4_from_displacements(s, in, u);
    out.energy += r.energy;
    for (int a = 0; a < 4; ++a) {
      out.f.segment<6>(6 * q[a]) += r.f.segment<6>(6 * a);
      for (int b = 0; b < 4; ++b)
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) trip.emplace_back(6 * q[a] + i, 6 * q[b] + j, r.K(6 * a + i, 6 * b + j));
    }
  }
  out.K.resize(n, n);
  out.K.setFromTriplets(trip.begin(), trip.end());
  return out;
}

Eigen::VectorXd uniform_surface_load(const ShellMesh& mesh, const Eigen::Matrix<double, 6, 1>& per_area) {
  Eigen::VectorXd F = Eigen::VectorXd::Zero(6 * static_cast<int>(mesh.nodes.size()));
  const double g = 1.0 / std::sqrt(3.0);
  const double xs[4] = {-1, 1, 1, -1}, es[4] = {-1, -1, 1, 1};
  for (const auto& e : mesh.quads) {
    for (double eta : {-g, g})
      for (double xi : {-g, g}) {
        Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
        for (int i = 0; i < 4; ++i) {
          const Eigen::Vector3d& p = mesh.nodes[e[i]];
          J(0, 0) += 0.25 * xs[i] * (1 + eta * es[i]) * p.x();
          J(0, 1) += 0.25 * xs[i] * (1 + eta * es[i]) * p.y();
          J(1, 0) += 0.25 * es[i] * (1 + xi * xs[i]) * p.x();
          J(1, 1) += 0.25 * es[i] * (1 + xi * xs[i]) * p.y();
        }
        for (int i = 0; i < 4; ++i)
          F.segment<6>(6 * e[i]) += per_area * 0.25 * (1 + xi * xs[i]) * (1 + eta * es[i]) * J.determinant();
      }
  }
  return F;
}

namespace {

// Solve K_ff u_f = r_f with the listed DOFs removed; returns the full-size increment (zero at fixed DOFs).
Eigen::VectorXd solve_free(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& r, const std::vector<bool>& fixed) {
  const int n = static_cast<int>(r.size());
  std::vector<int> map(n, -1);
  int nf = 0;
  for (int i = 0; i < n; ++i)
    if (!fixed[i]) map[i] = nf++;
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < K.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, k); it; ++it)
      if (map[it.row()] >= 0 && map[it.col()] >= 0) t.emplace_back(map[it.row()], map[it.col()], it.value());
  Eigen::SparseMatrix<double> Kf(nf, nf);
  Kf.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd rf(nf);
  for (int i = 0; i < n; ++i)
    if (map[i] >= 0) rf(map[i]) = r(i);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Kf);
  if (ldlt.info() != Eigen::Success) throw std::runtime_error("test assembler: singular stiffness");
  const Eigen::VectorXd uf = ldlt.solve(rf);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i)
    if (map[i] >= 0) u(i) = uf(map[i]);
  return u;
}

}  // namespace

Eigen::VectorXd solve_linear(const Assembled& at_rest, const Eigen::VectorXd& load, const std::map<int, double>& prescribed) {
  const int n = static_cast<int>(load.size());
  std::vector<bool> fixed(n, false);
  Eigen::VectorXd up = Eigen::VectorXd::Zero(n);
  for (const auto& [k, v] : prescribed) {
    fixed[k] = true;
    up(k) = v;
  }
  const Eigen::VectorXd r = load - at_rest.f - at_rest.K * up;
  return up + solve_free(at_rest.K, r, fixed);
}

NewtonResult solve_newton(const ShellMesh& mesh, const ShellSection& s, NodeState state, const Eigen::VectorXd& load,
                          const std::vector<int>& fixed_dofs, const std::vector<double>& dT_mean,
                          const std::vector<double>& dT_diff) {
  const int n = static_cast<int>(load.size());
  std::vector<bool> fixed(n, false);
  for (int k : fixed_dofs) fixed[k] = true;
  const double scale = std::max(load.norm(), 1e-300);
  NewtonResult res{state, 0.0, 0};
  double previous = 1.0;
  for (int it = 0; it < 30; ++it) {
    const Assembled a = assemble(mesh, s, res.state, dT_mean, dT_diff);
    Eigen::VectorXd r = load - a.f;
    for (int i = 0; i < n; ++i)
      if (fixed[i]) r(i) = 0.0;
    res.residual_rel = r.norm() / scale;
    res.iterations = it;
    // stop at 1e-12 or when round-off stalls the iteration (residual no longer halving)
    if (res.residual_rel < 1e-12 || (it >= 2 && res.residual_rel > 0.5 * previous)) break;
    previous = res.residual_rel;
    const Eigen::VectorXd du = solve_free(a.K, r, fixed);
    for (size_t k = 0; k < mesh.nodes.size(); ++k) {
      res.state.u[k] += du.segment<3>(6 * k + 3);
      res.state.R[k] = rotation_exp(du.segment<3>(6 * k)) * res.state.R[k];
    }
  }
  return res;
}

}  // namespace rtb::bodies::testing

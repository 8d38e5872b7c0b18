// Test-only assembler for meshes of co-rotational MITC4 shell elements (pure Eigen, not part of the library):
// builds the global internal force and tangent from shell_mitc4 at a given node state, solves linear problems
// with prescribed DOFs, and runs Newton iterations for the geometrically nonlinear checks. Global DOFs per node:
// [theta_x, theta_y, theta_z, u_x, u_y, u_z], the order of the element interface.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <map>
#include <vector>

#include "bodies/shell_mitc4.h"

namespace rtb::bodies::testing {

struct ShellMesh {
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 4>> quads;  // counter-clockwise about +z for the flat meshes below
};

// a x b rectangle in the z = 0 plane from the origin, nx x ny equal elements; node (i, j) has index j (nx+1) + i.
ShellMesh rectangular_mesh(double a, double b, int nx, int ny);

// MacNeal & Harder (1985) distorted 5-element patch on the 0.24 x 0.12 rectangle: corners 0-3, inner nodes 4-7.
ShellMesh macneal_harder_patch();

struct NodeState {
  std::vector<Eigen::Vector3d> u;  // displacements from the mesh's reference positions
  std::vector<Eigen::Matrix3d> R;
};
NodeState rest_state(const ShellMesh& mesh);

struct Assembled {
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd f;
  double energy = 0.0;
};

// dT_mean / dT_diff per node (empty: zero).
Assembled assemble(const ShellMesh& mesh, const ShellSection& s, const NodeState& state,
                   const std::vector<double>& dT_mean = {}, const std::vector<double>& dT_diff = {});

// Consistent nodal loads (integral of N_i times the load, 2x2 Gauss: exact for these bilinear elements) of a
// uniform load per unit area [m_x, m_y, m_z, p_x, p_y, p_z] on the flat mesh (z = 0 plane).
Eigen::VectorXd uniform_surface_load(const ShellMesh& mesh, const Eigen::Matrix<double, 6, 1>& per_area);

// Linear solve about the rest state: K u = load - f(rest), u_k = value for every prescribed DOF k.
Eigen::VectorXd solve_linear(const Assembled& at_rest, const Eigen::VectorXd& load, const std::map<int, double>& prescribed);

// Newton iterations on f(state) = load with the prescribed DOFs held at zero increment from the start state;
// returns the final state and the relative residual reached. Stops at 1e-12 or when the residual stops halving
// (round-off floor).
struct NewtonResult {
  NodeState state;
  double residual_rel;
  int iterations;
};
NewtonResult solve_newton(const ShellMesh& mesh, const ShellSection& s, NodeState start, const Eigen::VectorXd& load,
                          const std::vector<int>& fixed, const std::vector<double>& dT_mean = {},
                          const std::vector<double>& dT_diff = {});

inline int dof(int node, int k) { return 6 * node + k; }
enum : int { kTx = 0, kTy = 1, kTz = 2, kUx = 3, kUy = 4, kUz = 5 };

}  // namespace rtb::bodies::testing

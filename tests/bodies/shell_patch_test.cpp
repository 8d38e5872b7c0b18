// Patch tests of the MITC4 shell on the distorted MacNeal-Harder patch (MacNeal & Harder 1985, Finite Elem.
// Anal. Des. 1, 3): constant membrane strain, constant curvature of a free patch under uniform edge moments
// (kappa = M / (D (1 + nu))), constant transverse shear, free thermal expansion and thermal curvature, and the
// bending patch after a 40-degree rigid rotation solved by Newton iterations (co-rotational consistency).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "bodies/rotation_log.h"
#include "bodies/shell_mitc4_local.h"
#include "shell_test_assembler.h"

namespace rtb::bodies {
namespace {

using namespace rtb::bodies::testing;

constexpr double kE = 70e9, kNu = 0.3, kH = 2e-3;  // aluminium-like plate (values only set scales)
constexpr int kCorners = 4, kNodes = 8;

ShellSection plate() { return isotropic_shell_section(kE, kNu, kH, 2700.0, 23.6e-6); }

// Statically determinate 3-2-1 support of a free patch: all translations of node 0, y and z of node 1, z of
// node 3; removes the six rigid motions and adds no reaction to a self-equilibrated load.
std::map<int, double> determinate_support() {
  return {{dof(0, kUx), 0.0}, {dof(0, kUy), 0.0}, {dof(0, kUz), 0.0},
          {dof(1, kUy), 0.0}, {dof(1, kUz), 0.0}, {dof(3, kUz), 0.0}};
}

// Uniform edge moment M (moment per length of every edge, Mxx = Myy = M, Mxy = 0) on the rectangular patch
// boundary as consistent nodal moments (half of each edge to each end node). Virtual work: on x = const edges
// M dtheta_y with the sign of the outward normal, on y = const edges -M dtheta_x likewise.
Eigen::VectorXd edge_moment_load(const ShellMesh& m, double M) {
  Eigen::VectorXd F = Eigen::VectorXd::Zero(6 * static_cast<int>(m.nodes.size()));
  const double a = 0.24, b = 0.12;
  for (int n : {1, 2}) F(dof(n, kTy)) += M * b / 2.0;   // x = a
  for (int n : {0, 3}) F(dof(n, kTy)) -= M * b / 2.0;   // x = 0
  for (int n : {2, 3}) F(dof(n, kTx)) -= M * a / 2.0;   // y = b
  for (int n : {0, 1}) F(dof(n, kTx)) += M * a / 2.0;   // y = 0
  return F;
}

TEST(ShellPatch, ConstantMembraneStrainIsExact) {
  const ShellMesh m = macneal_harder_patch();
  const Assembled K0 = assemble(m, plate(), rest_state(m));
  const double exx = 1e-4, eyy = -3e-5, gxy = 7e-5;
  auto ux = [&](const Eigen::Vector3d& p) { return exx * p.x() + 0.5 * gxy * p.y(); };
  auto uy = [&](const Eigen::Vector3d& p) { return 0.5 * gxy * p.x() + eyy * p.y(); };
  std::map<int, double> bc;
  for (int n = 0; n < kCorners; ++n) {
    bc[dof(n, kUx)] = ux(m.nodes[n]);
    bc[dof(n, kUy)] = uy(m.nodes[n]);
    bc[dof(n, kTz)] = 0.0;  // the field has no in-plane rotation
  }
  for (int n = 0; n < kNodes; ++n)
    for (int k : {kTx, kTy, kUz}) bc[dof(n, k)] = 0.0;
  const Eigen::VectorXd u = solve_linear(K0, Eigen::VectorXd::Zero(6 * kNodes), bc);
  const double scale = exx * 0.24;
  for (int n = kCorners; n < kNodes; ++n) {
    // incompatible modes with Taylor's correction pass the patch test: exact to round-off (1e-10 of the scale)
    EXPECT_NEAR(u(dof(n, kUx)), ux(m.nodes[n]), 1e-10 * scale) << "node " << n;
    EXPECT_NEAR(u(dof(n, kUy)), uy(m.nodes[n]), 1e-10 * scale) << "node " << n;
    EXPECT_NEAR(u(dof(n, kTz)), 0.0, 1e-10 * exx) << "node " << n;
  }
}

TEST(ShellPatch, FreePatchUnderUniformEdgeMomentsHasConstantCurvature) {
  const ShellMesh m = macneal_harder_patch();
  const ShellSection s = plate();
  const double M = 10.0;  // N m / m
  const Eigen::VectorXd u = solve_linear(assemble(m, s, rest_state(m)), edge_moment_load(m, M), determinate_support());
  const double kappa = M / (s.D(0, 0) * (1.0 + kNu));
  // exact field: theta_y = kappa x + c1, theta_x = -kappa y + c2, w = -kappa (x^2 + y^2)/2 + rigid part
  for (int n = 1; n < kNodes; ++n) {
    const Eigen::Vector3d dp = m.nodes[n] - m.nodes[0];
    // brief: to 1e-6 relative (MITC4 is exact here; round-off is ~1e-12)
    EXPECT_NEAR(u(dof(n, kTy)) - u(dof(0, kTy)), kappa * dp.x(), 1e-6 * kappa * 0.24) << "node " << n;
    EXPECT_NEAR(u(dof(n, kTx)) - u(dof(0, kTx)), -kappa * dp.y(), 1e-6 * kappa * 0.24) << "node " << n;
  }
  // w at the nodes is the quadratic -kappa (x^2 + y^2) / 2 + a + b x + c y: fit a, b, c on nodes 0, 1, 3
  // (where w = 0) and check the rest; b = -theta_y - ..., so compare the quadratic residual directly.
  auto quad = [&](int n) { return -0.5 * kappa * m.nodes[n].head<2>().squaredNorm(); };
  Eigen::Matrix3d A;
  Eigen::Vector3d rhs;
  int row = 0;
  for (int n : {0, 1, 3}) {
    A.row(row) << 1.0, m.nodes[n].x(), m.nodes[n].y();
    rhs(row++) = u(dof(n, kUz)) - quad(n);
  }
  const Eigen::Vector3d abc = A.lu().solve(rhs);
  for (int n : {2, 4, 5, 6, 7}) {
    const double w = quad(n) + abc(0) + abc(1) * m.nodes[n].x() + abc(2) * m.nodes[n].y();
    EXPECT_NEAR(u(dof(n, kUz)), w, 1e-6 * kappa * 0.24 * 0.24) << "node " << n;
  }
}

TEST(ShellPatch, ConstantTransverseShearIsRepresentedExactly) {
  // Field w = gx x + gy y, theta = 0: constant shear gamma = (gx, gy) and no curvature. The MITC4 assumed
  // shear must reproduce it exactly in every distorted element (completeness), and the patch energy must be
  // exactly 1/2 gamma^T S gamma times the area, without spurious bending or membrane energy. (A constant-shear
  // state with zero moment is not in equilibrium without distributed moments, and MITC4's assumed strain
  // differs from the displacement interpolation of theta, so the displacement-driven patch is checked through
  // strains and energy rather than through a solve with consistent moment loads.)
  const ShellMesh m = macneal_harder_patch();
  const ShellSection s = plate();
  const Eigen::Vector2d g(2e-5, -1.2e-5);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6 * kNodes);
  for (int n = 0; n < kNodes; ++n) u(dof(n, kUz)) = g.dot(m.nodes[n].head<2>());
  for (const auto& q : m.quads) {
    std::array<Eigen::Vector2d, 4> p;
    Eigen::Matrix<double, 24, 1> d;
    for (int a = 0; a < 4; ++a) {
      p[a] = m.nodes[q[a]].head<2>();
      d.segment<6>(6 * a) = u.segment<6>(6 * q[a]);
    }
    for (const Eigen::Vector2d& xe : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.577, -0.577),
                                     Eigen::Vector2d(-0.9, 0.3), Eigen::Vector2d(0.7, 0.8)}) {
      const LocalShellStrains e = shell_mitc4_local_strains(p, d, xe.x(), xe.y());
      EXPECT_LT((e.shear - g).norm(), 1e-12 * g.norm());  // exact up to round-off
      EXPECT_LT(e.curvature.norm(), 1e-12 * g.norm() / 0.24);
      EXPECT_LT(e.membrane.norm(), 1e-12 * g.norm());
    }
  }
  const Assembled K0 = assemble(m, s, rest_state(m));
  const double energy = 0.5 * u.dot(K0.K * u);
  const double exact = 0.5 * g.dot(s.S * g) * 0.24 * 0.12;
  EXPECT_NEAR(energy, exact, 1e-12 * exact);
}

TEST(ShellPatch, UniformTemperatureExpandsFreelyWithoutBending) {
  const ShellMesh m = macneal_harder_patch();
  const ShellSection s = plate();
  const double dT = 40.0, alpha = 23.6e-6;
  const std::vector<double> Tm(kNodes, dT);
  const Eigen::VectorXd u =
      solve_linear(assemble(m, s, rest_state(m), Tm), Eigen::VectorXd::Zero(6 * kNodes), determinate_support());
  const double scale = alpha * dT * 0.24;
  for (int n = 0; n < kNodes; ++n) {
    const Eigen::Vector3d dp = m.nodes[n] - m.nodes[0];
    EXPECT_NEAR(u(dof(n, kUx)), alpha * dT * dp.x(), 1e-10 * scale) << "node " << n;
    EXPECT_NEAR(u(dof(n, kUy)), alpha * dT * dp.y(), 1e-10 * scale) << "node " << n;
    for (int k : {kTx, kTy, kTz}) EXPECT_NEAR(u(dof(n, k)), 0.0, 1e-10 * alpha * dT) << "node " << n;
    EXPECT_NEAR(u(dof(n, kUz)), 0.0, 1e-10 * scale) << "node " << n;
  }
}

// Free curvature alpha dT / d under a top-minus-bottom difference dT: d = h for the homogeneous plate (linear
// temperature through the thickness), d = t_c + t_f for the sandwich (faces at +-d/2).
void expect_thermal_curvature(const ShellSection& s, double alpha, double dT, double d) {
  const ShellMesh m = macneal_harder_patch();
  const std::vector<double> Td(kNodes, dT);
  const Eigen::VectorXd u =
      solve_linear(assemble(m, s, rest_state(m), {}, Td), Eigen::VectorXd::Zero(6 * kNodes), determinate_support());
  const double kappa = alpha * dT / d;
  for (int n = 1; n < kNodes; ++n) {
    const Eigen::Vector3d dp = m.nodes[n] - m.nodes[0];
    EXPECT_NEAR(u(dof(n, kTy)) - u(dof(0, kTy)), kappa * dp.x(), 1e-9 * kappa * 0.24) << "node " << n;
    EXPECT_NEAR(u(dof(n, kTx)) - u(dof(0, kTx)), -kappa * dp.y(), 1e-9 * kappa * 0.24) << "node " << n;
    EXPECT_NEAR(u(dof(n, kUx)), 0.0, 1e-9 * kappa * 0.24 * 0.24) << "no membrane strain at node " << n;
  }
}

TEST(ShellPatch, ThroughThicknessGradientGivesFreeCurvature) {
  expect_thermal_curvature(plate(), 23.6e-6, 5.0, kH);
  const double tf = 0.5e-3, tc = 69e-3, alpha_f = 2e-6;
  expect_thermal_curvature(sandwich_shell_section(50e9, 0.3, tf, 1550.0, alpha_f, 195e6, 150e6, 60.0, tc), alpha_f,
                           1.0, tc + tf);
}

TEST(ShellPatch, RotatedFreePatchSolvedByNewtonKeepsTheCurvature) {
  // The whole patch turned by 40 degrees about an oblique axis and moved 2.4 m, loaded by the rotated edge
  // moments: Newton on the co-rotational f must reach the same deformation (seen in the rotated frame) as the
  // linear solution of the unrotated patch. Sandwich section, M chosen for rotations of about 1e-4 rad.
  // Geometric nonlinearity changes the bending rotations by O(rotation); bound 10 * 1e-4 relative. The
  // fictitious drilling rotations are left out: dead spatial moments acquire O(theta M) drilling components
  // that the soft drilling penalty answers with drilling rotations of ~1e-6 rad (no mid-surface effect).
  // Residual floor: round-off of the deformational DOFs. In double it was |A| L * 2e-16 per node (5e7 N/m *
  // 0.24 m) against the load M L ~ 10 N m, measured 3e-10; with the extended-precision deformational DOFs
  // (shell_mitc4.cpp) it is measured at 2e-13; asserted below 1e-11.
  const ShellMesh m0 = macneal_harder_patch();
  const ShellSection s = sandwich_shell_section(50e9, 0.3, 0.5e-3, 1550.0, 2e-6, 195e6, 150e6, 60.0, 69e-3);
  const double kappa = 4e-4;  // 1/m: rotations up to kappa * 0.27 m = 1e-4 rad
  const double M = kappa * s.D(0, 0) * (1.0 + 0.3);
  const Eigen::VectorXd u_lin = solve_linear(assemble(m0, s, rest_state(m0)), edge_moment_load(m0, M), determinate_support());
  const Eigen::Matrix3d Q = rotation_exp(40.0 * M_PI / 180.0 * Eigen::Vector3d(1.0, 2.0, -0.5).normalized());
  const Eigen::Vector3d t(0.3, -1.2, 2.0);
  ShellMesh m = m0;
  for (auto& p : m.nodes) p = Q * p + t;
  Eigen::VectorXd F = edge_moment_load(m0, M);
  for (int n = 0; n < kNodes; ++n) F.segment<3>(6 * n) = Q * F.segment<3>(6 * n).eval();
  // 3-2-1 support along global axes is still statically determinate for this generic orientation
  std::vector<int> fixed;
  for (const auto& [k, v] : determinate_support()) fixed.push_back(k);
  const NewtonResult r = solve_newton(m, s, rest_state(m), F, fixed);
  std::printf("Newton: %d iterations, residual %.2e\n", r.iterations, r.residual_rel);
  EXPECT_LT(r.residual_rel, 1e-11);
  EXPECT_LE(r.iterations, 6);  // material tangent only: contraction of order the rotations per step
  for (int n = 1; n < kNodes; ++n) {
    const Eigen::Vector2d th = rotation_log(Q.transpose() * r.state.R[n] * r.state.R[0].transpose() * Q).head<2>();
    const Eigen::Vector2d th_lin = u_lin.segment<2>(6 * n) - u_lin.segment<2>(0);
    EXPECT_LT((th - th_lin).norm(), 1e-3 * th_lin.norm()) << "node " << n;
  }
}

}  // namespace
}  // namespace rtb::bodies

// Flat linear MITC4 shell element with incompatible membrane modes and an invariant drilling penalty.
// Per-node DOF order [theta_x, theta_y, theta_z, u, v, w]; Mindlin kinematics u = u0 + z theta_y,
// v = v0 - z theta_x, so kappa = [theta_y,x, -theta_x,y, theta_y,y - theta_x,x] and
// gamma = [w,x + theta_y, w,y - theta_x].
#include "bodies/shell_mitc4_local.h"

#include "core/number_format.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "core/error.h"

namespace rtb::bodies {
namespace {

using Mat24 = Eigen::Matrix<double, 24, 24>;
using Row24 = Eigen::Matrix<double, 1, 24>;
using B24 = Eigen::Matrix<double, 3, 24>;

constexpr std::array<double, 4> kXi{-1.0, 1.0, 1.0, -1.0};
constexpr std::array<double, 4> kEta{-1.0, -1.0, 1.0, 1.0};
enum : int { TX = 0, TY = 1, TZ = 2, U = 3, V = 4, W = 5 };

struct ShapeAt {
  Eigen::Vector4d N, dxi, deta;  // shape functions and their natural derivatives
  Eigen::Matrix2d J;             // [x,xi y,xi; x,eta y,eta]
  double detJ;
  Eigen::Vector4d dx, dy;        // Cartesian derivatives
};

ShapeAt shape_at(const std::array<Eigen::Vector2d, 4>& p, double xi, double eta) {
  ShapeAt s;
  for (int i = 0; i < 4; ++i) {
    s.N[i] = 0.25 * (1.0 + xi * kXi[i]) * (1.0 + eta * kEta[i]);
    s.dxi[i] = 0.25 * kXi[i] * (1.0 + eta * kEta[i]);
    s.deta[i] = 0.25 * kEta[i] * (1.0 + xi * kXi[i]);
  }
  s.J.setZero();
  for (int i = 0; i < 4; ++i) {
    s.J(0, 0) += s.dxi[i] * p[i].x();
    s.J(0, 1) += s.dxi[i] * p[i].y();
    s.J(1, 0) += s.deta[i] * p[i].x();
    s.J(1, 1) += s.deta[i] * p[i].y();
  }
  s.detJ = s.J.determinant();
  if (s.detJ > 0.0) {
    const Eigen::Matrix2d Ji = s.J.inverse();
    for (int i = 0; i < 4; ++i) {
      s.dx[i] = Ji(0, 0) * s.dxi[i] + Ji(0, 1) * s.deta[i];
      s.dy[i] = Ji(1, 0) * s.dxi[i] + Ji(1, 1) * s.deta[i];
    }
  } else {
    s.dx.setZero();
    s.dy.setZero();
  }
  return s;
}

B24 membrane_B(const ShapeAt& s) {
  B24 B = B24::Zero();
  for (int i = 0; i < 4; ++i) {
    B(0, 6 * i + U) = s.dx[i];
    B(1, 6 * i + V) = s.dy[i];
    B(2, 6 * i + U) = s.dy[i];
    B(2, 6 * i + V) = s.dx[i];
  }
  return B;
}

B24 bending_B(const ShapeAt& s) {
  B24 B = B24::Zero();
  for (int i = 0; i < 4; ++i) {
    B(0, 6 * i + TY) = s.dx[i];
    B(1, 6 * i + TX) = -s.dy[i];
    B(2, 6 * i + TY) = s.dy[i];
    B(2, 6 * i + TX) = -s.dx[i];
  }
  return B;
}

// Covariant transverse shear strains (gamma_xi, gamma_eta) of the displacement interpolation at a point:
// gamma_xi = w,xi + theta_y x,xi - theta_x y,xi (and likewise for eta).
Row24 covariant_shear_row(const ShapeAt& s, bool along_xi) {
  Row24 r = Row24::Zero();
  const int k = along_xi ? 0 : 1;
  const double xd = s.J(k, 0), yd = s.J(k, 1);
  for (int i = 0; i < 4; ++i) {
    r(6 * i + W) = along_xi ? s.dxi[i] : s.deta[i];
    r(6 * i + TY) = s.N[i] * xd;
    r(6 * i + TX) = -s.N[i] * yd;
  }
  return r;
}

// MITC4 tying: gamma_xi sampled at (0, -1) and (0, +1), gamma_eta at (-1, 0) and (+1, 0) (Bathe & Dvorkin).
struct ShearTying {
  Row24 xi_bottom, xi_top, eta_left, eta_right;
};

ShearTying shear_tying(const std::array<Eigen::Vector2d, 4>& p) {
  ShearTying t;
  t.xi_bottom = covariant_shear_row(shape_at(p, 0.0, -1.0), true);
  t.xi_top = covariant_shear_row(shape_at(p, 0.0, 1.0), true);
  t.eta_left = covariant_shear_row(shape_at(p, -1.0, 0.0), false);
  t.eta_right = covariant_shear_row(shape_at(p, 1.0, 0.0), false);
  return t;
}

Eigen::Matrix<double, 2, 24> assumed_shear_B(const ShearTying& t, const ShapeAt& s, double xi, double eta) {
  Eigen::Matrix<double, 2, 24> cov;
  cov.row(0) = 0.5 * (1.0 - eta) * t.xi_bottom + 0.5 * (1.0 + eta) * t.xi_top;
  cov.row(1) = 0.5 * (1.0 - xi) * t.eta_left + 0.5 * (1.0 + xi) * t.eta_right;
  return s.J.inverse() * cov;  // covariant = J * Cartesian
}

void check_geometry(const std::array<Eigen::Vector2d, 4>& p) {
  double scale = 0.0;
  for (int i = 0; i < 4; ++i) scale = std::max(scale, (p[(i + 1) % 4] - p[i]).squaredNorm());
  for (int i = 0; i < 4; ++i) {
    const double detJ = shape_at(p, kXi[i], kEta[i]).detJ;
    // detJ at a corner is a quarter of the cross product of its two edges; require it above 1e-10 of the
    // largest squared edge (an interior angle of about 1e-8 rad or more).
    if (!(detJ > 1e-10 * 0.25 * scale))
      throw ModelError("shell element: quadrilateral is degenerate, non-convex or not counter-clockwise about its "
                       "normal at node " + std::to_string(i) + " (corner Jacobian " + format_number(detJ, 6) +
                       "); check the node order and that no three nodes are collinear");
  }
}

}  // namespace

LocalShellMatrices shell_mitc4_local(const ShellSection& s, const std::array<Eigen::Vector2d, 4>& p,
                                     const std::array<double, 4>& dT_mean, const std::array<double, 4>& dT_diff) {
  check_geometry(p);
  const double g = 1.0 / std::sqrt(3.0);  // 2x2 Gauss-Legendre, unit weights
  const ShapeAt centre = shape_at(p, 0.0, 0.0);
  const Eigen::Matrix2d J0inv = centre.J.inverse();
  const ShearTying tying = shear_tying(p);

  Mat24 K = Mat24::Zero();
  Eigen::Matrix<double, 24, 4> Kda = Eigen::Matrix<double, 24, 4>::Zero();
  Eigen::Matrix4d Kaa = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 24, 1> F = Eigen::Matrix<double, 24, 1>::Zero();
  Eigen::Vector4d Fa = Eigen::Vector4d::Zero();
  double area = 0.0;

  for (double eta : {-g, g}) {
    for (double xi : {-g, g}) {
      const ShapeAt sh = shape_at(p, xi, eta);
      const double dA = sh.detJ;
      area += dA;
      const B24 Bm = membrane_B(sh);
      const B24 Bb = bending_B(sh);
      const Eigen::Matrix<double, 2, 24> Bs = assumed_shear_B(tying, sh, xi, eta);
      // incompatible modes P1 = 1 - xi^2, P2 = 1 - eta^2 for u and v, derivatives with J0 and the factor
      // detJ0/detJ (Taylor's correction: their strain integrates to zero, so constant strain is exact).
      const Eigen::Vector2d dP1 = centre.detJ / sh.detJ * J0inv * Eigen::Vector2d(-2.0 * xi, 0.0);
      const Eigen::Vector2d dP2 = centre.detJ / sh.detJ * J0inv * Eigen::Vector2d(0.0, -2.0 * eta);
      Eigen::Matrix<double, 3, 4> Ba;  // internal DOFs [a1u, a2u, a1v, a2v]
      Ba << dP1.x(), dP2.x(), 0.0, 0.0,  //
          0.0, 0.0, dP1.y(), dP2.y(),    //
          dP1.y(), dP2.y(), dP1.x(), dP2.x();

      K.noalias() += dA * (Bm.transpose() * s.A * Bm + Bb.transpose() * s.D * Bb + Bs.transpose() * s.S * Bs);
      Kda.noalias() += dA * Bm.transpose() * s.A * Ba;
      Kaa.noalias() += dA * Ba.transpose() * s.A * Ba;

      double Tm = 0.0, Td = 0.0;
      for (int i = 0; i < 4; ++i) {
        Tm += sh.N[i] * dT_mean[i];
        Td += sh.N[i] * dT_diff[i];
      }
      F.noalias() += dA * (Bm.transpose() * s.NT_per_K * Tm + Bb.transpose() * s.MT_per_K * Td);
      Fa.noalias() += dA * Ba.transpose() * s.NT_per_K * Tm;
    }
  }

  // drilling penalty: k_d * (area/4) * sum_i (theta_z,i - omega_centre)^2, k_d = factor * A_66.
  const double kd = s.drilling_stiffness_factor * s.A(2, 2);
  Row24 omega = Row24::Zero();
  for (int i = 0; i < 4; ++i) {
    omega(6 * i + V) = 0.5 * centre.dx[i];
    omega(6 * i + U) = -0.5 * centre.dy[i];
  }
  for (int i = 0; i < 4; ++i) {
    Row24 gi = -omega;
    gi(6 * i + TZ) += 1.0;
    K.noalias() += kd * 0.25 * area * gi.transpose() * gi;
  }

  // static condensation of the incompatible modes: alpha = Kaa^{-1} (Fa - Kda^T d)
  LocalShellMatrices out;
  const Eigen::LDLT<Eigen::Matrix4d> Kaa_f(Kaa);
  if (Kaa_f.info() != Eigen::Success || !(Kaa_f.vectorD().minCoeff() > 0.0))
    throw ModelError("shell element: membrane stiffness A is not positive definite; check the shell section");
  const Eigen::Matrix<double, 4, 24> KaaInvKad = Kaa_f.solve(Kda.transpose());
  const Eigen::Vector4d KaaInvFa = Kaa_f.solve(Fa);
  out.K = K - Kda * KaaInvKad;
  out.K = 0.5 * (out.K + out.K.transpose()).eval();
  out.F = F - Kda * KaaInvFa;
  out.c0 = -0.5 * Fa.dot(KaaInvFa);
  return out;
}

LocalShellStrains shell_mitc4_local_strains(const std::array<Eigen::Vector2d, 4>& p,
                                            const Eigen::Matrix<double, 24, 1>& d, double xi, double eta) {
  check_geometry(p);
  const ShapeAt sh = shape_at(p, xi, eta);
  LocalShellStrains e;
  e.membrane = membrane_B(sh) * d;
  e.curvature = bending_B(sh) * d;
  e.shear = assumed_shear_B(shear_tying(p), sh, xi, eta) * d;
  return e;
}

}  // namespace rtb::bodies

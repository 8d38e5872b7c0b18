// Co-rotational wrapper of the flat MITC4 shell element: element frame, deformational DOFs, projection of
// local forces and stiffness to the global node DOFs [theta, u] (Rankin & Nour-Omid 1988; Felippa & Haugen 2005).
#include "bodies/shell_mitc4.h"

#include "core/number_format.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "bodies/rotation_log.h"
#include "bodies/shell_mitc4_local.h"
#include "core/error.h"

namespace rtb::bodies {
namespace {

struct Frame {
  Eigen::Matrix3d E;   // columns e1, e2, e3 (global components)
  Eigen::Vector3d c;   // centroid of the nodes
  // spin of the frame: omega = sum_j G[j] dx_j
  std::array<Eigen::Matrix3d, 4> G;
};

constexpr std::array<double, 4> kMidSideSign{-1.0, 1.0, 1.0, -1.0};

// The deformational displacements are differences of nearly equal numbers (E^T r_i - p_i, element size against
// micrometres); the frame axes and these differences are formed in extended precision (x87 80-bit long double
// on x86-64: 11 more bits) so that the force round-off floor drops by about 2000 (see docs/elements.md).
using Vec3x = Eigen::Matrix<long double, 3, 1>;
using Mat3x = Eigen::Matrix<long double, 3, 3>;

// Element axes (columns e1, e2, e3) and centroid of the nodes x: the same construction as element_frame.
struct AxesX {
  Mat3x E;
  Vec3x c;
};
AxesX element_axes(const std::array<Vec3x, 4>& x) {
  AxesX ax;
  ax.c = (x[0] + x[1] + x[2] + x[3]) / 4.0L;
  const Vec3x e3 = (x[2] - x[0]).cross(x[3] - x[1]).normalized();
  const Vec3x a = x[1] + x[2] - x[0] - x[3];
  const Vec3x e1 = (a - e3 * e3.dot(a)).normalized();
  ax.E.col(0) = e1;
  ax.E.col(1) = e3.cross(e1);
  ax.E.col(2) = e3;
  return ax;
}

Frame element_frame(const std::array<Eigen::Vector3d, 4>& x) {
  Frame fr;
  fr.c = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  const Eigen::Vector3d d1 = x[2] - x[0], d2 = x[3] - x[1];
  const Eigen::Vector3d cr = d1.cross(d2);
  const double cn = cr.norm();
  const double diag2 = std::max(d1.squaredNorm(), d2.squaredNorm());
  if (!(cn > 1e-10 * diag2))
    throw ModelError("shell element: zero area (the diagonals are parallel or a node is repeated); check the mesh");
  const Eigen::Vector3d e3 = cr / cn;
  const Eigen::Vector3d a = x[1] + x[2] - x[0] - x[3];
  const Eigen::Vector3d ap = a - e3 * e3.dot(a);
  const double apn = ap.norm();
  if (!(apn > 1e-8 * std::sqrt(diag2)))
    throw ModelError("shell element: zero width between edges 4-1 and 2-3; check the mesh");
  const Eigen::Vector3d e1 = ap / apn;
  const Eigen::Vector3d e2 = e3.cross(e1);
  fr.E.col(0) = e1;
  fr.E.col(1) = e2;
  fr.E.col(2) = e3;
  // dc/dx_j for c = d1 x d2
  std::array<Eigen::Matrix3d, 4> C;
  C[0] = skew(d2);
  C[2] = -skew(d2);
  C[1] = -skew(d1);
  C[3] = skew(d1);
  const double e3a = e3.dot(a);
  for (int j = 0; j < 4; ++j) {
    const Eigen::RowVector3d e2C = e2.transpose() * C[j] / cn;
    const Eigen::RowVector3d r1 = -e2C;
    const Eigen::RowVector3d r2 = e1.transpose() * C[j] / cn;
    const Eigen::RowVector3d r3 = (kMidSideSign[j] * e2.transpose() - e3a * e2C) / apn;
    fr.G[j] = e1 * r1 + e2 * r2 + e3 * r3;
  }
  return fr;
}

void check_input(const ShellElementInput& in) {
  for (int i = 0; i < 4; ++i) {
    if (!in.X[i].allFinite() || !in.x[i].allFinite() || !in.R[i].allFinite() || !std::isfinite(in.dT_mean[i]) ||
        !std::isfinite(in.dT_diff[i]))
      throw ModelError("shell element: non-finite input at node " + std::to_string(i));
    if ((in.R[i].transpose() * in.R[i] - Eigen::Matrix3d::Identity()).norm() > 1e-9 || in.R[i].determinant() < 0.0)
      throw ModelError("shell element: node " + std::to_string(i) + " rotation is not a proper orthonormal matrix");
  }
}

}  // namespace

ElementResult24 shell_mitc4(const ShellSection& s, const ShellElementInput& in) {
  std::array<Eigen::Vector3d, 4> u;
  for (int i = 0; i < 4; ++i) u[i] = in.x[i] - in.X[i];
  return shell_mitc4_from_displacements(s, in, u);
}

ShellReference shell_mitc4_reference(const ShellSection& s, const ShellElementInput& in) {
  for (int i = 0; i < 4; ++i) {
    if (!in.X[i].allFinite() || !std::isfinite(in.dT_mean[i]) || !std::isfinite(in.dT_diff[i]))
      throw ModelError("shell element: non-finite input at node " + std::to_string(i));
  }
  // geometry relative to the reference centroid: P_i (reference) and r_i = P_i + (u_i - u_c) (current), so
  // that round-off scales with the element size and the displacements, not with the distance from the origin
  Vec3x Xc = Vec3x::Zero();
  for (int i = 0; i < 4; ++i) Xc += in.X[i].cast<long double>() / 4.0L;
  ShellReference ref;
  std::array<Eigen::Vector3d, 4> P;
  for (int i = 0; i < 4; ++i) {
    ref.P[i] = in.X[i].cast<long double>() - Xc;
    P[i] = ref.P[i].cast<double>();
  }
  element_frame(P);  // geometry checks of the reference (throws ModelError)
  const AxesX a0 = element_axes(ref.P);
  ref.E0 = a0.E;
  std::array<Eigen::Vector3d, 4> p3;
  std::array<Eigen::Vector2d, 4> p;
  for (int i = 0; i < 4; ++i) {
    ref.p3[i] = a0.E.transpose() * (ref.P[i] - a0.c);
    p3[i] = ref.p3[i].cast<double>();
    p[i] = p3[i].head<2>();
  }
  const double area = 0.5 * (P[2] - P[0]).cross(P[3] - P[1]).norm();
  double warp = 0.0;
  for (int i = 0; i < 4; ++i) warp = std::max(warp, std::abs(p3[i].z()));
  if (warp > kShellMaxWarpRatio * std::sqrt(area))
    throw ModelError("shell element: reference quadrilateral is warped: nodes lie " + format_number(warp, 6) +
                     " m off their mean plane, more than " + format_number(kShellMaxWarpRatio, 6) +
                     " x sqrt(area); refine the mesh");
  ref.loc = shell_mitc4_local(s, p, in.dT_mean, in.dT_diff);
  ref.dT_mean = in.dT_mean;
  ref.dT_diff = in.dT_diff;
  return ref;
}

namespace {

// The current-configuration part: f and energy, and K = T^T K_local T when `K` is given.
ElementForce24 corotate(const ShellReference& ref, const ShellElementInput& in, const std::array<Eigen::Vector3d, 4>& u,
                        Eigen::Matrix<double, 24, 24>* K) {
  ShellElementInput chk = in;
  chk.x = u;  // only finiteness is checked on x
  check_input(chk);
  Vec3x uc = Vec3x::Zero();
  for (int i = 0; i < 4; ++i) uc += u[i].cast<long double>() / 4.0L;
  std::array<Vec3x, 4> rx;
  std::array<Eigen::Vector3d, 4> rcur;
  for (int i = 0; i < 4; ++i) {
    rx[i] = ref.P[i] + (u[i].cast<long double>() - uc);
    rcur[i] = rx[i].cast<double>();
  }
  const LocalShellMatrices& loc = ref.loc;
  const Frame fr = element_frame(rcur);
  const AxesX ax = element_axes(rx);
  // local deformations d and T = dd/dq (q per node [theta, x], global)
  Eigen::Matrix<double, 24, 1> d;
  Eigen::Matrix<double, 24, 24> T = Eigen::Matrix<double, 24, 24>::Zero();
  const Eigen::Matrix3d Et = fr.E.transpose();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r = rcur[i] - fr.c;
    d.segment<3>(6 * i + 3) = (ax.E.transpose() * (rx[i] - ax.c) - ref.p3[i]).cast<double>();
    const Eigen::Vector3d th =
        rotation_log_t<long double>(ax.E.transpose() * in.R[i].cast<long double>() * ref.E0).cast<double>();
    if (th.norm() > 3.0)
      throw ModelError("shell element: deformational rotation at node " + std::to_string(i) + " is " +
                       format_number(th.norm(), 6) + " rad (> 3 rad); the element is torn apart");
    d.segment<3>(6 * i) = th;
    const Eigen::Matrix3d JE = left_jacobian_inverse(th) * Et;
    // d theta_d = J^{-1} E^T (d theta_i - omega);  d u_d = E^T (dx_i - dc + [r]x omega)
    T.block<3, 3>(6 * i, 6 * i) += JE;
    const Eigen::Matrix3d Er = Et * skew(r);
    for (int j = 0; j < 4; ++j) {
      T.block<3, 3>(6 * i, 6 * j + 3) -= JE * fr.G[j];
      T.block<3, 3>(6 * i + 3, 6 * j + 3) += Er * fr.G[j] - 0.25 * Et;
    }
    T.block<3, 3>(6 * i + 3, 6 * i + 3) += Et;
  }

  const Eigen::Matrix<double, 24, 1> Kd = loc.K * d;
  const Eigen::Matrix<double, 24, 1> fl = Kd - loc.F;
  ElementForce24 out;
  out.f = T.transpose() * fl;
  if (K) {
    *K = T.transpose() * loc.K * T;
    *K = 0.5 * (*K + K->transpose()).eval();
  }
  out.energy = 0.5 * d.dot(Kd) - d.dot(loc.F) + loc.c0;
  return out;
}

}  // namespace

ElementForce24 shell_mitc4_forces(const ShellReference& ref, const ShellElementInput& in,
                                  const std::array<Eigen::Vector3d, 4>& u) {
  return corotate(ref, in, u, nullptr);
}

ElementResult24 shell_mitc4_from_displacements(const ShellSection& s, const ShellElementInput& in,
                                               const std::array<Eigen::Vector3d, 4>& u) {
  ShellElementInput chk = in;
  chk.x = u;  // only finiteness is checked on x
  check_input(chk);
  const ShellReference ref = shell_mitc4_reference(s, in);
  ElementResult24 out;
  const ElementForce24 fe = corotate(ref, in, u, &out.K);
  out.f = fe.f;
  out.energy = fe.energy;
  return out;
}

}  // namespace rtb::bodies

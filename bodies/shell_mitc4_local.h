// Flat 4-node shell element in its own plane (linear): MITC4 transverse shear after Bathe & Dvorkin (1985,
// Int. J. Numer. Meth. Eng. 21, 367), bilinear membrane with Wilson's incompatible modes and Taylor's
// constant-strain correction (QM6; Taylor, Beresford & Wilson 1976), bilinear Mindlin bending, and a
// drilling penalty on the difference between each node's drilling rotation and the element's own in-plane
// rotation omega = (dv/dx - du/dy)/2 at the centre (Hughes & Brezzi 1989 style), so that an in-plane rigid
// rotation costs nothing. Thermal membrane force and thermal moment from bilinearly interpolated nodal
// temperatures. This is the local part of the co-rotational element in shell_mitc4.h.
#pragma once
#include <Eigen/Core>
#include <array>

#include "bodies/shell_section.h"

namespace rtb::bodies {

// Potential of the local element: Pi(d) = 1/2 d^T K d - d^T F + c0, per node d = [theta_x, theta_y, theta_z,
// u, v, w] in the element frame (after condensation of the incompatible modes, whose thermal part gives c0).
struct LocalShellMatrices {
  Eigen::Matrix<double, 24, 24> K;
  Eigen::Matrix<double, 24, 1> F;
  double c0 = 0.0;
};

// p: node coordinates in the element plane, counter-clockwise. Throws rtb::ModelError when the quadrilateral
// is degenerate, non-convex or clockwise (non-positive Jacobian at a node).
LocalShellMatrices shell_mitc4_local(const ShellSection& s, const std::array<Eigen::Vector2d, 4>& p,
                                     const std::array<double, 4>& dT_mean, const std::array<double, 4>& dT_diff);

// Generalised strains at the element point (xi, eta) in [-1,1]^2 for local displacements d: membrane strain
// (compatible part only), curvature and MITC4 assumed transverse shear. For tests and post-processing.
struct LocalShellStrains {
  Eigen::Vector3d membrane, curvature;
  Eigen::Vector2d shear;
};
LocalShellStrains shell_mitc4_local_strains(const std::array<Eigen::Vector2d, 4>& p,
                                            const Eigen::Matrix<double, 24, 1>& d, double xi, double eta);

}  // namespace rtb::bodies

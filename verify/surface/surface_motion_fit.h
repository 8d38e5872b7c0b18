// Best-fit small motion of a surface from its normal displacements w_i = u_i . n_i at points r_i (unit
// normals n_i, tributary areas A_i; verify/surface/tributary_area.h): the area-weighted linear least-squares problem
//   min  sum_i A_i (w_i - g_i . p)^2,   g_i = [ n_i ; (r_i - r0) x n_i ; -(x_i^2 + y_i^2) / (4 F^2) n_z,i ],
// p = [t ; theta ; dF]: a rigid body of translation t [m] at the reference point r0 and small rotation theta
// [rad] about it, whose normal component at r_i is n_i . (t + theta x (r_i - r0)) = g_i . [t ; theta]; and,
// when a focal length F is given, a change dF [m] of the focal length of the paraboloid z = (x^2 + y^2)/(4F)
// (vertex at the origin of the points' frame): dz = -(x^2 + y^2) dF / (4 F^2), normal component dz n_z.
// RMS of the residual: sqrt(sum A_i r_i^2 / sum A_i).
// Motions the normals cannot see are left out (minimum-norm solution): the in-plane translations and the spin
// of a flat surface (rank 3), and the spin about the axis of a paraboloid of revolution, which maps any piece
// of it onto itself (rank 5, or 6 with dF). A column of g whose weighted norm is below 1e-9 of a fully visible
// one (sqrt(sum A) for a translation, sqrt(sum A |r - r0|^2) for a rotation) is dropped (exactly zero for a
// flat surface's in-plane motions; round-off, ~1e-16, for the spin when r0 is on the axis); the others are
// scaled to unit columns and solved with Eigen's JacobiSVD, singular values below 1e-10 of the largest
// discarded (an exact degeneracy gives ~1e-16, a seen motion at least ~(surface size / 2F) / condition).
// rank() and condition() (largest / smallest kept singular value of the scaled problem) describe the fit.
#pragma once
#include <Eigen/Core>
#include <Eigen/SVD>
#include <optional>
#include <vector>

namespace rtb::verify {

struct SurfacePoints {
  Eigen::MatrixX3d position;  // r_i [m]
  Eigen::MatrixX3d normal;    // unit n_i
  Eigen::VectorXd area;       // A_i [m^2], >= 0, positive sum
};

struct SurfaceMotion {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // t at the reference point [m]
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();     // theta [rad]
  double focal_change = 0;                                // dF [m] (paraboloid fit; 0 otherwise)
};

struct SurfaceMotionFitResult {
  SurfaceMotion motion;
  Eigen::VectorXd residual;  // w - g . p per point [m]
  double rms = 0;            // area-weighted RMS of the residual [m]
};

class SurfaceMotionFit {
 public:
  // `reference`: r0. `focal_length`: fit dF too (the paraboloid); empty: the rigid body only. Throws
  // ConfigError for no points, a negative or non-finite area, no area or a focal length that is not positive,
  // InternalError for sizes that differ or a non-unit normal.
  SurfaceMotionFit(SurfacePoints points, const Eigen::Vector3d& reference, std::optional<double> focal_length);

  // `w`: one normal displacement per point [m]; throws InternalError for a wrong size.
  SurfaceMotionFitResult fit(const Eigen::VectorXd& w) const;
  // The linear map w -> normal component g . p of the best fit at other points (rows of `position` and
  // `normal`): other points x fitted points. Throws InternalError for sizes that differ or a non-unit normal.
  Eigen::MatrixXd fitted_at(const Eigen::MatrixX3d& position, const Eigen::MatrixX3d& normal) const;

  int unknowns() const { return int(visible_.size()); }  // 6, or 7 with dF
  int rank() const { return rank_; }
  double condition() const { return condition_; }

 private:
  Eigen::MatrixXd rows(const Eigen::MatrixX3d& position, const Eigen::MatrixX3d& normal) const;
  Eigen::MatrixXd pseudo_inverse() const;  // unknowns x points: p = P w
  SurfacePoints points_;
  Eigen::Vector3d reference_;
  std::optional<double> focal_length_;
  Eigen::VectorXd sqrt_area_;
  Eigen::VectorXd scale_;                 // weighted column norm of each visible unknown (0 when not seen)
  std::vector<bool> visible_;
  std::vector<int> columns_;              // visible unknowns, in order
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  int rank_ = 0;
  double condition_ = 0;
};

}  // namespace rtb::verify

// Area-weighted least-squares rigid-body (and focal-length) fit of normal displacements (see surface_motion_fit.h).
#include "verify/surface/surface_motion_fit.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/error.h"
#include "verify/surface/tributary_area.h"

namespace rtb::verify {

namespace {

constexpr double kInvisible = 1e-9;   // relative weighted column norm below which an unknown is not seen
constexpr double kSingular = 1e-10;   // relative singular value below which a combination is not seen

void check_rows(const Eigen::MatrixX3d& position, const Eigen::MatrixX3d& normal, const char* what) {
  if (position.rows() != normal.rows())
    throw InternalError(std::string("surface fit: ") + what + " has " + std::to_string(position.rows()) +
                      " positions and " + std::to_string(normal.rows()) + " normals");
  for (Eigen::Index i = 0; i < normal.rows(); ++i) {
    if (!(std::abs(normal.row(i).norm() - 1.0) < 1e-9))
      throw InternalError(std::string("surface fit: ") + what + " point " + std::to_string(i) +
                        " has a normal that is not of unit length");
  }
}

}  // namespace

SurfaceMotionFit::SurfaceMotionFit(SurfacePoints points, const Eigen::Vector3d& reference,
                                   std::optional<double> focal_length)
    : points_(std::move(points)), reference_(reference), focal_length_(focal_length) {
  const Eigen::Index n = points_.position.rows();
  if (n == 0) throw ConfigError("surface fit: no points");
  check_rows(points_.position, points_.normal, "the fitted surface");
  if (points_.area.size() != n)
    throw InternalError("surface fit: " + std::to_string(points_.area.size()) + " areas for " + std::to_string(n) +
                      " points");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(points_.area[i] >= 0) || !std::isfinite(points_.area[i]))
      throw ConfigError("surface fit: point " + std::to_string(i) + " has a negative or non-finite area");
  }
  const double total = points_.area.sum();
  if (!(total > 0)) throw ConfigError("surface fit: the points have no area");
  if (focal_length_ && !(*focal_length_ > 0 && std::isfinite(*focal_length_)))
    throw ConfigError("surface fit: the focal length must be positive and finite");
  sqrt_area_ = points_.area.cwiseSqrt();
  const Eigen::MatrixXd G = sqrt_area_.asDiagonal() * rows(points_.position, points_.normal);
  const int k = int(G.cols());
  // Fully visible column norms: sqrt(sum A) for translations, sqrt(sum A |r - r0|^2) for rotations; the
  // focal-length column is seen wherever the surface is curved, so it is measured against itself.
  const double lever = std::sqrt(
      (points_.area.asDiagonal() * (points_.position.rowwise() - reference_.transpose()).rowwise().squaredNorm())
          .sum());
  scale_ = Eigen::VectorXd::Zero(k);
  visible_.assign(std::size_t(k), false);
  for (int j = 0; j < k; ++j) {
    const double full = j < 3 ? std::sqrt(total) : j < 6 ? lever : G.col(j).norm();
    const double norm = G.col(j).norm();
    if (norm > 0 && norm > kInvisible * full) {
      visible_[std::size_t(j)] = true;
      scale_[j] = norm;
      columns_.push_back(j);
    }
  }
  Eigen::MatrixXd S(n, Eigen::Index(columns_.size()));
  for (std::size_t c = 0; c < columns_.size(); ++c) S.col(Eigen::Index(c)) = G.col(columns_[c]) / scale_[columns_[c]];
  if (S.cols() > 0) {
    svd_.setThreshold(kSingular);
    svd_.compute(S, Eigen::ComputeThinU | Eigen::ComputeThinV);
    rank_ = int(svd_.rank());
    condition_ = rank_ > 0 ? svd_.singularValues()[0] / svd_.singularValues()[rank_ - 1] : 0.0;
  }
}

Eigen::MatrixXd SurfaceMotionFit::rows(const Eigen::MatrixX3d& position, const Eigen::MatrixX3d& normal) const {
  const Eigen::Index n = position.rows();
  Eigen::MatrixXd g(n, focal_length_ ? 7 : 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d r = position.row(i).transpose(), nn = normal.row(i).transpose();
    g.block<1, 3>(i, 0) = nn.transpose();
    g.block<1, 3>(i, 3) = (r - reference_).cross(nn).transpose();
    if (focal_length_) {
      const double F = *focal_length_;
      g(i, 6) = -(r.x() * r.x() + r.y() * r.y()) / (4 * F * F) * nn.z();
    }
  }
  return g;
}

Eigen::MatrixXd SurfaceMotionFit::pseudo_inverse() const {
  const Eigen::Index n = points_.position.rows();
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(unknowns(), n);
  if (rank_ == 0) return P;
  const auto U = svd_.matrixU().leftCols(rank_);
  const auto V = svd_.matrixV().leftCols(rank_);
  const Eigen::VectorXd inv = svd_.singularValues().head(rank_).cwiseInverse();
  const Eigen::MatrixXd Ps = V * inv.asDiagonal() * U.transpose() * sqrt_area_.asDiagonal();
  for (std::size_t c = 0; c < columns_.size(); ++c) P.row(columns_[c]) = Ps.row(Eigen::Index(c)) / scale_[columns_[c]];
  return P;
}

SurfaceMotionFitResult SurfaceMotionFit::fit(const Eigen::VectorXd& w) const {
  if (w.size() != points_.position.rows())
    throw InternalError("surface fit: " + std::to_string(w.size()) + " normal displacements for " +
                      std::to_string(points_.position.rows()) + " points");
  Eigen::VectorXd p = Eigen::VectorXd::Zero(unknowns());
  if (rank_ > 0) {
    const Eigen::VectorXd ps = svd_.solve(sqrt_area_.cwiseProduct(w));
    for (std::size_t c = 0; c < columns_.size(); ++c) p[columns_[c]] = ps[Eigen::Index(c)] / scale_[columns_[c]];
  }
  SurfaceMotionFitResult r;
  r.motion.translation = p.head<3>();
  r.motion.rotation = p.segment<3>(3);
  if (focal_length_) r.motion.focal_change = p[6];
  r.residual = w - rows(points_.position, points_.normal) * p;
  r.rms = area_weighted_rms(r.residual, points_.area);
  return r;
}

Eigen::MatrixXd SurfaceMotionFit::fitted_at(const Eigen::MatrixX3d& position, const Eigen::MatrixX3d& normal) const {
  check_rows(position, normal, "the evaluated surface");
  return rows(position, normal) * pseudo_inverse();
}

}  // namespace rtb::verify

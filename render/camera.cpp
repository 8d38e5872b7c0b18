// Camera presets and view fitting (see camera.h).
#include "render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rtb::render {

CameraPreset camera_preset_from_name(const std::string& name) {
  if (name == "isometric") return CameraPreset::Isometric;
  if (name == "top") return CameraPreset::Top;
  if (name == "front") return CameraPreset::Front;
  if (name == "side") return CameraPreset::Side;
  throw ConfigError("unknown camera preset '" + name + "': use isometric, top, front or side");
}

std::string camera_preset_name(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Isometric: return "isometric";
    case CameraPreset::Top: return "top";
    case CameraPreset::Front: return "front";
    case CameraPreset::Side: return "side";
  }
  return "isometric";
}

Camera camera_preset(CameraPreset preset) {
  Camera c;
  switch (preset) {
    case CameraPreset::Isometric:
      c.view_direction = Eigen::Vector3d(-1.0, 1.0, -1.0);
      c.up = Eigen::Vector3d(0.0, 0.0, 1.0);
      break;
    case CameraPreset::Top:
      c.view_direction = Eigen::Vector3d(0.0, 0.0, -1.0);
      c.up = Eigen::Vector3d(0.0, 1.0, 0.0);
      break;
    case CameraPreset::Front:
      c.view_direction = Eigen::Vector3d(0.0, 1.0, 0.0);
      c.up = Eigen::Vector3d(0.0, 0.0, 1.0);
      break;
    case CameraPreset::Side:
      c.view_direction = Eigen::Vector3d(-1.0, 0.0, 0.0);
      c.up = Eigen::Vector3d(0.0, 0.0, 1.0);
      break;
  }
  return c;
}

View make_view(const Camera& camera, const Eigen::MatrixX3d& points, double aspect) {
  const double dn = camera.view_direction.norm();
  if (!(dn > 0.0) || !std::isfinite(dn)) throw ConfigError("camera view_direction must be a non-zero vector");
  const Eigen::Vector3d back = -camera.view_direction / dn;  // eye z axis points towards the viewer
  Eigen::Vector3d right = camera.up.cross(back);
  if (!(right.norm() > 1e-9 * std::max(1.0, camera.up.norm()))) {
    throw ConfigError("camera up vector is zero or parallel to the view direction: choose another up vector");
  }
  right.normalize();
  const Eigen::Vector3d up = back.cross(right);
  Eigen::Matrix3d rot;
  rot.row(0) = right.transpose();
  rot.row(1) = up.transpose();
  rot.row(2) = back.transpose();

  View v;
  Eigen::Vector3d centre = camera.centre;
  double half_w, half_h, depth;
  if (camera.fit_to_bounds && points.rows() > 0) {
    const Eigen::MatrixX3d eye = points * rot.transpose();
    const Eigen::Vector3d lo = eye.colwise().minCoeff().transpose(), hi = eye.colwise().maxCoeff().transpose();
    const Eigen::Vector3d mid = 0.5 * (lo + hi);
    centre = rot.transpose() * mid;
    half_w = 0.5 * (hi.x() - lo.x());
    half_h = 0.5 * (hi.y() - lo.y());
    depth = 0.5 * (hi.z() - lo.z());
    const double size = std::max({half_w, half_h, depth, 1e-6});
    half_w = std::max(half_w, 1e-3 * size);
    half_h = std::max(half_h, 1e-3 * size);
    const double grow = 1.0 / (1.0 - 2.0 * std::clamp(camera.margin, 0.0, 0.45));
    half_w *= grow;
    half_h *= grow;
    if (half_w / half_h > aspect) half_h = half_w / aspect; else half_w = half_h * aspect;
    depth = 1.5 * size + 1e-6;
  } else {
    if (!(camera.half_height > 0.0)) throw ConfigError("camera half_height must be positive");
    half_h = camera.half_height;
    half_w = half_h * aspect;
    depth = 1e3 * half_h;
  }
  v.model_view.topLeftCorner<3, 3>() = rot;
  v.model_view.topRightCorner<3, 1>() = -rot * centre;
  v.left = -half_w;
  v.right = half_w;
  v.bottom = -half_h;
  v.top = half_h;
  v.near_plane = -depth;
  v.far_plane = depth;
  return v;
}

}  // namespace rtb::render

// Tests of the camera presets and the fit to bounds: orthonormal right-handed views with the documented
// axes, and a fit that frames every point with the requested margin and aspect ratio.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/error.h"
#include "render/camera.h"

namespace rtb::render {
namespace {

Eigen::MatrixX3d box_corners() {
  Eigen::MatrixX3d p(8, 3);
  for (int i = 0; i < 8; ++i) p.row(i) << (i & 1 ? 2.5 : -2.5), (i & 2 ? 2.5 : -2.5), (i & 4 ? 0.5 : 0.0);
  return p;
}

TEST(RenderCamera, PresetsAreRightHandedRotationsWithTheDocumentedAxes) {
  for (auto preset : {CameraPreset::Isometric, CameraPreset::Top, CameraPreset::Front, CameraPreset::Side}) {
    const View v = make_view(camera_preset(preset), box_corners(), 4.0 / 3.0);
    const Eigen::Matrix3d r = v.model_view.topLeftCorner<3, 3>();
    EXPECT_TRUE((r * r.transpose()).isIdentity(1e-12)) << camera_preset_name(preset);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_EQ(camera_preset_from_name(camera_preset_name(preset)), preset);
  }
  const Eigen::Matrix3d top = make_view(camera_preset(CameraPreset::Top), box_corners(), 1.0).model_view.topLeftCorner<3, 3>();
  EXPECT_TRUE(top.row(0).isApprox(Eigen::RowVector3d(1, 0, 0)));  // x to the right
  EXPECT_TRUE(top.row(1).isApprox(Eigen::RowVector3d(0, 1, 0)));  // y up
  const Eigen::Matrix3d front = make_view(camera_preset(CameraPreset::Front), box_corners(), 1.0).model_view.topLeftCorner<3, 3>();
  EXPECT_TRUE(front.row(0).isApprox(Eigen::RowVector3d(1, 0, 0)));
  EXPECT_TRUE(front.row(1).isApprox(Eigen::RowVector3d(0, 0, 1)));  // z up
  EXPECT_THROW(camera_preset_from_name("oblique"), ConfigError);
}

TEST(RenderCamera, FitFramesAllPointsWithTheMarginAndAspect) {
  Camera c = camera_preset(CameraPreset::Isometric);
  c.margin = 0.1;
  const double aspect = 1.6;
  const Eigen::MatrixX3d p = box_corners();
  const View v = make_view(c, p, aspect);
  EXPECT_NEAR((v.right - v.left) / (v.top - v.bottom), aspect, 1e-12);
  double umin = 1, umax = 0, vmin = 1, vmax = 0;
  for (int i = 0; i < p.rows(); ++i) {
    const Eigen::Vector4d e = v.model_view * Eigen::Vector4d(p(i, 0), p(i, 1), p(i, 2), 1.0);
    const double u = (e.x() - v.left) / (v.right - v.left), w = (e.y() - v.bottom) / (v.top - v.bottom);
    umin = std::min(umin, u); umax = std::max(umax, u);
    vmin = std::min(vmin, w); vmax = std::max(vmax, w);
    EXPECT_GT(e.z(), v.near_plane);
    EXPECT_LT(e.z(), v.far_plane);
  }
  // The tighter direction fills exactly 1 - 2 margin of the image, centred; the other is centred inside it.
  const double fill = std::max(umax - umin, vmax - vmin);
  EXPECT_NEAR(fill, 0.8, 1e-12);
  EXPECT_NEAR(umin + umax, 1.0, 1e-12);
  EXPECT_NEAR(vmin + vmax, 1.0, 1e-12);
}

TEST(RenderCamera, DegenerateCameraIsAConfigError) {
  Camera c;
  c.view_direction = Eigen::Vector3d(0, 0, -1);
  c.up = Eigen::Vector3d(0, 0, 1);
  EXPECT_THROW(make_view(c, box_corners(), 1.0), ConfigError);
}

}  // namespace
}  // namespace rtb::render

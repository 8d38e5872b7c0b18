// Orthographic cameras for engineering views of the antenna (z along the boresight): the isometric, top,
// front and side presets, and the fit of a view to the bounds of the drawn geometry. Standard look-at and
// orthographic projection (Shreiner et al., OpenGL Programming Guide, appendix on gluLookAt / glOrtho).
#pragma once
#include <Eigen/Core>
#include <string>

namespace rtb::render {

enum class CameraPreset { Isometric, Top, Front, Side };

// Parses "isometric", "top", "front" or "side"; throws ConfigError listing them otherwise.
CameraPreset camera_preset_from_name(const std::string& name);
std::string camera_preset_name(CameraPreset preset);

struct Camera {
  Eigen::Vector3d view_direction{0.0, 0.0, -1.0};  // from the eye towards the scene (need not be unit)
  Eigen::Vector3d up{0.0, 1.0, 0.0};               // any vector not parallel to view_direction
  bool fit_to_bounds = true;                       // frame all geometry; otherwise use centre/half_height
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // [m] point at the middle of the image (fit_to_bounds false)
  double half_height = 1.0;                        // [m] half the visible height (fit_to_bounds false)
  double margin = 0.06;                            // fraction of the fitted extent left free on each side
};

// isometric: looking along (-1, 1, -1) from above the +x, -y corner; top: along -z (x right, y up);
// front: along +y (x right, z up); side: along -x (y right, z up).
Camera camera_preset(CameraPreset preset);

// A fitted view: world -> eye rotation and translation, and the orthographic box in eye coordinates.
struct View {
  Eigen::Matrix4d model_view = Eigen::Matrix4d::Identity();
  double left = -1, right = 1, bottom = -1, top = 1, near_plane = -1, far_plane = 1;
};

// The view of `camera` for a viewport of aspect ratio width/height, framing `points` (one per row, [m])
// when camera.fit_to_bounds. Throws ConfigError for a degenerate camera (zero or parallel vectors).
View make_view(const Camera& camera, const Eigen::MatrixX3d& points, double aspect);

}  // namespace rtb::render

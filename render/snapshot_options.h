// What a snapshot shows and how: image size, supersampling, camera, colour range, deformation scale,
// lighting, edges, colour bar and texts; and the two decisions made from them before drawing, the colour
// range and the page layout (3D viewport and colour bar).
#pragma once
#include <Eigen/Core>
#include <string>

#include "render/camera.h"
#include "render/colour_map.h"
#include "render/scene.h"

namespace rtb::render {

enum class RangeMode {
  Automatic,  // [min, max] of the field values over all surfaces
  Symmetric,  // [-m, m] with m the largest |value|
  Fixed,      // [range_min, range_max] as given (for comparable before/after images)
};

// The head light of the fixed-function model: colour = field colour x (ambient + diffuse max(0, n . l)) with
// n the unit normal (flipped to face the viewer) and l the unit light direction in eye coordinates (x right,
// y up, z towards the viewer). The default is mild so that shaded colours stay close to the colour bar.
struct Lighting {
  double ambient = 0.55;
  double diffuse = 0.45;
  Eigen::Vector3d direction{-0.3, 0.6, 1.0};  // towards the light, from the upper left of the viewer
};

struct SnapshotOptions {
  int width = 1200, height = 900;  // output image [px]
  int supersample = 3;             // render at this multiple and box-filter down (1 to 4)
  Camera camera = camera_preset(CameraPreset::Isometric);
  RangeMode range = RangeMode::Automatic;
  double range_min = 0.0, range_max = 0.0;  // field unit, for RangeMode::Fixed
  double deformation_scale = 1.0;           // multiplies every displacement
  bool lighting = true;                     // false: flat, unlit colours (exact colour-map values)
  Lighting light;
  bool edges = true;                        // draw quad outlines
  Rgb8 edge_colour{40, 40, 40};
  bool colour_bar = true;
  std::string title;
  std::string field_label;                  // colour bar heading; default: the first field's name
  std::string annotation;                   // extra text at the bottom (for instance a time or step)
};

// The colour range a snapshot uses [field unit]; never empty (a constant field gets +-1e-12 or +-1e-6 |v|).
struct ColourRange {
  double lo = 0.0, hi = 1.0;
};
ColourRange resolve_range(const Scene& scene, const SnapshotOptions& options);

// Where the parts of a snapshot go: the 3D viewport and the colour bar (pixels of the output image).
struct SnapshotLayout {
  int view_x = 0, view_y = 0, view_w = 0, view_h = 0;
  int bar_x = 0, bar_y = 0, bar_w = 0, bar_h = 0;
  int title_px = 0, label_px = 0;
};
SnapshotLayout snapshot_layout(const SnapshotOptions& options);

}  // namespace rtb::render

// What a snapshot shows: surfaces (plate meshes) coloured by a nodal scalar field and optionally displaced by
// a nodal displacement field, and line sets (truss members as lines, actuators as markers). Plain data from
// core/surface_mesh.h; all coordinates and displacements in metres.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/surface_mesh.h"
#include "render/colour_map.h"

namespace rtb::render {

struct SurfaceLayer {
  SurfaceMesh mesh;
  NodalField field;                 // empty values: drawn in plain grey, not part of the colour range
  Eigen::MatrixX3d displacement;    // empty, or one row per node [m]; multiplied by the deformation scale
};

enum class LineStyle { Lines, Markers };

struct LineLayer {
  LineSet lines;
  Eigen::MatrixX3d displacement;    // empty, or one row per point [m]
  LineStyle style = LineStyle::Lines;
  Rgb8 colour{90, 90, 90};
  double width_px = 2.0;            // line width or marker size in output pixels
};

struct Scene {
  std::vector<SurfaceLayer> surfaces;
  std::vector<LineLayer> lines;
};

// Checks every index, size and value; throws ConfigError naming the layer, the node and the fix.
void validate_scene(const Scene& scene);

// Node positions after adding scale x displacement (the undeformed positions when there is none).
Eigen::MatrixX3d displaced_nodes(const SurfaceLayer& layer, double scale);
Eigen::MatrixX3d displaced_points(const LineLayer& layer, double scale);

// A round (1, 2 or 5 x 10^k) deformation scale factor that makes the largest displacement about
// `fraction` of the size (bounding-box diagonal) of the scene; 1 when nothing is displaced.
double auto_deformation_scale(const Scene& scene, double fraction = 0.08);

}  // namespace rtb::render

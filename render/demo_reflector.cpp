// Synthetic demo reflector (see demo_reflector.h).
#include "render/demo_reflector.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace rtb::render {
namespace {

constexpr double kSide = 5.0;    // [m] aperture side
constexpr double kFocal = 3.0;   // [m] focal length of the paraboloid z = (x^2 + y^2) / (4 F)
constexpr int kPlates = 4;       // plates per side
constexpr int kCells = 6;        // quads per plate side

const std::string kMetre = "m";  // a named string: GCC 12 warns falsely (-Wrestrict) on assigning "m"

double surface_z(double x, double y) { return (x * x + y * y) / (4.0 * kFocal); }

// Synthetic normal displacement [m]: a thermal-bow-like pattern of about +-40 um.
double field(double x, double y) {
  const double pi = std::numbers::pi;
  return 25e-6 * std::cos(pi * x / kSide) * std::cos(pi * y / kSide) + 15e-6 * std::sin(2 * pi * x / kSide) -
         10e-6 * (x * x + y * y) / (kSide * kSide);
}

}  // namespace

Scene demo_reflector_scene() {
  Scene scene;
  const double plate = kSide / kPlates;
  const int n = kCells + 1;
  for (int pi = 0; pi < kPlates; ++pi) {
    for (int pj = 0; pj < kPlates; ++pj) {
      SurfaceLayer layer;
      layer.mesh.name = std::string("plate ").append(std::to_string(pi * kPlates + pj));
      layer.mesh.nodes.resize(n * n, 3);
      layer.field.name = "Normal displacement";
      layer.field.unit = kMetre;
      layer.field.values.resize(n * n);
      layer.displacement.resize(n * n, 3);
      const double gap = 0.01;  // [m] visible seam between plates
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double x = -kSide / 2 + pi * plate + gap + (plate - 2 * gap) * i / kCells;
          const double y = -kSide / 2 + pj * plate + gap + (plate - 2 * gap) * j / kCells;
          const int k = i * n + j;
          layer.mesh.nodes.row(k) << x, y, surface_z(x, y);
          const Eigen::Vector3d normal = Eigen::Vector3d(-x / (2 * kFocal), -y / (2 * kFocal), 1.0).normalized();
          layer.field.values(k) = field(x, y);
          layer.displacement.row(k) = field(x, y) * normal.transpose();
        }
      layer.mesh.quads.resize(kCells * kCells, 4);
      for (int i = 0; i < kCells; ++i)
        for (int j = 0; j < kCells; ++j)
          layer.mesh.quads.row(i * kCells + j) << i * n + j, (i + 1) * n + j, (i + 1) * n + j + 1, i * n + j + 1;
      scene.surfaces.push_back(std::move(layer));
    }
  }
  // Backing truss: a grid 0.4 m below the plate corners with diagonals; actuators join grid and plate corners.
  const int m = kPlates + 1;
  LineLayer truss, actuators, markers;
  truss.lines.name = "truss";
  truss.colour = {70, 70, 70};
  truss.width_px = 1.5;
  truss.lines.points.resize(m * m, 3);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const double x = -kSide / 2 + i * plate, y = -kSide / 2 + j * plate;
      truss.lines.points.row(i * m + j) << x, y, surface_z(x, y) - 0.4;
    }
  std::vector<std::array<int, 2>> seg;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      if (i + 1 < m) seg.push_back({i * m + j, (i + 1) * m + j});
      if (j + 1 < m) seg.push_back({i * m + j, i * m + j + 1});
      if (i + 1 < m && j + 1 < m) seg.push_back({i * m + j, (i + 1) * m + j + 1});
    }
  truss.lines.segments.resize(static_cast<Eigen::Index>(seg.size()), 2);
  for (std::size_t s = 0; s < seg.size(); ++s) truss.lines.segments.row(static_cast<Eigen::Index>(s)) << seg[s][0], seg[s][1];
  actuators.lines.name = "actuators";
  actuators.colour = {200, 40, 40};
  actuators.width_px = 3.0;
  actuators.lines.points.resize(2 * m * m, 3);
  actuators.lines.segments.resize(m * m, 2);
  for (int k = 0; k < m * m; ++k) {
    const Eigen::RowVector3d base = truss.lines.points.row(k);
    actuators.lines.points.row(2 * k) = base;
    actuators.lines.points.row(2 * k + 1) << base.x(), base.y(), surface_z(base.x(), base.y());
    actuators.lines.segments.row(k) << 2 * k, 2 * k + 1;
  }
  markers.lines.name = "actuator heads";
  markers.style = LineStyle::Markers;
  markers.colour = {200, 40, 40};
  markers.width_px = 6.0;
  markers.lines.points = actuators.lines.points(Eigen::seq(1, Eigen::last, 2), Eigen::all);
  scene.lines = {truss, actuators, markers};
  return scene;
}


}  // namespace rtb::render

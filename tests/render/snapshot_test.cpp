// Tests of the OSMesa snapshots: a flat plate seen from the top with a field linear in x shows viridis
// from viridis(0) at its left edge to viridis(1) at its right edge; lighting scales colours by the Lambert
// factor of the fixed-function model; the deformation scale moves geometry by scale x displacement; the
// colour bar is the colour map with nice ticks; the same input gives the same PNG bytes; bad input and a
// broken output folder give ConfigErrors that name the culprit.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "render/colour_bar.h"
#include "render/nice_ticks.h"
#include "render/png_file.h"
#include "render/snapshot_renderer.h"

namespace rtb::render {
namespace {

// One renderer for every test: creating the context and JIT-compiling the first frame dominate the cost.
SnapshotRenderer& renderer() {
  static SnapshotRenderer r;
  return r;
}

// A flat 2 m x 1 m plate in z = 0, n x m quads, with the field f = (x + 1) / 2 (0 on the left edge, 1 on the right).
SurfaceLayer flat_plate(int n = 8, int m = 4) {
  SurfaceLayer s;
  s.mesh.name = std::string("test plate");  // (move-assign: GCC 12 -Wrestrict misfires on = "literal")
  s.mesh.nodes.resize((n + 1) * (m + 1), 3);
  s.field.name = std::string("f");
  s.field.values.resize((n + 1) * (m + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= m; ++j) {
      const double x = -1.0 + 2.0 * i / n, y = -0.5 + 1.0 * j / m;
      s.mesh.nodes.row(i * (m + 1) + j) << x, y, 0.0;
      s.field.values(i * (m + 1) + j) = (x + 1.0) / 2.0;
    }
  s.mesh.quads.resize(n * m, 4);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int a = i * (m + 1) + j;
      s.mesh.quads.row(i * m + j) << a, a + m + 1, a + m + 2, a + 1;
    }
  return s;
}

SnapshotOptions top_view_options() {
  SnapshotOptions o;
  o.width = 320;
  o.height = 240;
  o.supersample = 2;
  o.camera = camera_preset(CameraPreset::Top);
  o.range = RangeMode::Fixed;
  o.range_min = 0.0;
  o.range_max = 1.0;
  o.lighting = false;
  o.edges = false;
  o.colour_bar = false;
  return o;
}

// The output pixel column whose centre sees world x, for a plate filling the top view.
double pixel_of_x(const SnapshotOptions& o, const Scene& scene, double x) {
  const SnapshotLayout L = snapshot_layout(o);
  const View v = make_view(o.camera, scene.surfaces[0].mesh.nodes, static_cast<double>(L.view_w) / L.view_h);
  return L.view_x + (x - v.left) / (v.right - v.left) * L.view_w - 0.5;
}

int max_channel_error(Rgb8 a, Rgb8 b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

TEST(RenderSnapshot, FlatPlateFromTopShowsTheColourMapAcrossIt) {
  Scene scene;
  scene.surfaces.push_back(flat_plate());
  const SnapshotOptions o = top_view_options();
  const Image img = renderer().render(scene, o);
  const SnapshotLayout L = snapshot_layout(o);
  const int row = L.view_y + L.view_h / 2;
  const double x_left = pixel_of_x(o, scene, -1.0), x_right = pixel_of_x(o, scene, 1.0);
  // Tolerance 3 levels per channel: 8-bit texels (0.5) + texture filtering and rasterisation rounding (1)
  // + box-filter rounding (0.5) + sub-pixel position of the pixel centre: viridis changes by at most
  // 2 levels per table entry, i.e. ~0.8 level per output pixel at this plate width of ~300 px (1).
  const int tolerance = 3;
  int checked = 0;
  for (int px = static_cast<int>(std::ceil(x_left)) + 1; px <= static_cast<int>(std::floor(x_right)) - 1; ++px) {
    const double t = (px - x_left) / (x_right - x_left);
    EXPECT_LE(max_channel_error(img.at(px, row), viridis(t)), tolerance) << "pixel " << px << " t " << t;
    ++checked;
  }
  EXPECT_GT(checked, 250);
  // Left and right edges: viridis(0) (dark purple) and viridis(1) (yellow).
  EXPECT_LE(max_channel_error(img.at(static_cast<int>(std::ceil(x_left)) + 1, row), viridis(0.0)), tolerance + 1);
  EXPECT_LE(max_channel_error(img.at(static_cast<int>(std::floor(x_right)) - 1, row), viridis(1.0)), tolerance + 1);
  // Outside the plate the page is white.
  EXPECT_EQ(img.at(static_cast<int>(x_left) - 3, row), (Rgb8{255, 255, 255}));
  EXPECT_EQ(img.at(1, 1), (Rgb8{255, 255, 255}));
}

TEST(RenderSnapshot, SymmetricRangePutsZeroAtTheMiddleColour) {
  // Field g = 4 f - 1 in [-1, 3]: the symmetric range is [-3, 3], so the plate's left edge (g = -1) shows
  // viridis(1/3), x = -0.5 (g = 0) the middle colour viridis(1/2) and the right edge (g = 3) viridis(1).
  Scene scene;
  scene.surfaces.push_back(flat_plate());
  scene.surfaces[0].field.values = 4.0 * scene.surfaces[0].field.values.array() - 1.0;
  SnapshotOptions o = top_view_options();
  o.range = RangeMode::Symmetric;
  const ColourRange r = resolve_range(scene, o);
  EXPECT_DOUBLE_EQ(r.lo, -3.0);
  EXPECT_DOUBLE_EQ(r.hi, 3.0);
  const Image img = renderer().render(scene, o);
  const SnapshotLayout L = snapshot_layout(o);
  const int row = L.view_y + L.view_h / 2;
  const double x_left = pixel_of_x(o, scene, -1.0), x_right = pixel_of_x(o, scene, 1.0);
  // The same 3-level budget as the linear test above; the sampled pixel centre lies within half a pixel of
  // the wanted x, where viridis changes by well under one level per pixel.
  for (const double x : {-0.75, -0.5, 0.0, 0.5}) {
    const int px = static_cast<int>(std::lround(pixel_of_x(o, scene, x)));
    const double t = ((4.0 * ((px - x_left) / (x_right - x_left)) - 1.0) + 3.0) / 6.0;
    EXPECT_LE(max_channel_error(img.at(px, row), viridis(t)), 3) << "x " << x << " t " << t;
  }
  EXPECT_LE(max_channel_error(img.at(static_cast<int>(std::lround(pixel_of_x(o, scene, -0.5))), row), viridis(0.5)), 3);
}

TEST(RenderSnapshot, LightingScalesColoursByTheLambertFactor) {
  Scene scene;
  scene.surfaces.push_back(flat_plate());
  SnapshotOptions o = top_view_options();
  const Image flat = renderer().render(scene, o);
  Lighting strong;
  strong.ambient = 0.2;
  strong.diffuse = 0.6;
  strong.direction = Eigen::Vector3d(0.5, 0.0, 1.0);
  for (const Lighting& light : {Lighting{}, strong}) {
    o.lighting = true;
    o.light = light;
    const Image lit = renderer().render(scene, o);
    // Fixed-function lighting: ambient + diffuse x cos(angle between the plate normal, eye z for a top view,
    // and the light direction) multiplies the texture colour (GL_MODULATE).
    const double factor = light.ambient + light.diffuse * light.direction.normalized().z();
    ASSERT_LT(factor, 0.95);  // the test must see a difference
    const SnapshotLayout L = snapshot_layout(o);
    const int row = L.view_y + L.view_h / 2;
    for (int px = L.view_w / 4; px < 3 * L.view_w / 4; px += 7) {
      const Rgb8 f = flat.at(px, row), l = lit.at(px, row);
      // Tolerance: 2 levels of rounding (texel x lit colour in 8 bits, then the box filter).
      EXPECT_NEAR(l.r, f.r * factor, 2.0) << px;
      EXPECT_NEAR(l.g, f.g * factor, 2.0) << px;
      EXPECT_NEAR(l.b, f.b * factor, 2.0) << px;
    }
  }
}

TEST(RenderSnapshot, DeformationScaleMovesThePlateByScaleTimesDisplacement) {
  Scene scene;
  scene.surfaces.push_back(flat_plate());
  SnapshotOptions o = top_view_options();
  o.camera.fit_to_bounds = false;  // a fixed view, so the plate moves in the image
  o.camera.half_height = 1.0;      // visible height 2 m over view_h pixels
  const SnapshotLayout L = snapshot_layout(o);
  auto left_edge = [&](const Image& img) {
    const int row = L.view_y + L.view_h / 2;
    for (int x = 0; x < L.view_w; ++x)
      if (img.at(x, row) != Rgb8{255, 255, 255}) return x;
    return -1;
  };
  const int x0 = left_edge(renderer().render(scene, o));
  scene.surfaces[0].displacement = Eigen::MatrixX3d::Zero(scene.surfaces[0].mesh.nodes.rows(), 3);
  scene.surfaces[0].displacement.col(0).setConstant(1e-4);  // 0.1 mm in +x
  o.deformation_scale = 2000.0;                             // drawn as 0.2 m
  const int x1 = left_edge(renderer().render(scene, o));
  const double expected_px = 0.2 / 2.0 * L.view_h;
  // Edge detection is exact to one pixel at each position.
  EXPECT_NEAR(x1 - x0, expected_px, 1.0);
}

TEST(RenderSnapshot, SameInputGivesTheSameBytes) {
  Scene scene;
  scene.surfaces.push_back(flat_plate(6, 3));
  scene.surfaces[0].displacement = Eigen::MatrixX3d::Zero(scene.surfaces[0].mesh.nodes.rows(), 3);
  scene.surfaces[0].displacement.col(2) = scene.surfaces[0].field.values * 2e-5;
  LineLayer truss;
  truss.lines.points.resize(2, 3);
  truss.lines.points << -1, -0.5, -0.2, 1, 0.5, -0.2;
  truss.lines.segments.resize(1, 2);
  truss.lines.segments << 0, 1;
  scene.lines.push_back(truss);
  SnapshotOptions o;
  o.width = 200;
  o.height = 150;
  o.supersample = 3;
  o.deformation_scale = 5000;
  o.title = std::string("Determinism");
  o.field_label = "Normal displacement";
  scene.surfaces[0].field.unit = std::string(1, 'm');
  const std::string a = encode_png(renderer().render(scene, o));
  const std::string b = encode_png(renderer().render(scene, o));
  SnapshotRenderer other;
  const std::string c = encode_png(other.render(scene, o));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

TEST(RenderSnapshot, ColourBarRunsFromViridisZeroToOneWithNiceTicks) {
  Scene scene;
  scene.surfaces.push_back(flat_plate());
  scene.surfaces[0].field.values *= 37e-6;  // 0 ... 37 um
  scene.surfaces[0].field.unit = std::string(1, 'm');
  SnapshotOptions o = top_view_options();
  o.width = 480;
  o.height = 360;
  o.colour_bar = true;
  o.range = RangeMode::Automatic;
  const Image img = renderer().render(scene, o);
  const SnapshotLayout L = snapshot_layout(o);
  const int cx = L.bar_x + L.bar_w / 2;
  // The gradient samples viridis at the centre of each row: top row t = 1 - 0.5 / h, bottom row t = 0.5 / h.
  EXPECT_LE(max_channel_error(img.at(cx, L.bar_y), viridis(1.0 - 0.5 / L.bar_h)), 0);
  EXPECT_LE(max_channel_error(img.at(cx, L.bar_y + L.bar_h - 1), viridis(0.5 / L.bar_h)), 0);
  // The ticks the bar labels (in um) are multiples of a 1-2-5 step inside the range.
  const TextRenderer text;
  Image scratch(200, 400);
  ColourBarStyle style;
  style.x = 20;
  style.y = 20;
  style.bar_height = 360;
  const std::vector<double> ticks = draw_colour_bar(scratch, text, 0.0, 37e-6, display_unit_for("m"), style);
  ASSERT_GE(ticks.size(), 3u);
  const double step = ticks[1] - ticks[0];
  EXPECT_TRUE(std::abs(step - 5.0) < 1e-9 || std::abs(step - 10.0) < 1e-9 || std::abs(step - 2.0) < 1e-9) << step;
  for (double v : ticks) {
    EXPECT_NEAR(v / step, std::round(v / step), 1e-9);
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 37.0);
  }
}

TEST(RenderSnapshot, BadInputIsAConfigErrorNamingTheLayer) {
  Scene scene;
  scene.surfaces.push_back(flat_plate());
  scene.surfaces[0].field.values.conservativeResize(3);
  try {
    renderer().render(scene, top_view_options());
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("test plate"), std::string::npos) << e.what();
  }
  scene.surfaces[0] = flat_plate();
  scene.surfaces[0].mesh.nodes(2, 1) = std::nan("");
  EXPECT_THROW(renderer().render(scene, top_view_options()), ConfigError);
  scene.surfaces[0] = flat_plate();
  SnapshotOptions o = top_view_options();
  o.range_max = o.range_min;
  EXPECT_THROW(renderer().render(scene, o), ConfigError);
  o = top_view_options();
  o.supersample = 9;
  EXPECT_THROW(renderer().render(scene, o), ConfigError);
}

TEST(RenderSnapshot, BrokenOutputFolderIsAConfigErrorNamingIt) {
  Scene scene;
  scene.surfaces.push_back(flat_plate(2, 1));
  try {
    renderer().render_to_png(scene, top_view_options(), "/nonexistent-rtb-out/snap.png");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-rtb-out"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rtb::render

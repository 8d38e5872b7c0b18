// Tests of the main job's outputs built from plain data: deployment frames (each plate placed by its rigid
// pose, frames at the nearest samples, a fixed camera framing every frame, the same run giving the same PNG and
// GIF bytes and a ParaView series listing existing files) and the report plots (Figure 6 carries the node's
// trajectory values, the Table 2 chart shows metres as micrometres, the convergence plot leaves out errors that
// a log axis cannot show, and plots are byte-identical run to run).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <unistd.h>

#include "core/error.h"
#include "render/png_file.h"
#include "verify/report/deployment_frames.h"
#include "verify/report/report_plots.h"

namespace rtb::verify {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

// A 1 m x 1 m flat plate in z = 0 with its lower left corner at (x0, 0), 2 x 2 quads.
SurfaceMesh square(double x0) {
  SurfaceMesh m;
  m.name = "plate";
  m.nodes.resize(9, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.nodes.row(3 * i + j) << x0 + 0.5 * i, 0.5 * j, 0.0;
  m.quads.resize(4, 4);
  m.quads << 0, 3, 4, 1, 1, 4, 5, 2, 3, 6, 7, 4, 4, 7, 8, 5;
  return m;
}

// A synthetic run: plate 0 fixed, plate 1 folding about the y axis through the origin from pi (stowed, on top
// of plate 0) to 0 (deployed) over 2 s, sampled every 0.1 s.
bodies::DeploymentResult synthetic_run() {
  bodies::DeploymentResult r;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k, angle = kPi * (1 - t / 2);
    r.time.push_back(t);
    bodies::RigidPose wing;
    wing.rotation = Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
    r.plate_poses.push_back({bodies::RigidPose{}, wing});
  }
  bodies::DeployedHinge h;
  h.name = "h";
  h.lock_time = 1.5;
  r.hinges.push_back(h);
  return r;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ReportFrames, SceneMovesEachPlateByItsPose) {
  const std::vector<SurfaceMesh> meshes = {square(-1.0), square(0.0)};
  const auto r = synthetic_run();
  const auto s = deployment_scene(meshes, r.plate_poses[0]);
  ASSERT_EQ(s.surfaces.size(), 2u);
  EXPECT_EQ(s.surfaces[0].mesh.nodes, meshes[0].nodes);  // identity pose
  // Folded by pi about y: (x, y, 0) -> (-x, y, 0) to rounding (sin pi = 1.2e-16).
  for (int n = 0; n < 9; ++n) {
    EXPECT_NEAR(s.surfaces[1].mesh.nodes(n, 0), -meshes[1].nodes(n, 0), 1e-15);
    EXPECT_NEAR(s.surfaces[1].mesh.nodes(n, 1), meshes[1].nodes(n, 1), 1e-15);
    EXPECT_NEAR(s.surfaces[1].mesh.nodes(n, 2), 0.0, 1e-15);
  }
  EXPECT_THROW(deployment_scene(meshes, {bodies::RigidPose{}}), ConfigError);
}

TEST(ReportFrames, SamplesAreTheNearestToEvenlySpacedTimes) {
  const auto r = synthetic_run();
  // 0 .. 1.5 s in 4 frames: 0, 0.5, 1.0, 1.5 s, samples 0, 5, 10, 15.
  EXPECT_EQ(frame_samples(r.time, 4, 1.5), (std::vector<std::size_t>{0, 5, 10, 15}));
  // 3 frames over 0 .. 0.25 s: 0, 0.125, 0.25 -> nearest samples 0, 1 (0.1), 2 or 3 (0.2 and 0.3 are 0.05 away).
  const auto s = frame_samples(r.time, 3, 0.25);
  EXPECT_EQ(s[0], 0u);
  EXPECT_EQ(s[1], 1u);
  EXPECT_TRUE(s[2] == 2u || s[2] == 3u);
  EXPECT_EQ(frame_samples(r.time, 2, 99.0).back(), 20u);  // clamped to the last sample
  EXPECT_THROW(frame_samples({}, 3, 1.0), ConfigError);
  EXPECT_THROW(frame_samples(r.time, 0, 1.0), ConfigError);
  EXPECT_DOUBLE_EQ(deployment_frames_end(r), 2.5);  // last lock + 1 s
}

TEST(ReportFrames, FixedCameraFramesEveryFrame) {
  const std::vector<SurfaceMesh> meshes = {square(-1.0), square(0.0)};
  const auto r = synthetic_run();
  std::vector<render::Scene> scenes;
  for (std::size_t k : {0u, 10u, 20u}) scenes.push_back(deployment_scene(meshes, r.plate_poses[k]));
  render::SnapshotOptions o;
  o.camera = render::camera_preset(render::CameraPreset::Front);  // looking along +y: x right, z up
  const auto c = fixed_camera(scenes, render::CameraPreset::Front, o);
  EXPECT_FALSE(c.fit_to_bounds);
  // Over the three frames x spans [-1, 1] and z [0, 1] (the half-folded wing stands upright at t = 1 s).
  // The fitted view is centred on the box, grown by the 6 % margins; its half height is at least half the z
  // extent over (1 - 2 margin).
  EXPECT_NEAR(c.centre.x(), 0.0, 1e-12);
  EXPECT_NEAR(c.centre.z(), 0.5, 1e-12);
  EXPECT_GE(c.half_height, 0.5 / (1 - 2 * 0.06) - 1e-12);
}

TEST(ReportFrames, SameRunGivesTheSameFilesAndTheSeriesListsThem) {
  const std::vector<SurfaceMesh> meshes = {square(-1.0), square(0.0)};
  const auto r = synthetic_run();
  DeploymentFrameOptions o;
  o.sheet_frames = 4;
  o.sheet_columns = 2;
  o.sheet_width = 160;
  o.sheet_height = 120;
  o.gif_frames = 3;
  o.gif_width = 120;
  o.gif_height = 90;
  render::SnapshotRenderer renderer;
  const fs::path base = fs::temp_directory_path() / ("rtb-frames-" + std::to_string(getpid()));
  fs::remove_all(base);
  std::vector<DeploymentFrameFiles> files;
  for (const char* d : {"a", "b"}) {
    fs::create_directories(base / d);
    files.push_back(write_deployment_frames(meshes, r, base / d, renderer, o));
  }
  const auto& f = files[0];
  EXPECT_EQ(f.sheet_times, (std::vector<double>{0.0, r.time[7], r.time[13], 2.0}));  // 0 .. 2.5 s clamped to 2 s
  EXPECT_EQ(f.vtu_files, 3);
  for (const auto& name : {f.sheet, f.gif, f.pvd}) {
    const std::string a = bytes(base / "a" / name), b = bytes(base / "b" / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, b) << name << " differs between two renderings of the same run";
  }
  EXPECT_EQ(bytes(base / "a" / f.gif).substr(0, 6), "GIF89a");
  const std::string pvd = bytes(base / "a" / f.pvd);
  for (int i = 0; i < 3; ++i) {
    const std::string vtu = "deployment_frames/frame_00" + std::to_string(i) + ".vtu";
    EXPECT_NE(pvd.find(vtu), std::string::npos) << vtu;
    EXPECT_TRUE(fs::is_regular_file(base / "a" / vtu)) << vtu;
  }
  // The sheet decodes and is white in its corner (page background).
  const auto sheet = render::decode_png(bytes(base / "a" / f.sheet));
  EXPECT_EQ(sheet.at(0, sheet.height - 1), (render::Rgb8{255, 255, 255}));
  fs::remove_all(base);
}

TEST(ReportPlots, Figure6CarriesTheNodeTrajectoryOfEveryController) {
  std::vector<lqr::Trajectory> runs(2);
  runs[0].controller = "lqr";
  runs[0].y = Eigen::MatrixXd::Random(5, 3);
  runs[1].controller = "multivariable_pi";
  runs[1].y = Eigen::MatrixXd::Random(5, 3);
  const auto p = figure6_plot(runs, 1, "µm");
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[0].name, "LQR");
  EXPECT_EQ(p.series[1].name, "multivariable PI");
  EXPECT_EQ(p.series[1].y, runs[1].y.col(1));
  EXPECT_EQ(p.series[0].x, Eigen::VectorXd::LinSpaced(5, 0, 4));  // steps 0..4
  EXPECT_NE(p.y_label.find("[µm]"), std::string::npos);
  EXPECT_THROW(figure6_plot(runs, 3, "µm"), ConfigError);
  EXPECT_THROW(figure6_plot({}, 0, "µm"), ConfigError);
  const std::string a = render::encode_png(render::render_line_plot(p)), b = render::encode_png(render::render_line_plot(p));
  EXPECT_EQ(a, b);
}

TEST(ReportPlots, BarChartIsInMicrometresAndChecksItsLabels) {
  Eigen::MatrixXd d(2, 2);
  d << 1e-6, -2.5e-6, 3e-5, 0;
  const auto b = model_truth_bar_chart("t", {"1", "2"}, {"truth", "paper"}, d);
  EXPECT_EQ(b.values, d * 1e6);
  EXPECT_NE(b.y_label.find("[µm]"), std::string::npos);
  EXPECT_THROW(model_truth_bar_chart("t", {"1"}, {"truth", "paper"}, d), ConfigError);
  // From 1 mm on the chart is in millimetres (four-digit axis labels at most).
  d(1, 1) = -2e-3;
  const auto m = model_truth_bar_chart("t", {"1", "2"}, {"truth", "paper"}, d);
  EXPECT_EQ(m.values, d * 1e3);
  EXPECT_NE(m.y_label.find("[mm]"), std::string::npos);
  // Columns near the reference: column 1 peaks at 2 mm, 67 x column 0's 30 um.
  EXPECT_EQ(columns_near(d, 0, 10.0), (std::vector<int>{0}));
  EXPECT_EQ(columns_near(d, 0, 100.0), (std::vector<int>{0, 1}));
  d(0, 0) = std::nan("");
  EXPECT_THROW(model_truth_bar_chart("t", {"1", "2"}, {"truth", "paper"}, d), ConfigError);
}

TEST(ReportPlots, ConvergencePlotLeavesOutExactPointsOnItsLogAxis) {
  const std::vector<reflector::ConvergencePoint> paper = {{1, 1, 0.5}, {2, 3, 0.1}, {3, 4, 0.0}};
  const auto p = convergence_plot("c", {{"paper", paper}});
  EXPECT_TRUE(p.log_y);
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_EQ(p.series[0].x, (Eigen::VectorXd(2) << 1, 2).finished());
  EXPECT_EQ(p.series[0].y, (Eigen::VectorXd(2) << 0.5, 0.1).finished());
  EXPECT_THROW(convergence_plot("c", {{"exact", {{1, 1, 0.0}}}}), ConfigError);
}

}  // namespace
}  // namespace rtb::verify

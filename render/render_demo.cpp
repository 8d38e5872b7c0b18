// Demo of the renderer: a paraboloid-like 5 m x 5 m reflector of 4 x 4 plates on a backing truss with
// actuators, carrying a synthetic normal displacement of some tens of micrometres, rendered from each camera
// preset; prints timings. Usage: rtb_render_demo OUT_DIR
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/bar_chart.h"
#include "render/contact_sheet.h"
#include "render/gif_file.h"
#include "render/line_plot.h"
#include "render/png_file.h"
#include "render/text_renderer.h"
#include "render/vtk_file.h"
#include "render/demo_reflector.h"
#include "render/snapshot_renderer.h"

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: rtb_render_demo OUT_DIR\n";
    return 2;
  }
  try {
    namespace r = rtb::render;
    const std::filesystem::path out = argv[1];
    rtb::ensure_output_dir(out);
    auto t0 = Clock::now();
    r::SnapshotRenderer renderer;
    std::printf("context + font + texture: %.1f ms\n", ms_since(t0));
    const r::Scene scene = r::demo_reflector_scene();
    r::SnapshotOptions o;
    o.deformation_scale = r::auto_deformation_scale(scene);
    o.title = "Synthetic thermal deformation, 5 m reflector (demo)";
    for (auto preset : {r::CameraPreset::Isometric, r::CameraPreset::Top, r::CameraPreset::Front,
                        r::CameraPreset::Side}) {
      o.camera = r::camera_preset(preset);
      t0 = Clock::now();
      const r::Image img = renderer.render(scene, o);
      const double t_render = ms_since(t0);
      t0 = Clock::now();
      r::write_png(out / ("snapshot_" + r::camera_preset_name(preset) + ".png"), img);
      std::printf("%-9s 1200x900 ss3: render %.1f ms, png %.1f ms\n", r::camera_preset_name(preset).c_str(),
                  t_render, ms_since(t0));
    }
    // One plate, top view, symmetric range (as for a mode shape), with a long title that must shrink to fit.
    {
      r::Scene one;
      one.surfaces.push_back(scene.surfaces[5]);
      r::SnapshotOptions p;
      p.camera = r::camera_preset(r::CameraPreset::Top);
      p.range = r::RangeMode::Symmetric;
      p.deformation_scale = r::auto_deformation_scale(one);
      p.title = "Plate 5 alone, symmetric colour range, top view: a deliberately long title that has to shrink";
      p.annotation = "single plate";
      renderer.render_to_png(one, p, out / "snapshot_plate5_top.png");
    }
    // Geometry only (no field: grey plates, no colour bar), as for deployment frames.
    {
      r::Scene bare = scene;
      for (auto& layer : bare.surfaces) {
        layer.field.values.resize(0);
        layer.displacement.resize(0, 3);
      }
      r::SnapshotOptions p;
      p.title = "Geometry only (deployment-frame style)";
      p.annotation = "t = 12.5 s";
      renderer.render_to_png(bare, p, out / "snapshot_geometry.png");
    }
    // Frames of a growing deformation, as a contact sheet and an animated GIF, and a ParaView series.
    std::vector<r::Image> frames;
    std::vector<std::string> captions;
    std::vector<r::PvdEntry> pvd;
    o.camera = r::camera_preset(r::CameraPreset::Isometric);
    o.range = r::RangeMode::Fixed;
    const r::ColourRange full = r::resolve_range(scene, r::SnapshotOptions{});
    o.range_min = full.lo;
    o.range_max = full.hi;
    o.width = 600;
    o.height = 450;
    o.supersample = 2;
    for (int k = 0; k <= 5; ++k) {
      r::Scene s = scene;
      const double a = k / 5.0;
      for (auto& layer : s.surfaces) {
        layer.field.values *= a;
        layer.displacement *= a;
      }
      o.title = "Frame " + std::to_string(k);
      o.annotation = "t = " + std::to_string(k) + " s";
      t0 = Clock::now();
      frames.push_back(renderer.render(s, o));
      std::printf("frame %d 600x450 ss2: %.1f ms\n", k, ms_since(t0));
      captions.push_back("load factor " + std::to_string(k * 20) + " %");
      const std::string name = "frame_" + std::to_string(k);
      r::write_vtu(out / (name + "_plates.vtu"), r::surface_grid(s.surfaces));
      r::write_vtu(out / (name + "_truss.vtu"), r::line_grid(s.lines));
      pvd.push_back({static_cast<double>(k), 0, name + "_plates.vtu"});
      pvd.push_back({static_cast<double>(k), 1, name + "_truss.vtu"});
    }
    r::write_pvd(out / "frames.pvd", pvd);
    const r::TextRenderer text;
    r::ContactSheetOptions sheet;
    sheet.title = "Synthetic deformation frames (demo)";
    t0 = Clock::now();
    r::write_png(out / "contact_sheet.png", r::contact_sheet(frames, captions, sheet, text));
    std::printf("contact sheet: %.1f ms\n", ms_since(t0));
    t0 = Clock::now();
    r::write_gif(out / "frames.gif", frames, 60);
    std::printf("gif (6 frames 600x450): %.1f ms\n", ms_since(t0));

    // Plots.
    r::LinePlotSpec curves;
    curves.title = "Node displacement during adjustment (demo data)";
    curves.x_label = "Adjustment step";
    curves.y_label = "Normal displacement [\u00b5m]";
    for (int node = 0; node < 5; ++node) {
      r::PlotSeries s;
      s.name = "node " + std::to_string(node + 1);
      s.x = Eigen::VectorXd::LinSpaced(11, 0, 10);
      s.y = s.x.unaryExpr([&](double t) { return (30.0 - 8.0 * node) * std::exp(-0.45 * t) * std::cos(0.3 * node * t); });
      s.markers = true;
      curves.series.push_back(s);
    }
    t0 = Clock::now();
    r::write_line_plot(out / "plot_curves.png", curves);
    std::printf("line plot: %.1f ms\n", ms_since(t0));
    r::LinePlotSpec err;
    err.title = "Z error against number of modes (demo data)";
    err.x_label = "Number of modes";
    err.y_label = "RMS Z error [\u00b5m]";
    err.log_y = true;
    r::PlotSeries e1;
    e1.name = "approximate model";
    e1.x = Eigen::VectorXd::LinSpaced(12, 1, 12);
    e1.y = e1.x.unaryExpr([](double m) { return 40.0 * std::pow(m, -2.2); });
    e1.markers = true;
    err.series.push_back(e1);
    r::write_line_plot(out / "plot_modes.png", err);
    r::BarChartSpec bars;
    bars.title = "Node displacement: models against truth (demo data)";
    bars.x_label = "Node";
    bars.y_label = "Displacement [\u00b5m]";
    bars.groups = {"1", "2", "3", "4", "5", "6"};
    bars.series = {"truth (Simbody)", "approximate, 6 modes", "approximate, 12 modes"};
    bars.values.resize(6, 3);
    for (int g = 0; g < 6; ++g) {
      const double truth = 20.0 * std::sin(0.9 * g + 0.4) - 4.0;
      bars.values.row(g) << truth, truth * 1.12 + 1.0, truth * 1.02;
    }
    t0 = Clock::now();
    r::write_bar_chart(out / "plot_bars.png", bars);
    std::printf("bar chart: %.1f ms\n", ms_since(t0));
  } catch (const rtb::ConfigError& e) {
    std::cerr << "rtb_render_demo: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rtb_render_demo: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

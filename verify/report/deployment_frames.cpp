// Deployment frames: scenes, contact sheet, GIF and ParaView series (see deployment_frames.h).
#include "verify/report/deployment_frames.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/contact_sheet.h"
#include "render/gif_file.h"
#include "render/png_file.h"
#include "render/text_renderer.h"
#include "render/vtk_file.h"

namespace rtb::verify {

std::vector<std::size_t> frame_samples(const std::vector<double>& time, int count, double t_end) {
  if (time.empty()) throw ConfigError("deployment frames: the run has no samples");
  if (count < 1) throw ConfigError("deployment frames: need at least one frame, got " + std::to_string(count));
  const double t0 = time.front(), t1 = std::clamp(t_end, t0, time.back());
  std::vector<std::size_t> out;
  std::size_t k = 0;
  for (int i = 0; i < count; ++i) {
    const double t = count == 1 ? t0 : t0 + (t1 - t0) * i / (count - 1);
    while (k + 1 < time.size() && std::abs(time[k + 1] - t) <= std::abs(time[k] - t)) ++k;
    out.push_back(k);
  }
  return out;
}

double deployment_frames_end(const bodies::DeploymentResult& r) {
  double last = 0;
  for (const auto& h : r.hinges) {
    if (h.lock_time < 0) return r.time.empty() ? 0.0 : r.time.back();
    last = std::max(last, h.lock_time);
  }
  return last + 1.0;
}

render::Scene deployment_scene(const std::vector<SurfaceMesh>& deployed, const std::vector<bodies::RigidPose>& poses) {
  if (deployed.size() != poses.size()) {
    throw ConfigError("deployment_scene: " + std::to_string(deployed.size()) + " plate meshes but " +
                      std::to_string(poses.size()) + " poses");
  }
  render::Scene s;
  for (std::size_t p = 0; p < deployed.size(); ++p) {
    render::SurfaceLayer layer;
    layer.mesh = deployed[p];
    const Eigen::Matrix3d& R = poses[p].rotation;
    layer.mesh.nodes = (deployed[p].nodes * R.transpose()).rowwise() + poses[p].translation.transpose();
    s.surfaces.push_back(std::move(layer));
  }
  return s;
}

render::Camera fixed_camera(const std::vector<render::Scene>& scenes, render::CameraPreset preset,
                            const render::SnapshotOptions& options) {
  Eigen::Index n = 0;
  for (const auto& s : scenes)
    for (const auto& l : s.surfaces) n += l.mesh.nodes.rows();
  Eigen::MatrixX3d all(n, 3);
  n = 0;
  for (const auto& s : scenes)
    for (const auto& l : s.surfaces) {
      all.middleRows(n, l.mesh.nodes.rows()) = l.mesh.nodes;
      n += l.mesh.nodes.rows();
    }
  render::Camera c = render::camera_preset(preset);
  const auto L = render::snapshot_layout(options);
  const render::View v = render::make_view(c, all, double(L.view_w) / L.view_h);
  const Eigen::Matrix3d rot = v.model_view.topLeftCorner<3, 3>();
  c.centre = -rot.transpose() * v.model_view.topRightCorner<3, 1>();
  c.half_height = v.top;
  c.fit_to_bounds = false;
  return c;
}

namespace {

std::string time_label(double t) {
  std::ostringstream s;
  s << "t = " << std::fixed << std::setprecision(2) << t << " s";
  return s.str();
}

std::vector<render::Scene> scenes_at(const std::vector<SurfaceMesh>& deployed, const bodies::DeploymentResult& r,
                                     const std::vector<std::size_t>& samples) {
  std::vector<render::Scene> out;
  for (std::size_t k : samples) out.push_back(deployment_scene(deployed, r.plate_poses.at(k)));
  return out;
}

render::SnapshotOptions frame_options(int w, int h) {
  render::SnapshotOptions o;
  o.width = w;
  o.height = h;
  o.supersample = 2;
  o.colour_bar = false;
  o.title = "Deployment";
  return o;
}

}  // namespace

DeploymentFrameFiles write_deployment_frames(const std::vector<SurfaceMesh>& deployed, const bodies::DeploymentResult& r,
                                             const std::filesystem::path& dir, render::SnapshotRenderer& renderer,
                                             const DeploymentFrameOptions& opt) {
  if (r.plate_poses.size() != r.time.size()) {
    throw ConfigError("deployment frames: the run has " + std::to_string(r.plate_poses.size()) + " pose samples for " +
                      std::to_string(r.time.size()) + " times");
  }
  DeploymentFrameFiles files;
  const double t_end = deployment_frames_end(r);
  // Contact sheet.
  {
    const auto samples = frame_samples(r.time, opt.sheet_frames, t_end);
    const auto scenes = scenes_at(deployed, r, samples);
    auto o = frame_options(opt.sheet_width, opt.sheet_height);
    o.camera = fixed_camera(scenes, render::CameraPreset::Isometric, o);
    std::vector<render::Image> images;
    std::vector<std::string> captions;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      o.title = "";
      images.push_back(renderer.render(scenes[i], o));
      captions.push_back(time_label(r.time[samples[i]]));
      files.sheet_times.push_back(r.time[samples[i]]);
    }
    render::ContactSheetOptions so;
    so.columns = opt.sheet_columns;
    so.tile_width = 420;
    so.caption_px = 20;
    so.title = "Deployment and latching of the wing plates (isometric view)";
    const render::TextRenderer text;
    files.sheet = opt.stem + "_sheet.png";
    render::write_png(dir / files.sheet, render::contact_sheet(images, captions, so, text));
  }
  // GIF and ParaView series at the same times.
  {
    const auto samples = frame_samples(r.time, opt.gif_frames, t_end);
    const auto scenes = scenes_at(deployed, r, samples);
    auto o = frame_options(opt.gif_width, opt.gif_height);
    o.camera = fixed_camera(scenes, render::CameraPreset::Isometric, o);
    std::vector<render::Image> frames;
    const std::string folder = opt.stem + "_frames";
    std::filesystem::create_directories(dir / folder);
    std::vector<render::PvdEntry> entries;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const double t = r.time[samples[i]];
      o.annotation = time_label(t);
      frames.push_back(renderer.render(scenes[i], o));
      std::ostringstream name;
      name << folder << "/frame_" << std::setw(3) << std::setfill('0') << i << ".vtu";
      render::write_vtu(dir / name.str(), render::surface_grid(scenes[i].surfaces));
      entries.push_back({t, 0, name.str()});
      files.series_times.push_back(t);
      ++files.vtu_files;
    }
    files.gif = opt.stem + ".gif";
    render::write_gif(dir / files.gif, frames, opt.gif_delay_cs);
    files.pvd = opt.stem + ".pvd";
    render::write_pvd(dir / files.pvd, entries);
  }
  return files;
}

}  // namespace rtb::verify

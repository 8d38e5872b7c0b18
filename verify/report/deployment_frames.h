// Deployment frames: the plates at chosen times of a deployment run (bodies/deployment.h), each
// deployed mesh placed by its rigid pose, as render scenes; and the files made of them: a contact sheet of
// frames labelled with their time, an animated GIF (fixed camera, so the view does not jump), and a ParaView
// time series (.pvd of one .vtu per frame).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "bodies/deployment.h"
#include "core/surface_mesh.h"
#include "render/camera.h"
#include "render/scene.h"
#include "render/snapshot_options.h"
#include "render/snapshot_renderer.h"

namespace rtb::verify {

// Indices of `count` (>= 1) samples nearest to evenly spaced times from time.front() to t_end (clamped to the
// last sample); ConfigError for an empty time list or count < 1.
std::vector<std::size_t> frame_samples(const std::vector<double>& time, int count, double t_end);

// The end of the interesting part of a run: one second after the last latch, or the end of the run when a
// hinge never latched.
double deployment_frames_end(const bodies::DeploymentResult& result);

// The plates at one sample: every deployed mesh moved by its pose (poses[p] for mesh p), plain grey
// surfaces. ConfigError when the counts differ.
render::Scene deployment_scene(const std::vector<SurfaceMesh>& deployed, const std::vector<bodies::RigidPose>& poses);

// A camera with a fixed view (fit_to_bounds false) that frames every scene in the viewport of `options`.
render::Camera fixed_camera(const std::vector<render::Scene>& scenes, render::CameraPreset preset,
                            const render::SnapshotOptions& options);

struct DeploymentFrameOptions {
  int sheet_frames = 8;   // contact sheet: frames, columns, frame size [px]
  int sheet_columns = 4;
  int sheet_width = 900, sheet_height = 675;
  int gif_frames = 27;    // GIF and ParaView series
  int gif_width = 640, gif_height = 480;
  int gif_delay_cs = 15;  // per frame [1/100 s]
  std::string stem = "deployment";  // file names: <stem>_sheet.png, <stem>.gif, <stem>.pvd, <stem>_frames/
};

struct DeploymentFrameFiles {
  std::string sheet, gif, pvd;          // relative to the folder
  std::vector<double> sheet_times;      // [s]
  std::vector<double> series_times;     // [s], GIF frames and .vtu files
  int vtu_files = 0;
};

// Renders and writes the contact sheet, the GIF and the ParaView series into `dir` (an existing folder).
DeploymentFrameFiles write_deployment_frames(const std::vector<SurfaceMesh>& deployed, const bodies::DeploymentResult& result,
                                             const std::filesystem::path& dir, render::SnapshotRenderer& renderer,
                                             const DeploymentFrameOptions& options = {});

}  // namespace rtb::verify

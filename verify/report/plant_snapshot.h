// One snapshot of the truth plant, as `rtb render` and the main job ask for it: what to show (the undeformed
// structure, a natural mode, a load case of the description, an orbital thermal case), which plates, the
// camera, the deformation scale and the colour range. Turns the request into the render scene and options
// (verify/report/plant_scene.h) after solving what it needs on the plant.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "bodies/static_solver.h"
#include "bodies/truth_plant.h"
#include "render/scene.h"
#include "render/snapshot_options.h"
#include "thermal/season.h"
#include "verify/thermal/thermal_load.h"

namespace rtb::verify {

enum class SnapshotSubject { Structure, Mode, LoadCase, Thermal };

// "structure", "mode", "load-case" or "thermal"; ConfigError naming --what and the choices otherwise.
SnapshotSubject snapshot_subject_from_name(const std::string& name);

struct PlantSnapshotRequest {
  SnapshotSubject what = SnapshotSubject::Structure;
  int mode = 1;                         // 1-based, as `rtb modes` numbers them (rigid-body modes included)
  std::string load_case;                // a load case of the description
  thermal::Season season;               // thermal: season and local solar time [h]
  double hour = kEquinoxHour;
  std::vector<int> plates;              // plate indices; empty: the whole antenna with truss and actuators
  render::CameraPreset camera = render::CameraPreset::Isometric;
  double scale = -1;                    // deformation scale; < 0: automatic (render::auto_deformation_scale)
  render::RangeMode range = render::RangeMode::Symmetric;
  double range_min = 0, range_max = 0;  // [m], RangeMode::Fixed
  int width = 1200, height = 900;       // [px]
};

// Parses --range: "auto" (data min to max), "symmetric" (+-max |value|) or "MIN,MAX" in micrometres
// (MIN < MAX, finite). ConfigError naming --range otherwise.
void parse_snapshot_range(const std::string& text, PlantSnapshotRequest& request);

// Resolves plate names to indices; ConfigError naming --plate and listing the plates for an unknown name.
std::vector<int> plate_indices(const bodies::StructureModel& model, const std::vector<std::string>& names);

// A mode shape (node translations, one row per model node) scaled to a 1 mm peak translation with the sign
// fixed so that the largest component is positive (eigenvector signs are arbitrary).
Eigen::MatrixX3d unit_peak_mode_shape(const Eigen::MatrixX3d& translations, double peak = 1e-3);

struct PlantSnapshot {
  render::Scene scene;
  render::SnapshotOptions options;
};

// Builds the snapshot. Throws ConfigError for a mode number above the computed count or below 1, an unknown
// load case, an hour outside [0, 24); the solvers' errors pass through.
PlantSnapshot plant_snapshot(bodies::TruthPlant& plant, const PlantSnapshotRequest& request);

// The scene and options for a given node displacement (one row per model node; empty: undeformed), with the
// request's plates, camera, scale and range; `title` and `field_label` as shown on the image.
PlantSnapshot displacement_snapshot(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement,
                                    const PlantSnapshotRequest& request, const std::string& title,
                                    const std::string& field_label);

}  // namespace rtb::verify

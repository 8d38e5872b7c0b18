// Snapshots of the truth plant from a request (see plant_snapshot.h).
#include "verify/report/plant_snapshot.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "bodies/modal_analysis.h"
#include "core/error.h"
#include "lqr/csv_matrix.h"
#include "thermal/thermal_case.h"
#include "verify/report/plant_scene.h"

namespace rtb::verify {

namespace {

std::string hour_text(double hour) {
  std::ostringstream s;
  s << std::setfill('0') << std::setw(2) << int(hour) << ":" << std::setw(2) << int(std::lround((hour - int(hour)) * 60) % 60);
  return s.str();
}

}  // namespace

SnapshotSubject snapshot_subject_from_name(const std::string& name) {
  if (name == "structure") return SnapshotSubject::Structure;
  if (name == "mode") return SnapshotSubject::Mode;
  if (name == "load-case") return SnapshotSubject::LoadCase;
  if (name == "thermal") return SnapshotSubject::Thermal;
  throw ConfigError("--what " + name + ": expected structure, mode, load-case or thermal");
}

void parse_snapshot_range(const std::string& text, PlantSnapshotRequest& r) {
  if (text == "auto") {
    r.range = render::RangeMode::Automatic;
    return;
  }
  if (text == "symmetric") {
    r.range = render::RangeMode::Symmetric;
    return;
  }
  Eigen::VectorXd v;
  try {
    v = lqr::parse_number_list(text, "--range");
  } catch (const ConfigError&) {
    throw ConfigError("--range " + text + ": expected auto, symmetric or MIN,MAX in micrometres (e.g. -20,20)");
  }
  if (v.size() != 2 || !(v(0) < v(1))) {
    throw ConfigError("--range " + text + ": expected two numbers MIN,MAX in micrometres with MIN < MAX");
  }
  r.range = render::RangeMode::Fixed;
  r.range_min = v(0) * 1e-6;
  r.range_max = v(1) * 1e-6;
}

std::vector<int> plate_indices(const bodies::StructureModel& model, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const auto& n : names) {
    int found = -1;
    std::string all;
    for (int k = 0; k < int(model.spec.plates.size()); ++k) {
      if (model.spec.plates[k].name == n) found = k;
      all += (k ? ", " : "") + model.spec.plates[k].name;
    }
    if (found < 0) throw ConfigError("--plate " + n + ": the description has no such plate (plates: " + all + ")");
    out.push_back(found);
  }
  return out;
}

Eigen::MatrixX3d unit_peak_mode_shape(const Eigen::MatrixX3d& t, double peak) {
  if (t.size() == 0) return t;
  Eigen::Index r = 0, c = 0;
  const double m = t.cwiseAbs().maxCoeff(&r, &c);
  const double norm = t.rowwise().norm().maxCoeff();
  if (!(m > 0) || !(norm > 0)) return Eigen::MatrixX3d::Zero(t.rows(), 3);
  return t * ((t(r, c) > 0 ? 1.0 : -1.0) * peak / norm);
}

PlantSnapshot displacement_snapshot(const bodies::StructureModel& model, const Eigen::MatrixX3d& d,
                                    const PlantSnapshotRequest& q, const std::string& title,
                                    const std::string& field_label) {
  PlantSnapshot s;
  s.scene = plant_scene(model, d, q.plates);
  auto& o = s.options;
  o.width = q.width;
  o.height = q.height;
  o.camera = render::camera_preset(q.camera);
  o.title = title;
  o.field_label = field_label;
  if (d.rows() == 0) {
    o.colour_bar = false;
  } else {
    o.deformation_scale = q.scale < 0 ? render::auto_deformation_scale(s.scene) : q.scale;
    o.range = q.range;
    o.range_min = q.range_min;
    o.range_max = q.range_max;
  }
  return s;
}

PlantSnapshot plant_snapshot(bodies::TruthPlant& plant, const PlantSnapshotRequest& q) {
  const bodies::StructureModel& model = plant.model();
  std::string where;
  if (!q.plates.empty()) {
    for (std::size_t i = 0; i < q.plates.size(); ++i) where += (i ? ", " : ", plate ") + model.spec.plates.at(q.plates[i]).name;
  }
  switch (q.what) {
    case SnapshotSubject::Structure:
      return displacement_snapshot(model, Eigen::MatrixX3d(), q, model.spec.name + where, "");
    case SnapshotSubject::Mode: {
      if (q.mode < 1) throw ConfigError("--mode " + std::to_string(q.mode) + ": modes are numbered from 1");
      bodies::ModalOptions mo;
      mo.count = q.mode;
      const auto modes = bodies::analyse_modes(plant, mo);
      if (int(modes.translations.size()) < q.mode) {
        throw ConfigError("--mode " + std::to_string(q.mode) + ": only " + std::to_string(modes.translations.size()) +
                          " modes were found");
      }
      std::ostringstream t;
      t << "Mode " << q.mode << ", " << std::setprecision(4) << modes.frequencies_hz[q.mode - 1] << " Hz" << where;
      return displacement_snapshot(model, unit_peak_mode_shape(modes.translations[q.mode - 1]), q, t.str(),
                                   "Normal displacement, 1 mm peak");
    }
    case SnapshotSubject::LoadCase: {
      const LoadCase* lc = nullptr;
      std::string all;
      for (const auto& c : model.spec.load_cases) {
        if (c.name == q.load_case) lc = &c;
        all += (all.empty() ? "" : ", ") + c.name;
      }
      if (!lc) {
        throw ConfigError("--load-case " + q.load_case + ": the description has no such load case (load cases: " +
                          (all.empty() ? std::string("none") : all) + ")");
      }
      bodies::StaticSolver solver(plant);
      const auto r = solver.solve(bodies::build_load_case(model, *lc));
      return displacement_snapshot(model, r.displacement, q, "Static load case " + lc->name + where,
                                   "Normal displacement");
    }
    case SnapshotSubject::Thermal: {
      thermal::check_hour(q.hour);
      const auto tcase = make_thermal_case(model, q.season);
      const double stress_free = stress_free_temperature(model, tcase);
      const auto day = thermal_fields(tcase, {q.hour});
      const auto load = thermal_load_case(model, day.steps.at(0), stress_free, "thermal");
      bodies::StaticSolver solver(plant);
      const auto r = solver.solve(load);
      return displacement_snapshot(model, r.displacement, q,
                                   std::string("Thermal deformation, ") + thermal::season_name(q.season.kind) + " " +
                                       hour_text(q.hour) + where,
                                   "Normal displacement");
    }
  }
  throw ConfigError("plant_snapshot: unknown subject");
}

}  // namespace rtb::verify

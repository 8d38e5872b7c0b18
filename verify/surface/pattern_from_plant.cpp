// The truth plant's deformed surface as the input of the far-field pattern (verify/surface/pattern_from_plant.h).
#include "verify/surface/pattern_from_plant.h"

#include <Eigen/Geometry>
#include <cmath>
#include <fmt/format.h>

#include "bodies/plate_mesher.h"
#include "render/line_plot.h"
#include "render/map_plot.h"
#include "core/error.h"
#include "verify/surface/surface_error.h"

namespace rtb::verify {

Eigen::VectorXd plant_normal_displacements(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement) {
  Eigen::VectorXd normal = Eigen::VectorXd::Zero(Eigen::Index(model.nodes.size()));
  for (const auto& ids : model.plate_nodes)
    for (int id : ids) normal[id] = normal_displacement(model, displacement, id);
  return normal;
}

rf::ReflectorSurface plant_reflector_surface(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement,
                                             double frequency_hz, double edge_taper_db, int subdivisions) {
  return plant_reflector_surface_from_normals(model, plant_normal_displacements(model, displacement), frequency_hz,
                                              edge_taper_db, subdivisions);
}

rf::ReflectorSurface plant_reflector_surface_from_normals(const bodies::StructureModel& model, const Eigen::VectorXd& normal,
                                                          double frequency_hz, double edge_taper_db,
                                                          int subdivisions) {
  if (normal.size() != Eigen::Index(model.nodes.size()))
    throw InternalError(fmt::format("plant_reflector_surface: {} normal displacements for {} model nodes",
                                    normal.size(), model.nodes.size()));
  if (!model.spec.surface.focal_length)
    throw ConfigError("rtb pattern: the description's surface is flat; the pattern needs \"surface\": "
                      "{\"type\": \"paraboloid\", \"focal_length_m\": F}");
  if (subdivisions < 1)
    throw ConfigError(fmt::format("rtb pattern: --subdivisions {} must be >= 1", subdivisions));
  const int s = subdivisions;
  std::vector<Eigen::Vector3d> pos;
  std::vector<double> dn, area;
  double radius = 0;
  for (std::size_t p = 0; p < model.plate_meshes.size(); ++p) {
    const auto& mesh = model.plate_meshes[p];
    const auto& ids = model.plate_nodes[p];
    Eigen::VectorXd w(mesh.nodes.rows());
    for (Eigen::Index i = 0; i < w.size(); ++i) {
      w[i] = normal[ids[std::size_t(i)]];
      radius = std::max(radius, mesh.nodes.row(i).head<2>().norm());
    }
    for (Eigen::Index c = 0; c < mesh.quads.rows(); ++c) {
      const Eigen::Vector4i q = mesh.quads.row(c).transpose();
      // Bilinear map of the parameter square (xi, eta) in [0, 1]^2 onto the cell's corners 0-1-2-3.
      auto weights = [](double xi, double eta) {
        return Eigen::Vector4d((1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta);
      };
      auto on_surface = [&](double xi, double eta) -> Eigen::Vector3d {
        const Eigen::Vector4d b = weights(xi, eta);
        Eigen::Vector2d v = Eigen::Vector2d::Zero();
        for (int k = 0; k < 4; ++k) v += b[k] * mesh.nodes.row(q[k]).head<2>().transpose();
        return {v.x(), v.y(), model.spec.surface.z(v.x(), v.y())};
      };
      auto normal_at = [&](double xi, double eta) {
        const Eigen::Vector4d b = weights(xi, eta);
        return b[0] * w[q[0]] + b[1] * w[q[1]] + b[2] * w[q[2]] + b[3] * w[q[3]];
      };
      for (int i = 0; i < s; ++i)
        for (int j = 0; j < s; ++j) {
          const double a0 = double(i) / s, a1 = double(i + 1) / s, b0 = double(j) / s, b1 = double(j + 1) / s;
          const Eigen::Vector3d p0 = on_surface(a0, b0), p1 = on_surface(a1, b0), p2 = on_surface(a1, b1),
                                p3 = on_surface(a0, b1);
          const double cell = 0.5 * (p2 - p0).cross(p3 - p1).norm();
          if (!(cell > 0)) continue;  // a degenerate corner of a triangle
          pos.push_back(on_surface(0.5 * (a0 + a1), 0.5 * (b0 + b1)));
          dn.push_back(normal_at(0.5 * (a0 + a1), 0.5 * (b0 + b1)));
          area.push_back(cell);
        }
    }
  }
  if (pos.empty()) throw ConfigError("rtb pattern: the description has no plates to radiate");
  rf::ReflectorSurface r;
  r.position.resize(Eigen::Index(pos.size()), 3);
  for (std::size_t i = 0; i < pos.size(); ++i) r.position.row(Eigen::Index(i)) = pos[i].transpose();
  r.normal_displacement = Eigen::Map<Eigen::VectorXd>(dn.data(), Eigen::Index(dn.size()));
  r.area = Eigen::Map<Eigen::VectorXd>(area.data(), Eigen::Index(area.size()));
  r.focal_length = *model.spec.surface.focal_length;
  r.aperture_diameter = 2.0 * radius;
  r.frequency = frequency_hz;
  r.edge_taper_db = edge_taper_db;
  return r;
}

namespace {

PatternAtFrequency pattern_of(const rf::ReflectorSurface& surface, const PatternDetail& detail = {}) {
  const double frequency_hz = surface.frequency;
  const auto ap = rf::reflector_aperture(surface);
  PatternAtFrequency out;
  out.frequency_hz = frequency_hz;
  out.feed_q = ap.feed_q;
  out.spillover_efficiency = ap.spillover_efficiency;
  out.ideal_directivity_dbi = 10.0 * std::log10(ap.ideal_gain);
  const double bw = ap.field.wavelength / surface.aperture_diameter;
  out.pattern = detail.ideal ? rf::compare_with_ideal(ap.field, bw, *detail.ideal) : rf::compare_with_ideal(ap.field, bw);
  out.aperture_efficiency = out.pattern.ideal.peak_gain / ap.ideal_gain;
  if (!detail.cuts) return out;
  const auto ideal = rf::ideal_aperture(ap.field);
  const Eigen::Vector2d c = out.pattern.ideal.peak_uv;
  const int n = 321;
  for (int axis = 0; axis < 2; ++axis) {
    PatternCut cut;
    cut.name = axis == 0 ? "E-plane (u)" : "H-plane (v)";
    cut.angle_deg.resize(n);
    cut.ideal_db.resize(n);
    cut.deformed_db.resize(n);
    // The n directions t = -4 .. 4 beamwidths along the axis, by the phase recurrence (rf/far_field.h).
    const Eigen::Vector2d d = axis == 0 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
    const double t0 = -4.0 * bw, dt = 8.0 * bw / (n - 1);
    const Eigen::VectorXd gi = rf::gain_along_line(ideal, c, d, t0, dt, n);
    const Eigen::VectorXd gd = rf::gain_along_line(ap.field, c, d, t0, dt, n);
    for (int k = 0; k < n; ++k) {
      const double t = (-4.0 + 8.0 * k / (n - 1)) * bw;
      cut.angle_deg[k] = std::asin(t) * 180.0 / M_PI;
      const double g0 = out.pattern.ideal.peak_gain;
      // Floor at -80 dB: an exact null of the ideal pattern has no logarithm.
      cut.ideal_db[k] = 10.0 * std::log10(std::max(gi[k] / g0, 1e-8));
      cut.deformed_db[k] = 10.0 * std::log10(std::max(gd[k] / g0, 1e-8));
    }
    out.cuts.push_back(std::move(cut));
  }
  return out;
}

}  // namespace

PatternAtFrequency pattern_at_frequency(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement,
                                        double frequency_hz, double edge_taper_db, int subdivisions) {
  return pattern_of(plant_reflector_surface(model, displacement, frequency_hz, edge_taper_db, subdivisions));
}

PatternAtFrequency pattern_at_frequency_from_normals(const bodies::StructureModel& model, const Eigen::VectorXd& normal,
                                                     double frequency_hz, double edge_taper_db, int subdivisions,
                                                     const PatternDetail& detail) {
  return pattern_of(plant_reflector_surface_from_normals(model, normal, frequency_hz, edge_taper_db, subdivisions), detail);
}

PatternMap pattern_map_from_normals(const bodies::StructureModel& model, const Eigen::VectorXd& normal, double frequency_hz,
                                    double edge_taper_db, int subdivisions, const rf::PatternComparison* figures,
                                    int points, double half_width) {
  if (points < 2 || !(half_width > 0))
    throw InternalError(fmt::format("pattern map: {} points over +-{:.6g} beamwidths", points, half_width));
  const auto surface = plant_reflector_surface_from_normals(model, normal, frequency_hz, edge_taper_db, subdivisions);
  const auto ap = rf::reflector_aperture(surface);
  const double bw = ap.field.wavelength / surface.aperture_diameter;
  const auto cmp = figures ? *figures : rf::compare_with_ideal(ap.field, bw);
  PatternMap map;
  map.frequency_hz = frequency_hz;
  map.gain_loss_db = cmp.gain_loss_db;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(points, -half_width * bw, half_width * bw);
  map.u = t.array() + cmp.ideal.peak_uv.x();
  map.v = t.array() + cmp.ideal.peak_uv.y();
  const Eigen::MatrixXd g = rf::gain_grid_direct(ap.field, map.u, map.v) / cmp.ideal.peak_gain;
  // Floor at -80 dB: an exact null has no logarithm.
  map.gain_db = (10.0 * g.cwiseMax(1e-8).array().log10()).matrix();
  return map;
}

void write_pattern_map(const std::filesystem::path& file, const PatternMap& map, const std::string& state) {
  render::MapPlotSpec plot;
  plot.title = fmt::format("{:.6g} GHz, {}: loss {:.3g} dB", map.frequency_hz * 1e-9, state, map.gain_loss_db);
  plot.x_label = "asin(u), E-plane [mdeg]";
  plot.y_label = "asin(v), H-plane [mdeg]";
  plot.bar_label = "Gain relative to the ideal peak [dB]";
  plot.x = map.u.array().asin() * (180e3 / M_PI);
  plot.y = map.v.array().asin() * (180e3 / M_PI);
  plot.value = map.gain_db;
  plot.lo = -40.0;
  plot.hi = 0.0;
  render::write_map_plot(file, plot);
}

nlohmann::json pattern_json(const PatternAtFrequency& p) {
  const auto& d = p.pattern.deformed;
  const auto& i = p.pattern.ideal;
  auto figures = [](const rf::PatternFigures& f) {
    return nlohmann::json{{"peak_gain_dbi", f.peak_gain_dbi},
                          {"peak_uv", {f.peak_uv.x(), f.peak_uv.y()}},
                          {"hpbw_deg", {f.hpbw_u_deg, f.hpbw_v_deg}},
                          {"first_sidelobe_db", f.sidelobe_found ? nlohmann::json(f.first_sidelobe_db)
                                                                 : nlohmann::json(nullptr)}};
  };
  return {{"frequency_ghz", p.frequency_hz / 1e9},
          {"peak_gain_dbi", d.peak_gain_dbi},
          {"gain_loss_db", p.pattern.gain_loss_db},
          {"hpbw_deg", 0.5 * (d.hpbw_u_deg + d.hpbw_v_deg)},
          {"hpbw_e_h_deg", {d.hpbw_u_deg, d.hpbw_v_deg}},
          {"first_sidelobe_db", d.sidelobe_found ? nlohmann::json(d.first_sidelobe_db) : nlohmann::json(nullptr)},
          {"pointing_error_deg", {p.pattern.pointing_error_deg.x(), p.pattern.pointing_error_deg.y()}},
          {"feed_q", p.feed_q},
          {"spillover_efficiency", p.spillover_efficiency},
          {"aperture_efficiency", p.aperture_efficiency},
          {"uniform_directivity_dbi", p.ideal_directivity_dbi},
          {"ideal", figures(i)}};
}

void write_pattern_cuts(const std::filesystem::path& file, const PatternAtFrequency& p, const std::string& state) {
  render::LinePlotSpec plot;
  plot.title = fmt::format("{:.6g} GHz, {}: gain loss {:.3g} dB", p.frequency_hz * 1e-9, state,
                           p.pattern.gain_loss_db);
  plot.x_label = "Angle from the ideal beam [mdeg]";
  plot.y_label = "Gain relative to the ideal peak [dB]";
  for (const auto& c : p.cuts) {
    const Eigen::VectorXd mdeg = c.angle_deg * 1e3;
    plot.series.push_back({c.name + ", ideal surface", mdeg, c.ideal_db.cwiseMax(-60.0), false});
    plot.series.push_back({c.name + ", deformed", mdeg, c.deformed_db.cwiseMax(-60.0), false});
  }
  render::write_line_plot(file, plot);
}

}  // namespace rtb::verify

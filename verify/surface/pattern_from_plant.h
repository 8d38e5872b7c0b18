// The truth plant's deformed surface as the input of the far-field pattern (rf/, docs/pattern.md): every plate
// quadrilateral of the model is divided into s x s sub-cells in its parameter square; each sub-cell radiates from
// its centre, placed on the design paraboloid at the bilinear interpolation of the cell's corners, with the
// bilinear interpolation of the corners' normal displacements (verify/surface/surface_error.h normal_displacement,
// towards the focus) and the vector area of its four mapped corners. The midpoint rule on the sub-cells is
// second order in their size: at 183 GHz and s = 4 a sub-cell of the default mesh spans ~0.04 m, and the phase
// k u h across it within 6 beamwidths is below 6 x 2 pi h / D ~ 0.3 rad. The gaps between plates carry no
// field. The aperture is centred on the paraboloid's axis with the diameter of the farthest plate node
// (the default antenna: 5 m); figures at each frequency for the deformed and the ideal surface
// (rf/pattern_figures.h) and the E- and H-plane cuts for plotting.
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bodies/structure_model.h"
#include "rf/pattern_figures.h"
#include "rf/reflector_aperture.h"

namespace rtb::verify {

// The default frequencies: the sounding bands of a geostationary microwave sounder, the 50-60 GHz oxygen band
// (its centre, 54 GHz), the 118.75 GHz oxygen line and the 183.31 GHz water-vapour line (line centres from
// ITU-R Recommendation P.676, "Attenuation by atmospheric gases and related effects").
inline const std::vector<double> kSounderFrequenciesGhz{54.0, 118.75, 183.31};

// Default edge illumination [dB] of the feed: -12 dB, the usual design point near maximum aperture efficiency
// of a cos^q-fed paraboloid (Stutzman and Thiele, "Antenna Theory and Design", 3rd ed., 2012, Sec. 7.5).
inline constexpr double kDefaultEdgeTaperDb = -12.0;

// The reflector surface of the model displaced by `displacement` (per model node, StaticResult::displacement).
// Throws ConfigError when the description's surface is flat (no focal length) or `subdivisions` < 1.
rf::ReflectorSurface plant_reflector_surface(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement,
                                             double frequency_hz, double edge_taper_db, int subdivisions = 4);
// The same from the normal displacement of every model node [m] (only plate nodes are read), e.g. an adjustment
// step's panel measurement scattered onto the model's nodes. InternalError for a size that differs from the
// model's node count.
rf::ReflectorSurface plant_reflector_surface_from_normals(const bodies::StructureModel& model, const Eigen::VectorXd& normal,
                                                          double frequency_hz, double edge_taper_db,
                                                          int subdivisions = 4);

struct PatternCut {
  std::string name;                  // "E-plane (u)" / "H-plane (v)"
  Eigen::VectorXd angle_deg;         // offset from the ideal peak [deg]
  Eigen::VectorXd ideal_db, deformed_db;  // gain relative to the ideal peak [dB]
};

struct PatternAtFrequency {
  double frequency_hz = 0;
  double feed_q = 0, spillover_efficiency = 0;
  double ideal_directivity_dbi = 0;  // 4 pi A / lambda^2 of the uniform aperture
  double aperture_efficiency = 0;    // ideal peak gain / that
  rf::PatternComparison pattern;     // deformed against the ideal surface
  std::vector<PatternCut> cuts;      // u and v cuts through the ideal peak, +-4 lambda / D
};

// What a pattern computes beyond the figures: the cuts (for plotting), and the ideal surface's figures when a
// series of states at one frequency has them already (null: computed).
struct PatternDetail {
  bool cuts = true;
  const rf::PatternFigures* ideal = nullptr;
};

// The normal displacement of every model node (0 off the plates) of a displacement field (StaticResult).
Eigen::VectorXd plant_normal_displacements(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement);

// Figures and cuts of the deformed surface at one frequency [Hz].
PatternAtFrequency pattern_at_frequency(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement,
                                        double frequency_hz, double edge_taper_db, int subdivisions = 4);
// The same from the normal displacement of every model node (plant_reflector_surface_from_normals).
PatternAtFrequency pattern_at_frequency_from_normals(const bodies::StructureModel& model, const Eigen::VectorXd& normal,
                                                     double frequency_hz, double edge_taper_db, int subdivisions = 4,
                                                     const PatternDetail& detail = {});

// The gain over a square (u, v) grid about the ideal peak by direct summation (rf/far_field.h gain_grid_direct),
// relative to the ideal peak [dB, floored at -80]: `points` x `points` directions over +-`half_width` lambda / D.
struct PatternMap {
  double frequency_hz = 0;
  Eigen::VectorXd u, v;     // direction cosines of the grid [-]
  Eigen::MatrixXd gain_db;  // rows u, columns v
  double gain_loss_db = 0;  // of the deformed peak (for the title)
};
// `figures`: the figures of the same surface at the same frequency (pattern_at_frequency_from_normals' `pattern`)
// when the caller has them, the ideal peak and the gain loss taken from there (null: found here).
PatternMap pattern_map_from_normals(const bodies::StructureModel& model, const Eigen::VectorXd& normal, double frequency_hz,
                                    double edge_taper_db, int subdivisions = 4, const rf::PatternComparison* figures = nullptr,
                                    int points = 129, double half_width = 4.0);
// A PNG of the map (render/map_plot.h) in the angles asin(u), asin(v) [mdeg] with a dB colour bar from -40 dB.
void write_pattern_map(const std::filesystem::path& file, const PatternMap& map, const std::string& state);

// The figures as JSON (docs/pattern.md): {"frequency_ghz", "peak_gain_dbi", "gain_loss_db", "hpbw_deg",
// "hpbw_e_h_deg", "first_sidelobe_db", "pointing_error_deg": [u, v], "feed_q", "spillover_efficiency",
// "aperture_efficiency", "uniform_directivity_dbi", "ideal": {...}}.
nlohmann::json pattern_json(const PatternAtFrequency& pattern);

// A PNG of the E- and H-plane cuts, ideal and deformed, relative to the ideal peak; `state` names the case in
// the title.
void write_pattern_cuts(const std::filesystem::path& file, const PatternAtFrequency& pattern, const std::string& state);

}  // namespace rtb::verify

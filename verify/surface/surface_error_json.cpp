// JSON of the surface-error figures (see surface_error_json.h).
#include "verify/surface/surface_error_json.h"

namespace rtb::verify {

namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

nlohmann::json surface_motion_json(const SurfaceMotion& m, bool with_focal_change) {
  nlohmann::json j = {{"translation_m", vec(m.translation)}, {"rotation_rad", vec(m.rotation)}};
  if (with_focal_change) j["focal_change_m"] = m.focal_change;
  return j;
}

nlohmann::json antenna_error_json(const AntennaSurfaceError& e) {
  return {{"rms_m", e.rms},
          {"rms_best_fit_rigid_m", e.rms_best_fit_rigid},
          {"rms_best_fit_paraboloid_m", e.rms_best_fit_paraboloid},
          {"paraboloid_fitted", e.paraboloid},
          {"reference_point_m", {0.0, 0.0, 0.0}},
          {"rigid_body", surface_motion_json(e.rigid, false)},
          {"paraboloid", surface_motion_json(e.best_paraboloid, e.paraboloid)}};
}

}  // namespace rtb::verify

// The surface-error figures (verify/surface/surface_error.h) as JSON, for `rtb thermal --json` and the report:
// a SurfaceMotion as {"translation_m": [x, y, z], "rotation_rad": [x, y, z]} (and "focal_change_m" for a
// paraboloid fit); the whole antenna as {"rms_m", "rms_best_fit_rigid_m", "rms_best_fit_paraboloid_m",
// "paraboloid_fitted", "rigid_body": motion, "paraboloid": motion with dF, "reference_point_m": [0, 0, 0]},
// every RMS area-weighted, rotations about the reference point (the paraboloid's vertex).
#pragma once
#include <nlohmann/json.hpp>

#include "verify/surface/surface_error.h"

namespace rtb::verify {

nlohmann::json surface_motion_json(const SurfaceMotion& motion, bool with_focal_change);
nlohmann::json antenna_error_json(const AntennaSurfaceError& error);

}  // namespace rtb::verify

// The report's calibration section, first after the structure summary: the antenna beside every figure the
// source paper prints (verify/paper/paper_calibration.h).
#include <algorithm>

#include "core/error.h"
#include "verify/paper/paper_calibration.h"
#include "verify/paper/paper_data.h"
#include "verify/report/report_sections.h"

namespace rtb::verify {

void calibration_section(Report& rep, ReportContext& ctx, const std::string& plate) {
  rep.md << "## Calibration against the paper\n\n";
  try {
    Report::progress("calibration: nodal influence, equinox deformation and adjustment of " + plate);
    // The noon case and its equilibrium are the context's (the thermal section's), the nodal Z the plate models'
    // (the approximate-models section's): each computed once.
    CalibrationKnown known{&ctx.equinox(), &ctx.thermal(), nullptr};
    const int on_plate = int(std::count_if(ctx.model().actuators.begin(), ctx.model().actuators.end(), [&](const auto& a) {
      return ctx.spec.plates[std::size_t(a.plate)].name == plate;
    }));
    // The plate models' failure is the approximate-models section's to report: here the calibration measures Z.
    try {
      if (on_plate == paper_controller_data().Z.rows())
        known.z_nodal = &ctx.measurements->plate_models(ctx.plant, ctx.solver, plate, kPlateModelModes).measured_nodal;
    } catch (const ConfigError&) {
      known.z_nodal = nullptr;
    }
    const auto c = paper_calibration(ctx.plant, ctx.solver, plate, 5, ctx.measurements, known);
    rep.json["calibration"] = calibration_json(c);
    rep.md << "Each figure the paper prints about its lower-left plate beside RTB's on this antenna "
              "(docs/paper-calibration.md; `rtb calibrate`).\n\n"
           << calibration_markdown(c) << "\n";
  } catch (const ConfigError& e) {
    // A description without the paper's eight-actuator plate has nothing to calibrate: say so, do not fail.
    rep.json["calibration"] = {{"skipped", e.what()}};
    rep.md << "Not computed: " << e.what() << "\n\n";
  }
}

}  // namespace rtb::verify

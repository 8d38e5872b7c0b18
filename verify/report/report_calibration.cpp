// The report's calibration section, first after the structure summary: the antenna beside every figure the
// source paper prints (verify/paper/paper_calibration.h).
#include "core/error.h"
#include "verify/paper/paper_calibration.h"
#include "verify/report/report_sections.h"

namespace rtb::verify {

void calibration_section(Report& rep, ReportContext& ctx, const std::string& plate) {
  rep.md << "## Calibration against the paper\n\n";
  try {
    Report::progress("calibration: nodal influence, equinox deformation and adjustment of " + plate);
    // The noon case and its equilibrium are the context's (the thermal section's): computed once.
    const auto c = paper_calibration(ctx.plant, ctx.solver, plate, 5, ctx.measurements, &ctx.equinox(), &ctx.thermal());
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

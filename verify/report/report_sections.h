// The sections of the main job's report (verify/report/main_job.h), one function each, in report order. Each appends
// its Markdown to rep.md, its figures to rep.json and writes its files into rep.dir; `ctx.renderer` is null
// when images are off.
#pragma once
#include <string>
#include <vector>

#include "verify/report/report.h"
#include "verify/report/report_context.h"

namespace rtb::verify {

// Modes exported for the approximate models of the compared plate (the approximate-models section's, which the
// calibration shares).
inline constexpr int kPlateModelModes = 40;

void structure_section(Report& rep, ReportContext& ctx);
void validation_section(Report& rep);
// The calibration table against the paper's printed figures on `plate` (verify/paper/paper_calibration.h).
void calibration_section(Report& rep, ReportContext& ctx, const std::string& plate);
void static_section(Report& rep, ReportContext& ctx);
void modes_section(Report& rep, ReportContext& ctx);
void thermal_section(Report& rep, ReportContext& ctx);
// The shipped mesh-convergence statement of the default antenna (verify/validation/mesh_convergence.h), printed
// when its default-resolution frequencies and equinox RMS are this run's own (after modes and thermal).
void mesh_convergence_section(Report& rep, ReportContext& ctx);
// The approximate models of `plate` against the truth plant (Table 2 procedure, bar chart of the first forced
// case, Z error against the number of modes).
void plate_models_section(Report& rep, ReportContext& ctx, const std::string& plate);
// The paper's Figure 6 on its own Table 1 data (embedded, verify/paper/paper_data.h).
void controllers_section(Report& rep, ReportContext& ctx);
void deployment_section(Report& rep, ReportContext& ctx);

// Shape adjustment (docs/adjustment.md): the equinox thermal deformation adjusted on the truth plant by LQR on every
// plate and the whole antenna with the description's stacks, then, with the stroke limit lifted, every controller and
// every approximate model; Figure 7 node curves, the RMS history with the least-squares bound, and the panel before
// and after adjustment (verify/report/report_adjustment.cpp).
void adjustment_section(Report& rep, ReportContext& ctx);

// The far-field pattern of ctx.pattern_states (verify/report/report_pattern.cpp, docs/pattern.md): the figures at the
// sounder frequencies, and with images the cuts at the highest frequency per state.
void pattern_section(Report& rep, ReportContext& ctx);
struct AdjustmentCase;      // verify/adjustment/adjustment_campaign.h
// The thermal state before the first case and the state after each case (null or refused cases skipped); the
// first case is labelled as run with the description's stacks, the others with unlimited stroke.
std::vector<PatternState> adjustment_pattern_states(const bodies::StructureModel& model,
                                                    const std::vector<const AdjustmentCase*>& cases);

}  // namespace rtb::verify

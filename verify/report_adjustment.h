// The main job's shape-adjustment section (issue 6 in the report of issue 8): the equinox thermal deformation
// adjusted on the truth plant by LQR on every plate and the whole antenna with the description's stacks, then,
// with the stroke limit lifted, every controller and every approximate model; the Figure 7 node curves, the
// RMS history, and the panel before and after adjustment as snapshots.
#pragma once
#include "bodies/static_solver.h"
#include "core/structure_spec.h"
#include "render/snapshot_renderer.h"
#include "verify/report.h"

namespace rtb {

// `plant`/`solver`: the description's truth plant (the unlimited-stroke runs build their own).
void adjustment_section(Report& rep, const StructureSpec& spec, TruthPlant& plant, StaticSolver& solver,
                        render::SnapshotRenderer* renderer);

}  // namespace rtb

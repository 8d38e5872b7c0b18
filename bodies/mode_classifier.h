// Per-plate classification of the truth plant's modes, the judgement the paper made by eye on its fitted
// mode surfaces (Section 2.2: keep the modes that bend or twist the plate, drop translations and repeats).
// Each mode's motion of one plate is measured by mass-weighted fits: its share of the modal kinetic energy,
// a rigid-body fit of the translations, the normal part of the deformation, and a polynomial fit of the
// normal deformation in the plate's own axes split by parity (the part odd about both axes is the twist).
// Criteria, thresholds and their justification: docs/modes.md.
#pragma once
#include <vector>

#include "bodies/modal_analysis.h"
#include "core/mode_set.h"

namespace rtb::bodies {

// The measures behind one classification (all dimensionless).
struct PlateModeMeasures {
  double activity = 0;         // plate's translational kinetic energy share / its mass share of the structure
  double rigid_fraction = 0;   // share of the plate's translations a rigid motion t + w x (x - c) explains
  double normal_fraction = 0;  // share of the non-rigid translation along the surface normal
  double fit_fraction = 0;     // share of the non-rigid normal displacement the polynomial fit explains
  double twist_share = 0;      // share of the fit that is odd in both plate axes (xi eta-like)
  double mac_earlier = 0;      // largest MAC with an earlier (moving) mode of this plate
  int repeats = 0;             // 1-based number of the mode it repeats (0: none)
  ModeClass cls = ModeClass::Other;
};

// Thresholds (docs/modes.md).
struct ModeClassCriteria {
  double negligible_activity = 0.01;  // below: the plate barely moves -> Other
  double rigid_fraction = 0.9;        // at or above: Rigid
  double normal_fraction = 0.5;       // below: in-plane deformation -> Other
  double fit_fraction = 0.5;          // below: finer than the fit resolves -> Other
  double torsion_share = 0.7;         // at or above: Torsion
  double bending_share = 0.3;         // at or below: Bending (between: BendingTorsion)
  double repeat_mac = 0.9;            // at or above against an earlier moving mode: Repeated
  int max_degree = 6;                 // polynomial degree of the fit (lowered for coarse meshes)
};

std::vector<PlateModeMeasures> classify_plate_modes(const StructureModel& model, int plate, const ModalAnalysis& modes,
                                                    const ModeClassCriteria& criteria = {});

// The export of one plate: node coordinates, frequencies, eigenvalues, normal shapes, mode numbers, classes.
PlateModeSet plate_mode_set(const StructureModel& model, int plate, const ModalAnalysis& modes,
                            const std::vector<PlateModeMeasures>& classes);

}  // namespace rtb::bodies

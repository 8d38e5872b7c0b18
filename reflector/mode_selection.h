// Mode selection of the paper's Section 2.2: of the modes exported for one plate, keep those whose
// deformation of the plate is bending or torsion and delete rigid translations and repeated modes
// (automatic, from the ModeClass of each mode), or keep an explicit list such as the paper's
// 1,2,5,6,8,9,10,12 for the lower-left plate.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/mode_set.h"

namespace rtb::reflector {

// The modes kept, in the order used for the rows of K, B and the columns of C.
struct ModeSelection {
  std::vector<int> columns;       // 0-based columns of PlateModeSet::shapes
  std::vector<int> mode_numbers;  // the matching 1-based global mode numbers
};

// Throws ConfigError naming the plate and the inconsistent field unless the mode set has at least one
// node and one mode, matching sizes, finite values and distinct mode numbers.
void validate_mode_set(const PlateModeSet& modes);

// True for the classes the paper keeps: Bending, Torsion, BendingTorsion.
bool is_paper_mode_class(ModeClass c);

// Automatic selection: every Bending/Torsion/BendingTorsion mode, ascending mode number. Throws ModelError
// naming the plate when no mode qualifies.
ModeSelection select_paper_modes(const PlateModeSet& modes);

// The paper's procedure (Section 2.2): N modes of the automatic selection, the lowest first, with N the number
// of actuators S (the paper keeps eight modes for the eight actuators of the lower left plate). Throws
// ModelError naming the plate when fewer than N modes qualify (export more modes).
ModeSelection select_paper_procedure_modes(const PlateModeSet& modes, int count);

// Explicit selection in the order given. Throws ConfigError naming the number when a mode number does not
// exist in the set, is repeated, or the list is empty.
ModeSelection select_listed_modes(const PlateModeSet& modes, const std::vector<int>& mode_numbers);

// Every mode of the set, ascending mode number (for the modal-flexibility model).
ModeSelection select_all_modes(const PlateModeSet& modes);

// Parses a list such as "1,2,5,6,8,9,10,12" (whitespace allowed). Throws ConfigError naming the bad item.
std::vector<int> parse_mode_list(std::string_view text);

}  // namespace rtb::reflector

// The truth plant's structure model as an Abaqus-style input deck for CalculiX (ccx 2.20 keyword syntax, the
// CalculiX 2.20 User's Manual by G. Dhondt): an independent finite-element check of RTB on the same nodes.
// Pure data in, text out (no Simbody):
//  - nodes: model node i is ccx node i + 1; mount springs add auxiliary nodes after the last model node;
//  - plates: S4 shells (ccx expands them into C3D8I solids) with the equivalent single-layer section of
//    calculix_equivalent.h (transversely isotropic, its 3 axis along each element's normal); a sliver
//    quadrilateral (an interior angle above 175 degrees) as two S3 triangles through that corner;
//  - truss members and beams: B32R (midside nodes added after the auxiliary nodes) with a BOX or RECT section (BeamSection's local y = the element's up = the
//    section's 1 axis);
//  - piezo stacks: SPRINGA axial springs of stiffness K_T between the truss and reflector node (paper Eq. 17 at
//    a held voltage);
//  - mounts: K = sum k_i a_i a_i^T split into its eigen-directions, one SPRINGA per direction to an auxiliary
//    node on that line, held (Ground) or tied to the truss node by *EQUATION (translations; linear analysis);
//  - supports and edge conditions: *BOUNDARY on the held global directions (1-3 translations, 4-6 rotations);
//  - masses: from the element densities (RTB lumps the same element masses at the nodes; it has no other
//    point masses);
//  - steps, in this order: *FREQUENCY (the lowest frequency_count modes); one *STATIC step per purely mechanical
//    load case of the description (point forces and pressures as RTB's nodal loads; cases with voltages or
//    temperatures are listed as skipped); one *STATIC step per actuator with its unit blocked-force pair (+1 N
//    on the reflector node, -1 N on the truss node, along the stack axis: the stack influence column); a
//    uniform soak of every node by soak_K. Each static step prints the displacements of the node set OUTPUT
//    (every actuator's reflector and truss node and every probe's node) to the .dat file.
#pragma once
#include <string>
#include <vector>

#include "bodies/structure_model.h"

namespace rtb::bodies {

struct CalculixDeckOptions {
  int frequency_count = 12;  // modes of the *FREQUENCY step (>= 1)
  double soak_K = 10;        // uniform temperature rise of the soak step [K]; 0: no soak step
  bool actuator_steps = true;  // one static step per actuator (its unit blocked-force pair)
};

struct CalculixDeck {
  std::string text;                        // the .inp file
  std::vector<std::string> static_steps;   // names of the static steps in deck order
  std::vector<std::string> skipped_cases;  // description load cases not exported (with the reason)
  std::vector<int> output_nodes;           // model nodes of the OUTPUT set, in ccx node order (ascending)
  int nodes = 0, elements = 0;             // ccx node and element counts (auxiliary nodes and springs included)
  int split_elements = 0;                  // quadrilaterals written as two S3 triangles (an angle above 175 deg)
};

// Throws ConfigError for options out of range (frequency_count < 1, a non-finite soak).
CalculixDeck calculix_deck(const StructureModel& model, const CalculixDeckOptions& options = {});

}  // namespace rtb::bodies

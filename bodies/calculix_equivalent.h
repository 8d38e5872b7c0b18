// What the CalculiX deck (bodies/calculix_deck.h) can represent of the truth plant, and RTB's model set to the
// same simplifications, so that a comparison of the two codes measures their elements and not their inputs.
// CalculiX 2.20 (Dhondt, "The Finite Element Method for Three-Dimensional Thermomechanical Applications", 2004;
// the CalculiX 2.20 User's Manual) expands S4 shells into C3D8I solids and takes a BOX beam section on B32R beams only:
//  - a shell is one solid layer through its thickness, so a section is an equivalent single homogeneous layer
//    that reproduces the resultant stiffness of shell_section.h: h^2 = 12 D11 / A11 (membrane and bending
//    together), in-plane E = A11 (1 - nu^2) / h with nu = A12 / A11, transverse shear G13 = S11 / h and
//    G23 = S22 / h (a linear displacement through one layer has a constant shear strain: shear factor 1),
//    density m / h, expansion NT / (A11 + A12). Its rotary inertia is m h^2 / 12, not the sandwich's
//    2 rho_f ((d/2 + t_f/2)^3 - (t_c/2)^3) / 3 + rho_c t_c^3 / 12 (twice as large for the default laminate);
//    a composite (layered) section is not used: a single linear layer would let the faces carry transverse
//    shear, which thin-face sandwich theory (Allen 1969) gives to the core, and ccx 2.20 rejects composite
//    shells attached to springs.
//  - its BOX beam section (B32R elements only) integrates four full-length walls, so the corners count twice:
//    A = 2 t (a + b), I = t a^3 / 6 + b t (a - t)^2 / 2 across the side a (measured: a 2 m cantilever of the
//    default 150 x 150 x 6 mm tube deflects 2.1199 mm in ccx against 2.1137 mm from these values and 2.2444 mm
//    from the exact hollow rectangle, i.e. I 5.9 % and A 4.2 % above the exact ones); its shear area is 0.965 A
//    and its torsion constant J = Iy + Iz (the polar moment) instead of the thin-wall values of beam_section.h
//    (Cowper's shear area, Bredt-Batho J);
//  - its beam materials are isotropic: G = E / (2 (1 + nu)) with nu < 0.5, so a fibre composite tube with
//    E / G > 3 (the default antenna's CFRP truss: 115 GPa / 20 GPa) gets nu = 0.49 and a shear modulus
//    E / 2.98 instead of its own.
// calculix_reference_model applies those differences to RTB's own model.
#pragma once
#include "bodies/beam_section.h"
#include "bodies/shell_section.h"
#include "bodies/structure_model.h"

namespace rtb::bodies {

// The single homogeneous, transversely isotropic layer CalculiX gets for a shell section (SI units).
struct EquivalentShellLayer {
  double thickness = 0;     // h [m]
  double E = 0, nu = 0;     // in-plane Young's modulus [Pa] and Poisson ratio
  double G_in_plane = 0;    // E / (2 (1 + nu)) [Pa]
  double G13 = 0, G23 = 0;  // transverse shear moduli [Pa]
  double density = 0;       // [kg/m^3]
  double cte = 0;           // [1/K]
  double rotary_inertia = 0;  // rho h^3 / 12 [kg]
};
EquivalentShellLayer equivalent_shell_layer(const ShellSection& s);

// CalculiX 2.20's BOX section constants (the shear areas and torsion constant it uses).
inline constexpr double kCalculixBoxShearAreaFactor = 0.965;

// ccx 2.20's BOX section of outer sides a (along its 1 axis) and b with walls t: area and second moments for
// bending across a (I_a, deflection along the 1 axis) and across b.
struct CalculixBoxSection {
  double A = 0, I_a = 0, I_b = 0;
};
CalculixBoxSection calculix_box_section(double a, double b, double t);

// Largest Poisson ratio the deck gives a beam material (ccx 2.20 requires nu < 0.5).
inline constexpr double kCalculixMaxPoisson = 0.49;
// The beam material's Poisson ratio in the deck: E / (2 G) - 1, limited to [0, kCalculixMaxPoisson].
double calculix_beam_poisson(const BeamSection& s);

// RTB's model with the deck's simplifications: each plate's rotary inertia that of its equivalent layer (the
// nodes' lumped rotary inertia scaled accordingly), each box beam section with ccx's A, Iy, Iz (calculix_box_section, the
// beam nodes' lumped masses accordingly), J = Iy + Iz and shear areas 0.965 A; each beam section's
// G = E / (2 (1 + calculix_beam_poisson)). Everything else (nodes, elements, supports, stacks, mounts) is unchanged.
StructureModel calculix_reference_model(StructureModel model);

}  // namespace rtb::bodies

// Cross-section properties of a straight beam: area, second moments, Saint-Venant torsion constant and
// shear areas. Solid rectangle: J from the series of Timoshenko & Goodier, "Theory of Elasticity" (1970),
// Sec. 109; shear area 5/6 A. Thin-walled rectangular box: exact second moments of the hollow rectangle,
// Bredt-Batho J = 4 A_m^2 t / perimeter_m, shear areas from the complementary shear energy of the wall shear
// flow, A_s = I^2 / (integral Q(s)^2 / t ds) (gives 0.417 A for a thin square tube, Cowper 1966 at nu = 0).
#pragma once

namespace rtb::bodies {

// Local axes: x along the beam, y along the element's "up" reference direction, z = x cross y.
// Iy = integral z^2 dA (bending about y, deflection along z), Iz = integral y^2 dA (deflection along y);
// Asy / Asz: shear areas for shear forces along y / z.
struct BeamSection { double E, G, A, Iy, Iz, J, Asy, Asz, rho, alpha; };  // Asy/Asz shear areas

// width along local y, height along local z, wall thickness (same for all four walls, < half of each side).
// Throws rtb::ConfigError for non-physical input.
BeamSection box_beam_section(double E, double G, double rho, double alpha, double width, double height, double wall);

// Solid rectangle, width along local y, height along local z. Throws rtb::ConfigError for non-physical input.
BeamSection rectangular_beam_section(double E, double G, double rho, double alpha, double width, double height);

}  // namespace rtb::bodies

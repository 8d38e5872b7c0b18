// Through-thickness (resultant) properties of a shell: membrane, bending and transverse-shear stiffness,
// thermal resultants, mass. Isotropic Mindlin-Reissner plate (Timoshenko & Woinowsky-Krieger; shear factor
// 5/6 after Reissner) and the symmetric thin-face sandwich of Allen (1969) / Zenkert (1995):
// D = E_f t_f d^2 / (2 (1 - nu_f^2)), S = G_c d^2 / t_c, d = t_c + t_f.
#pragma once
#include <Eigen/Core>

namespace rtb::bodies {

struct ShellSection {
  Eigen::Matrix3d A;        // membrane stiffness [N/m], N = A eps (Voigt xx, yy, xy engineering)
  Eigen::Matrix3d D;        // bending stiffness [N m], M = D kappa
  Eigen::Matrix2d S;        // transverse shear stiffness [N/m], Q = S gamma (xz, yz)
  Eigen::Vector3d NT_per_K; // membrane thermal force per K of mean temperature rise [N/(m K)]
  Eigen::Vector3d MT_per_K; // thermal moment per K of (top - bottom) face temperature difference [N m/(m K)]
  double areal_mass;        // [kg/m^2]
  double rotary_inertia;    // integral of rho z^2 dz [kg]
  double thickness;         // total [m]
  double drilling_stiffness_factor = 1e-3;  // fictitious drilling penalty, fraction of a membrane shear scale
};

// Homogeneous isotropic plate of thickness h: A = E h/(1-nu^2) Q, D = E h^3/(12(1-nu^2)) Q,
// S = (5/6) G h I, NT = E h alpha/(1-nu) [1,1,0], MT = E h^2 alpha/(12(1-nu)) [1,1,0] for a temperature
// linear through the thickness. Throws rtb::ConfigError for non-physical input.
ShellSection isotropic_shell_section(double E, double nu, double h, double rho, double alpha);

// Symmetric sandwich: two isotropic faces (E_face, nu_face, t_face, rho_face, alpha_face) on a core of
// thickness t_core with transverse shear moduli G_core_xz, G_core_yz (core in-plane and bending stiffness
// and the faces' own bending about their mid-planes are neglected; the latter is a fraction
// t_f^2/(3 d^2) of D, 1.7e-5 for the default 0.5 mm / 70 mm laminate). The faces carry the thermal
// resultants: a top-minus-bottom face difference dT gives the free curvature alpha_f dT / d.
// Top face is the +z side of the element normal. Throws rtb::ConfigError for non-physical input.
ShellSection sandwich_shell_section(double E_face, double nu_face, double t_face, double rho_face, double alpha_face,
                                    double G_core_xz, double G_core_yz, double rho_core, double t_core);

}  // namespace rtb::bodies

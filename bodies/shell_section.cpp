// Shell section resultants: isotropic Mindlin plate and Allen/Zenkert thin-face sandwich.
#include "bodies/shell_section.h"

#include "core/number_format.h"

#include <cmath>
#include <string>

#include "bodies/section_checks.h"
#include "core/error.h"

namespace rtb::bodies {
namespace {

using detail::require_positive;

void require_finite(double v, const char* what, const char* fn) {
  if (!std::isfinite(v)) throw ConfigError(std::string(fn) + ": " + what + " must be finite");
}

void require_poisson(double nu, const char* fn) {
  if (!(nu > -1.0 && nu < 0.5))
    throw ConfigError(std::string(fn) + ": Poisson ratio must lie in (-1, 0.5) (got " + format_number(nu, 6) + ")");
}

// Plane-stress reduced stiffness pattern of an isotropic material, divided by E/(1-nu^2).
Eigen::Matrix3d plane_stress_pattern(double nu) {
  Eigen::Matrix3d Q;
  Q << 1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu);
  return Q;
}

}  // namespace

ShellSection isotropic_shell_section(double E, double nu, double h, double rho, double alpha) {
  const char* fn = "isotropic_shell_section";
  require_positive(E, "Young's modulus E", fn);
  require_poisson(nu, fn);
  require_positive(h, "thickness h", fn);
  require_positive(rho, "density rho", fn);
  require_finite(alpha, "CTE alpha", fn);
  const double G = E / (2.0 * (1.0 + nu));
  const double shear_factor = 5.0 / 6.0;  // Reissner's shear correction for a homogeneous plate
  ShellSection s;
  const Eigen::Matrix3d Q = E / (1.0 - nu * nu) * plane_stress_pattern(nu);
  s.A = h * Q;
  s.D = h * h * h / 12.0 * Q;
  s.S = shear_factor * G * h * Eigen::Matrix2d::Identity();
  const double beta = E * alpha / (1.0 - nu);  // thermal stress per K in plane stress
  s.NT_per_K = Eigen::Vector3d(beta * h, beta * h, 0.0);
  // T(z) = dT z / h (top minus bottom = dT): M_T = int beta T z dz = beta dT h^2 / 12.
  s.MT_per_K = Eigen::Vector3d(beta * h * h / 12.0, beta * h * h / 12.0, 0.0);
  s.areal_mass = rho * h;
  s.rotary_inertia = rho * h * h * h / 12.0;
  s.thickness = h;
  return s;
}

ShellSection sandwich_shell_section(double E_face, double nu_face, double t_face, double rho_face, double alpha_face,
                                    double G_core_xz, double G_core_yz, double rho_core, double t_core) {
  const char* fn = "sandwich_shell_section";
  require_positive(E_face, "face Young's modulus E_face", fn);
  require_poisson(nu_face, fn);
  require_positive(t_face, "face thickness t_face", fn);
  require_positive(rho_face, "face density rho_face", fn);
  require_finite(alpha_face, "face CTE alpha_face", fn);
  require_positive(G_core_xz, "core shear modulus G_core_xz", fn);
  require_positive(G_core_yz, "core shear modulus G_core_yz", fn);
  if (!(rho_core >= 0.0) || !std::isfinite(rho_core)) throw ConfigError(std::string(fn) + ": rho_core must be >= 0");
  require_positive(t_core, "core thickness t_core", fn);

  const double d = t_core + t_face;  // distance between face mid-planes
  const Eigen::Matrix3d Q = E_face / (1.0 - nu_face * nu_face) * plane_stress_pattern(nu_face);
  ShellSection s;
  s.A = 2.0 * t_face * Q;                        // two faces, core in-plane stiffness neglected
  s.D = t_face * d * d / 2.0 * Q;                // faces at +-d/2 (Allen), own bending neglected
  s.S = Eigen::Vector2d(G_core_xz, G_core_yz).asDiagonal();
  s.S *= d * d / t_core;                         // Allen's S = G_c d^2 / t_c
  const double beta = E_face * alpha_face / (1.0 - nu_face * nu_face) * (1.0 + nu_face);  // = E alpha/(1-nu)
  s.NT_per_K = Eigen::Vector3d(2.0 * t_face * beta, 2.0 * t_face * beta, 0.0);
  // faces at +-d/2 at temperatures +-dT/2: M_T = 2 * beta t_f (dT/2)(d/2) = beta t_f d dT / 2.
  s.MT_per_K = Eigen::Vector3d(beta * t_face * d / 2.0, beta * t_face * d / 2.0, 0.0);
  s.areal_mass = 2.0 * rho_face * t_face + rho_core * t_core;
  const double zi = 0.5 * t_core, zo = 0.5 * t_core + t_face;
  s.rotary_inertia = 2.0 * rho_face * (zo * zo * zo - zi * zi * zi) / 3.0 + rho_core * t_core * t_core * t_core / 12.0;
  s.thickness = t_core + 2.0 * t_face;
  return s;
}

}  // namespace rtb::bodies

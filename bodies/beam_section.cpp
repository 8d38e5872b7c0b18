// Beam cross-section properties: solid rectangle and thin-walled rectangular box.
#include "bodies/beam_section.h"

#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "bodies/section_checks.h"
#include "core/error.h"

namespace rtb::bodies {
namespace {

using detail::require_positive;

void check_material(double E, double G, double rho, double alpha, const char* fn) {
  require_positive(E, "Young's modulus E", fn);
  require_positive(G, "shear modulus G", fn);
  require_positive(rho, "density rho", fn);
  if (!std::isfinite(alpha)) throw ConfigError(std::string(fn) + ": CTE alpha must be finite");
}

// Integral over [0, L] of a polynomial of degree <= 5 by 3-point Gauss-Legendre (exact).
template <class F>
double gauss3(double L, F f) {
  const double r = std::sqrt(0.6);
  return L / 2.0 * (5.0 / 9.0 * f(L / 2.0 * (1.0 - r)) + 8.0 / 9.0 * f(L / 2.0) + 5.0 / 9.0 * f(L / 2.0 * (1.0 + r)));
}

// Energy shear area of a thin-walled box for a shear force along the centre-line side b (other side c, wall t).
// The section is mirror symmetric about the axis along the force, so the shear flow vanishes at the mid-points
// of the two walls of length c, which cross that axis.
double box_shear_area(double b, double c, double t) {
  // second moment about the axis across the force (coordinate s along the force, from -b/2 to b/2):
  const double I = 2.0 * t * b * b * b / 12.0 + 2.0 * c * t * (b / 2.0) * (b / 2.0);
  // start at the middle of a wall of length c (at s = b/2), where Q = 0; go to the corner, then along a wall
  // of length b from s = b/2 to s = -b/2. The other three quarters follow by symmetry.
  const double half_c = gauss3(c / 2.0, [&](double y) {
    const double Q = t * (b / 2.0) * y;
    return Q * Q / t;
  });
  const double side_b = gauss3(b, [&](double u) {
    const double s = b / 2.0 - u;
    const double Q = t * (b / 2.0) * (c / 2.0) + t * (b * b / 4.0 - s * s) / 2.0;
    return Q * Q / t;
  });
  return I * I / (4.0 * half_c + 2.0 * side_b);
}

}  // namespace

BeamSection rectangular_beam_section(double E, double G, double rho, double alpha, double width, double height) {
  const char* fn = "rectangular_beam_section";
  check_material(E, G, rho, alpha, fn);
  require_positive(width, "width", fn);
  require_positive(height, "height", fn);
  BeamSection s{};
  s.E = E;
  s.G = G;
  s.rho = rho;
  s.alpha = alpha;
  s.A = width * height;
  s.Iz = height * width * width * width / 12.0;
  s.Iy = width * height * height * height / 12.0;
  // Saint-Venant torsion of a rectangle a >= b (Timoshenko & Goodier Sec. 109):
  // J = a b^3 / 3 * (1 - 192 b / (pi^5 a) * sum_{n odd} tanh(n pi a / (2 b)) / n^5); 50 terms: error < 1e-10.
  const double a = std::max(width, height), b = std::min(width, height);
  double sum = 0.0;
  for (int n = 1; n < 100; n += 2) sum += std::tanh(n * std::numbers::pi * a / (2.0 * b)) / std::pow(n, 5);
  s.J = a * b * b * b / 3.0 * (1.0 - 192.0 * b / (std::pow(std::numbers::pi, 5) * a) * sum);
  s.Asy = s.Asz = 5.0 / 6.0 * s.A;  // Timoshenko's shear factor of a rectangle
  return s;
}

BeamSection box_beam_section(double E, double G, double rho, double alpha, double width, double height, double wall) {
  const char* fn = "box_beam_section";
  check_material(E, G, rho, alpha, fn);
  require_positive(width, "width", fn);
  require_positive(height, "height", fn);
  require_positive(wall, "wall thickness", fn);
  if (!(2.0 * wall < std::min(width, height)))
    throw ConfigError(std::string(fn) + ": wall thickness " + format_number(wall, 6) +
                      " m must be less than half the smaller side (" + format_number(std::min(width, height), 6) + " m)");
  BeamSection s{};
  s.E = E;
  s.G = G;
  s.rho = rho;
  s.alpha = alpha;
  const double wi = width - 2.0 * wall, hi = height - 2.0 * wall;
  s.A = width * height - wi * hi;
  s.Iz = (height * width * width * width - hi * wi * wi * wi) / 12.0;
  s.Iy = (width * height * height * height - wi * hi * hi * hi) / 12.0;
  const double bm = width - wall, hm = height - wall;  // centre-line dimensions
  s.J = 4.0 * (bm * hm) * (bm * hm) * wall / (2.0 * (bm + hm));
  s.Asy = box_shear_area(bm, hm, wall);
  s.Asz = box_shear_area(hm, bm, wall);
  return s;
}

}  // namespace rtb::bodies

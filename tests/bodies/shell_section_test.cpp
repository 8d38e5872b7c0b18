// The sandwich section (bodies/shell_section.h) against the plate theory it approximates, derived here
// independently: the faces' bending stiffness by direct integration of E z^2 / (1 - nu^2) through their thickness,
// and the thermal curvature of a top-minus-bottom face difference from the faces' free strains.
#include <gtest/gtest.h>

#include <cmath>

#include "bodies/shell_section.h"

namespace rtb::bodies {
namespace {

TEST(ShellSection, SandwichBendingStiffnessIsTheFacesIntegral) {
  // Default laminate (core/default_antenna.json): 0.5 mm T300 faces, 69 mm core.
  const double E = 50e9, nu = 0.3, t = 0.0005, c = 0.069;
  const auto s = sandwich_shell_section(E, nu, t, 1550, 2e-6, 310e6, 170e6, 60, c);
  // Exact: D = E / (1 - nu^2) * 2 * int_{c/2}^{c/2 + t} z^2 dz. The section neglects the faces' own bending,
  // a fraction t^2 / (3 d^2) of D (d = c + t): the bound, plus rounding.
  const double exact = E / (1 - nu * nu) * 2.0 / 3.0 * (std::pow(c / 2 + t, 3) - std::pow(c / 2, 3));
  const double d = c + t;
  EXPECT_NEAR(s.D(0, 0) / exact, 1.0, t * t / (3 * d * d) + 1e-14);
  EXPECT_GT(exact, s.D(0, 0));  // what is neglected is positive
  // Isotropic faces: D = D11 [[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]].
  EXPECT_NEAR(s.D(0, 1), nu * s.D(0, 0), 1e-12 * s.D(0, 0));
  EXPECT_NEAR(s.D(2, 2), (1 - nu) / 2 * s.D(0, 0), 1e-12 * s.D(0, 0));
  // Orthotropic core: the two shear stiffnesses keep the ratio of the core moduli (S = G d^2 / c).
  EXPECT_NEAR(s.S(0, 0) / s.S(1, 1), 310.0 / 170.0, 1e-12);
}

}  // namespace
}  // namespace rtb::bodies

// The truth plant's deformed surface as the input of the far-field pattern (verify/surface/pattern_from_plant.h): the
// sub-cells' normal displacements are the bilinear interpolation of the nodes', so a normal displacement
// affine in (x, y) is reproduced exactly (the bilinear weights reproduce x and y themselves); the sub-cells
// cover the plates' area; the ideal surface has no gain loss and no pointing error.
#include <gtest/gtest.h>

#include <cmath>

#include "bodies/plate_mesher.h"
#include "core/error.h"
#include "core/spec_json.h"
#include "verify/surface/pattern_from_plant.h"
#include "verify/surface/tributary_area.h"

namespace rtb::verify {
namespace {

TEST(VerifyPatternFromPlant, AffineNormalDisplacementIsReproducedAndTheAreaCovered) {
  const auto model = bodies::build_structure_model(load_spec_or_default(""));
  // u = (c0 + c1 x + c2 y) n at every plate node: its normal component is the affine field itself.
  const double c0 = 2e-6, c1 = 3e-6, c2 = -1e-6;
  Eigen::MatrixX3d u = Eigen::MatrixX3d::Zero(Eigen::Index(model.nodes.size()), 3);
  double plate_area = 0;
  for (std::size_t p = 0; p < model.plate_nodes.size(); ++p) {
    plate_area += tributary_areas(model.plate_meshes[p]).sum();
    for (int id : model.plate_nodes[p]) {
      const Eigen::Vector3d x = model.nodes[std::size_t(id)].position;
      u.row(id) = (c0 + c1 * x.x() + c2 * x.y()) * bodies::surface_normal(model.spec.surface, x.x(), x.y()).transpose();
    }
  }
  const auto s = plant_reflector_surface(model, u, 54e9, -12.0, 3);
  for (Eigen::Index i = 0; i < s.position.rows(); ++i) {
    // Round-off of a few operations on micrometres.
    EXPECT_NEAR(s.normal_displacement[i], c0 + c1 * s.position(i, 0) + c2 * s.position(i, 1), 1e-18);
    EXPECT_NEAR(s.position(i, 2), model.spec.surface.z(s.position(i, 0), s.position(i, 1)), 1e-15);
  }
  // The sub-cells' corners lie on the paraboloid, the mesh cells' areas are those of flat quads through their
  // corners: the two differ by the cells' sag, second order in cell size / radius of curvature,
  // (0.18 m / 8 m)^2 = 5e-4 on the default mesh.
  EXPECT_NEAR(s.area.sum() / plate_area, 1.0, 5e-4);
  EXPECT_NEAR(s.aperture_diameter, 5.0, 1e-3);  // the farthest node is on the 5 m rim (corners at 2.499995 m)
}

TEST(VerifyPatternFromPlant, IdealSurfaceHasNoLossAndNoPointingError) {
  const auto model = bodies::build_structure_model(load_spec_or_default(""));
  const Eigen::MatrixX3d u = Eigen::MatrixX3d::Zero(Eigen::Index(model.nodes.size()), 3);
  const auto p = pattern_at_frequency(model, u, 54e9, -12.0, 2);
  EXPECT_EQ(p.pattern.gain_loss_db, 0.0);  // the same aperture evaluated twice: identical sums
  EXPECT_EQ(p.pattern.pointing_error_deg.norm(), 0.0);
  // Mirror-symmetric plates about both axes: the peak on boresight to the search resolution (1e-6 lambda/D).
  EXPECT_LT(p.pattern.ideal.peak_uv.norm(), 1e-6 * (299792458.0 / 54e9) / 5.0);
  // Aperture efficiency <= spillover efficiency (the taper efficiency is <= 1 by Cauchy-Schwarz).
  EXPECT_LE(p.aperture_efficiency, p.spillover_efficiency);
}

TEST(VerifyPatternFromPlant, FlatDescriptionIsAConfigError) {
  auto spec = load_spec_or_default("");
  spec.surface.focal_length.reset();
  const auto model = bodies::build_structure_model(spec);
  const Eigen::MatrixX3d u = Eigen::MatrixX3d::Zero(Eigen::Index(model.nodes.size()), 3);
  EXPECT_THROW(plant_reflector_surface(model, u, 54e9, -12.0), ConfigError);
}

}  // namespace
}  // namespace rtb::verify

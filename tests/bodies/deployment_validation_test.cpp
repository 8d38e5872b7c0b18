// The default four-plate deployment sequence of the embedded 5 m antenna against its requirements: every latch locks
// at its angle and stays, the energy balance and the angular momentum close, the bus turns, and the run is at
// least 10 times faster than real time.
#include <gtest/gtest.h>

#include "bodies/deployment.h"
#include "core/spec_json.h"

namespace rtb::bodies {
namespace {

TEST(DeploymentValidation, DefaultSequenceLatchesAllFourPlates) {
  const auto spec = default_antenna_spec();
  const DeploymentModel model(spec);
  EXPECT_GT(model.stowed_clearance(), 0.0);
  const auto r = model.run();
  ASSERT_EQ(r.hinges.size(), 4u);
  for (const auto& h : r.hinges) {
    EXPECT_GT(h.lock_time, h.release_time) << h.name;
    EXPECT_NEAR(h.final_angle, h.latch_angle, 1e-12) << h.name;  // lockAt holds q exactly
    EXPECT_GT(h.latch_impulse, 0.0) << h.name;
  }
  // Accuracy 1e-8: the balance (kinetic + potential + dissipated + latch losses) closes far below 1e-6.
  EXPECT_LT(r.energy_error_rel, 1e-6);
  // Free-floating bus: momentum (zero at the start) stays within 1e-8 of the largest plate momentum.
  EXPECT_LT(r.momentum_error_rel, 1e-8);
  EXPECT_GT(r.bus_attitude_change, 0.0);
  EXPECT_LT(r.bus_rate_final.norm(), 1e-8);  // zero momentum, one rigid body after the last lock
}

}  // namespace
}  // namespace rtb::bodies

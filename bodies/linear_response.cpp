// Linear static response of the truth plant (see linear_response.h).
#include "bodies/linear_response.h"

#include "core/number_format.h"

#include "core/error.h"

namespace rtb::bodies {

Eigen::VectorXd reference_generalized_force(TruthPlant& plant, const ModelLoadCase& load) {
  plant.reset_configuration();
  const auto clamps = plant.set_load(load);
  if (!clamps.empty()) {
    throw ModelError("load case '" + load.name + "': actuator " + clamps[0].actuator + " would need " +
                     format_number(clamps[0].commanded, 6) + " V, beyond its limits; lower the load");
  }
  // At the reference configuration every element is unstrained, so Simbody's generalized force is the applied
  // part alone.
  return plant.generalized_force();
}

LinearResponse linear_response(TruthPlant& plant, const StaticSolver& solver, const ModelLoadCase& load) {
  LinearResponse r;
  r.speeds = solver.solve_linear(reference_generalized_force(plant, load));
  r.translations = plant.node_translations_of(r.speeds);
  return r;
}

}  // namespace rtb::bodies

// Linear static response of the truth plant: the small-displacement limit of StaticSolver. A load at the
// reference (undeformed) configuration has the generalized force b = J^T f (point forces, moments) plus the
// stack pairs +-K_T n d33 V along each actuator axis (paper Eq. 15-17 at zero elongation); the response is
// x = K^-1 b with the solver's stored tangent factorisation, and the node motions are J x. Used for the
// residual (static) correction of truncated modal models (Craig & Kurdila, Fundamentals of Structural
// Dynamics, 2nd ed., Sec. 14.6: residual flexibility G_res = K^-1 - sum_kept phi phi^T / omega^2).
#pragma once
#include <Eigen/Core>

#include "bodies/static_solver.h"

namespace rtb::bodies {

// Generalized force of `load` at the reference configuration (leaves the plant there, with `load` set).
// Throws ModelError when the piezo limits would clamp a commanded voltage (the load is then not linear).
Eigen::VectorXd reference_generalized_force(TruthPlant& plant, const ModelLoadCase& load);

// x = K^-1 b in the plant's generalized speeds, and the node translations J x (rows: model nodes) [m].
struct LinearResponse {
  Eigen::VectorXd speeds;
  Eigen::MatrixX3d translations;
};
LinearResponse linear_response(TruthPlant& plant, const StaticSolver& solver, const ModelLoadCase& load);

}  // namespace rtb::bodies

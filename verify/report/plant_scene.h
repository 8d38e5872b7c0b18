// Snapshot scenes of the truth plant for the renderer: every plate mesh coloured by its normal
// displacement and displaced by the node displacements, the truss as lines, the actuators as markers.
#pragma once
#include <Eigen/Core>

#include "bodies/structure_model.h"
#include "render/scene.h"

namespace rtb::verify {

// Normal displacement u . n of every node of plate k [m] (n: the surface normal at the node).
Eigen::VectorXd plate_normal_displacement(const bodies::StructureModel& model, int k, const Eigen::MatrixX3d& displacement);

// `displacement` has one row per model node (empty: undeformed geometry, plain colours). `plates`: indices to
// draw (empty: all).
render::Scene plant_scene(const bodies::StructureModel& model, const Eigen::MatrixX3d& displacement,
                          const std::vector<int>& plates = {});

}  // namespace rtb::verify

// The discrete structural model built from a StructureSpec, before any Simbody object exists: nodes with
// their supports and lumped masses, MITC4 shell elements of the plates, Timoshenko beam elements of the truss
// and beams, piezo actuators between truss and reflector nodes, probes, and load cases reduced to nodal loads,
// nodal temperatures and actuator voltages. Plain data; the truth plant (truth_plant.h) turns it into a
// Simbody MultibodySystem.
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "bodies/beam_section.h"
#include "bodies/shell_section.h"
#include "core/structure_spec.h"
#include "core/surface_mesh.h"

namespace rtb::bodies {

struct ModelNode {
  enum class Kind { Plate, Truss, Beam } kind = Kind::Plate;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // reference position [m]
  Fixity fix;
  double mass = 0;            // lumped [kg]
  double rotary_inertia = 0;  // lumped, about every axis through the node [kg m^2]
  // Shell nodes: the fictitious drilling rotation (about each shell's normal) carries the inertia of the drilling
  // penalty at kDrillingFrequencyHz in place of the section's rotary inertia. The node's inertia tensor is
  // rotary_inertia I + drilling_inertia_correction (global axes; negative semi-definite, zero off the shells).
  Eigen::Matrix3d drilling_inertia_correction = Eigen::Matrix3d::Zero();
  int owner = -1;             // plate index (Plate), beam index (Beam), -1 for truss nodes
  std::string label;          // "lower_left[12,3]", truss node name, "beam[4]"
};

// Uncoupled frequency of a shell node's drilling rotation, sqrt(k_d / j_d) / (2 pi), with k_d the element's drilling
// penalty per unit area and j_d the drilling inertia per unit area (structure_model.cpp): far above every
// frequency of interest (the antenna's and the validation plates' classified modes lie below 5 kHz), so that the
// fictitious rotation adds no spurious mode there, and below the stiffness scale max K_ii / M_ii of the
// modal analysis (1e10 to 4e11 rad^2/s^2 against (2 pi 20 kHz)^2 = 1.6e10) so that its shift and rigid-body
// threshold stay as documented (docs/modes.md).
constexpr double kDrillingFrequencyHz = 2.0e4;

struct ModelShell {
  std::array<int, 4> nodes{};
  int plate = 0;              // index into plates; its section is shell_sections[plate]
};

struct ModelBeam {
  std::array<int, 2> nodes{};
  int section = 0;            // index into beam_sections
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  bool truss = true;          // truss member (true) or validation beam (false)
  int member = -1;            // index of the truss member or beam it belongs to
};

struct ModelActuator {
  std::string name;
  int plate = 0;
  int truss_node = 0, plate_node = 0;  // model node indices
  double length = 0;                   // reference distance between the two nodes [m]
  double snap_distance = 0;            // distance from the requested point to the node used [m]
  PiezoSpec piezo;
};

// A mount between a reflector node and a truss node (other_node) or Ground (other_node = -1): the force on the
// reflector node is -K (u_plate - u_other), K = sum_i k_i a_i a_i^T (core/structure_spec.h MountSpec).
struct ModelMount {
  std::string name;
  int plate_node = 0, other_node = -1;
  Eigen::Matrix3d K = Eigen::Matrix3d::Zero();  // [N/m], global axes
  double snap_distance = 0;
};

// A probe reads sum_i weights_i u(nodes_i): the element's shape functions at a plate point
// (bodies/plate_point_interpolation.h), or one node (a truss node, a beam end, a snapped plate point).
struct ModelProbe {
  std::string name;
  int node = 0;               // the nearest node (the one used when snapped)
  double snap_distance = 0;   // [m] from the requested point to the point used (0 when interpolated inside)
  bool snapped = false;
  std::vector<int> nodes;
  std::vector<double> weights;
  // The probe's displacement from the node displacements (rows: model nodes) [m].
  Eigen::Vector3d displacement(const Eigen::MatrixX3d& node_u) const {
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < nodes.size(); ++i) u += weights[i] * node_u.row(nodes[i]).transpose();
    return u;
  }
};

struct NodalLoad {
  int node = 0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // [N m]
};

// A load case on the model: everything the plant needs to set one static problem.
struct ModelLoadCase {
  std::string name;
  std::vector<NodalLoad> loads;
  Eigen::VectorXd actuator_voltage;   // commanded, absolute, before the piezo limits [V], one per actuator
  Eigen::VectorXd node_dT_mean;       // mean temperature rise at each node [K] (plate nodes)
  Eigen::VectorXd node_dT_diff;       // top minus bottom face at each node [K] (plate nodes)
  Eigen::VectorXd beam_dT;            // per beam element [K]
  // One per point force of the case: a plate point's force is spread over its element's nodes by the shape
  // functions unless snapped (on request) to the nearest node; the distance to the point used [m].
  struct PointForceLocation {
    bool snapped = false;
    double snap_distance = 0;
  };
  std::vector<PointForceLocation> point_force_locations;
};

struct StructureModel {
  StructureSpec spec;
  std::vector<ModelNode> nodes;
  std::vector<ModelShell> shells;
  std::vector<ShellSection> shell_sections;  // one per plate
  std::vector<ModelBeam> beams;
  std::vector<BeamSection> beam_sections;
  std::vector<std::string> beam_section_names;
  std::vector<ModelActuator> actuators;
  std::vector<ModelMount> mounts;
  std::vector<ModelProbe> probes;
  std::vector<SurfaceMesh> plate_meshes;          // one per plate, node coordinates = reference positions
  std::vector<std::vector<int>> plate_nodes;      // mesh node -> model node, one vector per plate
  std::vector<int> truss_node_ids;                // spec truss node -> model node
  std::vector<std::array<int, 2>> beam_end_nodes; // validation beam -> start/end model nodes

  int plate_index(const std::string& name) const;
  int truss_node_index(const std::string& name) const;  // model node
  int actuator_index(const std::string& name) const;
  // Nearest node of a plate to (x, y) (horizontal distance); throws ConfigError when the point is outside.
  int plate_node_near(const PlatePoint& p, double* distance = nullptr) const;
  int free_node_count() const;
};

// Builds the model; throws ConfigError for inconsistent descriptions (a point off its plate, an oblique
// simply supported edge, ...).
StructureModel build_structure_model(const StructureSpec& spec);

// Every actuator at its stack's bias voltage (the zero-error state) [V].
Eigen::VectorXd bias_voltages(const StructureModel& model);

// Reduces a load case to nodal loads, temperatures and voltages (absolute; unnamed actuators at their bias).
ModelLoadCase build_load_case(const StructureModel& model, const LoadCase& lc);

}  // namespace rtb::bodies

// The structure description: plain data for everything RTB builds from one JSON file (docs/configuration.md):
// the reflector surface, plates with their outlines, materials, truss, supports, hinges, piezo actuators,
// probes and load cases. The paper's 5 m antenna (Section 2, Figures 1-3) is the embedded default
// (core/default_antenna.json); validation structures (single plates and beams) use the same format.
// SI units throughout: m, Pa, kg/m^3, 1/K, V, N.
#pragma once
#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/thermal_spec.h"
#include "core/deployment_spec.h"

namespace rtb {

// Reflector surface z(x, y) on which plate nodes lie: a paraboloid z = (x^2 + y^2) / (4 F) with its vertex at
// the origin, or flat (z = 0) when focal_length is empty.
struct SurfaceSpec {
  std::optional<double> focal_length;  // [m]
  double z(double x, double y) const {
    return focal_length ? (x * x + y * y) / (4.0 * *focal_length) : 0.0;
  }
};

// Face sheet of a sandwich laminate (quasi-isotropic), or the whole section of a single-material plate.
struct IsotropicLayer {
  double E = 0;          // Young's modulus [Pa]
  double nu = 0;         // Poisson's ratio [-]
  double thickness = 0;  // [m]
  double density = 0;    // [kg/m^3]
  double cte = 0;        // coefficient of thermal expansion [1/K]
};

// Honeycomb core: transverse shear moduli in the ribbon (L) and transverse (W) directions.
struct HoneycombCore {
  double G_L = 0;        // [Pa], shear modulus in the x-z plane of the plate
  double G_W = 0;        // [Pa], shear modulus in the y-z plane of the plate
  double density = 0;    // [kg/m^3]
  double thickness = 0;  // [m]
  double cte = 0;        // [1/K] (enters nothing in the plate model: the faces carry the membrane)
};

struct PlateMaterial {
  enum class Kind { Isotropic, Sandwich } kind = Kind::Isotropic;
  IsotropicLayer layer;  // Isotropic: the plate; Sandwich: each of the two identical faces
  HoneycombCore core;    // Sandwich only
  std::string source;    // citation of the values
  double total_thickness() const {
    return kind == Kind::Sandwich ? 2 * layer.thickness + core.thickness : layer.thickness;
  }
};

struct BeamMaterial {
  enum class Section { Box, Rectangle } section = Section::Box;
  double E = 0, G = 0, density = 0, cte = 0;  // [Pa], [Pa], [kg/m^3], [1/K]
  double width = 0, height = 0;               // outer dimensions [m]
  double wall = 0;                            // Box: wall thickness [m]
  std::string source;
};

// Stack piezoelectric actuator, paper Eq. 15-17 about its bias voltage (the law: core/piezo_stack.h).
struct PiezoSpec {
  int layers = 0;            // n [-]
  double d33 = 0;            // [m/V]
  double stiffness = 0;      // K_T [N/m]
  double voltage_min = 0;    // [V]
  double voltage_max = 0;    // [V]
  double bias = 0;           // V_b: the voltage of the zero-error (assembly) state, within the range [V]
  double length = 0;         // stack length [m] (0: not given); datasheet information, enters no equation
  std::string source;
};

// Which of a node's six motions are held: rotations about and translations along the global axes.
struct Fixity {
  std::array<bool, 3> rotation{false, false, false};
  std::array<bool, 3> translation{false, false, false};
  bool any() const {
    return rotation[0] || rotation[1] || rotation[2] || translation[0] || translation[1] || translation[2];
  }
  bool all() const {
    return rotation[0] && rotation[1] && rotation[2] && translation[0] && translation[1] && translation[2];
  }
  Fixity& operator|=(const Fixity& o) {
    for (int i = 0; i < 3; ++i) {
      rotation[i] = rotation[i] || o.rotation[i];
      translation[i] = translation[i] || o.translation[i];
    }
    return *this;
  }
};

// Boundary condition of a plate edge (validation plates): free, simply supported (hard: w = 0, the in-plane
// translations held, the rotation about the edge normal held) or clamped (everything held).
enum class EdgeCondition { Free, SimplySupported, Clamped };

struct PlateSpec {
  std::string name;
  std::array<Eigen::Vector2d, 4> corners;      // outline corners (x, y), counter-clockwise seen from +z
  std::array<bool, 4> arc_edges{};             // edge i (corner i -> i+1) follows the circle about the z axis
  std::array<EdgeCondition, 4> edges{EdgeCondition::Free, EdgeCondition::Free, EdgeCondition::Free,
                                     EdgeCondition::Free};
  std::string material;
  int divisions_u = 0, divisions_v = 0;        // elements along edge 0 and along edge 3
};

// A point on a plate (x, y); it is snapped to the nearest mesh node.
struct PlatePoint {
  std::string plate;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

// A support on the reflector: a point, or every node within a radius of it (the paper's centre circle).
struct SupportSpec {
  std::string name;
  PlatePoint point;
  double radius = 0;     // [m]; 0: the nearest node only
  Fixity fix;
};

// A mount: linear springs along given axes between a reflector point and a truss node (or Ground when
// truss_node is empty), e.g. a blade flexure that holds a plate in its plane while the stack carries the normal
// load. Force on the reflector node f = -sum_i k_i a_i (a_i . (u_reflector - u_truss)) (small displacements).
struct MountSpring {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit vector, global axes
  double stiffness = 0;                             // [N/m]
};
struct MountSpec {
  std::string name;
  PlatePoint point;
  std::string truss_node;                           // empty: Ground
  std::vector<MountSpring> springs;
  std::string source;
};

struct TrussNodeSpec {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Fixity fix;
};

struct TrussMemberSpec {
  std::string name;
  std::string from, to;  // truss node names
  std::string material;
  int elements = 1;      // beam elements along the member
};

// A straight beam of the validation format (cantilevers and the like).
struct BeamSpec {
  std::string name;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // fixes the section's local y axis
  std::string material;
  int elements = 1;
  Fixity start_fix, end_fix;
};

struct ActuatorSpec {
  std::string name;
  PlatePoint point;      // reflector attachment
  std::string truss_node;
  std::string piezo;
};

struct HingeSpec {
  std::string name;
  std::string fixed_plate, moving_plate;        // the moving plate folds about the line
  std::array<Eigen::Vector2d, 2> line;          // hinge axis endpoints (x, y), at the truss
  double deployed_angle = 0;                    // [rad] fold angle from stowed to deployed
};

struct ProbeSpec {
  std::string name;
  std::optional<PlatePoint> point;              // a reflector node, or
  std::string truss_node;                       // a truss node
  std::string beam;                             // or the end of a beam ("end")
  bool snap = false;                            // a plate point: read the nearest node, not the interpolation
};

// Loads of one static case. Temperatures are rises over the stress-free reference temperature.
struct PlateTemperature {
  std::string plate;
  double soak = 0;                              // uniform rise [K]
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  // in-plane gradient of the mean rise [K/m]
  double through_thickness = 0;                 // top (+z face) minus bottom face [K]
};

struct PointForce {
  PlatePoint point;          // a reflector node, or
  std::string truss_node;    // a truss node, or
  std::string beam;          // the end of a beam
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N], global
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // [N m], global
  bool snap = false;         // a plate point: load the nearest node, not the element's nodes (consistent loads)
};

struct PressureLoad {
  std::string plate;
  double pressure = 0;       // [Pa] along +z (towards the focus)
  // Patch: the rectangle centre +- half_size; empty: the whole plate.
  std::optional<Eigen::Vector2d> centre, half_size;
};

struct LoadCase {
  std::string name;
  std::map<std::string, double> actuator_voltages;  // [V] absolute, by actuator name (others stay at their bias)
  std::map<std::string, double> actuator_forces;    // [N] blocked force over the bias (Eq. 16) by actuator name
  std::vector<PointForce> point_forces;
  std::vector<PressureLoad> pressures;
  std::vector<PlateTemperature> temperatures;
  double truss_soak = 0;                            // [K]
};

// Default limit on a model's degrees of freedom (key max_dof, option --max-dof): 25 times the default antenna's
// 7 984, refusing before allocation the meshes that would exhaust a workstation's memory (400 x 400 divisions on
// five plates are 4.8 million).
inline constexpr long long kDefaultMaxDof = 200000;

struct StructureSpec {
  std::string name;
  std::string description;
  SurfaceSpec surface;
  std::map<std::string, PlateMaterial> plate_materials;
  std::map<std::string, BeamMaterial> beam_materials;
  std::map<std::string, PiezoSpec> piezos;
  std::vector<PlateSpec> plates;
  std::vector<SupportSpec> supports;
  std::vector<MountSpec> mounts;
  std::vector<TrussNodeSpec> truss_nodes;
  std::vector<TrussMemberSpec> truss_members;
  std::vector<BeamSpec> beams;
  std::vector<ActuatorSpec> actuators;
  std::vector<HingeSpec> hinges;
  std::vector<ProbeSpec> probes;
  std::vector<LoadCase> load_cases;
  double reference_temperature = 293.15;            // stress-free temperature [K]
  std::optional<ThermalSpec> thermal;               // orbital thermal coefficients; empty: thermal/ defaults
  std::optional<DeploymentSpec> deployment;         // deployment and latching (core/deployment_spec.h)
  long long max_dof = kDefaultMaxDof;               // size limit checked before the model is allocated
  bool allow_shared_actuator_nodes = false;         // two actuators may act on one reflector node

  const PlateSpec* find_plate(const std::string& name) const;
};

}  // namespace rtb

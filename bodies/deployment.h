// Deployment and latching of the wing plates (docs/deployment.md): a separate Simbody system built from the
// structure description's plates, hinges and "deployment" section. The bus (with the retainer plate) is a Free
// body in orbit or welded to ground on a test rig; each wing plate is a rigid body on a Pin mobilizer about its
// hinge line, driven by a preloaded torsion spring (Force::MobilityLinearSpring), a viscous damper, a hard stop
// (Force::MobilityLinearStop), held stowed until its release time and locked by a latch at the deployed angle
// (TriggeredEventHandler + MobilizedBody::lockAt; the latch impact is a plastic impulse that conserves the
// system's momentum: u+ = u- - M^-1 G^T (G M^-1 G^T)^-1 G u-, Kane & Levinson, Dynamics, Ch. 5 on impulsive
// motion), or by a compliant latch (contact spring and damper with the play as a dead band). With the description's
// "flexible" section each wing (plate, truss portion, stacks) is a Craig-Bampton body of the truth plant's elements
// (bodies/wing_reduction.h): a rigid interface body on the Pin plus one modal body per retained mode (a point mass
// on a Slider or a flywheel on a Pin, with the modal spring and damper). Simbody stays inside deployment.cpp
// (pimpl).
#pragma once
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bodies/rigid_plate_mass.h"
#include "bodies/wing_reduction.h"
#include "core/structure_spec.h"
#include "core/surface_mesh.h"

namespace rtb::bodies {

struct DeployedHinge {
  std::string name, plate;
  double target_angle = 0;            // deployed angle of the description [rad]
  double latch_angle = 0;             // target + latch offset [rad]
  double release_time = 0;            // [s]
  double lock_time = -1;              // [s], -1: never latched
  double final_angle = 0;             // [rad], hinge angle at the end
  double peak_torque = 0;             // max |spring + damper + stop| torque [N m]
  double latch_impulse = 0;           // angular impulse of the latch at lock [N m s]
  double latch_energy_loss = 0;       // kinetic energy removed by the lock [J]
  double rate_at_lock = 0;            // hinge rate just before the lock [rad/s]
  // Latch shock and settling (docs/deployment.md). The compliant latch's contact torque; the impact latch's force
  // is an impulse (peak_latch_force = -1, latch_impulse holds it).
  double peak_latch_torque = 0;       // [N m]
  double peak_latch_force = 0;        // peak_latch_torque / latch arm [N]
  double latch_arm = 0;               // [m]
  bool compliant_latch = false;
  double settling_time = -1;          // [s] from the lock until the RMS vibration at the stacks stays below the
                                      // threshold; -1: not settled by the end (or never latched)
  double peak_strain = 0;             // largest hinge-region outer-fibre principal strain of the plate [-]
  std::vector<double> angle, rate, torque;  // sampled at DeploymentResult::time
  std::vector<double> latch_torque;   // compliant latch contact torque [N m], sampled
  // Peak hold between samples: the largest |latch contact torque| [N m] and hinge-region strain [-] over the
  // integrator's accepted steps since the previous sample (and at the sample itself). The contact rings at periods
  // near the output interval, so the sampled values alone alias.
  std::vector<double> latch_torque_peak, strain_peak;
  // RMS over the plate's stacks of the normal vibration amplitude about the settled state [m], sampled
  // (bodies/latch_settling.h: the rigid rotation's excursion plus each mode's damped-oscillator envelope).
  std::vector<double> vibration_rms;
  std::vector<Eigen::VectorXd> modal, modal_rate;  // modal coordinates of the wing and their rates (flexible), sampled
};

// The settled deployed shape of a wing plate: normal displacement from its target position at every mesh node (the
// latch error's rotation and the elastic deflection under the latch preload), averaged over the last second.
struct DeployedPlate {
  std::string plate;
  SurfaceMesh mesh;                   // deployed reference mesh
  Eigen::VectorXd normal_displacement;  // [m], per node
  double deployed_rms = 0;            // RMS of normal_displacement [m]
};

// Closest approach of two plates along the sampled trajectory: the exact distance of the plates' solids (faces
// offset by half the thickness, side walls; bodies/sweep_clearance.h), 0 at contact.
struct SweepClearance {
  double min_clearance = 0;           // [m]
  double time = 0;                    // [s]
  std::string plate_a, plate_b;
  bool contact = false;               // min_clearance <= 0 (the first contact's time and plates)
};

// Locked-geometry misalignment of one plate: the rigid rotation by the latch error (offset + play/2, the
// worst case) about the hinge axis, as normal displacement at the plate's mesh nodes.
struct PlateMisalignment {
  std::string plate;
  double rotation = 0;                // [rad]
  SurfaceMesh mesh;                   // deployed reference mesh
  Eigen::VectorXd normal_displacement;  // [m] along the surface normal (towards the focus), per node
};

// A rigid placement x = rotation x_deployed + translation: where a point of a plate, given at its deployed
// position in the antenna frame, is at one sample time (ground frame, which is the antenna frame at t = 0).
struct RigidPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return rotation * x + translation; }
};

struct DeploymentResult {
  std::vector<double> time;           // [s]
  // plate_poses[k][p]: pose at time[k] of plate p of the description (spec.plates order). Wing plates move
  // with their hinge body; the bus-mounted plate, and any plate on no deployment hinge, with the bus.
  std::vector<std::vector<RigidPose>> plate_poses;
  std::vector<DeployedHinge> hinges;
  std::vector<double> kinetic, potential, dissipated, latch_loss;  // energy histories [J]
  std::vector<Eigen::Vector3d> angular_momentum;  // about the system centre of mass [N m s]
  double energy_error_rel = 0;        // max |E(t) + dissipated + latch losses - E(0)| / energy scale
  double momentum_error_rel = 0;      // max |H(t) - H(0)| / momentum scale
  double bus_attitude_change = 0;     // rotation angle of the bus from start to end [rad]
  Eigen::Vector3d bus_rate_final = Eigen::Vector3d::Zero();  // residual bus rate after the last lock [rad/s]
  double residual_hinge_rate = 0;     // max |hinge rate| after the last lock [rad/s] (0 for rigid locked plates)
  double simulated = 0, wall = 0;     // [s]
  std::vector<PlateMisalignment> misalignment;
  bool flexible = false;              // Craig-Bampton wings (false: rigid plates)
  std::vector<DeployedPlate> plates;  // one per hinge
  SweepClearance clearance;
};

struct DeploymentOptions {
  double end_time = -1;               // < 0: the description's end_time
  bool latches = true;                // false: no latch events (free oscillation tests)
  std::function<void(double)> progress;  // called with the simulated time about once per simulated second
  // Rigid wings even when the description has a "flexible" section: each wing one rigid body with the reduced
  // wing's mass (the reference of the rigid-limit check).
  bool rigid_wings = false;
  // Initial modal coordinates per hinge (flexible wings; empty: at rest undeformed), e.g. a tip deflection.
  std::vector<Eigen::VectorXd> initial_modal;
  bool sweep_check = true;            // the plate-plate clearance along the trajectory
  // A clearance <= 0 along the trajectory (the plates' solids touch or pass through each other) is a ModelError
  // naming the plates and the time (true, the default), or only reported in SweepClearance::contact (false).
  bool contact_is_error = true;
};

class DeploymentModel {
 public:
  // Requires spec.deployment; throws ConfigError for a missing section and ModelError when the stowed plates
  // pass through each other.
  explicit DeploymentModel(const StructureSpec& spec);
  ~DeploymentModel();
  DeploymentModel(const DeploymentModel&) = delete;
  DeploymentModel& operator=(const DeploymentModel&) = delete;

  DeploymentResult run(const DeploymentOptions& options = {}) const;

  // Rigid mass properties of a wing plate (by hinge index) and the bus body (bus + retainer).
  const RigidMassProperties& plate_mass(int hinge) const;
  const RigidMassProperties& bus_mass() const;
  // Unit hinge axis (positive rotation deploys) and a point on it, antenna frame.
  Eigen::Vector3d hinge_axis(int hinge) const;
  Eigen::Vector3d hinge_point(int hinge) const;
  // Stowed mesh of every plate (the retainer unchanged) and the smallest clear gap between stowed plates [m].
  const std::vector<SurfaceMesh>& stowed_meshes() const;
  // Deployed mesh of every plate (spec.plates order): the reference geometry that RigidPose places.
  const std::vector<SurfaceMesh>& deployed_meshes() const;
  double stowed_clearance() const;
  int hinge_count() const;
  // The Craig-Bampton wing of a hinge, or nullptr for rigid plates.
  const WingReduction* wing(int hinge) const;
  // Displacement of the plate's mesh nodes (rows) for the wing's modal coordinates eta (zero for rigid plates).
  Eigen::MatrixX3d plate_deflection(int hinge, const Eigen::VectorXd& eta) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rtb::bodies

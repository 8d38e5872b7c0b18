// Deployment model (bodies/deployment.h) on one flat aluminium plate hinged to a base plate: the rigid mass
// properties against the closed form, the spring-driven hinge against the exact harmonic oscillator, energy
// and angular momentum conservation, and the latch (lock at its angle, plastic impact loss and impulse).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "bodies/deployment.h"
#include "core/error.h"
#include "core/spec_json.h"

namespace rtb::bodies {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAxisX = 0.005;                 // hinge line x [m]
constexpr double kD0 = 0.01 - kAxisX, kD1 = 1.01 - kAxisX;  // wing edges' distances from the axis [m]
constexpr double kThick = 0.002, kRho = 2700.0;  // aluminium sheet [m], [kg/m^3]

StructureSpec one_hinge(bool free_base, double damping) {
  StructureSpec s;
  s.name = "one-hinge";
  PlateMaterial al;
  // Aluminium 6061-T6: E 68.9 GPa, nu 0.33, 2700 kg/m^3 (ASM Handbook Vol. 2); only the density matters here.
  al.layer = {68.9e9, 0.33, kThick, kRho, 23.6e-6};
  al.source = "ASM Handbook Vol. 2, 6061-T6";
  s.plate_materials["al"] = al;
  PlateSpec base;
  base.name = "base";
  base.corners = {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(0.0, -0.5), Eigen::Vector2d(0.0, 0.5),
                  Eigen::Vector2d(-0.5, 0.5)};
  base.material = "al";
  base.divisions_u = base.divisions_v = 2;
  PlateSpec wing = base;
  wing.name = "wing";
  wing.corners = {Eigen::Vector2d(0.01, -0.5), Eigen::Vector2d(1.01, -0.5), Eigen::Vector2d(1.01, 0.5),
                  Eigen::Vector2d(0.01, 0.5)};
  wing.divisions_u = wing.divisions_v = 4;
  s.plates = {base, wing};
  HingeSpec h;
  h.name = "h";
  h.fixed_plate = "base";
  h.moving_plate = "wing";
  h.line = {Eigen::Vector2d(kAxisX, -0.5), Eigen::Vector2d(kAxisX, 0.5)};
  h.deployed_angle = kPi / 2;
  s.hinges = {h};
  DeploymentSpec d;
  d.base = free_base ? DeploymentSpec::Base::Free : DeploymentSpec::Base::Fixed;
  d.bus_mass = 20;
  d.bus_inertia = Eigen::Vector3d(2, 2, 3);
  d.bus_centre = Eigen::Vector3d(-0.25, 0, -0.3);
  d.end_time = 4;
  d.report_interval = 0.01;
  d.accuracy = 1e-10;
  d.source = "test";
  DeploymentHingeSpec x;
  x.hinge = "h";
  x.axis_z = 0;
  x.stiffness = 2;
  x.preload = 1;
  x.damping = damping;
  x.stop_overtravel = 4;  // keeps the free oscillation (up to q = 2 q0 + pi/2 = 2.57 rad) off the stop
  d.hinges = {x};
  s.deployment = d;
  return s;
}

// Inertia of the flat wing about the hinge axis: m (d1^3 - d0^3) / (3 (d1 - d0)) + m t^2 / 12.
double wing_inertia() {
  const double m = kRho * kThick * (kD1 - kD0) * 1.0;
  return m * (std::pow(kD1, 3) - std::pow(kD0, 3)) / (3 * (kD1 - kD0)) + m * kThick * kThick / 12;
}

TEST(Deployment, RigidMassPropertiesOfAFlatPlate) {
  const DeploymentModel model(one_hinge(false, 0));
  const auto& m = model.plate_mass(0);
  // The triangulated flat rectangle is the plate: the integrals are exact up to rounding (1e-12 relative).
  EXPECT_NEAR(m.mass, kRho * kThick * 1.0, 1e-12 * m.mass);
  EXPECT_NEAR(m.centre.x(), 0.51, 1e-12);
  const Eigen::Vector3d a = model.hinge_axis(0);
  EXPECT_NEAR(a.dot(m.inertia_about(model.hinge_point(0)) * a), wing_inertia(), 1e-12 * wing_inertia());
}

TEST(Deployment, SpringHingeIsTheExactHarmonicOscillator) {
  // A Pin with a linear torsion spring on a fixed base is linear in q: q(t) = q0 + (q_s - q0) cos(w t) exactly,
  // w = sqrt(k / I_axis), at any amplitude.
  const DeploymentModel model(one_hinge(false, 0));
  DeploymentOptions o;
  o.latches = false;
  const auto r = model.run(o);
  const double w = std::sqrt(2.0 / wing_inertia()), q0 = 0.5, qs = -kPi / 2;
  double err = 0, peak = -1e9;
  for (size_t k = 0; k < r.time.size(); ++k) {
    const double q = r.hinges[0].angle[k] - kPi / 2;
    err = std::max(err, std::abs(q - (q0 + (qs - q0) * std::cos(w * r.time[k]))));
    peak = std::max(peak, q);
  }
  // Merson at 1e-10 relative accuracy: ~1e3 steps over 4 s accumulate at most ~1e-7 of the 2 rad amplitude;
  // 1e-6 rad leaves a factor 10 (a 1e-6 error in w would show as 1e-5 rad after 4 s).
  EXPECT_LT(err, 1e-6);
  // Amplitude: the swing peaks at 2 q0 - q_s (the sampled peak lies within (w dt)^2/2 * 2 rad = 2e-4 rad).
  EXPECT_NEAR(peak, 2 * q0 - qs, 2e-4);
}

TEST(Deployment, EnergyIsConservedWithoutDampingAndLatch) {
  DeploymentOptions o;
  o.latches = false;
  const auto r = DeploymentModel(one_hinge(true, 0)).run(o);
  // Error-controlled RK at 1e-10 keeps the energy drift orders below the required 1e-6 relative.
  EXPECT_LT(r.energy_error_rel, 1e-6);
  const auto rd = DeploymentModel(one_hinge(true, 0.3)).run(o);
  // With damping the balance includes the integrated dissipation (Measure::Integrate at the same accuracy).
  EXPECT_LT(rd.energy_error_rel, 1e-6);
  EXPECT_GT(rd.dissipated.back(), 0.1 * rd.potential.front());  // the damper does take energy out
}

TEST(Deployment, FreeFloatingMomentumIsConservedAndTheBusTurns) {
  const auto r = DeploymentModel(one_hinge(true, 0.1)).run();
  ASSERT_GE(r.hinges[0].lock_time, 0);
  // The system starts at rest: H stays zero to integrator accuracy through the motion and the latch impulse
  // (the impulse is internal); 1e-8 of the largest plate momentum, the required closure.
  EXPECT_LT(r.momentum_error_rel, 1e-8);
  EXPECT_GT(r.bus_attitude_change, 1e-3);  // the reaction turned the bus (a 20 kg bus, a 5 kg plate)
  // After the lock everything is one rigid body with zero momentum: it must not rotate.
  EXPECT_LT(r.bus_rate_final.norm(), 1e-8);
}

TEST(Deployment, LatchLocksAtItsAngleAndTheImpactIsPlastic) {
  auto spec = one_hinge(false, 0);
  spec.deployment->hinges[0].latch_offset = 1e-3;
  spec.deployment->hinges[0].stop_overtravel = 0.02;
  const auto r = DeploymentModel(spec).run();
  const auto& h = r.hinges[0];
  ASSERT_GT(h.lock_time, 0);
  // Analytic lock time from the oscillator: q(t) = q_latch.
  const double w = std::sqrt(2.0 / wing_inertia()), q0 = 0.5, qs = -kPi / 2, ql = 1e-3;
  const double t_lock = std::acos(1 - (ql - qs) / (q0 - qs)) / w;
  EXPECT_NEAR(h.lock_time, t_lock, 1e-6);  // event localisation and trajectory error, both << 1e-6 s
  for (size_t k = 0; k < r.time.size(); ++k) {
    if (r.time[k] <= h.lock_time) continue;
    EXPECT_NEAR(h.angle[k], kPi / 2 + ql, 1e-12);  // lockAt holds q exactly (rounding)
    EXPECT_EQ(h.rate[k], 0.0);
  }
  // On a fixed base the lock stops the only moving body: it takes all of 1/2 I w^2 and an impulse I w.
  const double I = wing_inertia();
  EXPECT_NEAR(h.latch_energy_loss, 0.5 * I * h.rate_at_lock * h.rate_at_lock, 1e-9 * h.latch_energy_loss);
  EXPECT_NEAR(h.latch_impulse, I * h.rate_at_lock, 1e-9 * std::abs(h.latch_impulse));
  EXPECT_LT(r.energy_error_rel, 1e-6);  // the latch loss closes the energy balance
  // Misalignment: the plate's normal displacement is the rigid rotation (offset + play/2) times the lever arm.
  const auto& mis = r.misalignment[0];
  EXPECT_NEAR(mis.rotation, ql, 1e-12);
  EXPECT_NEAR(mis.normal_displacement.cwiseAbs().maxCoeff(), ql * kD1, 1e-9);
}

TEST(Deployment, PlatePosesPlaceTheDeployedMeshWhereTheHingeAngleSays) {
  // Free base, damped, latched: the poses come from Simbody's body transforms, the stowed mesh from an
  // Eigen rotation of the deployed mesh about the hinge axis; both are the same rigid motion at t = 0.
  const DeploymentModel model(one_hinge(true, 0.1));
  const auto r = model.run();
  ASSERT_EQ(r.plate_poses.size(), r.time.size());
  ASSERT_EQ(r.plate_poses[0].size(), 2u);
  const auto& deployed = model.deployed_meshes()[1];
  const auto& stowed = model.stowed_meshes()[1];
  for (Eigen::Index n = 0; n < deployed.nodes.rows(); ++n) {
    const Eigen::Vector3d x = r.plate_poses[0][1].apply(deployed.nodes.row(n).transpose());
    // Two rotations of a point about 1 m from the axis: rounding only (1e-12 m).
    EXPECT_LT((x - stowed.nodes.row(n).transpose()).norm(), 1e-12) << "node " << n;
  }
  // At every sample the wing's pose relative to the bus is the rotation about the hinge axis by
  // (angle - deployed angle) through the hinge point; Simbody composes the same transform, so the only
  // error is rounding of the 3 x 3 products (1e-12 on unit rotation entries).
  const Eigen::Vector3d a = model.hinge_axis(0), c = model.hinge_point(0);
  for (size_t k = 0; k < r.time.size(); k += 50) {
    const RigidPose& bus = r.plate_poses[k][0];
    const RigidPose& wing = r.plate_poses[k][1];
    const Eigen::Matrix3d rel = bus.rotation.transpose() * wing.rotation;
    const Eigen::Matrix3d expect = Eigen::AngleAxisd(r.hinges[0].angle[k] - kPi / 2, a).toRotationMatrix();
    EXPECT_LT((rel - expect).cwiseAbs().maxCoeff(), 1e-12) << "t = " << r.time[k];
    // The hinge point is fixed on both bodies.
    EXPECT_LT((wing.apply(c) - bus.apply(c)).norm(), 1e-12) << "t = " << r.time[k];
  }
  // The bus turns (reaction of the free base), so the bus pose is not the identity at the end.
  EXPECT_GT((r.plate_poses.back()[0].rotation - Eigen::Matrix3d::Identity()).norm(), 1e-4);
}

TEST(Deployment, FixedBaseGravityAndFullOffload) {
  DeploymentOptions o;
  o.latches = false;
  o.end_time = 2;
  auto spec = one_hinge(false, 0);
  spec.deployment->gravity = Eigen::Vector3d(0, 0, -9.80665);  // standard gravity (CGPM 1901)
  const auto rg = DeploymentModel(spec).run(o);
  // Gravity is conservative: the balance with its potential closes like the spring's.
  EXPECT_LT(rg.energy_error_rel, 1e-6);
  spec.deployment->offload_fraction = 1.0;
  const auto r1 = DeploymentModel(spec).run(o);
  spec.deployment->gravity.setZero();
  const auto r0 = DeploymentModel(spec).run(o);
  double diff_full = 0, diff_g = 0;
  for (size_t k = 0; k < r0.time.size(); ++k) {
    diff_full = std::max(diff_full, std::abs(r1.hinges[0].angle[k] - r0.hinges[0].angle[k]));
    diff_g = std::max(diff_g, std::abs(rg.hinges[0].angle[k] - r0.hinges[0].angle[k]));
  }
  EXPECT_EQ(diff_full, 0.0);  // a rig carrying all the weight is the zero-g case (same arithmetic)
  EXPECT_GT(diff_g, 0.1);     // the 53 N weight on a 0.5 m arm (26 N m) dominates the 2 N m/rad spring
}

TEST(Deployment, DescriptionErrorsNameTheItem) {
  const auto spec = default_antenna_spec();
  ASSERT_TRUE(spec.deployment.has_value());
  EXPECT_EQ(spec.deployment->hinges.size(), 4u);
  auto text = default_antenna_json();
  const auto at = text.find("\"hinge\": \"hinge_lower_left\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 28, "\"hinge\": \"hinge_nowhere\"");
  EXPECT_THROW(parse_structure_spec(text, "test"), ConfigError);
  auto no_dep = spec;
  no_dep.deployment.reset();
  EXPECT_THROW(DeploymentModel{no_dep}, ConfigError);
  // Stowing both wings at the same hinge height folds them through each other.
  auto flat = spec;
  for (auto& h : flat.deployment->hinges) h.axis_z = flat.deployment->hinges[2].axis_z;
  EXPECT_THROW(DeploymentModel{flat}, ModelError);
}

}  // namespace
}  // namespace rtb::bodies

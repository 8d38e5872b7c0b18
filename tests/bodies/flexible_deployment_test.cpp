// Flexible wings of the deployment (bodies/wing_reduction.h, bodies/deployment.h): the Craig-Bampton body against
// the full finite-element model of its assembly, a cantilever wing released with a tip deflection, the rigid limit,
// the energy balance with every damper off, the compliant latch and the sweep collision check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "bodies/deployment.h"
#include "bodies/latch_settling.h"
#include "bodies/modal_analysis.h"
#include "bodies/sweep_clearance.h"
#include "bodies/truth_plant.h"
#include "bodies/wing_assembly.h"
#include "bodies/wing_reduction.h"
#include "core/error.h"
#include "core/spec_json.h"

namespace rtb::bodies {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;

// A 1 m x 0.6 m aluminium wing (3 mm, 6061-T6: E 68.9 GPa, nu 0.33, 2700 kg/m^3, ASM Handbook Vol. 2) hinged
// along x = 0.005 to a base plate on a bus; the wing folds by `angle` onto the base's back.
StructureSpec flexible_wing(double angle, bool free_base) {
  StructureSpec s;
  s.name = "flexible-wing";
  PlateMaterial al;
  al.layer = {68.9e9, 0.33, 0.003, 2700.0, 23.6e-6};
  al.source = "ASM Handbook Vol. 2, 6061-T6";
  s.plate_materials["al"] = al;
  auto rectangle = [](const std::string& name, double x0, double x1, int nu) {
    PlateSpec p;
    p.name = name;
    p.material = "al";
    p.corners = {Eigen::Vector2d(x0, -0.3), Eigen::Vector2d(x1, -0.3), Eigen::Vector2d(x1, 0.3),
                 Eigen::Vector2d(x0, 0.3)};
    p.divisions_u = nu;
    p.divisions_v = 4;
    return p;
  };
  s.plates = {rectangle("base", -0.6, 0.0, 3), rectangle("wing", 0.01, 1.01, 8)};
  s.hinges = {{"h", "base", "wing", {Eigen::Vector2d(0.005, -0.3), Eigen::Vector2d(0.005, 0.3)}, angle}};
  // Bus 30 kg; hinge spring 3 N m/rad with 1 N m preload, no damper, an elastic stop 0.05 rad beyond the latch.
  DeploymentSpec d{free_base ? DeploymentSpec::Base::Free : DeploymentSpec::Base::Fixed, 30, Eigen::Vector3d(3, 3, 4),
                   Eigen::Vector3d(-0.3, 0, -0.4), Eigen::Vector3d::Zero(), 0, {}, 2, 0.002, 1e-10, {}, "test"};
  DeploymentHingeSpec x;
  x.hinge = "h";
  std::tie(x.stiffness, x.preload, x.stop_overtravel, x.stop_dissipation) = std::make_tuple(3.0, 1.0, 0.05, 0.0);
  d.hinges = {x};
  DeploymentFlexSpec f;
  f.cutoff_hz = 200;
  f.max_modes = 6;
  f.damping_ratio = 0;
  f.source = "test";
  d.flexible = f;
  s.deployment = d;
  return s;
}

// The wing's hinge with a compliant latch: 2e3 N m/rad, no contact damper, 2 mrad play.
DeploymentHingeSpec& with_compliant_latch(StructureSpec& spec) {
  auto& h = spec.deployment->hinges[0];
  h.latch_model = DeploymentHingeSpec::LatchModel::Compliant;
  h.latch_stiffness = 2e3;
  h.latch_damping = 0;
  h.latch_play = 2e-3;
  return h;
}

// The full assembly's fixed-interface frequencies, from the truth plant's modal analysis (an independent path).
Eigen::VectorXd full_fixed_interface_hz(const StructureSpec& spec, int count) {
  TruthPlant plant(build_structure_model(wing_assembly(spec, spec.hinges[0]).spec));
  ModalOptions o;
  o.count = count;
  return analyse_modes(plant, o).frequencies_hz;
}

TEST(WingReduction, ClampedWingModesAreTheFullModelsAndThePinnedBodyMatchesTo0p5Percent) {
  const auto spec = flexible_wing(kPi / 2, false);
  const DeploymentModel model(spec);
  const auto* w = model.wing(0);
  ASSERT_NE(w, nullptr);
  const Eigen::VectorXd full = full_fixed_interface_hz(spec, static_cast<int>(w->omega.size()));
  for (Eigen::Index i = 0; i < w->omega.size(); ++i) {
    // The retained modes are the clamped assembly's eigenpairs: the same eigenproblem to Spectra's tolerance.
    EXPECT_NEAR(w->omega(i) / kTwoPi, full(i), 1e-8 * full(i));
  }
  // A flat plate's modes are out-of-plane: their participation rows are line vectors, represented exactly.
  EXPECT_LT(w->representation_error, 1e-8);
  // Hinge free: the reduced body against the full assembly. Craig-Bampton frequencies converge from above with the
  // retained modes; the brief's criterion is 0.5 % over the retained range (the hinge-free frequencies up to the
  // highest retained fixed-interface one: the reduced body's top pinned mode has no partner below it).
  ASSERT_EQ(w->pinned_full_hz.size(), w->omega.size());
  for (Eigen::Index i = 0; i < w->pinned_full_hz.size(); ++i) {
    EXPECT_GE(w->pinned_reduced_hz(i), w->pinned_full_hz(i) * (1 - 1e-9));  // Rayleigh-Ritz: an upper bound
  }
  EXPECT_LT(w->pinned_max_error, 5e-3) << w->pinned_full_hz.transpose() << " | " << w->pinned_reduced_hz.transpose();
  // Rigid mass: the plate's areal mass over its area plus nothing else (no stacks, no hardware).
  EXPECT_NEAR(w->rigid.mass, 2700 * 0.003 * 1.0 * 0.6, 1e-9 * w->rigid.mass);
}

TEST(WingReduction, DefaultAntennaWingWithItsTrussAndStacks) {
  const auto spec = default_antenna_spec();
  const auto& hinge = spec.hinges[0];
  const auto wa = wing_assembly(spec, hinge);
  // lower_left: its eight stacks, its truss (8 nodes) and the two hinge fittings held.
  EXPECT_EQ(wa.interface_nodes.size(), 2u);
  EXPECT_EQ(wa.spec.actuators.size(), 8u);
  WingReductionOptions o;
  o.hinge_point = Eigen::Vector3d(hinge.line[0].x(), hinge.line[0].y(), -0.26);
  o.hinge_axis = Eigen::Vector3d(0, -1, 0);
  o.cutoff_hz = 150;
  o.max_modes = 6;
  const auto w = reduce_wing(spec, hinge, o);
  ASSERT_GT(w.omega.size(), 0);
  EXPECT_LT(w.pinned_max_error, 5e-3);  // the brief's 0.5 % over the retained range
}

TEST(FlexibleDeployment, CantileverReleasedWithATipDeflectionOscillatesAtTheFirstFrequency) {
  auto spec = flexible_wing(kPi / 2, false);
  spec.deployment->hinges[0].release_time = 10;  // held: the wing is a cantilever on its hinge fitting
  spec.deployment->end_time = 1.2;
  spec.deployment->report_interval = 5e-4;
  const DeploymentModel model(spec);
  const auto* w = model.wing(0);
  DeploymentOptions o;
  Eigen::VectorXd eta0 = Eigen::VectorXd::Zero(w->omega.size());
  eta0(0) = 0.01 / w->plate_normal.col(0).cwiseAbs().maxCoeff();  // 10 mm tip deflection in the first mode
  o.initial_modal = {eta0};
  const auto r = model.run(o);
  // Period from the rising zero crossings of the tip's normal deflection (linear interpolation between samples:
  // at a crossing the sine is straight, the interpolation error is O((w dt)^3), 1e-8 of a period here).
  Eigen::Index tip = 0;
  w->plate_normal.col(0).cwiseAbs().maxCoeff(&tip);
  std::vector<double> crossings;
  double prev = 0;
  for (size_t k = 0; k < r.time.size(); ++k) {
    const double x = w->plate_normal.row(tip).dot(r.hinges[0].modal[k]);
    if (k > 0 && prev < 0 && x >= 0) crossings.push_back(r.time[k - 1] + (r.time[k] - r.time[k - 1]) * (-prev) / (x - prev));
    prev = x;
  }
  ASSERT_GE(crossings.size(), 3u);
  const double f = (crossings.size() - 1) / (crossings.back() - crossings.front());
  const double f_full = full_fixed_interface_hz(spec, 2)(0);
  // A clamped interface leaves each modal body an independent oscillator at its omega: the only errors are the
  // integrator's phase (1e-10 accuracy) and the interpolation, far below 1e-6.
  EXPECT_NEAR(f, f_full, 1e-6 * f_full);
}

TEST(FlexibleDeployment, AWingReleasedWithAModalAmplitudeSettlesAtLnOfTheAmplitudeRatioOverZetaOmega) {
  // The held wing (a cantilever on its hinge fitting, as after the lock) with its first mode deflected to an RMS
  // deflection of 1 mm over the plate, at rest, and modal damping zeta = 0.1: a free damped oscillator
  // e = d0 exp(-sigma t) (cos omega_d t + sigma / omega_d sin omega_d t), sigma = zeta omega, whose envelope is
  // A0 exp(-sigma t) with A0 = d0 / sqrt(1 - zeta^2), so its vibration stays below 1 um from
  // t* = ln(A0 / 1 um) / (zeta omega) on.
  auto spec = flexible_wing(kPi / 2, false);
  const double zeta = 0.1, threshold = 1e-6, d0 = 1e-3, a0 = d0 / std::sqrt(1 - zeta * zeta);
  spec.deployment->hinges[0].release_time = 100;  // held for the whole run
  spec.deployment->end_time = 10.0;
  spec.deployment->report_interval = 2e-3;
  spec.deployment->flexible->damping_ratio = zeta;
  const DeploymentModel model(spec);
  const auto* w = model.wing(0);
  const auto& mesh = model.deployed_meshes()[1];
  const double phi_rms = w->plate_normal.col(0).norm() / std::sqrt(static_cast<double>(mesh.nodes.rows()));
  DeploymentOptions o;
  o.sweep_check = false;
  Eigen::VectorXd eta0 = Eigen::VectorXd::Zero(w->omega.size());
  eta0(0) = d0 / phi_rms;
  o.initial_modal = {eta0};
  const auto r = model.run(o);
  WingGeometry g;
  g.axis = model.hinge_axis(0);
  g.point = model.hinge_point(0);
  g.wing = w;
  g.mesh = &mesh;
  g.surface = &spec.surface;
  g.damping_ratio = zeta;
  for (Eigen::Index n = 0; n < mesh.nodes.rows(); ++n) g.stack_nodes.push_back(static_cast<int>(n));
  std::vector<double> q;
  for (double a : r.hinges[0].angle) q.push_back(a - kPi / 2);
  const auto s = latch_settling(g, r.time, q, {r.hinges[0].modal, r.hinges[0].modal_rate}, 0.0, threshold);
  const double sigma = zeta * w->omega(0);
  const double expected = std::log(a0 / threshold) / sigma;
  ASSERT_LT(expected, spec.deployment->end_time - 1.0);
  // Bounds: the measure is the first sample after the last one above the threshold, so it lies in
  // (t*, t* + dt] for the exact envelope. The settled reference (the mean over the last second) is within the
  // envelope at t_end - 1 of zero; a reference error e_ref shifts the amplitude by at most (1 + sigma / omega_d)
  // |e_ref| < 1.2 |e_ref|, a relative error delta = 1.2 A(t_end - 1) / threshold at the crossing, i.e. a time shift
  // of delta / sigma. The integrator (relative accuracy 1e-10 per step, some 1e4 steps) keeps the amplitude to
  // 1e-6 relative: 1e-6 / sigma more.
  const double dt = spec.deployment->report_interval;
  const double a_ref = a0 * std::exp(-sigma * (spec.deployment->end_time - 1.0));
  const double slack = 1.2 * a_ref / threshold / sigma + 1e-6 / sigma;
  EXPECT_GT(s.settling_time, expected - slack);
  EXPECT_LE(s.settling_time, expected + dt + slack);
  // The amplitude is the envelope, not the oscillation: a quarter of the way it is A0 exp(-sigma t) to the
  // integrator's and the reference's relative error (above; 1e-4 covers both), though the deflection itself passes
  // through zero twice a period.
  const size_t k = static_cast<size_t>(std::lround(0.25 * expected / dt));
  EXPECT_NEAR(s.vibration_rms[k], a0 * std::exp(-sigma * r.time[k]), 1e-4 * a0 * std::exp(-sigma * r.time[k]));
}

TEST(FlexibleDeployment, RigidLimitReproducesTheRigidLockTimesAndAngles) {
  auto spec = flexible_wing(kPi / 2, true);
  spec.deployment->hinges[0].latch_offset = 1e-3;
  spec.deployment->flexible->stiffness_scale = 1e4;
  spec.deployment->flexible->max_modes = 1;  // the first mode carries 60 % of the mass; 100 x its frequency is 250 Hz
  spec.deployment->flexible->damping_ratio = 0.02;
  spec.deployment->accuracy = 1e-9;
  const DeploymentModel model(spec);
  DeploymentOptions rigid;
  rigid.rigid_wings = true;
  const auto a = model.run(rigid), b = model.run();
  ASSERT_GT(a.hinges[0].lock_time, 0);
  ASSERT_GT(b.hinges[0].lock_time, 0);
  // The wing's quasi-static lag is (w_hinge / w_1)^2 of its motion: 1e-4 times that of the real wing, whose first
  // mode is ~50 x the hinge frequency; the brief's criterion is 1e-4 relative.
  EXPECT_NEAR(b.hinges[0].lock_time, a.hinges[0].lock_time, 1e-4 * a.hinges[0].lock_time);
  EXPECT_NEAR(b.hinges[0].final_angle, a.hinges[0].final_angle, 1e-4 * a.hinges[0].final_angle);
}

TEST(FlexibleDeployment, EnergyBalancesWithEveryDamperOffAndTheCompliantLatchHolds) {
  auto spec = flexible_wing(kPi / 2, true);
  auto& h = with_compliant_latch(spec);
  spec.deployment->flexible->max_modes = 3;
  spec.deployment->end_time = 1.5;
  const DeploymentModel model(spec);
  const auto r = model.run();
  ASSERT_GT(r.hinges[0].lock_time, 0);
  // Kinetic + strain (modal springs) + potential (hinge spring, latch contact) + dissipated: without dampers only
  // the integrator's error remains, Merson at 1e-10 over ~1e4 steps: the brief's 1e-6 of the initial energy.
  EXPECT_LT(r.energy_error_rel, 1e-6);
  EXPECT_GT(r.hinges[0].peak_latch_force, 0);
  EXPECT_NEAR(r.hinges[0].latch_energy_loss, 0, 1e-12);  // a latch without damper removes nothing
  // Held between the latch face and the pawl: the preloaded spring pushes against the face, and the deflection
  // there never exceeds the play's dead band by more than the impact's overshoot.
  for (size_t k = 0; k < r.time.size(); ++k) {
    if (r.time[k] <= r.hinges[0].lock_time) continue;
    EXPECT_GT(r.hinges[0].angle[k], kPi / 2 - 0.05);
  }
  // With the latch damper the contact removes energy and the balance still closes.
  h.latch_damping = 2.0;
  const auto rd = DeploymentModel(spec).run();
  EXPECT_GT(rd.hinges[0].latch_energy_loss, 0);
  EXPECT_LT(rd.energy_error_rel, 1e-6);
}

TEST(FlexibleDeployment, PeakLatchForceDoesNotDependOnTheOutputInterval) {
  auto spec = flexible_wing(kPi / 2, false);
  with_compliant_latch(spec);
  spec.deployment->end_time = 1.5;
  DeploymentOptions rigid;
  rigid.rigid_wings = true;
  auto peak_at = [&](double interval) {
    spec.deployment->report_interval = interval;
    return DeploymentModel(spec).run(rigid).hinges[0];
  };
  const auto fine = peak_at(5e-4), coarse = peak_at(5e-2);
  ASSERT_GT(fine.lock_time, 0);
  ASSERT_GT(fine.peak_latch_force, 0);
  // The wing (about 1.7 kg m^2 about the hinge) on the 2e3 N m/rad latch rings at omega ~ 34 rad/s: a contact lasts
  // ~90 ms, so 50 ms samples alone miss its peak by up to 1 - cos(omega 25 ms) ~ 35 %. Sampled every 0.5 ms the
  // peak is resolved to (omega 0.25 ms)^2 / 2 ~ 4e-5; the peak over the integrator's accepted steps (Merson at
  // 1e-10 takes steps of a few ms here) to (omega h / 2)^2 / 2, 1e-3 for h = 2.6 ms: the two agree within 2e-3
  // (measured 7e-6; the 50 ms samples alone were 1.2 % low).
  EXPECT_NEAR(coarse.peak_latch_force, fine.peak_latch_force, 2e-3 * fine.peak_latch_force);
  ASSERT_EQ(coarse.latch_torque_peak.size(), coarse.latch_torque.size());  // one peak hold per sample
}

TEST(FlexibleDeployment, ACollidingSequenceIsAModelErrorNamingThePlatesAndTheTime) {
  // Two wings folded under the base at different heights; the upper one swings down through the lower one when it
  // is released first.
  StructureSpec s = flexible_wing(kPi, true);
  s.deployment->flexible.reset();
  auto left = s.plates[1];
  left.name = "left";
  left.corners = {Eigen::Vector2d(-1.61, -0.3), Eigen::Vector2d(-0.61, -0.3), Eigen::Vector2d(-0.61, 0.3),
                  Eigen::Vector2d(-1.61, 0.3)};
  s.plates.push_back(left);
  s.hinges.push_back({"hl", "base", "left", {Eigen::Vector2d(-0.605, 0.3), Eigen::Vector2d(-0.605, -0.3)}, kPi});
  auto& d = *s.deployment;
  d.hinges[0].axis_z = -0.05;   // wing (right): stowed 0.1 m under the base
  d.hinges[0].release_time = 0;
  auto hl = d.hinges[0];
  hl.hinge = "hl";
  hl.axis_z = -0.15;            // left: stowed 0.3 m under the base, below the wing
  hl.release_time = 5;
  d.hinges.push_back(hl);
  d.end_time = 1.5;
  d.accuracy = 1e-8;
  const DeploymentModel model(s);
  try {
    DeploymentOptions strict;
    strict.contact_is_error = true;
    model.run(strict);
    FAIL() << "the upper wing swings through the lower one";
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("wing"), std::string::npos) << what;
    EXPECT_NE(what.find("left"), std::string::npos) << what;
    EXPECT_NE(what.find(" s "), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rtb::bodies

// Truth-plant mechanics that every load case relies on: invariance under rigid motion, a tangent stiffness
// consistent with Simbody's generalized forces, Maxwell reciprocity, supports, free-motion diagnosis,
// piezo actuators (paper Eq. 15-17) and determinism.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <memory>

#include "bodies/plate_mesher.h"
#include "bodies/static_solver.h"
#include "core/error.h"
#include "core/number_format.h"
#include "core/piezo_stack.h"
#include "core/spec_json.h"
#include "verify/validation/validation_structures.h"

namespace rtb::bodies {
namespace {

// A free-floating plate with a two-element truss member hanging from it on three piezo actuators.
StructureSpec free_plate_with_beam() {
  auto s = verify::rectangular_plate(1.0, 0.6, 4, 3, EdgeCondition::Free, verify::aluminium_plate(0.01));
  BeamMaterial box;
  box.section = BeamMaterial::Section::Box;
  box.E = 115e9;
  box.G = 20e9;
  box.density = 1600;
  box.width = box.height = 0.15;
  box.wall = 0.003;
  box.source = "M55J box, core/default_antenna.json";
  s.beam_materials["box"] = box;
  TrussNodeSpec a{"a", Eigen::Vector3d(0.1, 0.1, -0.3), {}}, b{"b", Eigen::Vector3d(0.9, 0.5, -0.3), {}};
  s.truss_nodes = {a, b};
  s.truss_members = {{"ab", "a", "b", "box", 2}};
  PiezoSpec pz{600, 593e-12, 1e8, -20, 120, 0.0, 0.036, "typical PZT-5H stack data"};
  s.piezos["pz"] = pz;
  s.actuators = {{"A1", {"plate", {0.0, 0.0}}, "a", "pz"}, {"A2", {"plate", {1.0, 0.6}}, "b", "pz"},
                 {"A3", {"plate", {1.0, 0.0}}, "a", "pz"}};
  return s;
}

// The plant of `spec` with an empty load case set, in its reference configuration.
std::unique_ptr<TruthPlant> unloaded_plant(const StructureSpec& spec) {
  auto model = build_structure_model(spec);
  LoadCase none;
  none.name = "none";
  const auto load = build_load_case(model, none);
  auto plant = std::make_unique<TruthPlant>(std::move(model));
  plant->set_load(load);
  plant->reset_configuration();
  return plant;
}

TEST(TruthPlant, RigidMotionOfAFreeStructureGivesNoInternalForce) {
  const auto owned = unloaded_plant(free_plate_with_beam());
  TruthPlant& plant = *owned;
  // Reference force level: a deformation of 1 nm at one node.
  Eigen::VectorXd du = Eigen::VectorXd::Zero(plant.dof());
  du[5] = 1e-9;
  plant.apply_increment(du);
  const double f_ref = plant.generalized_force().norm();
  // A 40 degree rotation about an oblique axis plus a 0.5 m translation. An element that is not invariant
  // (a linear one) would give forces of order K * 0.3 m, 1e8 times f_ref; co-rotational elements leave
  // round-off, K * eps * 1 m, about 1e-7 f_ref.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(40 * M_PI / 180, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  plant.set_rigid_motion(R, Eigen::Vector3d(0.3, -0.2, 0.5));
  EXPECT_LT(plant.generalized_force().norm(), 1e-4 * f_ref);
  const auto d = plant.node_displacements();
  EXPECT_NEAR(d(0, 0), (R * plant.model().nodes[0].position)[0] + 0.3 - plant.model().nodes[0].position[0], 1e-12);
}

TEST(TruthPlant, TangentStiffnessMatchesFiniteDifferencesOfSimbodyForces) {
  auto spec = free_plate_with_beam();
  verify::add_determinate_supports(spec, 1.0, 0.6);
  const auto owned = unloaded_plant(spec);
  TruthPlant& plant = *owned;
  const Eigen::SparseMatrix<double> K = plant.tangent_stiffness();
  const Eigen::MatrixXd Kd(K);
  EXPECT_LT((Kd - Kd.transpose()).norm(), 1e-12 * Kd.norm());  // symmetric to round-off
  // Central differences with step h have truncation O(h^2 f''') ~ (h/L)^2 relative and round-off
  // eps |f| / h: h = 1e-7 m (rad) keeps both below 1e-6 of a column.
  const double h = 1e-7;
  double worst = 0;
  for (int j = 0; j < plant.dof(); ++j) {
    Eigen::VectorXd du = Eigen::VectorXd::Zero(plant.dof());
    du[j] = h;
    plant.reset_configuration();
    plant.apply_increment(du);
    const Eigen::VectorXd fp = plant.generalized_force();
    plant.reset_configuration();
    plant.apply_increment(-du);
    const Eigen::VectorXd fm = plant.generalized_force();
    const Eigen::VectorXd fd = (fm - fp) / (2 * h);
    worst = std::max(worst, (fd - Kd.col(j)).norm() / Kd.col(j).norm());
  }
  EXPECT_LT(worst, 1e-5);
}

StructureSpec coarse_antenna() {
  auto spec = default_antenna_spec();
  for (auto& p : spec.plates) {
    p.divisions_u = std::max(4, p.divisions_u / 2);
    p.divisions_v = std::max(4, p.divisions_v / 2);
  }
  return spec;
}

TEST(TruthPlant, MaxwellReciprocityOnTheAntenna) {
  // Unit loads of 1 N at two actuator nodes of the lower-left plate: displacements of ~1 um keep the
  // geometric nonlinearity at ~1e-7, and the Newton residual leaves < 1e-9; reciprocity must hold to 1e-6.
  auto model = build_structure_model(coarse_antenna());
  auto node_of = [&](const char* name) { return model.actuators[model.actuator_index(name)].plate_node; };
  const int a = node_of("LL1"), b = node_of("LL5");
  LoadCase la, lb;
  la.name = "at LL1";
  lb.name = "at LL5";
  PointForce fa, fb;
  fa.point = {"lower_left", model.nodes[a].position.head<2>()};
  fb.point = {"lower_left", model.nodes[b].position.head<2>()};
  fa.force = fb.force = Eigen::Vector3d(0, 0, 1.0);
  la.point_forces = {fa};
  lb.point_forces = {fb};
  const auto load_a = build_load_case(model, la), load_b = build_load_case(model, lb);
  TruthPlant plant(std::move(model));
  StaticSolver solver(plant);
  const auto ra = solver.solve(load_a), rb = solver.solve(load_b);
  const double w_ba = ra.displacement(b, 2), w_ab = rb.displacement(a, 2);
  ASSERT_GT(std::abs(w_ab), 1e-9);
  EXPECT_NEAR(w_ba / w_ab, 1.0, 1e-6);
}

TEST(TruthPlant, UnsupportedPlateIsReportedWithItsFreeMotions) {
  auto model = build_structure_model(verify::rectangular_plate(1, 1, 3, 3, EdgeCondition::Free, verify::aluminium_plate(0.01)));
  TruthPlant plant(std::move(model));
  try {
    StaticSolver solver(plant);
    FAIL() << "an unsupported plate must be rejected";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    for (const char* m : {"translate along x", "translate along y", "translate along z", "rotate about x",
                          "rotate about y", "rotate about z"}) {
      EXPECT_NE(msg.find(m), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find("plate 'plate'"), std::string::npos) << msg;
  }
}

TEST(TruthPlant, PinnedPlateIsReportedAsRotatingAboutItsPin) {
  auto spec = verify::rectangular_plate(1, 1, 3, 3, EdgeCondition::Free, verify::aluminium_plate(0.01));
  spec.supports.push_back({"pin", {"plate", {0, 0}}, 0.0, verify::fix(true, true, true)});
  auto model = build_structure_model(spec);
  TruthPlant plant(std::move(model));
  try {
    StaticSolver solver(plant);
    FAIL() << "a plate on one pin must be rejected";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("rotate about z"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("translate"), std::string::npos) << msg;
  }
}

TEST(TruthPlant, SupportsBecomeMobilizersWithExactlyTheFreeMotions) {
  // Simply supported 2 x 2 plate (3 x 3 nodes): the centre node is free (6), edge nodes keep their rotation about
  // the edge and the drilling rotation (2 each, 4 nodes), corners keep only the drilling rotation (1 each).
  auto model = build_structure_model(verify::rectangular_plate(1, 1, 2, 2, EdgeCondition::SimplySupported,
                                                            verify::aluminium_plate(0.01)));
  TruthPlant plant(std::move(model));
  EXPECT_EQ(plant.dof(), 6 + 4 * 2 + 4 * 1);
}

TEST(TruthPlant, PiezoActuatorFollowsEq15To17AndClampsVoltages) {
  auto model = build_structure_model(coarse_antenna());
  LoadCase lc;
  lc.name = "LL4";
  lc.actuator_voltages["LL4"] = 100;
  lc.actuator_voltages["LL5"] = 500;  // above the 120 V limit
  const auto load = build_load_case(model, lc);
  const int i4 = model.actuator_index("LL4"), i5 = model.actuator_index("LL5");
  const auto piezo = model.actuators[i4].piezo;
  TruthPlant plant(std::move(model));
  StaticSolver solver(plant);
  const auto r = solver.solve(load);
  ASSERT_EQ(r.clamps.size(), 1u);
  EXPECT_EQ(r.clamps[0].actuator, "LL5");
  EXPECT_DOUBLE_EQ(r.actuator_voltage[i5], 120.0);
  EXPECT_GT(r.actuator_force[i4], 0);
}

// Both stack tests compare the nonlinear truth with linear theory. The stack is stiff, so its projected
// elongation is small against the lateral motion of its ends, and the stack's true length change carries the
// quadratic term u_lat^2 / 2L: the relative deviation from linear theory grows in proportion to the load (measured
// 4.03e-6, 4.04e-5, 4.04e-4, 4.04e-3 per N at 1, 10, 100, 1000 N: order 1.00). Richardson extrapolation of the
// ratios at loads s and 2s, 2 r(s) - r(2s), removes that first-order term; what remains is the second-order term
// (~(4e-6 s)^2, 3e-7 at s = 100 N) and the Newton residual (< 1e-9): 1e-6.
double richardson(const std::function<double(double)>& ratio, double s) { return 2 * ratio(s) - ratio(2 * s); }

TEST(TruthPlant, StackElongationIsTheSeriesSpringOfStackAndStructure) {
  // A free stroke d0 = n d33 V (Eq. 15) in a spring K_T working against the structure of stiffness K_s (seen
  // between the stack's two nodes along its axis) elongates by e = d0 K_T / (K_T + K_s) (Eq. 17's force
  // tau = K_T (d0 - e)). 1 / (K_T + K_s) is measured independently: an external force pair +-P on the two nodes
  // along the axis, with the stack in place, changes their distance by P / (K_T + K_s).
  auto model = build_structure_model(coarse_antenna());
  const int i4 = model.actuator_index("LL4");
  const auto a = model.actuators[i4];
  const std::string truss_node = model.spec.actuators[std::size_t(i4)].truss_node;
  const std::string plate = model.spec.plates[a.plate].name;
  const Eigen::Vector3d axis = (model.nodes[a.plate_node].position - model.nodes[a.truss_node].position).normalized();
  TruthPlant plant(std::move(model));
  StaticSolver solver(plant);
  const auto& m = plant.model();
  const auto elongation = [&](const StaticResult& r) {
    return (r.displacement.row(a.plate_node) - r.displacement.row(a.truss_node)).dot(axis.transpose());
  };
  const auto ratio = [&](double volts) {  // the pair P = volts newtons
    LoadCase by_voltage, by_pair;
    by_voltage.name = "LL4 voltage";
    by_voltage.actuator_voltages["LL4"] = a.piezo.bias + volts;  // volts over the bias
    by_pair.name = "pair on LL4";
    PointForce on_plate, on_truss;
    on_plate.point = {plate, m.nodes[a.plate_node].position.head<2>()};
    on_plate.force = volts * axis;
    on_truss.truss_node = truss_node;
    on_truss.force = -volts * axis;
    by_pair.point_forces = {on_plate, on_truss};
    const auto rv = solver.solve(build_load_case(m, by_voltage)), rp = solver.solve(build_load_case(m, by_pair));
    const double compliance = elongation(rp) / volts;  // 1 / (K_T + K_s)
    const double d0 = PiezoStack(a.piezo).free_stroke(a.piezo.bias + volts);  // Eq. 15: n d33 volts
    // Eq. 17 as the plant reports it, with the stack's true length change (not its projection).
    const Eigen::Vector3d d = (m.nodes[a.plate_node].position + rv.displacement.row(a.plate_node).transpose()) -
                              (m.nodes[a.truss_node].position + rv.displacement.row(a.truss_node).transpose());
    EXPECT_NEAR(rv.actuator_force[i4], a.piezo.stiffness * (d0 - (d.norm() - a.length)), 1e-9 * std::abs(rv.actuator_force[i4]));
    EXPECT_GT(compliance, 0);
    return elongation(rv) / (d0 * a.piezo.stiffness * compliance);
  };
  // 20 and 40 V over the bias stay inside the default stack's range (bias 50 V, at most 120 V).
  const double r = richardson(ratio, 20.0);
  RecordProperty("richardson_minus_1", format_number(r - 1, 6));
  EXPECT_NEAR(r, 1.0, 1e-6);
}

TEST(TruthPlant, StackActuationIsReciprocalToAnExternalForce) {
  // Betti's theorem ties the stack model (Eq. 15-17) to the structure: a free stroke d0 = n d33 V in a spring K_T
  // loads the structure that contains the spring with the pair +-tau = +-K_T d0 along the stack axis. So the
  // normal displacement w_j at node j due to tau at stack i, times a force F along n_j, equals tau times the
  // change of stack i's end-to-end length along its axis due to F at node j: F w_j(tau) = tau e_i(F).
  // A stack force applied at the wrong node, along the wrong axis or without its truss reaction breaks it.
  auto model = build_structure_model(coarse_antenna());
  const auto stack = model.actuators[model.actuator_index("LL2")];
  const int j = model.actuators[model.actuator_index("LL6")].plate_node;
  const Eigen::Vector3d Xj = model.nodes[j].position;
  const Eigen::Vector3d nj = surface_normal(model.spec.surface, Xj.x(), Xj.y());
  const Eigen::Vector3d axis =
      (model.nodes[stack.plate_node].position - model.nodes[stack.truss_node].position).normalized();
  TruthPlant plant(std::move(model));
  StaticSolver solver(plant);
  const auto ratio = [&](double load) {  // tau = F = load
    LoadCase by_stack, by_force;
    by_stack.name = "LL2 blocked force";
    by_stack.actuator_forces["LL2"] = load;
    by_force.name = "force at LL6";
    PointForce f;
    f.point = {"lower_left", Xj.head<2>()};
    f.force = load * nj;
    by_force.point_forces = {f};
    const auto rs = solver.solve(build_load_case(plant.model(), by_stack));
    const auto rf = solver.solve(build_load_case(plant.model(), by_force));
    const double force_on_stack_field = load * rs.displacement.row(j).dot(nj.transpose());
    const double stack_on_force_field =
        load * (rf.displacement.row(stack.plate_node) - rf.displacement.row(stack.truss_node)).dot(axis.transpose());
    EXPECT_GT(std::abs(force_on_stack_field), 0);
    return stack_on_force_field / force_on_stack_field;
  };
  const double r = richardson(ratio, 50.0);
  RecordProperty("richardson_minus_1", format_number(r - 1, 6));
  EXPECT_NEAR(r, 1.0, 1e-6);
}

TEST(TruthPlant, SameInputGivesBitIdenticalResults) {
  auto solve_once = [] {
    auto model = build_structure_model(coarse_antenna());
    const auto load = build_load_case(model, model.spec.load_cases[0]);
    TruthPlant plant(std::move(model));
    StaticSolver solver(plant);
    return solver.solve(load).displacement;
  };
  const Eigen::MatrixX3d a = solve_once(), b = solve_once();
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
}

TEST(TruthPlant, LoadCaseAfterAnotherEqualsTheSameCaseOnAFreshPlant) {
  // The plant keeps each shell's reference-geometry part between evaluations and rebuilds it when the
  // temperatures change. A thermal case solved after a mechanical one (and that one after the thermal) must
  // give the displacements of a fresh plant: the same operations, so equal bit for bit (tolerance 0, well
  // inside the 1e-9 relative that statics promises), with the same iterations and residual.
  auto spec = coarse_antenna();
  auto model = build_structure_model(spec);
  int thermal = -1, mechanical = -1;
  for (int i = 0; i < int(spec.load_cases.size()); ++i) {
    const auto lc = build_load_case(model, spec.load_cases[std::size_t(i)]);
    const bool hot = lc.node_dT_mean.cwiseAbs().maxCoeff() > 0 || lc.node_dT_diff.cwiseAbs().maxCoeff() > 0;
    int& slot = hot ? thermal : mechanical;
    if (slot < 0) slot = i;  // the first of each kind
  }
  ASSERT_GE(thermal, 0);
  ASSERT_GE(mechanical, 0);
  const auto thermal_load = build_load_case(model, spec.load_cases[std::size_t(thermal)]);
  const auto mechanical_load = build_load_case(model, spec.load_cases[std::size_t(mechanical)]);
  auto fresh = [&](const ModelLoadCase& load) {
    TruthPlant plant(model);
    StaticSolver solver(plant);
    return solver.solve(load);
  };
  TruthPlant plant(model);
  StaticSolver solver(plant);
  const auto m1 = solver.solve(mechanical_load);
  const auto t1 = solver.solve(thermal_load);
  const auto m2 = solver.solve(mechanical_load);
  const auto m0 = fresh(mechanical_load), t0 = fresh(thermal_load);
  EXPECT_EQ((t1.displacement - t0.displacement).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((t1.rotation - t0.rotation).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((m1.displacement - m0.displacement).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((m2.displacement - m0.displacement).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(t1.iterations, t0.iterations);
  EXPECT_EQ(t1.residual_rel, t0.residual_rel);
  EXPECT_TRUE(t1.residual_rel < 1e-9 || t1.at_floor);  // StaticOptions::tolerance or the round-off floor
}

TEST(TruthPlant, DefaultAntennaHasAtLeast5000DegreesOfFreedom) {
  auto model = build_structure_model(default_antenna_spec());
  TruthPlant plant(std::move(model));
  EXPECT_GE(plant.dof(), 5000);  // required of the default resolution
  EXPECT_EQ(plant.model().actuators.size(), 40u);
}

}  // namespace
}  // namespace rtb::bodies
namespace rtb::bodies {
namespace {

TEST(StructureModel, PointOffItsPlateNamesTheReferencingItem) {
  auto spec = coarse_antenna();
  spec.actuators[0].point.at = Eigen::Vector2d(40.0, 40.0);  // far off the retainer
  try {
    build_structure_model(spec);
    FAIL() << "an actuator off its plate must be refused";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("actuators." + spec.actuators[0].name + ": point (40"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace rtb::bodies

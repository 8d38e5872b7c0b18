// The shared validation pass (bodies/structure_checks.h): each bad input of the default antenna is refused by
// build_structure_model with a ConfigError naming the key path and the item, before a large model is allocated.
#include "bodies/structure_checks.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/error.h"
#include "core/spec_json.h"

namespace rtb::bodies {
namespace {

void expect_refused(const StructureSpec& spec, std::initializer_list<const char*> fragments) {
  try {
    build_structure_model(spec);
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const char* f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << msg;
  }
}

TEST(BodiesStructureChecks, DefaultAntennaPasses) {
  const auto spec = default_antenna_spec();
  EXPECT_NO_THROW(build_structure_model(spec));
}

TEST(BodiesStructureChecks, EstimateIsSixPerNode) {
  // One 2 x 3 plate: (2 + 1)(3 + 1) = 12 nodes; one two-element member between two truss nodes: 2 + 1 nodes.
  StructureSpec s;
  PlateSpec p;
  p.divisions_u = 2;
  p.divisions_v = 3;
  s.plates.push_back(p);
  s.truss_nodes.resize(2);
  TrussMemberSpec m;
  m.elements = 2;
  s.truss_members.push_back(m);
  EXPECT_EQ(estimated_dof(s), 6 * (12 + 3));
}

TEST(BodiesStructureChecks, TwoActuatorsOnOneNodeAreRefusedUnlessAllowed) {
  auto spec = default_antenna_spec();
  auto copy = spec.actuators[0];
  copy.name = "LL1_copy";
  spec.actuators.push_back(copy);
  expect_refused(spec, {"actuators[40] ('LL1_copy')", "actuators[0]", "allow_shared_actuator_nodes"});
  spec.allow_shared_actuator_nodes = true;
  EXPECT_NO_THROW(build_structure_model(spec));
}

TEST(BodiesStructureChecks, ActuatorOnAFullyHeldNodeIsRefused) {
  auto spec = default_antenna_spec();
  ASSERT_TRUE(spec.supports[0].fix.all());
  auto a = spec.actuators[0];
  a.name = "on_support";
  a.point = spec.supports[0].point;  // the centre of the held circle
  spec.actuators.push_back(a);
  expect_refused(spec, {"actuators[40] ('on_support')", "fully held"});
}

TEST(BodiesStructureChecks, ActuatorOffItsPlateIsRefused) {
  auto spec = default_antenna_spec();
  spec.actuators[5].point.at = {40.0, 40.0};
  expect_refused(spec, {spec.actuators[5].name.c_str(), "is not on plate"});
}

TEST(BodiesStructureChecks, CoordinatesBeyondTheBoundAreRefused) {
  auto spec = default_antenna_spec();
  spec.truss_nodes[2].position.x() = 1e300;
  expect_refused(spec, {"truss.nodes[2].position_m[0]", "outside +-1000 m"});
  spec = default_antenna_spec();
  spec.plates[1].corners[2].y() = -1e300;
  expect_refused(spec, {"plates[1].corners_m[2][1]", "outside"});
  spec = default_antenna_spec();
  spec.actuators[3].point.at.x() = std::numeric_limits<double>::quiet_NaN();
  expect_refused(spec, {"actuators[3].at_m[0]", "nan"});
}

TEST(BodiesStructureChecks, MaterialAndSectionValuesBeyondPhysicalRangesAreRefused) {
  auto spec = default_antenna_spec();
  spec.beam_materials.begin()->second.height = 2147483648.0;  // a mutated height of 2^31 m
  expect_refused(spec, {("beam_materials." + spec.beam_materials.begin()->first + ".height_m").c_str(), "[0.001, 10] m"});
  spec = default_antenna_spec();
  spec.plate_materials.begin()->second.layer.E = 1e300;
  expect_refused(spec, {("plate_materials." + spec.plate_materials.begin()->first).c_str(), "E_Pa", "1e+13] Pa"});
}

// The floors (structure_checks.h): a value below one made `rtb static` see a mechanism (or Newton stall) on a
// description `config --check` accepted. Each is refused naming its key and its range; the floors themselves pass.
TEST(BodiesStructureChecks, MaterialAndSectionValuesBelowTheFloorsAreRefused) {
  const auto base = default_antenna_spec();
  auto spec = base;
  spec.beam_materials.begin()->second.G = 1.0;  // the truss was a mechanism at G = 1 Pa
  expect_refused(spec, {"G_Pa", "[100000, 1e+13] Pa"});
  spec = base;
  spec.plate_materials.begin()->second.core.G_L = 1e-300;  // `rtb static` ran for more than 300 s on it
  expect_refused(spec, {"core.G_L_Pa", "a modulus"});
  spec = base;
  spec.plate_materials.begin()->second.layer.thickness = 1e-300;
  expect_refused(spec, {"face.thickness_m", "[1e-05, 10] m"});
  spec = base;
  auto& beam = spec.beam_materials.begin()->second;
  beam.width = beam.height = 1e-4;
  beam.wall = 2.5e-5;
  expect_refused(spec, {"height_m", "[0.001, 10] m"});
  spec = base;
  spec.piezos.begin()->second.stiffness = 1e-3;
  expect_refused(spec, {"stiffness_N_per_m", "a stack stiffness"});
  spec = base;
  spec.mounts[3].springs[0].stiffness = 1e-3;
  expect_refused(spec, {"mounts[3].springs[0].stiffness_N_per_m", "[1000, 1e+12] N/m"});
  spec = base;  // every floor at once builds (the default's values lie above them)
  for (auto& [name, m] : spec.plate_materials) {
    m.layer.E = m.core.G_L = m.core.G_W = kMinModulus;
    m.layer.thickness = m.core.thickness = kMinLayerThickness;
  }
  for (auto& [name, m] : spec.beam_materials) {
    m.E = m.G = kMinModulus;
    m.width = m.height = kMinSectionSize;
    m.wall = kMinWall;
  }
  for (auto& [name, p] : spec.piezos) p.stiffness = kMinStackStiffness;
  for (auto& mount : spec.mounts) {
    for (auto& k : mount.springs) k.stiffness = kMinSpringStiffness;
  }
  EXPECT_NO_THROW(build_structure_model(spec));
}

// Values found by setting every numeric key of the default antenna to +-1e300 that passed the check and then made
// the plant's forces non-finite (the stack law with d33 = 1e300, a soak of 1e300 K) or that enter the thermal model
// unbounded: each is refused naming its key and its bound (structure_checks.h).
TEST(BodiesStructureChecks, HugeStackLoadAndThermalValuesAreRefused) {
  auto spec = default_antenna_spec();
  spec.piezos.begin()->second.d33 = 1e300;
  expect_refused(spec, {("piezo_stacks." + spec.piezos.begin()->first + ".d33_m_per_V").c_str(), "1e-07 m/V"});
  spec = default_antenna_spec();
  spec.load_cases[2].temperatures[0].soak = -1e300;
  expect_refused(spec, {"load_cases[2].temperatures[0].soak_K", "10000 K"});
  spec = default_antenna_spec();
  spec.reference_temperature = 1e300;
  expect_refused(spec, {"reference_temperature_K", "(0, 10000] K"});
  spec = default_antenna_spec();
  spec.thermal->core_conductance = 1e300;
  expect_refused(spec, {"thermal.core.conductance_W_per_m2K", "1e+07"});
  spec = default_antenna_spec();
  spec.thermal->face_heat_capacity = 1e300;  // `rtb thermal` ran for more than 300 s on it before the bound
  expect_refused(spec, {"thermal.core.face_heat_capacity_J_per_m2K", "1e+07"});
  spec = default_antenna_spec();
  spec.load_cases[2].truss_soak = 1e300;
  expect_refused(spec, {"load_cases[2].truss_soak_K"});
  spec = default_antenna_spec();
  spec.plate_materials.begin()->second.core.cte = 1e300;
  expect_refused(spec, {"core.cte_per_K"});
  spec = default_antenna_spec();
  spec.load_cases[0].actuator_voltages.begin()->second = -1e300;
  expect_refused(spec, {"load_cases[0].actuator_voltages_V.", "1e+10 V"});
}

TEST(BodiesStructureChecks, OversizedMeshIsRefusedBeforeAllocationNamingTheKey) {
  auto spec = default_antenna_spec();
  for (auto& p : spec.plates) p.divisions_u = p.divisions_v = 400;
  // The retainer's 401^2 nodes and the four wings' 3 k^2 + 3 k + 1 (k = 200, three-block meshes,
  // bodies/plate_mesher.h) alone are 3.9 million degrees of freedom, 19 times the default limit.
  ASSERT_GT(estimated_dof(spec), 6LL * (401 * 401 + 4 * (3 * 200 * 200 + 3 * 200 + 1)));
  expect_refused(spec, {"degrees of freedom", "plates[0].divisions [400, 400]", "max_dof", "--max-dof",
                        std::to_string(estimated_dof(spec)).c_str()});
  spec = default_antenna_spec();
  spec.truss_members[0].elements = 1000000;
  expect_refused(spec, {"truss.members[0].elements (1000000)", "max_dof"});
  // A raised limit lets the degree-of-freedom check pass (only the check: the model is not built); the memory
  // check then compares the estimate with the memory available.
  spec.max_dof = estimated_dof(spec);
  EXPECT_NO_THROW(check_model_size(spec, std::nullopt));
  const double need = estimate_size(spec).memory_bytes;
  EXPECT_NO_THROW(check_model_size(spec, need * 1.01));
  try {
    check_model_size(spec, need * 0.99);
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const char* f : {"GB of memory", "MemAvailable", "truss.members[0].elements (1000000)", "non-zeros"}) {
      EXPECT_NE(msg.find(f), std::string::npos) << msg;
    }
  }
}

}  // namespace
}  // namespace rtb::bodies

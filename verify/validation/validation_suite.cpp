// Textbook validation cases of the truth plant (see validation_suite.h).
#include "verify/validation/validation_suite.h"

#include <cmath>

#include "bodies/static_solver.h"

namespace rtb::verify {

namespace {

PlateMaterial isotropic(double E, double nu, double h, const char* source) {
  PlateMaterial m;
  m.layer = {E, nu, h, 2700, 23.6e-6};
  m.source = source;
  return m;
}

StructureSpec square(int n, EdgeCondition e, const PlateMaterial& m) {
  StructureSpec s;
  s.name = "square";
  s.plate_materials["m"] = m;
  PlateSpec p;
  p.name = "plate";
  p.material = "m";
  p.corners = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1)};
  p.edges = {e, e, e, e};
  p.divisions_u = p.divisions_v = n;
  s.plates.push_back(p);
  return s;
}

struct Solved {
  double w = 0, D = 0, S = 0;
  int dof = 0;
};

Solved solve_centre(const StructureSpec& spec, const LoadCase& lc) {
  auto model = bodies::build_structure_model(spec);
  const auto load = bodies::build_load_case(model, lc);
  Solved r;
  r.D = model.shell_sections[0].D(0, 0);
  r.S = model.shell_sections[0].S(0, 0);
  const int node = model.plate_node_near({"plate", {0.5, 0.5}});
  bodies::TruthPlant plant(std::move(model));
  r.dof = plant.dof();
  bodies::StaticSolver solver(plant);
  r.w = solver.solve(load).displacement(node, 2);
  return r;
}

// Navier series, simply supported unit square under uniform q, Mindlin shear term with S (inf: Kirchhoff).
double navier_centre(double q, double D, double S) {
  double w = 0;
  for (int m = 1; m < 400; m += 2)
    for (int n = 1; n < 400; n += 2) {
      const double k2 = M_PI * M_PI * (m * m + n * n);
      w += 16 * q / (M_PI * M_PI * m * n) * (1 / (D * k2 * k2) + (std::isinf(S) ? 0.0 : 1 / (S * k2))) *
           std::sin(m * M_PI / 2) * std::sin(n * M_PI / 2);
    }
  return w;
}

ValidationCase make(const std::string& name, const std::string& ref, double computed, double exact, double tol,
                    int dof) {
  return {name, ref, computed, exact, (computed - exact) / exact, tol, dof};
}

}  // namespace

std::vector<ValidationCase> run_validation_suite() {
  std::vector<ValidationCase> out;
  const auto alu = isotropic(70e9, 0.3, 0.01, "aluminium plate, 1 m x 10 mm");
  LoadCase uniform;
  uniform.name = "uniform";
  uniform.pressures.push_back({"plate", 10.0, std::nullopt, std::nullopt});
  LoadCase point;
  point.name = "point";
  PointForce f;
  f.point = {"plate", {0.5, 0.5}};
  f.force = Eigen::Vector3d(0, 0, 10);
  point.point_forces.push_back(f);

  auto r = solve_centre(square(16, EdgeCondition::SimplySupported, alu), uniform);
  out.push_back(make("simply supported square, uniform load", "Timoshenko & Woinowsky-Krieger: 0.00406235 q a^4/D",
                     r.w, 0.00406235 * 10 / r.D, 0.01, r.dof));
  r = solve_centre(square(16, EdgeCondition::SimplySupported, alu), point);
  out.push_back(make("simply supported square, central point load", "Timoshenko: 0.01160084 P a^2/D", r.w,
                     0.01160084 * 10 / r.D, 0.01, r.dof));
  r = solve_centre(square(16, EdgeCondition::Clamped, alu), uniform);
  out.push_back(make("clamped square, uniform load", "Taylor & Govindjee (2004): 0.00126532 q a^4/D", r.w,
                     0.00126532 * 10 / r.D, 0.01, r.dof));
  PlateMaterial sandwich;
  sandwich.kind = PlateMaterial::Kind::Sandwich;
  sandwich.layer = {50e9, 0.3, 0.0005, 1550, 2.0e-6};
  sandwich.core = {195e6, 195e6, 60, 0.069, 0};
  sandwich.source = "T300 quasi-isotropic faces, 5052 honeycomb core (docs/references.md: TORAY-T300, HEXCEL-HEXWEB)";
  r = solve_centre(square(16, EdgeCondition::SimplySupported, sandwich), uniform);
  const double kirchhoff = navier_centre(10, r.D, INFINITY), mindlin = navier_centre(10, r.D, r.S);
  out.push_back(make("sandwich square (70 mm), core-shear correction", "Navier series with the shear term q_mn/(S k^2)",
                     r.w - kirchhoff, mindlin - kirchhoff, 0.05, r.dof));

  StructureSpec beam;
  beam.name = "cantilever";
  BeamMaterial steel;
  steel.section = BeamMaterial::Section::Rectangle;
  steel.E = 210e9;
  steel.G = 80.8e9;
  steel.density = 7850;
  steel.width = 0.05;
  steel.height = 0.1;
  steel.source = "steel, EN 1993-1-1";
  beam.beam_materials["steel"] = steel;
  BeamSpec b;
  b.name = "b";
  b.end = Eigen::Vector3d(2, 0, 0);
  b.material = "steel";
  b.elements = 10;
  b.start_fix.rotation = b.start_fix.translation = {true, true, true};
  beam.beams.push_back(b);
  LoadCase tip;
  tip.name = "tip";
  PointForce t;
  t.beam = "b";
  t.force = Eigen::Vector3d(0, 0, -10);
  tip.point_forces.push_back(t);
  auto model = bodies::build_structure_model(beam);
  const auto load = bodies::build_load_case(model, tip);
  const int tip_node = model.beam_end_nodes[0][1];
  bodies::TruthPlant plant(std::move(model));
  bodies::StaticSolver solver(plant);
  const double w = solver.solve(load).displacement(tip_node, 2);
  const double I = 0.05 * 0.001 / 12, As = 5.0 / 6.0 * 0.005;
  out.push_back(make("cantilever beam, tip load", "P L^3/(3 E I) + P L/(G A_s)", w,
                     -10 * 8 / (3 * 210e9 * I) - 10 * 2 / (80.8e9 * As), 1e-6, plant.dof()));
  return out;
}

}  // namespace rtb::verify

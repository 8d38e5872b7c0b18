// The CalculiX equivalent layer and RTB's model at the deck's simplifications (calculix_equivalent.h).
#include "bodies/calculix_equivalent.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rtb::bodies {

EquivalentShellLayer equivalent_shell_layer(const ShellSection& s) {
  const double A11 = s.A(0, 0), D11 = s.D(0, 0);
  if (!(A11 > 0) || !(D11 > 0)) throw InternalError("equivalent_shell_layer: a shell section without membrane or bending stiffness");
  EquivalentShellLayer e;
  e.nu = s.A(0, 1) / A11;
  e.thickness = std::sqrt(12.0 * D11 / A11);
  e.E = A11 * (1.0 - e.nu * e.nu) / e.thickness;
  e.G_in_plane = e.E / (2.0 * (1.0 + e.nu));
  e.G13 = s.S(0, 0) / e.thickness;
  e.G23 = s.S(1, 1) / e.thickness;
  e.density = s.areal_mass / e.thickness;
  e.cte = s.NT_per_K(0) / (A11 + s.A(0, 1));
  e.rotary_inertia = e.density * e.thickness * e.thickness * e.thickness / 12.0;
  return e;
}

double calculix_beam_poisson(const BeamSection& s) {
  return std::clamp(s.E / (2.0 * s.G) - 1.0, 0.0, kCalculixMaxPoisson);
}

CalculixBoxSection calculix_box_section(double a, double b, double t) {
  CalculixBoxSection s;
  s.A = 2.0 * t * (a + b);
  s.I_a = t * a * a * a / 6.0 + b * t * (a - t) * (a - t) / 2.0;
  s.I_b = t * b * b * b / 6.0 + a * t * (b - t) * (b - t) / 2.0;
  return s;
}

StructureModel calculix_reference_model(StructureModel m) {
  std::vector<double> ratio;
  for (auto& s : m.shell_sections) {
    const double target = equivalent_shell_layer(s).rotary_inertia;
    ratio.push_back(s.rotary_inertia > 0 ? target / s.rotary_inertia : 1.0);
    s.rotary_inertia = target;
  }
  // A plate node's lumped rotary inertia is its plates' share only (structure_model.cpp: beams end on truss and
  // beam nodes), so it scales with its plate's section.
  for (auto& n : m.nodes) {
    if (n.kind == ModelNode::Kind::Plate && n.owner >= 0) n.rotary_inertia *= ratio.at(std::size_t(n.owner));
  }
  std::vector<BeamSection> before = m.beam_sections;
  for (std::size_t i = 0; i < m.beam_sections.size(); ++i) {
    auto& b = m.beam_sections[i];
    b.G = b.E / (2.0 * (1.0 + calculix_beam_poisson(b)));
    const auto& bm = m.spec.beam_materials.at(m.beam_section_names[i]);
    if (bm.section != BeamMaterial::Section::Box) continue;
    const auto box = calculix_box_section(bm.height, bm.width, bm.wall);
    b.A = box.A;
    b.Iz = box.I_a;  // the description's height lies along local y (structure_model.cpp), ccx's 1 axis
    b.Iy = box.I_b;
    b.J = b.Iy + b.Iz;
    b.Asy = b.Asz = kCalculixBoxShearAreaFactor * b.A;
  }
  // The beams' lumped node masses follow their sections (structure_model.cpp: rho A L / 2 and
  // rho (Iy + Iz) / 2 L / 2 at each end).
  for (const auto& be : m.beams) {
    const auto &s0 = before[be.section], &s1 = m.beam_sections[be.section];
    const double L = (m.nodes[be.nodes[1]].position - m.nodes[be.nodes[0]].position).norm();
    for (int id : be.nodes) {
      m.nodes[id].mass += s1.rho * (s1.A - s0.A) * L / 2;
      m.nodes[id].rotary_inertia += s1.rho * 0.5 * (s1.Iy + s1.Iz - s0.Iy - s0.Iz) * L / 2;
    }
  }
  return m;
}

}  // namespace rtb::bodies

// StructureModel -> CalculiX input deck (calculix_deck.h).
#include "bodies/calculix_deck.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>

#include "bodies/calculix_equivalent.h"
#include "core/error.h"

namespace rtb::bodies {

namespace {

// Length of the line from a mount's reflector node to its auxiliary node [m]; any positive length gives the
// same linear spring (the force is k times the relative motion along the line).
constexpr double kMountLineLength = 0.1;

std::string num(double x) { return fmt::format("{:.12g}", x); }

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()); }

// A node list as *NSET / *ELSET data lines, 8 ids a line (ccx reads up to 16).
void id_lines(std::string& out, const std::vector<int>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    out += std::to_string(ids[i]);
    out += (i + 1 == ids.size() || i % 8 == 7) ? ",\n" : ", ";
  }
}

struct Spring {
  int a = 0, b = 0;  // ccx nodes
  double k = 0;
  std::string name;
};

// Interior angle above which a quadrilateral is split into two triangles [deg]: the default antenna's wing
// outlines meet in corner elements of 177.5 degrees, whose C3D8I expansion fails in ccx 2.20, while its
// 171.5-degree neighbours expand and are kept.
constexpr double kSplitAngleDeg = 175.0;

struct ShellRecord {
  int plate = 0;
  std::array<int, 4> nodes{};  // model nodes; nodes[3] = -1 for a triangle
  int id = 0;                  // ccx element
};

// The corner of a shell with an interior angle above kSplitAngleDeg, or -1.
int largest_angle_corner(const StructureModel& m, const ModelShell& s) {
  int best = -1;
  double worst = kSplitAngleDeg;
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector3d x = m.nodes[s.nodes[c]].position;
    const Eigen::Vector3d u = m.nodes[s.nodes[(c + 1) % 4]].position - x, v = m.nodes[s.nodes[(c + 3) % 4]].position - x;
    const double angle = std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
    if (angle > worst) worst = angle, best = c;
  }
  return best;
}

struct BeamGroup {
  int section = 0;
  Eigen::Vector3d axis1 = Eigen::Vector3d::Zero();  // the section's 1 axis (RTB's local y)
  std::vector<int> elements;
};

}  // namespace

CalculixDeck calculix_deck(const StructureModel& m, const CalculixDeckOptions& o) {
  if (o.frequency_count < 1) throw ConfigError(fmt::format("frequencies: {} is not a mode count; give 1 or more", o.frequency_count));
  if (!std::isfinite(o.soak_K)) throw ConfigError("soak: the temperature rise must be a finite number of kelvin");
  CalculixDeck deck;
  std::string& t = deck.text;
  const int nn = int(m.nodes.size());

  t += "** RTB truth plant '" + m.spec.name + "' as a CalculiX deck (rtb export --format calculix)\n";
  t += "** S4 shells with equivalent single-layer sections, B32R beams, stacks and mounts as SPRINGA springs;\n";
  t += "** model node i is ccx node i+1. Steps: frequency, description load cases, actuator unit pairs, soak.\n";
  t += "*HEADING\n" + m.spec.name + "\n";

  // Mount springs: eigen-directions of each K, each to an auxiliary node.
  std::vector<Spring> springs;
  std::vector<Eigen::Vector3d> aux_position;
  std::vector<int> aux_ground, aux_tied_to;  // ccx node ids
  for (const auto& a : m.actuators) {
    springs.push_back({a.truss_node + 1, a.plate_node + 1, a.piezo.stiffness, "STACK_" + a.name});
  }
  for (const auto& mt : m.mounts) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(mt.K);
    const double kmax = es.eigenvalues().cwiseAbs().maxCoeff();
    for (int d = 0; d < 3; ++d) {
      const double k = es.eigenvalues()[d];
      if (!(k > 1e-12 * kmax)) continue;  // a direction the mount leaves free (round-off of the eigen-split)
      const int aux = nn + int(aux_position.size()) + 1;
      aux_position.push_back(m.nodes[mt.plate_node].position + kMountLineLength * es.eigenvectors().col(d));
      if (mt.other_node < 0) aux_ground.push_back(aux);
      else aux_tied_to.push_back(aux), aux_tied_to.push_back(mt.other_node + 1);
      springs.push_back({mt.plate_node + 1, aux, k, "MOUNT_" + mt.name + "_" + std::to_string(d)});
    }
  }
  // B32R beams (the one element type ccx 2.20 takes a BOX section on): a midside node per beam element.
  const int first_mid = nn + int(aux_position.size()) + 1;
  deck.nodes = first_mid - 1 + int(m.beams.size());

  t += "*NODE, NSET=NALL\n";
  for (int i = 0; i < nn; ++i) t += std::to_string(i + 1) + ", " + vec(m.nodes[i].position) + "\n";
  t += "*NODE, NSET=NAUX\n";
  for (std::size_t i = 0; i < aux_position.size(); ++i) t += std::to_string(nn + int(i) + 1) + ", " + vec(aux_position[i]) + "\n";
  for (std::size_t i = 0; i < m.beams.size(); ++i) {
    const auto& b = m.beams[i];
    t += std::to_string(first_mid + int(i)) + ", " + vec(0.5 * (m.nodes[b.nodes[0]].position + m.nodes[b.nodes[1]].position)) + "\n";
  }

  // Shells, one element set per plate. A quadrilateral with an interior angle above kSplitAngle is written as
  // two S3 triangles split through that corner (ccx's solid expansion of such a sliver has a non-positive
  // Jacobian); each triangle keeps the element's nodes, so the mesh stays conforming.
  std::vector<int> structural(nn, 0);  // 1: the node carries rotations (shell or beam)
  std::vector<ShellRecord> shells;
  std::string s3;
  for (const auto& s : m.shells) {
    for (int a : s.nodes) structural[a] = 1;
    const int c = largest_angle_corner(m, s);
    if (c < 0) {
      shells.push_back({s.plate, {s.nodes[0], s.nodes[1], s.nodes[2], s.nodes[3]}});
    } else {
      ++deck.split_elements;
      shells.push_back({s.plate, {s.nodes[c], s.nodes[(c + 1) % 4], s.nodes[(c + 2) % 4], -1}});
      shells.push_back({s.plate, {s.nodes[c], s.nodes[(c + 2) % 4], s.nodes[(c + 3) % 4], -1}});
    }
  }
  int eid = 0;
  std::vector<std::vector<int>> plate_elements(m.shell_sections.size());
  for (const bool quad : {true, false}) {
    bool header = false;
    for (auto& r : shells) {
      if ((r.nodes[3] >= 0) != quad) continue;
      if (!header) t += std::string("*ELEMENT, TYPE=") + (quad ? "S4" : "S3") + ", ELSET=SHELLS\n", header = true;
      r.id = ++eid;
      t += std::to_string(eid);
      for (int a : r.nodes) if (a >= 0) t += ", " + std::to_string(a + 1);
      t += "\n";
      plate_elements[r.plate].push_back(eid);
    }
  }

  // Beams, grouped by section and section axis.
  std::vector<BeamGroup> groups;
  if (!m.beams.empty()) t += "*ELEMENT, TYPE=B32R, ELSET=BEAMS\n";
  for (std::size_t i = 0; i < m.beams.size(); ++i) {
    const auto& b = m.beams[i];
    ++eid;
    t += std::to_string(eid) + ", " + std::to_string(b.nodes[0] + 1) + ", " + std::to_string(first_mid + int(i)) + ", " +
         std::to_string(b.nodes[1] + 1) + "\n";
    structural[b.nodes[0]] = structural[b.nodes[1]] = 1;
    const Eigen::Vector3d x = (m.nodes[b.nodes[1]].position - m.nodes[b.nodes[0]].position).normalized();
    const Eigen::Vector3d up = b.up.normalized();
    const Eigen::Vector3d axis1 = (up - x * x.dot(up)).normalized();  // as beam_timoshenko.cpp
    auto g = std::find_if(groups.begin(), groups.end(), [&](const BeamGroup& q) {
      return q.section == b.section && (q.axis1 - axis1).norm() < 1e-12;
    });
    if (g == groups.end()) {
      groups.push_back({b.section, axis1, {}});
      g = groups.end() - 1;
    }
    g->elements.push_back(eid);
  }
  for (const auto& s : springs) {
    ++eid;
    t += "*ELEMENT, TYPE=SPRINGA, ELSET=" + s.name + "\n" + std::to_string(eid) + ", " + std::to_string(s.a) + ", " +
         std::to_string(s.b) + "\n";
  }
  deck.elements = eid;

  // Plate materials and sections.
  for (std::size_t k = 0; k < m.shell_sections.size(); ++k) {
    if (plate_elements[k].empty()) continue;
    const auto L = equivalent_shell_layer(m.shell_sections[k]);
    const std::string mat = "PLATE_" + std::to_string(k);
    t += "** plate " + m.spec.plates[k].name + ": equivalent single layer of its section (calculix_equivalent.h)\n";
    t += "*MATERIAL, NAME=" + mat + "\n*ELASTIC, TYPE=ENGINEERING CONSTANTS\n";
    t += num(L.E) + ", " + num(L.E) + ", " + num(L.E) + ", " + num(L.nu) + ", 0, 0, " + num(L.G_in_plane) + ", " +
         num(L.G13) + ",\n" + num(L.G23) + ", 0\n";
    t += "*DENSITY\n" + num(L.density) + "\n*EXPANSION, ZERO=0\n" + num(L.cte) + "\n";
    bool flat = true;
    std::vector<Eigen::Vector3d> e1, e2;  // per element of the plate, in plate_elements order
    for (int id : plate_elements[k]) {
      const auto& q = std::find_if(shells.begin(), shells.end(), [&](const ShellRecord& r) { return r.id == id; })->nodes;
      const Eigen::Vector3d a = m.nodes[q[1]].position - m.nodes[q[0]].position;
      const Eigen::Vector3d b = m.nodes[q[q[3] >= 0 ? 3 : 2]].position - m.nodes[q[0]].position;
      flat = flat && std::abs(a.cross(b).normalized().z()) > 1 - 1e-12;
      e1.push_back(a);
      e2.push_back(b);
    }
    if (flat) {  // global axes are the material axes: 3 along z
      t += "*ELSET, ELSET=" + mat + "\n";
      id_lines(t, plate_elements[k]);
      t += "*SHELL SECTION, ELSET=" + mat + ", MATERIAL=" + mat + "\n" + num(L.thickness) + "\n";
      continue;
    }
    for (std::size_t i = 0; i < plate_elements[k].size(); ++i) {  // 3 along each element's normal
      const std::string id = std::to_string(plate_elements[k][i]);
      t += "*ORIENTATION, NAME=OR" + id + ", SYSTEM=RECTANGULAR\n" + vec(e1[i]) + ", " + vec(e2[i]) + "\n";
      t += "*ELSET, ELSET=SH" + id + "\n" + id + ",\n";
      t += "*SHELL SECTION, ELSET=SH" + id + ", MATERIAL=" + mat + ", ORIENTATION=OR" + id + "\n" + num(L.thickness) + "\n";
    }
  }

  // Beam materials and sections.
  for (std::size_t i = 0; i < m.beam_sections.size(); ++i) {
    const auto& s = m.beam_sections[i];
    t += "*MATERIAL, NAME=BEAM_" + std::to_string(i) + "\n*ELASTIC\n" + num(s.E) + ", " + num(calculix_beam_poisson(s)) +
         "\n*DENSITY\n" + num(s.rho) + "\n*EXPANSION, ZERO=0\n" + num(s.alpha) + "\n";
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& bm = m.spec.beam_materials.at(m.beam_section_names[groups[g].section]);
    const std::string set = "BEAMSET_" + std::to_string(g);
    t += "*ELSET, ELSET=" + set + "\n";
    id_lines(t, groups[g].elements);
    // Along the section's 1 axis (RTB's local y, the description's up) lies the description's height.
    t += "*BEAM SECTION, ELSET=" + set + ", MATERIAL=BEAM_" + std::to_string(groups[g].section);
    if (bm.section == BeamMaterial::Section::Box) {
      t += ", SECTION=BOX\n" + num(bm.height) + ", " + num(bm.width) + ", " + num(bm.wall) + ", " + num(bm.wall) + ", " +
           num(bm.wall) + ", " + num(bm.wall) + "\n";
    } else {
      t += ", SECTION=RECT\n" + num(bm.height) + ", " + num(bm.width) + "\n";
    }
    t += vec(groups[g].axis1) + "\n";
  }
  // ccx reads a *SPRING data line of integers as the degrees of freedom of SPRING1/SPRING2: the stiffness is
  // written with a decimal point and exponent, and SPRINGA has no degree-of-freedom line.
  for (const auto& s : springs) t += "*SPRING, ELSET=" + s.name + "\n" + fmt::format("{:.12e}", s.k) + "\n";

  // Supports, mount ties.
  t += "*BOUNDARY\n";
  for (int i = 0; i < nn; ++i) {
    const auto& f = m.nodes[i].fix;
    for (int d = 0; d < 3; ++d) {
      if (f.translation[d]) t += std::to_string(i + 1) + ", " + std::to_string(d + 1) + ", " + std::to_string(d + 1) + "\n";
      if (f.rotation[d] && structural[i]) t += std::to_string(i + 1) + ", " + std::to_string(d + 4) + ", " + std::to_string(d + 4) + "\n";
    }
  }
  for (int aux : aux_ground) t += std::to_string(aux) + ", 1, 3\n";
  if (!aux_tied_to.empty()) {
    t += "*EQUATION\n";
    for (std::size_t i = 0; i < aux_tied_to.size(); i += 2) {
      for (int d = 1; d <= 3; ++d) {
        t += "2\n" + std::to_string(aux_tied_to[i]) + ", " + std::to_string(d) + ", 1, " + std::to_string(aux_tied_to[i + 1]) +
             ", " + std::to_string(d) + ", -1\n";
      }
    }
  }

  // Output set: actuator reflector and truss nodes, probes (ccx prints them in ascending node order).
  std::set<int> out;
  for (const auto& a : m.actuators) out.insert(a.plate_node), out.insert(a.truss_node);
  for (const auto& p : m.probes) out.insert(p.node);
  if (out.empty()) for (int i = 0; i < nn; ++i) out.insert(i);
  deck.output_nodes.assign(out.begin(), out.end());
  std::vector<int> out_ids;
  for (int i : deck.output_nodes) out_ids.push_back(i + 1);
  t += "*NSET, NSET=OUTPUT\n";
  id_lines(t, out_ids);
  t += "*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, 0\n";

  t += "*STEP\n*FREQUENCY\n" + std::to_string(o.frequency_count) + "\n*END STEP\n";
  auto static_step = [&](const std::string& name, const std::vector<std::array<double, 3>>& loads, double soak) {
    deck.static_steps.push_back(name);
    t += "** static step " + std::to_string(deck.static_steps.size()) + ": " + name + "\n*STEP\n*STATIC\n*CLOAD, OP=NEW\n";
    for (const auto& l : loads) {  // node, dof, value
      if (l[2] != 0) t += std::to_string(int(l[0])) + ", " + std::to_string(int(l[1])) + ", " + num(l[2]) + "\n";
    }
    if (soak != 0) t += "*TEMPERATURE\nNALL, " + num(soak) + "\n";
    t += "*NODE PRINT, NSET=OUTPUT\nU\n*END STEP\n";
  };
  for (const auto& lc : m.spec.load_cases) {
    if (!lc.actuator_voltages.empty() || !lc.actuator_forces.empty() || !lc.temperatures.empty() || lc.truss_soak != 0) {
      deck.skipped_cases.push_back(lc.name + " (actuator voltages, forces or temperatures: not a nodal load)");
      t += "** load case " + lc.name + " skipped: actuator voltages, forces or temperatures\n";
      continue;
    }
    std::vector<std::array<double, 3>> loads;
    for (const auto& l : build_load_case(m, lc).loads) {
      for (int d = 0; d < 3; ++d) {
        loads.push_back({double(l.node + 1), double(d + 1), l.force[d]});
        if (structural[l.node]) loads.push_back({double(l.node + 1), double(d + 4), l.moment[d]});
      }
    }
    static_step("case " + lc.name, loads, 0);
  }
  for (const auto& a : m.actuators) {
    if (!o.actuator_steps) break;
    const Eigen::Vector3d e = (m.nodes[a.plate_node].position - m.nodes[a.truss_node].position).normalized();
    std::vector<std::array<double, 3>> loads;
    for (int d = 0; d < 3; ++d) {
      loads.push_back({double(a.plate_node + 1), double(d + 1), e[d]});
      loads.push_back({double(a.truss_node + 1), double(d + 1), -e[d]});
    }
    static_step("actuator " + a.name + " unit pair", loads, 0);
  }
  if (o.soak_K != 0) static_step(fmt::format("soak {:.6g} K", o.soak_K), {}, o.soak_K);
  return deck;
}

}  // namespace rtb::bodies

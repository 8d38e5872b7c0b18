// JSON structure description -> StructureSpec, with the checks listed in docs/configuration.md.
#include "core/spec_json.h"

#include "core/description_error.h"

#include "core/number_format.h"
#include "core/deployment_spec_json.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <fmt/core.h>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/json_reader.h"
#include "core/json_text.h"
#include "core/thermal_spec_json.h"

namespace rtb {

const PlateSpec* StructureSpec::find_plate(const std::string& n) const {
  for (const auto& p : plates) {
    if (p.name == n) return &p;
  }
  return nullptr;
}

namespace {

// "all", "none", or an array of tokens x y z rx ry rz.
Fixity read_fixity(const JsonObject& o, const std::string& key) {
  Fixity f;
  if (!o.has(key)) return f;
  const auto& v = o.raw(key);
  if (v.is_string()) {
    const auto s = v.get<std::string>();
    if (s == "all") {
      f.rotation = {true, true, true};
      f.translation = {true, true, true};
      return f;
    }
    if (s == "none") return f;
    o.fail(key, "expected \"all\", \"none\" or an array of x, y, z, rx, ry, rz; found \"" + s + "\"");
  }
  if (!v.is_array()) o.fail(key, "expected \"all\", \"none\" or an array of x, y, z, rx, ry, rz");
  for (const auto& t : v) {
    const std::string s = t.is_string() ? t.get<std::string>() : std::string("?");
    if (s == "x") f.translation[0] = true;
    else if (s == "y") f.translation[1] = true;
    else if (s == "z") f.translation[2] = true;
    else if (s == "rx") f.rotation[0] = true;
    else if (s == "ry") f.rotation[1] = true;
    else if (s == "rz") f.rotation[2] = true;
    else o.fail(key, "unknown motion '" + s + "' (use x, y, z, rx, ry, rz)");
  }
  return f;
}

EdgeCondition read_edge(const nlohmann::json& v, const std::string& path) {
  const std::string s = v.is_string() ? v.get<std::string>() : std::string("?");
  if (s == "free") return EdgeCondition::Free;
  if (s == "simply_supported") return EdgeCondition::SimplySupported;
  if (s == "clamped") return EdgeCondition::Clamped;
  throw ConfigError(path + ": expected \"free\", \"simply_supported\" or \"clamped\", found " + v.dump());
}

void require_source(const JsonObject& o) {
  if (o.string("source").empty()) o.fail("source", "must cite where the values come from");
}

IsotropicLayer read_layer(const JsonObject& o) {
  o.allow_only({"E_Pa", "nu", "thickness_m", "density_kg_m3", "cte_per_K"});
  IsotropicLayer l;
  l.E = o.positive("E_Pa");
  l.nu = o.number("nu");
  if (!(l.nu > -1.0 && l.nu < 0.5)) o.fail("nu", "must lie in (-1, 0.5)");
  l.thickness = o.positive("thickness_m");
  l.density = o.positive("density_kg_m3");
  l.cte = o.number("cte_per_K", 0.0);
  return l;
}

PlateMaterial read_plate_material(const JsonObject& o) {
  PlateMaterial m;
  const auto type = o.string("type");
  if (type == "isotropic") {
    o.allow_only({"type", "layer", "source"});
    m.kind = PlateMaterial::Kind::Isotropic;
    m.layer = read_layer(o.object("layer"));
  } else if (type == "sandwich") {
    o.allow_only({"type", "face", "core", "source"});
    m.kind = PlateMaterial::Kind::Sandwich;
    m.layer = read_layer(o.object("face"));
    const auto c = o.object("core");
    c.allow_only({"G_L_Pa", "G_W_Pa", "density_kg_m3", "thickness_m", "cte_per_K"});
    m.core.G_L = c.positive("G_L_Pa");
    m.core.G_W = c.positive("G_W_Pa");
    m.core.density = c.positive("density_kg_m3");
    m.core.thickness = c.positive("thickness_m");
    m.core.cte = c.number("cte_per_K", 0.0);
  } else {
    o.fail("type", "expected \"isotropic\" or \"sandwich\", found \"" + type + "\"");
  }
  require_source(o);
  m.source = o.string("source");
  return m;
}

BeamMaterial read_beam_material(const JsonObject& o) {
  o.allow_only({"section", "E_Pa", "G_Pa", "density_kg_m3", "cte_per_K", "width_m", "height_m", "wall_m", "source"});
  BeamMaterial m;
  const auto section = o.string("section");
  if (section == "box") m.section = BeamMaterial::Section::Box;
  else if (section == "rectangle") m.section = BeamMaterial::Section::Rectangle;
  else o.fail("section", "expected \"box\" or \"rectangle\", found \"" + section + "\"");
  m.E = o.positive("E_Pa");
  m.G = o.positive("G_Pa");
  m.density = o.positive("density_kg_m3");
  m.cte = o.number("cte_per_K", 0.0);
  m.width = o.positive("width_m");
  m.height = o.positive("height_m");
  if (m.section == BeamMaterial::Section::Box) {
    m.wall = o.positive("wall_m");
    if (2 * m.wall >= std::min(m.width, m.height)) o.fail("wall_m", "a box wall must be thinner than half the section");
  } else if (o.has("wall_m")) {
    o.fail("wall_m", "only a box section has a wall");
  }
  require_source(o);
  m.source = o.string("source");
  return m;
}

PiezoSpec read_piezo(const JsonObject& o) {
  o.allow_only({"layers", "d33_m_per_V", "stiffness_N_per_m", "voltage_min_V", "voltage_max_V", "bias_V", "length_m",
                "source"});
  PiezoSpec p;
  p.layers = o.integer("layers", 0, 1);
  if (!o.has("layers")) o.fail("layers", "missing (required)");
  p.d33 = o.positive("d33_m_per_V");
  p.stiffness = o.positive("stiffness_N_per_m");
  p.voltage_min = o.number("voltage_min_V");
  p.voltage_max = o.number("voltage_max_V");
  if (!(p.voltage_max > p.voltage_min)) o.fail("voltage_max_V", "must exceed voltage_min_V");
  // An actuator a load case does not mention is at its bias: the range must admit it.
  p.bias = o.number("bias_V", 0.0);
  if (p.bias < p.voltage_min || p.bias > p.voltage_max)
    o.fail("bias_V", "the bias must lie within voltage_min_V .. voltage_max_V");
  if (o.has("length_m")) p.length = o.positive("length_m");
  require_source(o);
  p.source = o.string("source");
  return p;
}

PlatePoint read_plate_point(const JsonObject& o) {
  PlatePoint p;
  p.plate = o.string("plate");
  p.at = o.vec2("at_m");
  return p;
}

// A mount (core/structure_spec.h MountSpec): springs along unit axes; `names` holds "truss node:NAME" entries.
MountSpec read_mount(const JsonObject& o, const StructureSpec& s, const std::set<std::string>& names) {
  o.allow_only({"name", "plate", "at_m", "truss_node", "springs", "source"});
  MountSpec m;
  m.name = o.string("name");
  m.point = read_plate_point(o);
  if (!s.find_plate(m.point.plate)) o.fail("plate", "no plate named '" + m.point.plate + "'");
  if (o.has("truss_node")) {
    m.truss_node = o.string("truss_node");
    if (!names.count("truss node:" + m.truss_node)) o.fail("truss_node", "no truss node named '" + m.truss_node + "'");
  }
  for (const auto& sp : o.array_of_objects("springs")) {
    sp.allow_only({"axis", "stiffness_N_per_m"});
    MountSpring k;
    const Eigen::Vector3d a = sp.vec3("axis");
    // stableNorm: a direction of 1e300 has a finite length (norm() squares it to infinity: a zero axis).
    const double length = a.stableNorm();
    if (!(length > 0)) sp.fail("axis", "must be a non-zero direction");
    k.axis = a / length;
    k.stiffness = sp.positive("stiffness_N_per_m");
    m.springs.push_back(k);
  }
  if (m.springs.empty()) o.fail("springs", "a mount needs at least one spring");
  require_source(o);
  m.source = o.string("source");
  return m;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

void check_plate(const PlateSpec& p, const JsonObject& o) {
  // Convex and counter-clockwise: every corner turns left.
  for (int i = 0; i < 4; ++i) {
    const auto& a = p.corners[i];
    const auto& b = p.corners[(i + 1) % 4];
    const auto& c = p.corners[(i + 2) % 4];
    if (cross2(b - a, c - b) <= 0) {
      o.fail("corners_m", "the outline must be a convex quadrilateral listed counter-clockwise (seen from +z); "
                          "corner " + std::to_string((i + 1) % 4) + " does not turn left");
    }
  }
  for (int i = 0; i < 4; ++i) {
    if (!p.arc_edges[i]) continue;
    const double r0 = p.corners[i].norm(), r1 = p.corners[(i + 1) % 4].norm();
    if (std::abs(r0 - r1) > 1e-6 * std::max(r0, r1)) {
      o.fail("arc_edges", "edge " + std::to_string(i) + " is an arc about the z axis, so its corners must be at the "
                          "same radius (found " + format_number(r0, 6) + " m and " + format_number(r1, 6) + " m)");
    }
  }
}

// The description's sections, read in order into one StructureSpec: each section may refer to the names of
// the sections before it (a member to its truss nodes, an actuator to its plate, truss node and stack).
class SpecReader {
 public:
  explicit SpecReader(const nlohmann::json& doc) : root(doc, "") {}

  StructureSpec read() {
    read_header();
    read_surface();
    read_named_objects("plate_materials", read_plate_material, s.plate_materials);
    read_named_objects("beam_materials", read_beam_material, s.beam_materials);
    read_named_objects("piezo_stacks", read_piezo, s.piezos);
    for (const auto& o : root.array_of_objects("plates")) s.plates.push_back(read_plate(o));
    for (const auto& o : root.array_of_objects("supports")) s.supports.push_back(read_support(o));
    if (root.has("truss")) read_truss(root.object("truss"));
    for (const auto& o : root.array_of_objects("beams")) s.beams.push_back(read_beam(o));
    for (const auto& o : root.array_of_objects("mounts")) {
      s.mounts.push_back(read_mount(o, s, names));
      unique(o, "mount", s.mounts.back().name);
    }
    for (const auto& o : root.array_of_objects("actuators")) s.actuators.push_back(read_actuator(o));
    for (const auto& o : root.array_of_objects("hinges")) s.hinges.push_back(read_hinge(o));
    for (const auto& o : root.array_of_objects("probes")) s.probes.push_back(read_probe(o));
    for (const auto& o : root.array_of_objects("load_cases")) s.load_cases.push_back(read_load_case(o));
    if (s.plates.empty() && s.beams.empty() && s.truss_members.empty()) {
      throw ConfigError("the description has no plates, beams or truss members: nothing to build");
    }
    if (root.has("deployment")) s.deployment = parse_deployment_spec(root.object("deployment"), s);
    return std::move(s);
  }

 private:
  const JsonObject root;
  StructureSpec s;
  std::set<std::string> names;  // "kind:name" of every named item read so far

  void read_header() {
    root.allow_only({"name", "description", "reference_temperature_K", "surface", "plate_materials", "beam_materials",
                     "piezo_stacks", "plates", "supports", "mounts", "truss", "beams", "actuators", "hinges", "probes",
                     "load_cases", "thermal", "deployment", "max_dof", "allow_shared_actuator_nodes", "$comment"});
    s.name = root.string("name");
    s.description = root.string("description", "");
    s.reference_temperature = root.number("reference_temperature_K", 293.15);
    if (!(s.reference_temperature > 0)) root.fail("reference_temperature_K", "must be positive (kelvin)");
    if (root.has("max_dof")) s.max_dof = json_integer(root.raw("max_dof"), "max_dof", 1, 1000000000);
    s.allow_shared_actuator_nodes = root.boolean("allow_shared_actuator_nodes", false);
    if (root.has("thermal")) s.thermal = parse_thermal_spec(root.object("thermal"));
  }

  void read_surface() {
    if (!root.has("surface")) return;
    const auto o = root.object("surface");
    const auto type = o.string("type");
    if (type == "paraboloid") {
      o.allow_only({"type", "focal_length_m"});
      s.surface.focal_length = o.positive("focal_length_m");
    } else if (type == "flat") {
      o.allow_only({"type"});
    } else {
      o.fail("type", "expected \"paraboloid\" or \"flat\", found \"" + type + "\"");
    }
  }

  template <class Reader, class Map>
  void read_named_objects(const char* key, Reader&& reader, Map& out) {
    if (!root.has(key)) return;
    const auto o = root.object(key);
    for (const auto& item : root.raw(key).items()) {
      out[item.key()] = reader(JsonObject(item.value(), o.key_path(item.key())));
    }
  }

  void unique(const JsonObject& o, const std::string& kind, const std::string& name) {
    if (name.empty()) o.fail("name", "must not be empty");
    if (!names.insert(kind + ":" + name).second) o.fail("name", "duplicate " + kind + " name '" + name + "'");
  }

  void check_plate_ref(const JsonObject& o, const std::string& plate) const {
    if (!s.find_plate(plate)) o.fail("plate", "no plate named '" + plate + "'");
  }

  // A plate point (plate + at_m) on a plate of this description.
  PlatePoint read_known_plate_point(const JsonObject& o) const {
    PlatePoint p = read_plate_point(o);
    check_plate_ref(o, p.plate);
    return p;
  }

  // The truss node named under "truss_node", which this description must define before.
  std::string read_truss_node_ref(const JsonObject& o) const {
    std::string node = o.string("truss_node");
    if (!names.count("truss node:" + node)) o.fail("truss_node", "no truss node named '" + node + "'");
    return node;
  }

  // Where a probe or point force acts: exactly one of a plate point (plate + at_m), a truss node or a beam's end.
  void read_target(const JsonObject& o, const std::string& key, const std::string& what,
                   std::optional<PlatePoint>& point, std::string& truss_node, std::string& beam) const {
    const int kinds = int(o.has("plate")) + int(o.has("truss_node")) + int(o.has("beam"));
    if (kinds != 1) o.fail(key, what + " names exactly one of plate (with at_m), truss_node or beam");
    if (o.has("plate")) {
      point = read_known_plate_point(o);
    } else if (o.has("truss_node")) {
      truss_node = read_truss_node_ref(o);
    } else {
      beam = o.string("beam");
      if (!names.count("beam:" + beam)) o.fail("beam", "no beam named '" + beam + "'");
    }
  }

  PlateSpec read_plate(const JsonObject& o) {
    o.allow_only({"name", "material", "corners_m", "arc_edges", "edges", "divisions"});
    PlateSpec p;
    p.name = o.string("name");
    unique(o, "plate", p.name);
    p.material = o.string("material");
    if (!s.plate_materials.count(p.material)) o.fail("material", "no plate material named '" + p.material + "'");
    const auto& c = o.raw("corners_m");
    if (!c.is_array() || c.size() != 4) o.fail("corners_m", "expected four [x, y] corners");
    for (int i = 0; i < 4; ++i) p.corners[i] = json_vec2(c[i], o.key_path("corners_m") + "[" + std::to_string(i) + "]");
    if (o.has("arc_edges")) {
      const auto& a = o.raw("arc_edges");
      if (!a.is_array() || a.size() != 4) o.fail("arc_edges", "expected four booleans (one per edge)");
      for (int i = 0; i < 4; ++i) {
        if (!a[i].is_boolean()) o.fail("arc_edges", "expected four booleans (one per edge)");
        p.arc_edges[i] = a[i].get<bool>();
      }
    }
    if (o.has("edges")) {
      const auto& e = o.raw("edges");
      if (!e.is_array() || e.size() != 4) o.fail("edges", "expected four edge conditions (one per edge)");
      for (int i = 0; i < 4; ++i) p.edges[i] = read_edge(e[i], o.key_path("edges") + "[" + std::to_string(i) + "]");
    }
    const auto& d = o.raw("divisions");
    if (!d.is_array() || d.size() != 2) {
      o.fail("divisions", "expected two integers in 1..400 (elements along edge 0 and edge 3)");
    }
    p.divisions_u = static_cast<int>(json_integer(d[0], o.key_path("divisions") + "[0]", 1, 400));
    p.divisions_v = static_cast<int>(json_integer(d[1], o.key_path("divisions") + "[1]", 1, 400));
    check_plate(p, o);
    return p;
  }

  SupportSpec read_support(const JsonObject& o) {
    o.allow_only({"name", "plate", "at_m", "radius_m", "fix"});
    SupportSpec sp;
    sp.name = o.string("name");
    unique(o, "support", sp.name);
    sp.point = read_known_plate_point(o);
    sp.radius = o.non_negative("radius_m", 0.0);
    sp.fix = read_fixity(o, "fix");
    if (!sp.fix.any()) o.fail("fix", "a support must hold at least one motion");
    return sp;
  }

  void read_truss(const JsonObject& t) {
    t.allow_only({"nodes", "members"});
    for (const auto& o : t.array_of_objects("nodes")) {
      o.allow_only({"name", "position_m", "fix"});
      TrussNodeSpec n;
      n.name = o.string("name");
      unique(o, "truss node", n.name);
      n.position = o.vec3("position_m");
      n.fix = read_fixity(o, "fix");
      s.truss_nodes.push_back(n);
    }
    for (const auto& o : t.array_of_objects("members")) {
      o.allow_only({"name", "from", "to", "material", "elements"});
      TrussMemberSpec m;
      m.name = o.string("name", "");
      m.from = o.string("from");
      m.to = o.string("to");
      if (m.name.empty()) m.name = m.from + "-" + m.to;
      unique(o, "truss member", m.name);
      m.material = o.string("material");
      m.elements = o.integer("elements", 1, 1);
      if (!s.beam_materials.count(m.material)) o.fail("material", "no beam material named '" + m.material + "'");
      if (!names.count("truss node:" + m.from)) o.fail("from", "no truss node named '" + m.from + "'");
      if (!names.count("truss node:" + m.to)) o.fail("to", "no truss node named '" + m.to + "'");
      if (m.from == m.to) o.fail("to", "a member needs two different nodes");
      s.truss_members.push_back(m);
    }
  }

  BeamSpec read_beam(const JsonObject& o) {
    o.allow_only({"name", "start_m", "end_m", "up", "material", "elements", "start_fix", "end_fix"});
    BeamSpec b;
    b.name = o.string("name");
    unique(o, "beam", b.name);
    b.start = o.vec3("start_m");
    b.end = o.vec3("end_m");
    if ((b.end - b.start).norm() <= 0) o.fail("end_m", "a beam needs a positive length");
    b.up = o.optional_vec3("up").value_or(Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d axis = (b.end - b.start).normalized();
    // The same 1e-3 (sine of the angle) below which the model replaces a truss member's default up vector.
    if (b.up.norm() == 0 || axis.cross(b.up.normalized()).norm() < 1e-3) {
      o.fail("up", "must not be parallel to the beam axis (angle at least 1 mrad)");
    }
    b.material = o.string("material");
    if (!s.beam_materials.count(b.material)) o.fail("material", "no beam material named '" + b.material + "'");
    b.elements = o.integer("elements", 1, 1);
    b.start_fix = read_fixity(o, "start_fix");
    b.end_fix = read_fixity(o, "end_fix");
    return b;
  }

  ActuatorSpec read_actuator(const JsonObject& o) {
    o.allow_only({"name", "plate", "at_m", "truss_node", "piezo"});
    ActuatorSpec a;
    a.name = o.string("name");
    unique(o, "actuator", a.name);
    a.point = read_known_plate_point(o);
    a.truss_node = read_truss_node_ref(o);
    a.piezo = o.string("piezo");
    if (!s.piezos.count(a.piezo)) o.fail("piezo", "no piezo stack named '" + a.piezo + "'");
    return a;
  }

  HingeSpec read_hinge(const JsonObject& o) {
    o.allow_only({"name", "fixed_plate", "moving_plate", "line_m", "deployed_angle_rad"});
    HingeSpec h;
    h.name = o.string("name");
    unique(o, "hinge", h.name);
    h.fixed_plate = o.string("fixed_plate");
    h.moving_plate = o.string("moving_plate");
    if (!s.find_plate(h.fixed_plate)) o.fail("fixed_plate", "no plate named '" + h.fixed_plate + "'");
    if (!s.find_plate(h.moving_plate)) o.fail("moving_plate", "no plate named '" + h.moving_plate + "'");
    const auto& l = o.raw("line_m");
    if (!l.is_array() || l.size() != 2) o.fail("line_m", "expected two [x, y] points");
    h.line[0] = json_vec2(l[0], o.key_path("line_m") + "[0]");
    h.line[1] = json_vec2(l[1], o.key_path("line_m") + "[1]");
    if ((h.line[1] - h.line[0]).norm() <= 0) o.fail("line_m", "the two points must differ");
    h.deployed_angle = o.number("deployed_angle_rad", M_PI);
    return h;
  }

  ProbeSpec read_probe(const JsonObject& o) {
    o.allow_only({"name", "plate", "at_m", "truss_node", "beam", "snap"});
    ProbeSpec p;
    p.name = o.string("name");
    unique(o, "probe", p.name);
    read_target(o, "name", "a probe", p.point, p.truss_node, p.beam);
    p.snap = o.boolean("snap", false);
    if (p.snap && !p.point) o.fail("snap", "only a plate point (plate with at_m) can snap to a node");
    return p;
  }

  LoadCase read_load_case(const JsonObject& o) {
    o.allow_only({"name", "actuator_voltages_V", "actuator_forces_N", "point_forces", "pressures", "temperatures",
                  "truss_soak_K"});
    LoadCase lc;
    lc.name = o.string("name");
    unique(o, "load case", lc.name);
    for (const char* key : {"actuator_voltages_V", "actuator_forces_N"}) {
      if (!o.has(key)) continue;
      const auto m = o.object(key);
      for (const auto& item : o.raw(key).items()) {
        if (!names.count("actuator:" + item.key())) m.fail(item.key(), "no actuator named '" + item.key() + "'");
        const double v = json_number(item.value(), m.key_path(item.key()));
        (std::string(key) == "actuator_voltages_V" ? lc.actuator_voltages : lc.actuator_forces)[item.key()] = v;
      }
    }
    for (const auto& f : o.array_of_objects("point_forces")) {
      f.allow_only({"plate", "at_m", "truss_node", "beam", "force_N", "moment_Nm", "snap"});
      PointForce pf;
      std::optional<PlatePoint> point;
      read_target(f, "plate", "a point force", point, pf.truss_node, pf.beam);
      pf.snap = f.boolean("snap", false);
      if (pf.snap && !point) f.fail("snap", "only a plate point (plate with at_m) can snap to a node");
      if (point) pf.point = *point;
      pf.force = f.optional_vec3("force_N").value_or(Eigen::Vector3d::Zero());
      pf.moment = f.optional_vec3("moment_Nm").value_or(Eigen::Vector3d::Zero());
      lc.point_forces.push_back(pf);
    }
    for (const auto& p : o.array_of_objects("pressures")) {
      p.allow_only({"plate", "pressure_Pa", "centre_m", "half_size_m"});
      PressureLoad pl;
      pl.plate = p.string("plate");
      check_plate_ref(p, pl.plate);
      pl.pressure = p.number("pressure_Pa");
      if (p.has("centre_m") != p.has("half_size_m")) p.fail("centre_m", "a patch needs both centre_m and half_size_m");
      if (p.has("centre_m")) {
        pl.centre = p.vec2("centre_m");
        pl.half_size = p.vec2("half_size_m");
        if (!(pl.half_size->x() > 0 && pl.half_size->y() > 0)) p.fail("half_size_m", "must be positive");
      }
      lc.pressures.push_back(pl);
    }
    for (const auto& t : o.array_of_objects("temperatures")) {
      t.allow_only({"plate", "soak_K", "gradient_K_per_m", "through_thickness_K"});
      PlateTemperature pt;
      pt.plate = t.string("plate");
      check_plate_ref(t, pt.plate);
      pt.soak = t.number("soak_K", 0.0);
      if (t.has("gradient_K_per_m")) pt.gradient = t.vec2("gradient_K_per_m");
      pt.through_thickness = t.number("through_thickness_K", 0.0);
      lc.temperatures.push_back(pt);
    }
    lc.truss_soak = o.number("truss_soak_K", 0.0);
    return lc;
  }
};

}  // namespace

StructureSpec parse_structure_spec(const std::string& json_text, const std::string& origin) {
  const nlohmann::json doc = parse_json_text(json_text, origin);
  try {
    return SpecReader(doc).read();
  } catch (const ConfigError& e) {
    throw ConfigError(origin + ": " + e.what());
  }
}

StructureSpec load_structure_spec(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) {
    throw ConfigError("configuration file '" + file.string() + "' does not exist: give the path of a JSON description");
  }
  if (std::filesystem::is_directory(status)) {
    throw ConfigError("configuration file '" + file.string() + "' is a directory: give the path of a JSON description in it");
  }
  // A bound on the file before it is read: the default antenna is 0.1 MB; a 100 MB description took 0.55 GB and
  // 5 s to read (nlohmann's document holds each value several times over), so 16 MB leaves room for any real
  // structure (plates are meshed from four corners, not listed node by node) and refuses a runaway file.
  constexpr std::uintmax_t kMaxDescriptionBytes = 16u << 20;
  const auto bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > kMaxDescriptionBytes) {
    throw ConfigError(fmt::format("configuration file '{}' is {:.3g} MB, above the 16 MB bound on a description (the "
                                  "default antenna is 0.1 MB); give the structure's description, not data",
                                  file.string(), double(bytes) / 1048576.0));
  }
  std::ifstream in(file);
  std::stringstream ss;
  if (in) ss << in.rdbuf();
  if (!in || in.bad()) {
    throw ConfigError("configuration file '" + file.string() + "' cannot be read (check its permissions)");
  }
  return parse_structure_spec(ss.str(), file.string());
}

StructureSpec default_antenna_spec() { return parse_structure_spec(default_antenna_json(), "embedded default antenna"); }

namespace {
long long max_dof_limit = 0;  // the --max-dof override; 0: none
}  // namespace

void set_max_dof_override(long long max_dof) { max_dof_limit = max_dof; }
long long max_dof_override() { return max_dof_limit; }

StructureSpec load_spec_or_default(const std::string& file) {
  set_description_origin(file.empty() ? "embedded default antenna" : file);
  auto spec = file.empty() ? default_antenna_spec() : load_structure_spec(file);
  if (max_dof_limit > 0) spec.max_dof = max_dof_limit;
  return spec;
}

}  // namespace rtb

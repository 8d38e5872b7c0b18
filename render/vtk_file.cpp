// VTK XML writers (see vtk_file.h).
#include "render/vtk_file.h"

#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"

namespace rtb::render {
namespace {

// Shortest text that reads back to the same double (%.17g round-trips IEEE 754 binary64).
void put(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string field_name(const NodalField& f) {
  const std::string name = f.name.empty() ? "field" : f.name;
  return f.unit.empty() ? name : name + " [" + f.unit + "]";
}

// One layer's share of a grid: its points, displacement (or none) and cells in local indices.
struct Piece {
  const Eigen::MatrixX3d* points;
  const Eigen::MatrixX3d* displacement;
  std::vector<std::vector<int>> cells;
};

// Concatenates pieces into one grid with the "displacement [m]" vector and the "part" cell index.
UnstructuredGrid concatenate(const std::vector<Piece>& pieces) {
  UnstructuredGrid g;
  Eigen::Index n = 0;
  std::size_t nc = 0;
  for (const auto& p : pieces) {
    n += p.points->rows();
    nc += p.cells.size();
  }
  g.points.resize(n, 3);
  Eigen::MatrixX3d disp = Eigen::MatrixX3d::Zero(n, 3);
  Eigen::VectorXi part(static_cast<Eigen::Index>(nc));
  Eigen::Index off = 0;
  for (std::size_t li = 0; li < pieces.size(); ++li) {
    const Piece& p = pieces[li];
    const Eigen::Index m = p.points->rows();
    g.points.middleRows(off, m) = *p.points;
    if (p.displacement->rows() == m) disp.middleRows(off, m) = *p.displacement;
    for (auto cell : p.cells) {
      for (int& k : cell) k += static_cast<int>(off);
      part(static_cast<Eigen::Index>(g.cells.size())) = static_cast<int>(li);
      g.cells.push_back(std::move(cell));
    }
    off += m;
  }
  g.vectors.emplace_back("displacement [m]", disp);
  g.cell_ints.emplace_back("part", part);
  return g;
}

}  // namespace

UnstructuredGrid surface_grid(const std::vector<SurfaceLayer>& surfaces) {
  Scene check;
  check.surfaces = surfaces;
  validate_scene(check);
  std::vector<Piece> pieces;
  for (const auto& s : surfaces) {
    Piece p{&s.mesh.nodes, &s.displacement, {}};
    for (Eigen::Index q = 0; q < s.mesh.quads.rows(); ++q) {
      const auto& row = s.mesh.quads.row(q);
      p.cells.push_back(row(2) == row(3) ? std::vector<int>{row(0), row(1), row(2)}
                                         : std::vector<int>{row(0), row(1), row(2), row(3)});
    }
    pieces.push_back(std::move(p));
  }
  UnstructuredGrid g = concatenate(pieces);
  // One scalar array per distinct field name; nodes of layers without that field get 0.
  Eigen::Index off = 0;
  for (const auto& s : surfaces) {
    const Eigen::Index m = s.mesh.nodes.rows();
    if (s.field.values.size() == m) {
      const std::string name = field_name(s.field);
      auto it = std::find_if(g.scalars.begin(), g.scalars.end(), [&](const auto& a) { return a.first == name; });
      if (it == g.scalars.end()) {
        g.scalars.emplace_back(name, Eigen::VectorXd::Zero(g.points.rows()));
        it = g.scalars.end() - 1;
      }
      it->second.segment(off, m) = s.field.values;
    }
    off += m;
  }
  return g;
}

UnstructuredGrid line_grid(const std::vector<LineLayer>& lines) {
  Scene check;
  check.lines = lines;
  validate_scene(check);
  std::vector<Piece> pieces;
  for (const auto& l : lines) {
    Piece p{&l.lines.points, &l.displacement, {}};
    for (Eigen::Index s = 0; s < l.lines.segments.rows(); ++s) {
      p.cells.push_back({l.lines.segments(s, 0), l.lines.segments(s, 1)});
    }
    pieces.push_back(std::move(p));
  }
  return concatenate(pieces);
}

std::string vtu_text(const UnstructuredGrid& g) {
  const Eigen::Index n = g.points.rows();
  const auto nc = static_cast<Eigen::Index>(g.cells.size());
  if (!g.points.allFinite()) throw ConfigError("VTU points contain a non-finite coordinate");
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    const auto& cell = g.cells[c];
    if (cell.size() < 2 || cell.size() > 4) {
      throw ConfigError("VTU cell " + std::to_string(c) + " has " + std::to_string(cell.size()) +
                        " nodes: only lines (2), triangles (3) and quads (4) are written");
    }
    for (int k : cell)
      if (k < 0 || k >= n) {
        throw ConfigError("VTU cell " + std::to_string(c) + " refers to point " + std::to_string(k) + " of " +
                          std::to_string(n));
      }
  }
  for (const auto& [name, v] : g.scalars)
    if (v.size() != n || !v.allFinite()) {
      throw ConfigError("VTU scalar '" + name + "' needs one finite value per point (" + std::to_string(n) + ")");
    }
  for (const auto& [name, v] : g.vectors)
    if (v.rows() != n || !v.allFinite()) {
      throw ConfigError("VTU vector '" + name + "' needs one finite 3-vector per point (" + std::to_string(n) + ")");
    }
  for (const auto& [name, v] : g.cell_ints)
    if (v.size() != nc) throw ConfigError("VTU cell array '" + name + "' needs one value per cell");

  std::string o;
  o += "<?xml version=\"1.0\"?>\n";
  o += "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  o += "  <UnstructuredGrid>\n";
  o += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfCells=\"" + std::to_string(nc) + "\">\n";
  o += "      <PointData";
  if (!g.scalars.empty()) o += " Scalars=\"" + xml_escape(g.scalars.front().first) + "\"";
  if (!g.vectors.empty()) o += " Vectors=\"" + xml_escape(g.vectors.front().first) + "\"";
  o += ">\n";
  for (const auto& [name, v] : g.scalars) {
    o += "        <DataArray type=\"Float64\" Name=\"" + xml_escape(name) + "\" format=\"ascii\">\n";
    for (Eigen::Index i = 0; i < n; ++i) {
      o += i % 6 == 0 ? "          " : " ";
      put(o, v(i));
      if (i % 6 == 5 || i == n - 1) o += "\n";
    }
    o += "        </DataArray>\n";
  }
  for (const auto& [name, v] : g.vectors) {
    o += "        <DataArray type=\"Float64\" Name=\"" + xml_escape(name) +
         "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (Eigen::Index i = 0; i < n; ++i) {
      o += "          ";
      put(o, v(i, 0)); o += " "; put(o, v(i, 1)); o += " "; put(o, v(i, 2)); o += "\n";
    }
    o += "        </DataArray>\n";
  }
  o += "      </PointData>\n";
  o += "      <CellData>\n";
  for (const auto& [name, v] : g.cell_ints) {
    o += "        <DataArray type=\"Int32\" Name=\"" + xml_escape(name) + "\" format=\"ascii\">\n          ";
    for (Eigen::Index i = 0; i < nc; ++i) o += std::to_string(v(i)) + (i + 1 < nc ? " " : "");
    o += "\n        </DataArray>\n";
  }
  o += "      </CellData>\n";
  o += "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < n; ++i) {
    o += "          ";
    put(o, g.points(i, 0)); o += " "; put(o, g.points(i, 1)); o += " "; put(o, g.points(i, 2)); o += "\n";
  }
  o += "        </DataArray>\n      </Points>\n";
  o += "      <Cells>\n        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& cell : g.cells) {
    o += "          ";
    for (std::size_t k = 0; k < cell.size(); ++k) o += std::to_string(cell[k]) + (k + 1 < cell.size() ? " " : "\n");
  }
  o += "        </DataArray>\n        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n          ";
  std::size_t offset = 0;
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    offset += g.cells[c].size();
    o += std::to_string(offset) + (c + 1 < g.cells.size() ? " " : "");
  }
  o += "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n          ";
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    const int type = g.cells[c].size() == 2 ? 3 : g.cells[c].size() == 3 ? 5 : 9;  // VTK_LINE, _TRIANGLE, _QUAD
    o += std::to_string(type) + (c + 1 < g.cells.size() ? " " : "");
  }
  o += "\n        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return o;
}

void write_vtu(const std::filesystem::path& path, const UnstructuredGrid& grid) {
  write_file_atomic(path, vtu_text(grid));
}

std::string pvd_text(const std::vector<PvdEntry>& entries) {
  std::string o = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                  "  <Collection>\n";
  for (const auto& e : entries) {
    if (!std::isfinite(e.time)) throw ConfigError("PVD entry '" + e.file + "' has a non-finite time");
    if (e.file.empty()) throw ConfigError("PVD entry at time " + format_number(e.time, 6) + " has no file name");
    o += "    <DataSet timestep=\"";
    put(o, e.time);
    o += "\" group=\"\" part=\"" + std::to_string(e.part) + "\" file=\"" + xml_escape(e.file) + "\"/>\n";
  }
  o += "  </Collection>\n</VTKFile>\n";
  return o;
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  write_file_atomic(path, pvd_text(entries));
}

}  // namespace rtb::render

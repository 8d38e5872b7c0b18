// Off-screen snapshot rendering with legacy OpenGL on OSMesa (see snapshot_renderer.h). Shading: the fixed-
// function Gouraud model (ambient + Lambert diffuse, no specular so colours stay readable; OpenGL 1.x
// lighting equation, Segal & Akeley, The OpenGL Graphics System 1.5, section 2.14.1), one directional head light; colours: viridis as a 1D texture with linear filtering, texture coordinate
// s = (0.5 + 255 t) / 256 so that t = 0 and t = 1 land on the centres of the first and last texels.
#include "render/snapshot_renderer.h"

#include <GL/osmesa.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/number_format.h"
#include "render/colour_bar.h"
#include "render/offscreen_context.h"
#include "render/png_file.h"
#include "render/text_renderer.h"

namespace rtb::render {
namespace {

// Per-node unit normals: the sum of the (area-weighted) normals of the quads around each node.
Eigen::MatrixX3d node_normals(const Eigen::MatrixX3d& p, const SurfaceMesh& mesh) {
  Eigen::MatrixX3d n = Eigen::MatrixX3d::Zero(p.rows(), 3);
  for (Eigen::Index q = 0; q < mesh.quads.rows(); ++q) {
    const int a = mesh.quads(q, 0), b = mesh.quads(q, 1), c = mesh.quads(q, 2), d = mesh.quads(q, 3);
    Eigen::Vector3d nq;
    if (c == d) {
      nq = (p.row(b) - p.row(a)).transpose().cross((p.row(c) - p.row(a)).transpose());
    } else {
      nq = (p.row(c) - p.row(a)).transpose().cross((p.row(d) - p.row(b)).transpose());  // 2 x area x normal
    }
    for (int k = 0; k < (c == d ? 3 : 4); ++k) n.row(mesh.quads(q, k)) += nq.transpose();
  }
  for (Eigen::Index i = 0; i < n.rows(); ++i) {
    const double len = n.row(i).norm();
    if (len > 0.0) n.row(i) /= len; else n.row(i) = Eigen::RowVector3d(0, 0, 1);
  }
  return n;
}

std::string format_value(double v) {
  std::string s = format_number(v, 3);
  if (s == "-0") s = "0";
  // A typographic minus sign reads better than a hyphen.
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

std::string format_scale(double s) {
  // A whole factor below 1e7 in full (seven significant digits print it without an exponent), else three digits.
  return format_number(s, s >= 1.0 && s < 1e7 && s == std::floor(s) ? 7 : 3);
}

// The largest font size up to `px` (down to 8) at which `line` fits in `width` pixels, so that a long
// title or footer shrinks instead of being cut at the image border.
int fitting_size(const TextRenderer& text, const std::string& line, int px, int width) {
  while (px > 8 && text.text_width(line, px) > width) --px;
  return px;
}

// The scene's geometry after deformation: per surface and per line set, and all points together (for the view fit).
struct DisplacedScene {
  std::vector<Eigen::MatrixX3d> surfaces, lines;
  Eigen::MatrixX3d all;
};

DisplacedScene displaced_scene(const Scene& scene, double deformation_scale) {
  DisplacedScene g;
  Eigen::Index total = 0;
  for (const auto& s : scene.surfaces) {
    g.surfaces.push_back(displaced_nodes(s, deformation_scale));
    total += g.surfaces.back().rows();
  }
  for (const auto& l : scene.lines) {
    g.lines.push_back(displaced_points(l, deformation_scale));
    total += g.lines.back().rows();
  }
  g.all.resize(total, 3);
  Eigen::Index row = 0;
  for (const auto& p : g.surfaces) { g.all.middleRows(row, p.rows()) = p; row += p.rows(); }
  for (const auto& p : g.lines) { g.all.middleRows(row, p.rows()) = p; row += p.rows(); }
  return g;
}

// Clears the bw x bh buffer, loads the orthographic projection of `view` and the head light of `o`.
void set_up_view_and_light(const View& view, const SnapshotOptions& o, int bw, int bh) {
  glViewport(0, 0, bw, bh);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(view.left, view.right, view.bottom, view.top, view.near_plane, view.far_plane);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  // Head light fixed in eye space (loaded while the model-view matrix is the identity).
  const Eigen::Vector3d l = o.light.direction.normalized();
  const auto dif = static_cast<GLfloat>(o.light.diffuse), amb = static_cast<GLfloat>(o.light.ambient);
  const GLfloat light_dir[4] = {static_cast<GLfloat>(l.x()), static_cast<GLfloat>(l.y()), static_cast<GLfloat>(l.z()),
                                0.0f};
  const GLfloat diffuse[4] = {dif, dif, dif, 1.0f};
  const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const GLfloat ambient[4] = {amb, amb, amb, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLoadMatrixd(view.model_view.data());
}

}  // namespace

struct SnapshotRenderer::Impl {
  OffscreenContext context;
  TextRenderer text;
  GLuint texture = 0;

  Impl() {
    std::vector<std::uint8_t> texels(256 * 3);
    const auto& tab = viridis_table();
    for (int i = 0; i < 256; ++i)
      for (int c = 0; c < 3; ++c)
        texels[3 * i + c] = static_cast<std::uint8_t>(std::lround(std::clamp(tab[i][c], 0.0f, 1.0f) * 255.0f));
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_1D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  }

  Image draw_3d(const Scene& scene, const SnapshotOptions& o, const ColourRange& range, int w, int h) {
    const int ss = o.supersample;
    context.bind(w * ss, h * ss);
    const DisplacedScene geometry = displaced_scene(scene, o.deformation_scale);
    set_up_view_and_light(make_view(o.camera, geometry.all, static_cast<double>(w) / h), o, w * ss, h * ss);
    draw_surfaces(scene, geometry.surfaces, o, range);
    if (o.edges) draw_mesh_edges(scene, geometry.surfaces, o, ss);
    draw_line_sets(scene, geometry.lines, ss);
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw ModelError("OpenGL error " + std::to_string(err) + " while drawing a snapshot");
    return downsample_box(context.read_image(), ss);
  }

  // Surfaces: the field through the colour-map texture (grey without one), lit or flat.
  void draw_surfaces(const Scene& scene, const std::vector<Eigen::MatrixX3d>& surf_pts, const SnapshotOptions& o,
                     const ColourRange& range) const {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
      const SurfaceLayer& s = scene.surfaces[i];
      const Eigen::MatrixX3d& p = surf_pts[i];
      const Eigen::MatrixX3d n = node_normals(p, s.mesh);
      const bool coloured = s.field.values.size() > 0;
      if (o.lighting) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_COLOR_MATERIAL);
      } else {
        glDisable(GL_LIGHTING);
      }
      if (coloured) {
        glEnable(GL_TEXTURE_1D);
        glBindTexture(GL_TEXTURE_1D, texture);
        glColor3f(1.0f, 1.0f, 1.0f);
      } else {
        glDisable(GL_TEXTURE_1D);
        glColor3f(0.75f, 0.75f, 0.75f);
      }
      auto vertex = [&](int k) {
        if (coloured) {
          const double t = std::clamp((s.field.values(k) - range.lo) / (range.hi - range.lo), 0.0, 1.0);
          glTexCoord1d((0.5 + 255.0 * t) / 256.0);
        }
        glNormal3d(n(k, 0), n(k, 1), n(k, 2));
        glVertex3d(p(k, 0), p(k, 1), p(k, 2));
      };
      glBegin(GL_TRIANGLES);
      for (Eigen::Index q = 0; q < s.mesh.quads.rows(); ++q) {
        const int a = s.mesh.quads(q, 0), b = s.mesh.quads(q, 1), c = s.mesh.quads(q, 2), d = s.mesh.quads(q, 3);
        vertex(a); vertex(b); vertex(c);
        if (c != d) { vertex(a); vertex(c); vertex(d); }
      }
      glEnd();
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_TEXTURE_1D);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
  }

  // Mesh edges of every surface, in the edge colour.
  static void draw_mesh_edges(const Scene& scene, const std::vector<Eigen::MatrixX3d>& surf_pts, const SnapshotOptions& o,
                              int ss) {
    glLineWidth(static_cast<GLfloat>(ss));
    glColor3ub(o.edge_colour.r, o.edge_colour.g, o.edge_colour.b);
    glBegin(GL_LINES);
    for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
      const auto& mesh = scene.surfaces[i].mesh;
      const Eigen::MatrixX3d& p = surf_pts[i];
      for (Eigen::Index q = 0; q < mesh.quads.rows(); ++q) {
        const int m = mesh.quads(q, 2) == mesh.quads(q, 3) ? 3 : 4;
        for (int k = 0; k < m; ++k) {
          const int a = mesh.quads(q, k), b = mesh.quads(q, (k + 1) % m);
          glVertex3d(p(a, 0), p(a, 1), p(a, 2));
          glVertex3d(p(b, 0), p(b, 1), p(b, 2));
        }
      }
    }
    glEnd();
  }

  // Line sets: truss members as lines, actuators as square markers.
  static void draw_line_sets(const Scene& scene, const std::vector<Eigen::MatrixX3d>& line_pts, int ss) {
    for (std::size_t i = 0; i < scene.lines.size(); ++i) {
      const LineLayer& l = scene.lines[i];
      const Eigen::MatrixX3d& p = line_pts[i];
      glColor3ub(l.colour.r, l.colour.g, l.colour.b);
      const auto size = static_cast<GLfloat>(l.width_px * ss);
      if (l.style == LineStyle::Lines) {
        glLineWidth(size);
        glBegin(GL_LINES);
        for (Eigen::Index s = 0; s < l.lines.segments.rows(); ++s)
          for (int k = 0; k < 2; ++k) {
            const int a = l.lines.segments(s, k);
            glVertex3d(p(a, 0), p(a, 1), p(a, 2));
          }
        glEnd();
      } else {
        glPointSize(size);
        glBegin(GL_POINTS);
        for (Eigen::Index a = 0; a < p.rows(); ++a) glVertex3d(p(a, 0), p(a, 1), p(a, 2));
        glEnd();
      }
    }
  }
};

SnapshotRenderer::SnapshotRenderer() : impl_(std::make_unique<Impl>()) {}
SnapshotRenderer::~SnapshotRenderer() = default;

Image SnapshotRenderer::render(const Scene& scene, const SnapshotOptions& o) {
  if (o.supersample < 1 || o.supersample > 4) {
    throw ConfigError("supersample " + std::to_string(o.supersample) + " is out of range: use 1 to 4");
  }
  if (o.width < 64 || o.height < 48) {
    throw ConfigError("snapshot size " + std::to_string(o.width) + " x " + std::to_string(o.height) +
                      " is too small: use at least 64 x 48 pixels");
  }
  if (!(o.light.ambient >= 0.0) || !(o.light.diffuse >= 0.0) || o.light.ambient + o.light.diffuse > 2.0 ||
      !(o.light.direction.norm() > 0.0)) {
    throw ConfigError("lighting needs ambient >= 0, diffuse >= 0 (sum <= 2) and a non-zero direction");
  }
  if (!std::isfinite(o.deformation_scale) || o.deformation_scale < 0.0) {
    throw ConfigError("deformation_scale must be a finite number >= 0");
  }
  validate_scene(scene);
  const ColourRange range = resolve_range(scene, o);
  const SurfaceLayer* first = nullptr;  // the first coloured surface gives the unit and label
  for (const auto& s : scene.surfaces)
    if (s.field.values.size() > 0) { first = &s; break; }
  SnapshotOptions layout_options = o;
  layout_options.colour_bar = o.colour_bar && first != nullptr;  // no room kept for a bar that is not drawn
  const SnapshotLayout L = snapshot_layout(layout_options);
  Image out(o.width, o.height);
  blit(impl_->draw_3d(scene, o, range, L.view_w, L.view_h), out, L.view_x, L.view_y);

  const Rgb8 black{0, 0, 0};
  const TextRenderer& text = impl_->text;
  if (!o.title.empty()) {
    const int px = fitting_size(text, o.title, L.title_px, o.width - L.label_px);
    text.draw(out, o.title, o.width / 2, L.title_px / 2, px, black, HAlign::Centre, VAlign::Top);
  }
  std::string footer;
  bool displaced = false;
  for (const auto& s : scene.surfaces) displaced = displaced || s.displacement.rows() > 0;
  for (const auto& l : scene.lines) displaced = displaced || l.displacement.rows() > 0;
  if (displaced) footer = "Deformation scale \u00d7" + format_scale(o.deformation_scale);
  if (first && o.colour_bar) {
    const DisplayUnit unit = display_unit_for(first->field.unit);
    const std::string label = o.field_label.empty() ? first->field.name : o.field_label;
    ColourBarStyle style;
    style.x = L.bar_x;
    style.y = L.bar_y;
    style.bar_width = L.bar_w;
    style.bar_height = L.bar_h;
    style.font_px = L.label_px;
    draw_colour_bar(out, text, range.lo, range.hi, unit, style);
    const std::string heading = unit.label.empty() ? label : label + " [" + unit.label + "]";
    text.draw(out, heading, o.width - L.label_px, L.bar_y - L.label_px,
              fitting_size(text, heading, L.label_px, o.width - L.label_px), black, HAlign::Right,
              VAlign::Bottom);
    const char* mode = o.range == RangeMode::Fixed ? "fixed" : o.range == RangeMode::Symmetric ? "symmetric" : "data";
    if (!footer.empty()) footer += "    ";
    footer += "Colour range " + format_value(range.lo * unit.factor) + " to " + format_value(range.hi * unit.factor) +
              " " + unit.label + " (" + mode + ")";
  }
  if (!o.annotation.empty()) footer += (footer.empty() ? "" : "    ") + o.annotation;
  if (!footer.empty()) {
    text.draw(out, footer, L.label_px / 2, o.height - L.label_px * 7 / 10,
              fitting_size(text, footer, L.label_px, o.width - L.label_px), black, HAlign::Left,
              VAlign::Bottom);
  }
  return out;
}

void SnapshotRenderer::render_to_png(const Scene& scene, const SnapshotOptions& o, const std::filesystem::path& path) {
  write_png(path, render(scene, o));
}

}  // namespace rtb::render

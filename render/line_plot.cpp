// PLplot line plots (see line_plot.h).
#include "render/line_plot.h"

#include "core/number_format.h"

#include <plstream.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/plot_page.h"
#include "render/png_file.h"

namespace rtb::render {

Image render_line_plot(const LinePlotSpec& spec) {
  if (spec.series.empty()) throw ConfigError("line plot '" + spec.title + "' has no series: give at least one");
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  std::vector<std::vector<PLFLT>> xs, ys;
  for (const auto& s : spec.series) {
    if (s.x.size() != s.y.size() || s.x.size() == 0) {
      throw ConfigError("series '" + s.name + "' of plot '" + spec.title + "' has " + std::to_string(s.x.size()) +
                        " x and " + std::to_string(s.y.size()) + " y values: give the same number, at least one");
    }
    xs.emplace_back();
    ys.emplace_back();
    for (Eigen::Index i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x(i)) || !std::isfinite(s.y(i))) {
        throw ConfigError("series '" + s.name + "' of plot '" + spec.title + "' has a non-finite point at index " +
                          std::to_string(i));
      }
      if (spec.log_y && !(s.y(i) > 0.0)) {
        throw ConfigError("series '" + s.name + "' of plot '" + spec.title + "' has y = " + format_number(s.y(i), 6) +
                          " at index " + std::to_string(i) + ": a logarithmic y axis needs y > 0");
      }
      const double y = spec.log_y ? std::log10(s.y(i)) : s.y(i);
      xs.back().push_back(s.x(i));
      ys.back().push_back(y);
      xmin = std::min(xmin, s.x(i));
      xmax = std::max(xmax, s.x(i));
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
  }
  if (!(xmax > xmin)) { xmin -= 0.5; xmax += 0.5; }
  if (!(ymax > ymin)) {
    const double d = spec.log_y ? 0.5 : std::max(0.5 * std::abs(ymax), 1e-12);
    ymin -= d;
    ymax += d;
  }
  const double pad = 0.05 * (ymax - ymin);
  ymin -= pad;
  ymax += pad;

  PlotPage page(spec.width, spec.height);
  plstream& p = page.pls();
  page.text_height(page.label_px());
  std::vector<std::string> names;
  std::vector<bool> markers;
  for (const auto& s : spec.series) {
    names.push_back(s.name);
    markers.push_back(s.markers || s.x.size() == 1);
  }
  page.set_plot_viewport(names);
  p.wind(xmin, xmax, ymin, ymax);
  const char* yopt = spec.log_y ? "bcnstlv" : "bcnstv";
  if (spec.grid) {
    p.col0(9);
    p.box("g", 0.0, 0, spec.log_y ? "gl" : "g", 0.0, 0);
  }
  p.col0(1);
  p.width(1.0);
  p.box("bcnst", 0.0, 0, yopt, 0.0, 0);
  p.mtex("b", 3.0, 0.5, 0.5, plplot_text(spec.x_label).c_str());
  p.mtex("l", 5.0, 0.5, 0.5, plplot_text(spec.y_label).c_str());
  page.draw_title(spec.title);
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    p.col0(PlotPage::series_colour(k));
    p.lsty(PlotPage::series_style(k));
    p.width(2.0);
    const auto n = static_cast<PLINT>(xs[k].size());
    if (n > 1) p.line(n, xs[k].data(), ys[k].data());
    if (spec.series[k].markers || n == 1) p.string(n, xs[k].data(), ys[k].data(), "\u2022");
  }
  p.width(1.0);
  p.lsty(1);
  p.col0(1);
  page.draw_legend(names, false, markers);
  return page.finish();
}

void write_line_plot(const std::filesystem::path& path, const LinePlotSpec& spec) {
  write_png(path, render_line_plot(spec));
}

}  // namespace rtb::render

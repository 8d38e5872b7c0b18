// Colour range and page layout of a snapshot (see snapshot_options.h).
#include "render/snapshot_options.h"

#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace rtb::render {

ColourRange resolve_range(const Scene& scene, const SnapshotOptions& o) {
  double lo = INFINITY, hi = -INFINITY;
  bool any = false;
  for (const auto& s : scene.surfaces) {
    if (s.field.values.size() == 0) continue;
    any = true;
    lo = std::min(lo, s.field.values.minCoeff());
    hi = std::max(hi, s.field.values.maxCoeff());
  }
  ColourRange r;
  switch (o.range) {
    case RangeMode::Fixed:
      if (!std::isfinite(o.range_min) || !std::isfinite(o.range_max) || !(o.range_max > o.range_min)) {
        throw ConfigError("fixed colour range [" + format_number(o.range_min, 6) + ", " +
                          format_number(o.range_max, 6) + "] is invalid: give finite range_min < range_max");
      }
      return {o.range_min, o.range_max};
    case RangeMode::Symmetric:
      if (!any) return r;
      hi = std::max(std::abs(lo), std::abs(hi));
      lo = -hi;
      break;
    case RangeMode::Automatic:
      if (!any) return r;
      break;
  }
  if (!(hi - lo > 1e-12 * std::max(std::abs(lo), std::abs(hi)))) {
    const double d = std::max(1e-6 * std::abs(hi), 1e-12);
    lo -= d;
    hi += d;
  }
  return {lo, hi};
}

SnapshotLayout snapshot_layout(const SnapshotOptions& o) {
  SnapshotLayout L;
  L.title_px = std::max(12, static_cast<int>(std::lround(o.height * 0.032)));
  L.label_px = std::max(10, static_cast<int>(std::lround(o.height * 0.021)));
  const int top = o.title.empty() ? L.label_px : 2 * L.title_px;
  const int bottom = static_cast<int>(std::lround(2.4 * L.label_px));
  const int right = o.colour_bar ? static_cast<int>(std::lround(8.5 * L.label_px)) : 0;
  L.view_x = 0;
  L.view_y = top;
  L.view_w = std::max(8, o.width - right);
  L.view_h = std::max(8, o.height - top - bottom);
  L.bar_w = std::max(10, static_cast<int>(std::lround(1.4 * L.label_px)));
  L.bar_x = o.width - right + static_cast<int>(std::lround(1.5 * L.label_px));
  L.bar_y = top + 2 * L.label_px;
  L.bar_h = std::max(20, o.height - bottom - L.bar_y - L.label_px);
  return L;
}

}  // namespace rtb::render

// Colour bar drawing (see colour_bar.h).
#include "render/colour_bar.h"

#include <algorithm>
#include <cmath>

#include "render/nice_ticks.h"

namespace rtb::render {

DisplayUnit display_unit_for(const std::string& unit) {
  if (unit == "m") return {1e6, "\u00b5m"};
  return {1.0, unit};
}

std::vector<double> draw_colour_bar(Image& image, const TextRenderer& text, double lo, double hi,
                                    const DisplayUnit& unit, const ColourBarStyle& s) {
  const Rgb8 black{0, 0, 0};
  // Gradient: the top row is hi, the bottom row lo; each row samples viridis at its centre.
  for (int r = 0; r < s.bar_height; ++r) {
    const double t = 1.0 - (r + 0.5) / s.bar_height;
    image.fill_rect(s.x, s.y + r, s.bar_width, 1, viridis(t));
  }
  // Frame.
  image.fill_rect(s.x - 1, s.y - 1, s.bar_width + 2, 1, black);
  image.fill_rect(s.x - 1, s.y + s.bar_height, s.bar_width + 2, 1, black);
  image.fill_rect(s.x - 1, s.y - 1, 1, s.bar_height + 2, black);
  image.fill_rect(s.x + s.bar_width, s.y - 1, 1, s.bar_height + 2, black);
  if (!s.heading.empty()) {
    text.draw(image, s.heading, s.x + s.bar_width / 2, s.y - s.font_px / 2, s.font_px, black, HAlign::Centre,
              VAlign::Bottom);
  }
  const double dlo = lo * unit.factor, dhi = hi * unit.factor;
  const int target = std::max(3, std::min(8, s.bar_height / (3 * s.font_px)));
  const Ticks ticks = nice_ticks(dlo, dhi, target);
  const int tick_len = std::max(4, s.bar_width / 4);
  for (double v : ticks.values) {
    const double t = (v - dlo) / (dhi - dlo);
    const int y = s.y + static_cast<int>(std::lround((1.0 - t) * (s.bar_height - 1)));
    image.fill_rect(s.x + s.bar_width - tick_len, y, tick_len, 1, black);
    image.fill_rect(s.x + s.bar_width + 1, y, tick_len / 2, 1, black);
    std::string label = tick_label(v, ticks.decimals);
    if (label[0] == '-') label = "\u2212" + label.substr(1);  // typographic minus sign
    text.draw(image, label, s.x + s.bar_width + tick_len / 2 + s.font_px / 3, y, s.font_px, black, HAlign::Left,
              VAlign::Middle);
  }
  return ticks.values;
}

}  // namespace rtb::render

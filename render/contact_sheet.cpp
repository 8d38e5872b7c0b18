// Contact sheet layout (see contact_sheet.h).
#include "render/contact_sheet.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rtb::render {

Image resize_area(const Image& src, int width, int height) {
  if (src.width <= 0 || src.height <= 0) throw ConfigError("cannot resize an empty image");
  Image out(width, height);
  const double sx = static_cast<double>(src.width) / width, sy = static_cast<double>(src.height) / height;
  for (int y = 0; y < height; ++y) {
    const double y0 = y * sy, y1 = (y + 1) * sy;
    for (int x = 0; x < width; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx;
      double acc[3] = {0, 0, 0}, area = 0;
      for (int v = static_cast<int>(y0); v < std::min(src.height, static_cast<int>(std::ceil(y1))); ++v) {
        const double wy = std::min(y1, v + 1.0) - std::max(y0, static_cast<double>(v));
        for (int u = static_cast<int>(x0); u < std::min(src.width, static_cast<int>(std::ceil(x1))); ++u) {
          const double w = wy * (std::min(x1, u + 1.0) - std::max(x0, static_cast<double>(u)));
          const Rgb8 c = src.at(u, v);
          acc[0] += w * c.r;
          acc[1] += w * c.g;
          acc[2] += w * c.b;
          area += w;
        }
      }
      auto q = [&](double a) { return static_cast<std::uint8_t>(std::clamp(std::lround(a / area), 0L, 255L)); };
      out.set(x, y, {q(acc[0]), q(acc[1]), q(acc[2])});
    }
  }
  return out;
}

Image contact_sheet(const std::vector<Image>& images, const std::vector<std::string>& captions,
                    const ContactSheetOptions& o, const TextRenderer& text) {
  if (images.empty()) throw ConfigError("contact sheet needs at least one image");
  if (captions.size() != images.size()) {
    throw ConfigError("contact sheet has " + std::to_string(images.size()) + " images but " +
                      std::to_string(captions.size()) + " captions: give one caption per image");
  }
  if (o.columns < 1 || o.tile_width < 16 || o.caption_px < 6) {
    throw ConfigError("contact sheet needs columns >= 1, tile_width >= 16 and caption_px >= 6");
  }
  for (std::size_t i = 0; i < images.size(); ++i)
    if (images[i].width <= 0 || images[i].height <= 0) {
      throw ConfigError("contact sheet image " + std::to_string(i) + " ('" + captions[i] + "') is empty");
    }
  const int cols = std::min<int>(o.columns, static_cast<int>(images.size()));
  const int rows = (static_cast<int>(images.size()) + cols - 1) / cols;
  const int tw = o.tile_width;
  const int th = std::max(1, static_cast<int>(std::lround(static_cast<double>(tw) * images[0].height / images[0].width)));
  const int pad = o.caption_px;
  const int cap_h = 2 * o.caption_px;
  const int title_h = o.title.empty() ? 0 : 3 * o.caption_px;
  Image sheet(pad + cols * (tw + pad), title_h + pad + rows * (th + cap_h + pad));
  const Rgb8 black{0, 0, 0}, frame{170, 170, 170};
  if (!o.title.empty()) {
    text.draw(sheet, o.title, sheet.width / 2, o.caption_px, static_cast<int>(o.caption_px * 1.4), black,
              HAlign::Centre, VAlign::Top);
  }
  for (std::size_t i = 0; i < images.size(); ++i) {
    const int c = static_cast<int>(i) % cols, r = static_cast<int>(i) / cols;
    const int x = pad + c * (tw + pad), y = title_h + pad + r * (th + cap_h + pad);
    sheet.fill_rect(x - 1, y - 1, tw + 2, th + 2, frame);
    blit(resize_area(images[i], tw, th), sheet, x, y);
    text.draw(sheet, captions[i], x + tw / 2, y + th + o.caption_px / 2, o.caption_px, black, HAlign::Centre,
              VAlign::Top);
  }
  return sheet;
}

}  // namespace rtb::render

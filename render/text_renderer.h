// Text drawn onto images with FreeType from the DejaVu Sans TrueType font (Debian package fonts-dejavu-core):
// anti-aliased 8-bit glyph coverage blended over the image, with kerning, for titles, captions and tick labels.
#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include "render/image.h"

namespace rtb::render {

// Where the text's reference point (x, y) sits relative to the text box.
enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Baseline, Bottom };

class TextRenderer {
 public:
  // Loads the font. Throws ConfigError naming the file and the Debian package when it is missing or unreadable.
  explicit TextRenderer(const std::filesystem::path& font_file = default_font_file());
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  static std::filesystem::path default_font_file();  // /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf

  // Width of `text` (UTF-8) in pixels at `pixel_size` (the font's em height in pixels).
  int text_width(const std::string& text, int pixel_size) const;
  // Ascender and descender (positive, pixels) at `pixel_size`.
  int ascender(int pixel_size) const;
  int descender(int pixel_size) const;

  // Draws `text` with its reference point at (x, y); returns the drawn width.
  int draw(Image& image, const std::string& text, int x, int y, int pixel_size, Rgb8 colour,
           HAlign h = HAlign::Left, VAlign v = VAlign::Baseline) const;

 private:
  struct Face;
  std::unique_ptr<Face> face_;
};

}  // namespace rtb::render

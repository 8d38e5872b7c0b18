// FreeType text rendering (see text_renderer.h).
#include "render/text_renderer.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdint>
#include <vector>

#include "core/error.h"

namespace rtb::render {
namespace {

// Decodes UTF-8 into code points; invalid bytes become U+FFFD.
std::vector<char32_t> utf8_decode(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + len > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += len;
  }
  return out;
}

// Walks the glyphs of `text` with kerning: place(glyph, pen) is called with the pen position (26.6 fixed
// point) and returns the glyph's advance. Returns the final pen position.
template <class Place>
long walk_glyphs(FT_Face f, const std::string& text, Place place) {
  long pen = 0;
  FT_UInt prev = 0;
  for (char32_t cp : utf8_decode(text)) {
    const FT_UInt glyph = FT_Get_Char_Index(f, cp);
    if (prev && glyph && FT_HAS_KERNING(f)) {
      FT_Vector k;
      FT_Get_Kerning(f, prev, glyph, FT_KERNING_DEFAULT, &k);
      pen += k.x;
    }
    prev = glyph;
    pen += place(glyph, pen);
  }
  return pen;
}

}  // namespace

struct TextRenderer::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  void size(int px) const {
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px > 0 ? px : 1)) != 0) {
      throw ConfigError("FreeType cannot set a font size of " + std::to_string(px) + " pixels");
    }
  }
};

std::filesystem::path TextRenderer::default_font_file() {
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

TextRenderer::TextRenderer(const std::filesystem::path& font_file) : face_(std::make_unique<Face>()) {
  if (!std::filesystem::is_regular_file(font_file)) {
    throw ConfigError("font file '" + font_file.string() +
                      "' not found: install the Debian package fonts-dejavu-core (scripts/setup.sh)");
  }
  if (FT_Init_FreeType(&face_->library) != 0) throw ConfigError("FreeType could not be initialised");
  if (FT_New_Face(face_->library, font_file.c_str(), 0, &face_->face) != 0) {
    throw ConfigError("font file '" + font_file.string() + "' is not a font FreeType can read");
  }
}

TextRenderer::~TextRenderer() = default;

int TextRenderer::ascender(int pixel_size) const {
  face_->size(pixel_size);
  return static_cast<int>((face_->face->size->metrics.ascender + 63) >> 6);
}

int TextRenderer::descender(int pixel_size) const {
  face_->size(pixel_size);
  return static_cast<int>((-face_->face->size->metrics.descender + 63) >> 6);
}

int TextRenderer::text_width(const std::string& text, int pixel_size) const {
  face_->size(pixel_size);
  FT_Face f = face_->face;
  const long pen = walk_glyphs(f, text, [f](FT_UInt glyph, long) -> long {
    return FT_Load_Glyph(f, glyph, FT_LOAD_DEFAULT) == 0 ? f->glyph->advance.x : 0;
  });
  return static_cast<int>((pen + 63) >> 6);
}

int TextRenderer::draw(Image& image, const std::string& text, int x, int y, int pixel_size, Rgb8 colour, HAlign h,
                       VAlign v) const {
  const int width = text_width(text, pixel_size);
  const int asc = ascender(pixel_size), desc = descender(pixel_size);
  face_->size(pixel_size);
  int x0 = h == HAlign::Left ? x : h == HAlign::Centre ? x - width / 2 : x - width;
  int baseline = v == VAlign::Baseline ? y : v == VAlign::Top ? y + asc : v == VAlign::Bottom ? y - desc
                                                                                          : y + (asc - desc) / 2;
  FT_Face f = face_->face;
  walk_glyphs(f, text, [&](FT_UInt glyph, long pen) -> long {
    if (FT_Load_Glyph(f, glyph, FT_LOAD_RENDER) != 0) return 0;
    const FT_GlyphSlot g = f->glyph;
    const FT_Bitmap& bm = g->bitmap;
    const int gx = x0 + static_cast<int>(pen >> 6) + g->bitmap_left;
    const int gy = baseline - g->bitmap_top;
    for (unsigned r = 0; r < bm.rows; ++r) {
      const unsigned char* row = bm.buffer + static_cast<long>(r) * bm.pitch;
      for (unsigned c = 0; c < bm.width; ++c) {
        image.blend(gx + static_cast<int>(c), gy + static_cast<int>(r), colour, row[c]);
      }
    }
    return g->advance.x;
  });
  return width;
}

}  // namespace rtb::render

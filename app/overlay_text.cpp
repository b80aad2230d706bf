#include "app/overlay_text.h"

#include <algorithm>
#include <cstring>

#include "app/stb_easy_font_include.h"

namespace lfm::app {

namespace {

constexpr float kLineUnits = 12;   // stb_easy_font's line advance
constexpr int kBytesPerQuad = 64;  // 4 vertices of x, y, z floats and 4 colour bytes

// stb_easy_font indexes its glyph table by character − 32, 95 glyphs.
std::string printable(const std::string& line) {
  std::string out = line;
  for (char& c : out)
    if (c < 32 || c > 126) c = '?';
  return out;
}

// Clips to the box; false when nothing is left.
bool clip(renderer::OverlayRect* r, float width, float height) {
  r->x0 = std::clamp(r->x0, 0.0f, width);
  r->x1 = std::clamp(r->x1, 0.0f, width);
  r->y0 = std::clamp(r->y0, 0.0f, height);
  r->y1 = std::clamp(r->y1, 0.0f, height);
  return r->x0 < r->x1 && r->y0 < r->y1;
}

renderer::OverlayRect rectWithColour(float x0, float y0, float x1, float y1, const float colour[4]) {
  renderer::OverlayRect r;
  r.x0 = x0, r.y0 = y0, r.x1 = x1, r.y1 = y1;
  std::copy(colour, colour + 4, r.colour);
  return r;
}

}  // namespace

std::vector<renderer::OverlayRect> layoutOverlayText(const std::vector<std::string>& lines, const OverlayStyle& style,
                                                     uint32_t box_width, uint32_t box_height) {
  const float width = float(box_width), height = float(box_height);
  std::vector<renderer::OverlayRect> text;
  float widest = 0;
  std::vector<char> vertices;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string line = printable(lines[i]);
    if (line.empty()) continue;
    widest = std::max(widest, float(stb_easy_font_width(line.data())));
    vertices.resize(line.size() * 40 * kBytesPerQuad);  // no glyph has 40 bars
    const int quads =
        stb_easy_font_print(0, kLineUnits * float(i), line.data(), nullptr, vertices.data(), int(vertices.size()));
    for (int q = 0; q < quads; ++q) {
      // The quad's corners 0 and 2 are opposite (stb_easy_font_draw_segs).
      float corner0[2], corner2[2];
      std::memcpy(corner0, vertices.data() + size_t(q) * kBytesPerQuad, sizeof(corner0));
      std::memcpy(corner2, vertices.data() + size_t(q) * kBytesPerQuad + 32, sizeof(corner2));
      const float x0 = style.x + style.padding + style.scale * std::min(corner0[0], corner2[0]);
      const float x1 = style.x + style.padding + style.scale * std::max(corner0[0], corner2[0]);
      const float y0 = style.y + style.padding + style.scale * std::min(corner0[1], corner2[1]);
      const float y1 = style.y + style.padding + style.scale * std::max(corner0[1], corner2[1]);
      renderer::OverlayRect r = rectWithColour(x0, y0, x1, y1, style.text);
      if (clip(&r, width, height)) text.push_back(r);
    }
  }
  if (text.empty()) return {};
  std::vector<renderer::OverlayRect> out;
  renderer::OverlayRect backdrop = rectWithColour(
      style.x, style.y, style.x + 2 * style.padding + style.scale * widest,
      style.y + 2 * style.padding + style.scale * kLineUnits * float(lines.size()) - style.scale * 2, style.backdrop);
  if (clip(&backdrop, width, height)) out.push_back(backdrop);
  out.insert(out.end(), text.begin(), text.end());
  return out;
}

}  // namespace lfm::app

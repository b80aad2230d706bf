#pragma once
// The viewer's text overlay as rectangles for the renderer (renderer::OverlayRect): lines of
// ASCII text drawn with stb_easy_font's bar font over a translucent backdrop.

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/present_target.h"

namespace lfm::app {

struct OverlayStyle {
  float x = 8, y = 8;  // pixels: top-left corner of the backdrop
  float scale = 1;     // pixels per font unit (a line is 12 units high)
  float padding = 4;   // pixels of backdrop around the text
  float text[4] = {1, 1, 1, 1};
  float backdrop[4] = {0, 0, 0, 0.55f};  // linear RGB, alpha
};

// Rectangles in pixels of a box_width × box_height image, the backdrop first: every rectangle
// lies inside the box (clipped; those left empty are dropped). Characters outside printable
// ASCII are drawn as '?'. No lines, or only empty ones: no rectangles.
std::vector<renderer::OverlayRect> layoutOverlayText(const std::vector<std::string>& lines, const OverlayStyle& style,
                                                     uint32_t box_width, uint32_t box_height);

}  // namespace lfm::app

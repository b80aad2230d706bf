#include "app/overlay_text.h"

#include <gtest/gtest.h>

namespace lfm::app {
namespace {

bool inside(const renderer::OverlayRect& r, float width, float height) {
  return r.x0 >= 0 && r.y0 >= 0 && r.x1 <= width && r.y1 <= height && r.x0 < r.x1 && r.y0 < r.y1;
}

TEST(OverlayText, LinesBecomeRectanglesInsideTheBox) {
  OverlayStyle style;
  const auto rects = layoutOverlayText({"FPS 59.9", "terms 3 of 3   multi-pass"}, style, 640, 480);
  ASSERT_GT(rects.size(), 20u);  // dozens of bars for ~30 glyphs
  for (const renderer::OverlayRect& r : rects) EXPECT_TRUE(inside(r, 640, 480));
  // The backdrop comes first, covers every glyph bar, and has the backdrop colour.
  const renderer::OverlayRect& backdrop = rects.front();
  EXPECT_FLOAT_EQ(backdrop.colour[3], style.backdrop[3]);
  EXPECT_FLOAT_EQ(backdrop.x0, style.x);
  EXPECT_FLOAT_EQ(backdrop.y0, style.y);
  for (size_t i = 1; i < rects.size(); ++i) {
    EXPECT_GE(rects[i].x0, backdrop.x0);
    EXPECT_LE(rects[i].x1, backdrop.x1);
    EXPECT_GE(rects[i].y0, backdrop.y0);
    EXPECT_LE(rects[i].y1, backdrop.y1);
    EXPECT_FLOAT_EQ(rects[i].colour[0], style.text[0]);
  }
}

TEST(OverlayText, SecondLineIsBelowTheFirstAndScaleScales) {
  OverlayStyle style;
  const auto one = layoutOverlayText({"A"}, style, 1000, 1000);
  const auto two = layoutOverlayText({"A", "A"}, style, 1000, 1000);
  ASSERT_GT(one.size(), 1u);
  ASSERT_EQ(two.size(), 2 * one.size() - 1);  // one backdrop, the glyph twice
  for (size_t i = 1; i < one.size(); ++i) EXPECT_FLOAT_EQ(two[i + one.size() - 1].y0, one[i].y0 + 12);
  style.scale = 2;
  const auto big = layoutOverlayText({"A"}, style, 1000, 1000);
  ASSERT_EQ(big.size(), one.size());
  EXPECT_FLOAT_EQ(big.back().x1 - big.back().x0, 2 * (one.back().x1 - one.back().x0));
}

TEST(OverlayText, EmptyTextGivesNoRectangles) {
  EXPECT_TRUE(layoutOverlayText({}, OverlayStyle{}, 640, 480).empty());
  EXPECT_TRUE(layoutOverlayText({"", ""}, OverlayStyle{}, 640, 480).empty());
  EXPECT_TRUE(layoutOverlayText({" "}, OverlayStyle{}, 640, 480).empty());  // a space draws no bars
}

TEST(OverlayText, ClipsToATinyBoxAndDropsWhatFallsOutside) {
  const auto rects = layoutOverlayText({"a long line of text that cannot fit"}, OverlayStyle{}, 40, 14);
  ASSERT_FALSE(rects.empty());
  for (const renderer::OverlayRect& r : rects) EXPECT_TRUE(inside(r, 40, 14));
  EXPECT_TRUE(layoutOverlayText({"text"}, OverlayStyle{}, 1, 1).empty() ||
              inside(layoutOverlayText({"text"}, OverlayStyle{}, 1, 1).front(), 1, 1));
  // A box the text starts beyond: nothing at all.
  OverlayStyle far;
  far.x = 500;
  EXPECT_TRUE(layoutOverlayText({"text"}, far, 100, 100).empty());
}

TEST(OverlayText, NonAsciiIsDrawnAsQuestionMark) {
  const auto odd = layoutOverlayText({"\xC3\xA9"}, OverlayStyle{}, 200, 100);  // é in UTF-8: two bytes
  const auto marks = layoutOverlayText({"??"}, OverlayStyle{}, 200, 100);
  ASSERT_EQ(odd.size(), marks.size());
  for (size_t i = 0; i < odd.size(); ++i) EXPECT_FLOAT_EQ(odd[i].x0, marks[i].x0);
}

}  // namespace
}  // namespace lfm::app

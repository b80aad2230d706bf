#include "renderer/culling_compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "renderer/vulkan_test_env.h"

namespace lfm::render_testing {

using renderer::FrameImages;
using renderer::FrameSettings;
using renderer::RenderMode;

namespace {

// Pixels where accumulation or output differ, and pixels the culled frame covers.
struct PixelDifference {
  size_t differing = 0, covered = 0;
};

PixelDifference pixelDifference(const FrameImages& a, const FrameImages& b) {
  PixelDifference d;
  for (size_t p = 0; p + 3 < a.output.size(); p += 4) {
    bool differs = false;
    for (size_t c = 0; c < 4; ++c)
      differs = differs || a.output[p + c] != b.output[p + c] || a.accumulation[p + c] != b.accumulation[p + c];
    d.differing += differs;
    d.covered += a.output[p + 3] > 0;
  }
  return d;
}

}  // namespace

void expectCullingChangesNoPixel(renderer::Renderer& renderer, const renderer::ViewCamera& camera,
                                 const std::function<void(FrameSettings&, bool)>& set_culling,
                                 const std::function<void(const FrameImages&, const FrameImages&)>& check,
                                 double max_differing_fraction) {
  const std::vector<RenderMode> modes = modesOf(renderer);
  for (RenderMode mode : modes) {
    SCOPED_TRACE(mode == RenderMode::Fused ? "fused" : "multipass");
    FrameSettings culled, unculled;
    culled.mode = unculled.mode = mode;
    set_culling(culled, true);
    set_culling(unculled, false);
    auto a = renderer.render(camera, culled);
    auto b = renderer.render(camera, unculled);
    ASSERT_TRUE(a.isOk() && b.isOk()) << a.status().toString() << b.status().toString();
    ASSERT_EQ(a.value().accumulation.size(), b.value().accumulation.size());
    ASSERT_EQ(a.value().output.size(), b.value().output.size());
    ASSERT_EQ(a.value().accumulation.size(), a.value().output.size());
    const PixelDifference d = pixelDifference(a.value(), b.value());
    EXPECT_LE(double(d.differing), max_differing_fraction * double(d.covered))
        << d.differing << " of " << d.covered << " covered pixels differ";
    check(a.value(), b.value());
  }
}

void expectCullingChangesNoPixel(renderer::Renderer& renderer, const renderer::ViewCamera& camera,
                                 const std::function<void(const FrameImages&, const FrameImages&)>& check) {
  expectCullingChangesNoPixel(
      renderer, camera, [](FrameSettings& settings, bool on) { settings.cull_segments = on; }, check);
}

}  // namespace lfm::render_testing

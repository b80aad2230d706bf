#include "renderer/culling_compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lfm::render_testing {

using renderer::FrameImages;
using renderer::FrameSettings;
using renderer::RenderMode;

void expectCullingChangesNoPixel(renderer::Renderer& renderer, const renderer::ViewCamera& camera,
                                 const std::function<void(FrameSettings&, bool)>& set_culling,
                                 const std::function<void(const FrameImages&, const FrameImages&)>& check) {
  std::vector<RenderMode> modes{RenderMode::MultiPass};
  if (renderer.device().capabilities.fused_mode) modes.push_back(RenderMode::Fused);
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
    size_t differing = 0;
    for (size_t i = 0; i < a.value().accumulation.size(); ++i)
      differing += a.value().accumulation[i] != b.value().accumulation[i];
    EXPECT_EQ(differing, 0u) << "accumulation values that differ";
    EXPECT_EQ(a.value().output, b.value().output);
    check(a.value(), b.value());
  }
}

void expectCullingChangesNoPixel(renderer::Renderer& renderer, const renderer::ViewCamera& camera,
                                 const std::function<void(const FrameImages&, const FrameImages&)>& check) {
  expectCullingChangesNoPixel(
      renderer, camera, [](FrameSettings& settings, bool on) { settings.cull_segments = on; }, check);
}

}  // namespace lfm::render_testing

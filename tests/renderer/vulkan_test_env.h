#pragma once
// GoogleTest support for the Vulkan suites: every renderer is created with the Khronos
// validation layer, and any warning or error it reports (including leaks reported while the
// renderer is destroyed) fails the test.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "renderer/renderer.h"

namespace lfm::render_testing {

class VulkanTest : public ::testing::Test {
 protected:
  // Creates renderer_ (validation on; synchronisation validation when asked). Fails the test
  // with the renderer's message when there is no device.
  void createRenderer(bool synchronization_validation = false);
  void TearDown() override;

  renderer::DebugMessages messages_;  // outlives renderer_: destruction-time messages land here
  std::unique_ptr<renderer::Renderer> renderer_;
};

// Messages joined one per line, for failure output.
std::string joinMessages(const std::vector<std::string>& messages);

// The render modes the renderer's device offers: multi-pass always, fused where it can.
std::vector<renderer::RenderMode> modesOf(const renderer::Renderer& renderer);

}  // namespace lfm::render_testing

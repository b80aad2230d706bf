#include "renderer/vulkan_test_env.h"

namespace lfm::render_testing {

void VulkanTest::createRenderer(bool synchronization_validation) {
  renderer::RendererOptions options;
  options.instance.validation = true;
  options.instance.synchronization_validation = synchronization_validation;
  options.instance.messages = &messages_;
  auto created = renderer::Renderer::create(options);
  ASSERT_TRUE(created.isOk()) << created.status().toString();
  renderer_ = std::move(created).value();
  ASSERT_TRUE(renderer_->validationEnabled());
}

void VulkanTest::TearDown() {
  renderer_.reset();
  const std::vector<std::string> messages = messages_.take();
  EXPECT_TRUE(messages.empty()) << "validation reported " << messages.size() << " message(s):\n"
                                << joinMessages(messages);
}

std::string joinMessages(const std::vector<std::string>& messages) {
  std::string out;
  for (const std::string& m : messages) out += m + "\n";
  return out;
}

std::vector<renderer::RenderMode> modesOf(const renderer::Renderer& renderer) {
  std::vector<renderer::RenderMode> modes{renderer::RenderMode::MultiPass};
  if (renderer.device().capabilities.fused_mode) modes.push_back(renderer::RenderMode::Fused);
  return modes;
}

}  // namespace lfm::render_testing

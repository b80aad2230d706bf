#include "renderer/shader_library.h"

#include <gtest/gtest.h>

namespace {

// The build compiled every shader in shaders/ with glslang and embedded the result.
TEST(ShaderLibrary, EveryShaderIsSpirv16) {
  for (lfm::renderer::ShaderId id : lfm::renderer::kAllShaders) {
    std::span<const uint32_t> words = lfm::renderer::shaderSpirv(id);
    ASSERT_GE(words.size(), 5u);       // SPIR-V header is five words
    EXPECT_EQ(words[0], 0x07230203u);  // magic number
    EXPECT_GE(words[1], 0x00010600u);  // Vulkan 1.3 targets SPIR-V 1.6
    EXPECT_EQ(words[4], 0u);           // reserved schema word
  }
}

}  // namespace

#include "renderer/shader_library.h"

#include <cstdint>

#include "shaders/placeholder_comp.h"

namespace lfm::renderer {

std::span<const uint32_t> placeholderComputeSpirv() { return placeholder_comp; }

}  // namespace lfm::renderer

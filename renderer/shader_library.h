#pragma once
// SPIR-V modules compiled from shaders/ at build time and embedded in the binary, so the
// renderer needs no shader files at run time.

#include <cstdint>
#include <span>

namespace lfm::renderer {

// Words of the placeholder compute shader (shaders/placeholder.comp).
std::span<const uint32_t> placeholderComputeSpirv();

}  // namespace lfm::renderer

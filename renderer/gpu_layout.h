#pragma once
// The C++ side of shaders/lfm_layout.h, with the std430 offsets the shaders assume checked at
// compile time (a field added on one side only fails the build here).

#include <cstddef>

#include "shaders/lfm_layout.h"

namespace lfm::gpu {

static_assert(sizeof(vec2) == 8 && alignof(vec2) == 8);
static_assert(sizeof(vec4) == 16 && alignof(vec4) == 16);
static_assert(sizeof(mat4) == 64 && alignof(mat4) == 16);

static_assert(sizeof(GpuVertex) == 48);
static_assert(offsetof(GpuVertex, tangent) == 16 && offsetof(GpuVertex, bitangent) == 32);

static_assert(sizeof(GpuTriangle) == 16 && offsetof(GpuTriangle, term_count) == 12);

static_assert(sizeof(GpuMapRef) == 48);
static_assert(offsetof(GpuMapRef, atlas) == 8 && offsetof(GpuMapRef, node_scale) == 12);
static_assert(offsetof(GpuMapRef, scale) == 16 && offsetof(GpuMapRef, bias) == 32);

static_assert(offsetof(GpuPush, eye) == 64 && offsetof(GpuPush, pass) == 80 && offsetof(GpuPush, term) == 84);
static_assert(offsetof(GpuPush, surface_atlas) == 88 && offsetof(GpuPush, view_atlas) == 92);
static_assert(offsetof(GpuPush, term_count) == 96 && offsetof(GpuPush, triangle_count) == 100);
static_assert(offsetof(GpuPush, vertex_count) == 104 && offsetof(GpuPush, exposure) == 108);
static_assert(offsetof(GpuPush, reflected_terms_low) == 112 && offsetof(GpuPush, reflected_terms_high) == 116);
static_assert(sizeof(GpuPush) == 128);  // rounded up to the mat4's 16-byte alignment, as std430 does
// Vulkan guarantees 128 bytes of push constants on every device.
static_assert(sizeof(GpuPush) <= 128);

}  // namespace lfm::gpu

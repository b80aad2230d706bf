#pragma once
// Building a glTF model's one binary buffer: the .glb writers' shared steps (the ground-truth
// mesh, mesh_gltf_write.cpp; the diffuse-layer export, offline/export/gltf_export.cpp).

#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lfmformat/status.h"

namespace lfm {

// Appends bytes to buffer 0 as a new bufferView (target 0: none, e.g. an image), starting on a
// 4-byte boundary as float and u32 accessors need; returns its index.
int appendBufferView(tinygltf::Model* model, const void* bytes, size_t size, int target);

// A new accessor of `count` elements of component_type × type at byte_offset in `view`; returns
// its index.
int appendAccessor(tinygltf::Model* model, int view, size_t byte_offset, size_t count, int component_type, int type);

// The model as .glb bytes (embedded buffer, no pretty-printing). Error: Internal when tinygltf
// fails or throws.
Result<std::vector<uint8_t>> glbBytes(const tinygltf::Model& model);

}  // namespace lfm

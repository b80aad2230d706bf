#include "offline/capture/gltf_buffers.h"

#include <sstream>
#include <string>

namespace lfm {

int appendBufferView(tinygltf::Model* model, const void* bytes, size_t size, int target) {
  std::vector<unsigned char>& data = model->buffers[0].data;
  data.resize((data.size() + 3) / 4 * 4, 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = size;
  view.target = target;
  const auto* begin = static_cast<const unsigned char*>(bytes);
  data.insert(data.end(), begin, begin + size);
  model->bufferViews.push_back(view);
  return int(model->bufferViews.size() - 1);
}

int appendAccessor(tinygltf::Model* model, int view, size_t byte_offset, size_t count, int component_type, int type) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = byte_offset;
  accessor.count = count;
  accessor.componentType = component_type;
  accessor.type = type;
  model->accessors.push_back(accessor);
  return int(model->accessors.size() - 1);
}

Result<std::vector<uint8_t>> glbBytes(const tinygltf::Model& model) {
  std::ostringstream glb;
  tinygltf::TinyGLTF writer;
  bool ok = false;
  try {
    ok = writer.WriteGltfSceneToStream(&model, glb, false, true);
  } catch (const std::exception& e) {
    return Status(StatusCode::Internal, std::string("glTF serialisation failed: ") + e.what());
  }
  if (!ok) return Status(StatusCode::Internal, "glTF serialisation failed");
  const std::string bytes = std::move(glb).str();
  return std::vector<uint8_t>(bytes.begin(), bytes.end());
}

}  // namespace lfm

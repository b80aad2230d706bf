// glTF writing half of mesh_gltf.h: one .glb with a single buffer, shared vertex accessors and
// one primitive per run of same-material triangles, written crash-safely.
#include <tiny_gltf.h>

#include <map>

#include "lfmformat/atomic_file.h"
#include "offline/capture/gltf_buffers.h"
#include "offline/capture/mesh_gltf.h"

namespace lfm {

namespace {

Status checkWritable(const std::string& path, const TriangleMesh& m) {
  const std::string prefix = path + ": cannot write mesh: ";
  const size_t v = m.positions.size() / 3, t = m.indices.size() / 3;
  if (t == 0 || m.indices.size() % 3 != 0 || m.positions.size() % 3 != 0)
    return invalidArgument(prefix + "needs whole triangles and positions, has " + std::to_string(m.indices.size()) +
                           " indices and " + std::to_string(m.positions.size()) + " position floats");
  if ((!m.normals.empty() && m.normals.size() != v * 3) || (!m.texcoords.empty() && m.texcoords.size() != v * 2) ||
      (!m.material_of_triangle.empty() && m.material_of_triangle.size() != t))
    return invalidArgument(prefix +
                           "normals, texcoords or material_of_triangle do not match the vertex/triangle count");
  for (uint32_t i : m.indices)
    if (i >= v)
      return invalidArgument(prefix + "index " + std::to_string(i) + " out of range (" + std::to_string(v) +
                             " vertices)");
  for (uint32_t id : m.material_of_triangle)
    if (id >= std::max<size_t>(m.materials.size(), 1))
      return invalidArgument(prefix + "material " + std::to_string(id) + " out of range");
  return Status::ok();
}

template <typename T>
int addBufferView(tinygltf::Model* model, const std::vector<T>& values, int target) {
  return appendBufferView(model, values.data(), values.size() * sizeof(T), target);
}

// POSITION, NORMAL and TEXCOORD_0 accessors shared by every primitive (glTF requires POSITION's bounds).
std::map<std::string, int> addVertexAttributes(tinygltf::Model* model, const TriangleMesh& m) {
  std::map<std::string, int> attributes;
  const int positions = addBufferView(model, m.positions, TINYGLTF_TARGET_ARRAY_BUFFER);
  const int position =
      appendAccessor(model, positions, 0, m.vertexCount(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3);
  tinygltf::Accessor& a = model->accessors[size_t(position)];
  a.minValues.assign(3, INFINITY);
  a.maxValues.assign(3, -INFINITY);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    a.minValues[i % 3] = std::min(a.minValues[i % 3], double(m.positions[i]));
    a.maxValues[i % 3] = std::max(a.maxValues[i % 3], double(m.positions[i]));
  }
  attributes["POSITION"] = position;
  if (!m.normals.empty())
    attributes["NORMAL"] = appendAccessor(model, addBufferView(model, m.normals, TINYGLTF_TARGET_ARRAY_BUFFER), 0,
                                       m.vertexCount(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3);
  if (!m.texcoords.empty())
    attributes["TEXCOORD_0"] = appendAccessor(model, addBufferView(model, m.texcoords, TINYGLTF_TARGET_ARRAY_BUFFER), 0,
                                           m.vertexCount(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2);
  return attributes;
}

// One primitive per run of consecutive triangles with one material, so that reading the file
// back gives the triangles in their original order.
void addPrimitives(tinygltf::Model* model, const TriangleMesh& m, const std::map<std::string, int>& attributes) {
  const int indices = addBufferView(model, m.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  auto material_of = [&](size_t t) { return m.material_of_triangle.empty() ? 0u : m.material_of_triangle[t]; };
  tinygltf::Mesh mesh;
  for (size_t first = 0, end = 0; first < m.triangleCount(); first = end) {
    for (end = first + 1; end < m.triangleCount() && material_of(end) == material_of(first);) ++end;
    tinygltf::Primitive primitive;
    primitive.attributes = attributes;
    primitive.indices = appendAccessor(model, indices, first * 3 * sizeof(uint32_t), (end - first) * 3,
                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR);
    primitive.material = m.materials.empty() ? -1 : int(material_of(first));
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(std::move(primitive));
  }
  model->meshes.push_back(std::move(mesh));
}

tinygltf::Model buildModel(const TriangleMesh& m) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "lightfieldmapping";
  model.buffers.emplace_back();
  for (const MeshMaterial& material : m.materials) {
    tinygltf::Material out;
    out.name = material.name;
    out.pbrMetallicRoughness.baseColorFactor.assign(material.base_color, material.base_color + 4);
    out.pbrMetallicRoughness.metallicFactor = material.metallic;
    out.pbrMetallicRoughness.roughnessFactor = material.roughness;
    model.materials.push_back(std::move(out));
  }
  addPrimitives(&model, m, addVertexAttributes(&model, m));
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  model.scenes.emplace_back().nodes = {0};
  model.defaultScene = 0;
  return model;
}

}  // namespace

Status writeGlb(const std::string& path, const TriangleMesh& mesh) {
  LFM_RETURN_IF_ERROR(checkWritable(path, mesh));
  const tinygltf::Model model = buildModel(mesh);
  Result<std::vector<uint8_t>> bytes = glbBytes(model);
  if (!bytes.isOk()) return {bytes.status().code(), path + ": " + bytes.status().message()};
  return writeFileAtomically(path, bytes.value());
}

}  // namespace lfm

// Over 500 lines: glTF's node tree, accessors and Draco extension are one reader sharing its internal types.
#include "offline/capture/mesh_gltf.h"

#include <tiny_gltf.h>

#include <draco/compression/decode.h>
#include <nlohmann/json.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <string_view>
#include <tuple>

#include "offline/capture/json_limits.h"
#include "offline/capture/mesh_file.h"

namespace lfm {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian; add byte swapping");

constexpr int kMaxNodeDepth = 256;  // deeper than any real scene; stops cycles in hostile files
constexpr const char* kDracoExtension = "KHR_draco_mesh_compression";

using Mat4 = std::array<double, 16>;  // column-major, as glTF stores it
constexpr Mat4 kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return m;
}

// glTF: matrix when given, else translation × rotation × scale.
Mat4 localMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Mat4 m;
    std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
    return m;
  }
  const double* t = node.translation.size() == 3 ? node.translation.data() : nullptr;
  const double* s = node.scale.size() == 3 ? node.scale.data() : nullptr;
  double x = 0, y = 0, z = 0, w = 1;
  if (node.rotation.size() == 4) {
    const double len = std::sqrt(node.rotation[0] * node.rotation[0] + node.rotation[1] * node.rotation[1] +
                                 node.rotation[2] * node.rotation[2] + node.rotation[3] * node.rotation[3]);
    if (len > 0)
      std::tie(x, y, z, w) = std::make_tuple(node.rotation[0] / len, node.rotation[1] / len, node.rotation[2] / len,
                                             node.rotation[3] / len);
  }
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  Mat4 m = kIdentity;
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) m[c * 4 + row] = r[row][c] * (s ? s[c] : 1.0);
  for (int row = 0; row < 3; ++row) m[12 + row] = t ? t[row] : 0.0;
  return m;
}

// Positions by the full matrix, normals by the inverse transpose of its 3×3 part, whose columns
// are the cross products of the 3×3's columns over its determinant.
struct VertexTransform {
  Mat4 m = kIdentity;
  std::array<double, 9> normal{};  // column-major 3×3
  double determinant = 1;
  bool identity = true;

  explicit VertexTransform(const Mat4& world) : m(world), identity(world == kIdentity) {
    const double* a0 = &m[0];
    const double* a1 = &m[4];
    const double* a2 = &m[8];
    auto cross = [](const double* u, const double* v, double* out) {
      out[0] = u[1] * v[2] - u[2] * v[1];
      out[1] = u[2] * v[0] - u[0] * v[2];
      out[2] = u[0] * v[1] - u[1] * v[0];
    };
    cross(a1, a2, &normal[0]);
    cross(a2, a0, &normal[3]);
    cross(a0, a1, &normal[6]);
    determinant = a0[0] * normal[0] + a0[1] * normal[1] + a0[2] * normal[2];
    for (double& v : normal) v = determinant != 0 ? v / determinant : 0.0;
  }

  void position(float* p) const {
    if (identity) return;
    const double x = p[0], y = p[1], z = p[2];
    for (int r = 0; r < 3; ++r) p[r] = float(m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r]);
  }
  void direction(float* n) const {
    if (identity) return;
    double out[3];
    for (int r = 0; r < 3; ++r) out[r] = normal[r] * n[0] + normal[3 + r] * n[1] + normal[6 + r] * n[2];
    const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
    for (int r = 0; r < 3; ++r) n[r] = len > 0 ? float(out[r] / len) : 0.0f;
  }
};

// One primitive's vertices and triangles before they join the mesh; normals/texcoords may be empty.
struct PrimitiveData {
  std::vector<float> positions, normals, texcoords;
  std::vector<uint32_t> indices;
};

struct GltfReader {
  const std::string& path;
  const tinygltf::Model& model;
  TriangleMesh mesh;
  std::vector<int32_t> triangle_material;  // glTF material id per triangle, -1 for none
  bool any_normals = false, any_texcoords = false;
  // Primitives of one node that share vertex accessors share the vertices too (writeGlb relies on it).
  std::map<std::tuple<int, int, int, int>, uint32_t> first_vertex_of;
  int instance = 0;
  size_t node_visits = 0;

  Status error(int mesh_id, size_t primitive, const std::string& what) const {
    return invalidData(path + ": mesh " + std::to_string(mesh_id) + " primitive " + std::to_string(primitive) + ": " +
                       what);
  }
};

}  // namespace

namespace {

// A bounds-checked view of one accessor's elements inside its buffer.
struct AccessorView {
  const uint8_t* data = nullptr;
  size_t stride = 0, count = 0;
  int component_type = 0, components = 0;
  bool normalized = false;
};

Status viewAccessor(const GltfReader& r, int mesh_id, size_t prim, int id, const std::string& what,
                    AccessorView* view) {
  const std::string name = what + " accessor " + std::to_string(id);
  if (id < 0 || size_t(id) >= r.model.accessors.size()) return r.error(mesh_id, prim, name + " does not exist");
  const tinygltf::Accessor& a = r.model.accessors[size_t(id)];
  if (a.sparse.isSparse) return {StatusCode::Unsupported, r.path + ": " + name + " is sparse (not supported)"};
  if (a.bufferView < 0 || size_t(a.bufferView) >= r.model.bufferViews.size())
    return r.error(mesh_id, prim, name + " has no valid bufferView");
  const tinygltf::BufferView& bv = r.model.bufferViews[size_t(a.bufferView)];
  if (bv.buffer < 0 || size_t(bv.buffer) >= r.model.buffers.size())
    return r.error(mesh_id, prim, name + ": bufferView " + std::to_string(a.bufferView) + " has no valid buffer");
  const std::vector<unsigned char>& buffer = r.model.buffers[size_t(bv.buffer)].data;
  const int component_size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
  const int components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  if (component_size <= 0 || components <= 0) return r.error(mesh_id, prim, name + " has an unknown type");
  const size_t element = size_t(component_size) * size_t(components);
  const size_t stride = bv.byteStride ? bv.byteStride : element;
  // Compare sizes by subtraction so that hostile offsets cannot overflow the sums.
  const bool view_fits = bv.byteOffset <= buffer.size() && bv.byteLength <= buffer.size() - bv.byteOffset;
  const bool elements_fit = a.count == 0 || (a.byteOffset <= bv.byteLength && element <= bv.byteLength - a.byteOffset &&
                                             (a.count - 1) <= (bv.byteLength - a.byteOffset - element) / stride);
  if (!view_fits || !elements_fit)
    return r.error(mesh_id, prim,
                   name + ": " + std::to_string(a.count) + " elements of " + std::to_string(element) +
                       " bytes do not fit bufferView " + std::to_string(a.bufferView) + " (" +
                       std::to_string(bv.byteLength) + " bytes) in buffer " + std::to_string(bv.buffer) + " (" +
                       std::to_string(buffer.size()) + " bytes)");
  *view = {buffer.data() + bv.byteOffset + a.byteOffset, stride, a.count, a.componentType, components, a.normalized};
  return Status::ok();
}

// glTF's normalised-integer rule: unsigned by the type's maximum, signed clamped at -1.
double componentValue(const uint8_t* p, int type, bool normalized) {
  auto load = [p]<typename T>(T) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return double(v);
  };
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load(float());
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? load(uint8_t()) / 255.0 : load(uint8_t());
    case TINYGLTF_COMPONENT_TYPE_BYTE: return normalized ? std::max(load(int8_t()) / 127.0, -1.0) : load(int8_t());
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return normalized ? load(uint16_t()) / 65535.0 : load(uint16_t());
    case TINYGLTF_COMPONENT_TYPE_SHORT: return normalized ? std::max(load(int16_t()) / 32767.0, -1.0) : load(int16_t());
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load(uint32_t());
    default: return 0;
  }
}

Status readFloats(const GltfReader& r, int mesh_id, size_t prim, int id, const std::string& what, int components,
                  std::vector<float>* out) {
  AccessorView view;
  LFM_RETURN_IF_ERROR(viewAccessor(r, mesh_id, prim, id, what, &view));
  if (view.components != components)
    return r.error(mesh_id, prim,
                   what + " accessor " + std::to_string(id) + " has " + std::to_string(view.components) +
                       " components, expected " + std::to_string(components));
  const int component_size = tinygltf::GetComponentSizeInBytes(uint32_t(view.component_type));
  out->resize(view.count * size_t(components));
  for (size_t i = 0; i < view.count; ++i)
    for (int c = 0; c < components; ++c)
      (*out)[i * size_t(components) + size_t(c)] = float(componentValue(
          view.data + i * view.stride + size_t(c * component_size), view.component_type, view.normalized));
  return Status::ok();
}

Status readIndices(const GltfReader& r, int mesh_id, size_t prim, int id, std::vector<uint32_t>* out) {
  AccessorView view;
  LFM_RETURN_IF_ERROR(viewAccessor(r, mesh_id, prim, id, "indices", &view));
  const int type = view.component_type;
  if (view.components != 1 ||
      (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
    return r.error(mesh_id, prim, "indices accessor " + std::to_string(id) + " is not scalar unsigned byte/short/int");
  out->resize(view.count);
  for (size_t i = 0; i < view.count; ++i)
    (*out)[i] = uint32_t(componentValue(view.data + i * view.stride, type, false));
  return Status::ok();
}

int attributeAccessor(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

}  // namespace

namespace {

Status readDracoAttribute(const GltfReader& r, int mesh_id, size_t prim, const draco::Mesh& dm,
                          const tinygltf::Value& attributes, const char* name, int components,
                          std::vector<float>* out) {
  if (!attributes.Has(name)) return Status::ok();
  const tinygltf::Value& id = attributes.Get(name);
  const draco::PointAttribute* a = id.IsNumber() ? dm.GetAttributeByUniqueId(uint32_t(id.GetNumberAsInt())) : nullptr;
  if (!a || a->num_components() != components)
    return r.error(
        mesh_id, prim,
        std::string("Draco stream has no ") + std::to_string(components) + "-component attribute for " + name);
  out->resize(size_t(dm.num_points()) * size_t(components));
  for (uint32_t p = 0; p < dm.num_points(); ++p) {
    const draco::AttributeValueIndex value = a->mapped_index(draco::PointIndex(p));
    if (value.value() >= a->size() ||
        !a->ConvertValue<float>(value, int8_t(components), &(*out)[p * size_t(components)]))
      return r.error(mesh_id, prim, std::string("Draco ") + name + " of point " + std::to_string(p) + " is unreadable");
  }
  return Status::ok();
}

// KHR_draco_mesh_compression: the primitive's data is a Draco stream in the extension's bufferView;
// its "attributes" map glTF semantics to Draco attribute ids.
Status readDracoPrimitive(const GltfReader& r, int mesh_id, size_t prim, const tinygltf::Value& ext,
                          PrimitiveData* out) {
  const tinygltf::Value& view_id = ext.Get("bufferView");
  const tinygltf::Value& attributes = ext.Get("attributes");
  const int id = view_id.IsNumber() ? view_id.GetNumberAsInt() : -1;
  if (id < 0 || size_t(id) >= r.model.bufferViews.size() || !attributes.IsObject())
    return r.error(mesh_id, prim, std::string(kDracoExtension) + " needs a valid bufferView and attributes");
  const tinygltf::BufferView& bv = r.model.bufferViews[size_t(id)];
  if (bv.buffer < 0 || size_t(bv.buffer) >= r.model.buffers.size() ||
      bv.byteOffset > r.model.buffers[size_t(bv.buffer)].data.size() ||
      bv.byteLength > r.model.buffers[size_t(bv.buffer)].data.size() - bv.byteOffset)
    return r.error(mesh_id, prim, "Draco bufferView " + std::to_string(id) + " lies outside its buffer");
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(r.model.buffers[size_t(bv.buffer)].data.data() + bv.byteOffset),
              bv.byteLength);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) return r.error(mesh_id, prim, std::string("Draco: ") + decoded.status().error_msg());
  const draco::Mesh& dm = *decoded.value();
  if (!attributes.Has("POSITION")) return r.error(mesh_id, prim, "Draco attributes have no POSITION");
  LFM_RETURN_IF_ERROR(readDracoAttribute(r, mesh_id, prim, dm, attributes, "POSITION", 3, &out->positions));
  LFM_RETURN_IF_ERROR(readDracoAttribute(r, mesh_id, prim, dm, attributes, "NORMAL", 3, &out->normals));
  LFM_RETURN_IF_ERROR(readDracoAttribute(r, mesh_id, prim, dm, attributes, "TEXCOORD_0", 2, &out->texcoords));
  out->indices.resize(size_t(dm.num_faces()) * 3);
  for (uint32_t f = 0; f < dm.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) out->indices[f * 3 + size_t(c)] = dm.face(draco::FaceIndex(f))[c].value();
  return Status::ok();
}

Status readPlainIndices(const GltfReader& r, int mesh_id, size_t prim, const tinygltf::Primitive& p,
                        size_t vertex_count, std::vector<uint32_t>* indices) {
  if (p.indices >= 0) return readIndices(r, mesh_id, prim, p.indices, indices);
  indices->resize(vertex_count);  // non-indexed: corners are consecutive vertices
  for (size_t i = 0; i < vertex_count; ++i) (*indices)[i] = uint32_t(i);
  return Status::ok();
}

Status readPlainAttributes(const GltfReader& r, int mesh_id, size_t prim, const tinygltf::Primitive& p,
                           PrimitiveData* out) {
  const int position = attributeAccessor(p, "POSITION");
  if (position < 0) return r.error(mesh_id, prim, "no POSITION attribute");
  LFM_RETURN_IF_ERROR(readFloats(r, mesh_id, prim, position, "POSITION", 3, &out->positions));
  if (const int normal = attributeAccessor(p, "NORMAL"); normal >= 0)
    LFM_RETURN_IF_ERROR(readFloats(r, mesh_id, prim, normal, "NORMAL", 3, &out->normals));
  if (const int texcoord = attributeAccessor(p, "TEXCOORD_0"); texcoord >= 0)
    LFM_RETURN_IF_ERROR(readFloats(r, mesh_id, prim, texcoord, "TEXCOORD_0", 2, &out->texcoords));
  return Status::ok();
}

Status checkPrimitive(const GltfReader& r, int mesh_id, size_t prim, const PrimitiveData& data, size_t vertex_count) {
  if ((!data.normals.empty() && data.normals.size() != vertex_count * 3) ||
      (!data.texcoords.empty() && data.texcoords.size() != vertex_count * 2))
    return r.error(mesh_id, prim, "NORMAL or TEXCOORD_0 count differs from POSITION's " + std::to_string(vertex_count));
  if (data.indices.size() % 3 != 0)
    return r.error(mesh_id, prim, std::to_string(data.indices.size()) + " indices, not a multiple of 3");
  for (size_t i = 0; i < data.indices.size(); ++i)
    if (data.indices[i] >= vertex_count)
      return r.error(mesh_id, prim,
                     "index " + std::to_string(data.indices[i]) + " at " + std::to_string(i) + " out of range (" +
                         std::to_string(vertex_count) + " vertices)");
  return Status::ok();
}

// Appends the primitive's vertices in world space; attributes another primitive already lacked
// or had are padded with zeros so every vertex has the same set.
uint32_t appendVertices(GltfReader* r, PrimitiveData& data, const VertexTransform& transform) {
  TriangleMesh& m = r->mesh;
  const uint32_t first = m.vertexCount();
  const size_t count = data.positions.size() / 3;
  for (size_t v = 0; v < count; ++v) transform.position(&data.positions[v * 3]);
  m.positions.insert(m.positions.end(), data.positions.begin(), data.positions.end());
  if (!data.normals.empty()) {
    for (size_t v = 0; v < count; ++v) transform.direction(&data.normals[v * 3]);
    r->any_normals = true;
    m.normals.resize(size_t(first) * 3, 0.0f);
    m.normals.insert(m.normals.end(), data.normals.begin(), data.normals.end());
  }
  if (!data.texcoords.empty()) {
    r->any_texcoords = true;
    m.texcoords.resize(size_t(first) * 2, 0.0f);
    m.texcoords.insert(m.texcoords.end(), data.texcoords.begin(), data.texcoords.end());
  }
  if (r->any_normals) m.normals.resize(m.positions.size(), 0.0f);
  if (r->any_texcoords) m.texcoords.resize(m.positions.size() / 3 * 2, 0.0f);
  return first;
}

}  // namespace

namespace {

Status appendPrimitive(GltfReader* r, int mesh_id, size_t prim, const VertexTransform& transform) {
  const tinygltf::Primitive& p = r->model.meshes[size_t(mesh_id)].primitives[prim];
  if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != -1) return Status::ok();  // points, lines, strips
  if (p.material >= int(r->model.materials.size()))
    return r->error(mesh_id, prim, "material " + std::to_string(p.material) + " does not exist");
  const auto draco = p.extensions.find(kDracoExtension);
  const std::tuple<int, int, int, int> key{r->instance, attributeAccessor(p, "POSITION"),
                                           attributeAccessor(p, "NORMAL"), attributeAccessor(p, "TEXCOORD_0")};
  PrimitiveData data;
  uint32_t first = 0;
  size_t vertex_count = 0;
  if (draco != p.extensions.end()) {
    LFM_RETURN_IF_ERROR(readDracoPrimitive(*r, mesh_id, prim, draco->second, &data));
    vertex_count = data.positions.size() / 3;
    LFM_RETURN_IF_ERROR(checkPrimitive(*r, mesh_id, prim, data, vertex_count));
    first = appendVertices(r, data, transform);
  } else if (auto cached = r->first_vertex_of.find(key); cached != r->first_vertex_of.end()) {
    first = cached->second;
    vertex_count = r->model.accessors[size_t(std::get<1>(key))].count;
    LFM_RETURN_IF_ERROR(readPlainIndices(*r, mesh_id, prim, p, vertex_count, &data.indices));
    LFM_RETURN_IF_ERROR(checkPrimitive(*r, mesh_id, prim, data, vertex_count));
  } else {
    LFM_RETURN_IF_ERROR(readPlainAttributes(*r, mesh_id, prim, p, &data));
    vertex_count = data.positions.size() / 3;
    LFM_RETURN_IF_ERROR(readPlainIndices(*r, mesh_id, prim, p, vertex_count, &data.indices));
    LFM_RETURN_IF_ERROR(checkPrimitive(*r, mesh_id, prim, data, vertex_count));
    first = appendVertices(r, data, transform);
    r->first_vertex_of.emplace(key, first);
  }
  // A mirroring transform turns counter-clockwise into clockwise; glTF asks to flip it back.
  for (size_t t = 0; t < data.indices.size(); t += 3) {
    if (transform.determinant < 0) std::swap(data.indices[t + 1], data.indices[t + 2]);
    for (size_t c = 0; c < 3; ++c) r->mesh.indices.push_back(first + data.indices[t + c]);
  }
  r->triangle_material.insert(r->triangle_material.end(), data.indices.size() / 3, p.material);
  return Status::ok();
}

Status visitNode(GltfReader* r, int node_id, const Mat4& parent, int depth) {
  if (node_id < 0 || size_t(node_id) >= r->model.nodes.size())
    return invalidData(r->path + ": node " + std::to_string(node_id) + " does not exist");
  // A tree visits each node once per scene; more means shared children or a cycle, which could
  // otherwise take exponential time.
  if (depth > kMaxNodeDepth || ++r->node_visits > r->model.nodes.size() * std::max<size_t>(r->model.scenes.size(), 1))
    return invalidData(r->path + ": node " + std::to_string(node_id) +
                       " is reached more than once or nested deeper than " + std::to_string(kMaxNodeDepth) +
                       " levels; the node hierarchy must be a tree");
  const tinygltf::Node& node = r->model.nodes[size_t(node_id)];
  const Mat4 world = multiply(parent, localMatrix(node));
  if (node.mesh >= 0) {
    if (size_t(node.mesh) >= r->model.meshes.size())
      return invalidData(r->path + ": node " + std::to_string(node_id) + " mesh " + std::to_string(node.mesh) +
                         " does not exist");
    const VertexTransform transform(world);
    ++r->instance;
    for (size_t prim = 0; prim < r->model.meshes[size_t(node.mesh)].primitives.size(); ++prim)
      LFM_RETURN_IF_ERROR(appendPrimitive(r, node.mesh, prim, transform));
  }
  for (int child : node.children) LFM_RETURN_IF_ERROR(visitNode(r, child, world, depth + 1));
  return Status::ok();
}

// The default scene's roots; every scene's when none is the default; every parentless node when
// the file has no scenes at all.
std::vector<int> rootNodes(const tinygltf::Model& model) {
  if (model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size())
    return model.scenes[size_t(model.defaultScene)].nodes;
  std::vector<int> roots;
  for (const tinygltf::Scene& scene : model.scenes) roots.insert(roots.end(), scene.nodes.begin(), scene.nodes.end());
  if (!model.scenes.empty()) return roots;
  std::vector<bool> is_child(model.nodes.size(), false);
  for (const tinygltf::Node& node : model.nodes)
    for (int child : node.children)
      if (child >= 0 && size_t(child) < is_child.size()) is_child[size_t(child)] = true;
  for (size_t n = 0; n < model.nodes.size(); ++n)
    if (!is_child[n]) roots.push_back(int(n));
  return roots;
}

MeshMaterial toMeshMaterial(const tinygltf::Material& m) {
  MeshMaterial out;
  out.name = m.name;
  const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
  for (size_t c = 0; c < 4; ++c)
    out.base_color[c] = pbr.baseColorFactor.size() == 4 ? float(pbr.baseColorFactor[c]) : 1.0f;
  out.metallic = float(pbr.metallicFactor);
  out.roughness = float(pbr.roughnessFactor);
  return out;
}

// Materials in file order; triangles without one get an extra default material. Ids all 0 are
// stored as an empty material_of_triangle, the mesh's own spelling of "all material 0".
void assignMaterials(GltfReader* r) {
  if (r->model.materials.empty()) return;
  for (const tinygltf::Material& m : r->model.materials) r->mesh.materials.push_back(toMeshMaterial(m));
  const uint32_t fallback = uint32_t(r->mesh.materials.size());
  bool all_zero = true, needs_fallback = false;
  for (int32_t id : r->triangle_material) {
    needs_fallback |= id < 0;
    all_zero &= id == 0;
  }
  if (needs_fallback) r->mesh.materials.push_back(MeshMaterial{.name = "default"});
  if (all_zero) return;
  r->mesh.material_of_triangle.reserve(r->triangle_material.size());
  for (int32_t id : r->triangle_material) r->mesh.material_of_triangle.push_back(id < 0 ? fallback : uint32_t(id));
}

// tinygltf 2.7 built without Draco rejects a compressed primitive's indices accessor, which has no
// bufferView; the triangles come from the Draco stream anyway, so the reference is dropped first.
bool dropDracoIndexReferences(std::string_view json_text, std::string* rewritten) {
  if (json_text.find(kDracoExtension) == std::string_view::npos) return false;
  nlohmann::json doc = nlohmann::json::parse(json_text, nullptr, false);
  if (doc.is_discarded() || !doc.contains("meshes") || !doc["meshes"].is_array()) return false;
  bool changed = false;
  for (nlohmann::json& mesh : doc["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (nlohmann::json& primitive : mesh["primitives"])
      if (primitive.is_object() && primitive.contains("extensions") && primitive["extensions"].is_object() &&
          primitive["extensions"].contains(kDracoExtension))
        changed |= primitive.erase("indices") > 0;
  }
  if (changed) *rewritten = doc.dump();
  return changed;
}

// The JSON chunk of a .glb container; nullopt when the header is too broken to tell (tinygltf
// reports the broken container).
std::optional<std::string_view> glbJsonChunk(std::string_view bytes) {
  if (bytes.size() < 20) return std::nullopt;
  uint32_t json_length = 0;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  if (json_length > bytes.size() - 20) return std::nullopt;
  return bytes.substr(20, json_length);
}

// Applies dropDracoIndexReferences to a .gltf text or to the JSON chunk of a .glb container.
void prepareForTinygltf(std::string* bytes, bool binary) {
  std::string json_text;
  if (!binary) {
    if (dropDracoIndexReferences(*bytes, &json_text)) *bytes = std::move(json_text);
    return;
  }
  const std::optional<std::string_view> chunk = glbJsonChunk(*bytes);
  if (!chunk || !dropDracoIndexReferences(*chunk, &json_text)) return;
  const size_t json_length = chunk->size();
  json_text.resize((json_text.size() + 3) / 4 * 4, ' ');  // chunks stay 4-byte aligned
  std::string glb = bytes->substr(0, 12);
  const uint32_t new_length = uint32_t(json_text.size());
  glb.append(reinterpret_cast<const char*>(&new_length), 4);
  glb.append(*bytes, 16, 4);
  glb += json_text;
  glb.append(*bytes, 20 + json_length, std::string::npos);
  const uint32_t total = uint32_t(glb.size());
  std::memcpy(glb.data() + 8, &total, 4);
  *bytes = std::move(glb);
}

Status loadModel(const std::string& path, tinygltf::Model* model) {
  LFM_ASSIGN_OR_RETURN(std::string bytes, readWholeFile(path));
  if (bytes.size() > UINT32_MAX) return {StatusCode::Unsupported, path + ": glTF files over 4 GiB are not supported"};
  // The container is told by its magic, not its extension, so a misnamed .gltf still loads.
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  // tinygltf converts extras and extensions to its own values recursively, and the Draco rewrite
  // prints the JSON again: text nested deeper than json_limits.h allows would overflow the stack.
  const std::string_view json_text = binary ? glbJsonChunk(bytes).value_or("") : std::string_view(bytes);
  if (jsonNestingDepth(json_text) > kMaxJsonDepth)
    return invalidData(path + ": glTF: nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  prepareForTinygltf(&bytes, binary);
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  bool ok = false;
  try {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    ok = binary ? loader.LoadBinaryFromMemory(model, &error, &warning, data, unsigned(bytes.size()), folderOf(path))
                : loader.LoadASCIIFromString(model, &error, &warning, bytes.data(), unsigned(bytes.size()),
                                             folderOf(path));
  } catch (const std::exception& e) {  // tinygltf's JSON library may throw on malformed input
    error = e.what();
  }
  if (!ok) return invalidData(path + ": glTF: " + (error.empty() ? "could not be parsed" : error));
  return Status::ok();
}

}  // namespace

Result<TriangleMesh> readGltf(const std::string& path) {
  tinygltf::Model model;
  LFM_RETURN_IF_ERROR(loadModel(path, &model));
  GltfReader reader{path, model, {}, {}, false, false, {}, 0, 0};
  for (int root : rootNodes(model)) LFM_RETURN_IF_ERROR(visitNode(&reader, root, kIdentity, 0));
  if (reader.mesh.indices.empty())
    return invalidData(path + ": no TRIANGLES primitive with triangles in the scene (" +
                       std::to_string(model.meshes.size()) + " meshes)");
  assignMaterials(&reader);
  return std::move(reader.mesh);
}

}  // namespace lfm

#include "offline/export/gltf_export.h"

#include <tiny_gltf.h>

#include <cmath>
#include <string>

#include "lfmformat/validate.h"
#include "offline/capture/gltf_buffers.h"
#include "offline/capture/up_axis.h"
#include "offline/export/diffuse_texture.h"

namespace lfm {
namespace {

constexpr const char* kUnlit = "KHR_materials_unlit";
constexpr int kLinear = 9729;        // glTF sampler filter LINEAR
constexpr int kClampToEdge = 33071;  // glTF sampler wrap CLAMP_TO_EDGE
constexpr uint32_t kNoAtlas = TileRef::kNone;

int addAccessor(tinygltf::Model* model, int view, size_t count, int component_type, int type) {
  return appendAccessor(model, view, 0, count, component_type, type);
}

// One primitive's vertices, one per triangle corner.
struct CornerVertices {
  std::vector<float> positions, normals, texcoords;
  std::vector<uint32_t> indices;
};

CornerVertices cornerVertices(const LfmFile& file, const std::vector<uint32_t>& triangles, const Atlas* atlas) {
  CornerVertices out;
  for (uint32_t t : triangles) {
    std::array<std::array<float, 2>, 3> texels{};
    if (atlas) texels = diffuseCornerTexels(*atlas, file.diffuse[t].tile);
    for (uint32_t c = 0; c < 3; ++c) {
      const uint32_t v = file.geometry.indices[size_t(t) * 3 + c];
      out.indices.push_back(uint32_t(out.indices.size()));
      out.positions.insert(out.positions.end(), &file.geometry.positions[size_t(v) * 3],
                           &file.geometry.positions[size_t(v) * 3] + 3);
      if (!file.frames.empty()) {
        const Vec3& n = file.frames[v].normal;
        out.normals.insert(out.normals.end(), {n.x, n.y, n.z});
      }
      if (atlas)
        out.texcoords.insert(out.texcoords.end(),
                             {texels[c][0] / float(atlas->width), texels[c][1] / float(atlas->height)});
    }
  }
  return out;
}

int addVec(tinygltf::Model* model, const std::vector<float>& values, int type, int components) {
  const int view = appendBufferView(model, values.data(), values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  return addAccessor(model, view, values.size() / size_t(components), TINYGLTF_COMPONENT_TYPE_FLOAT, type);
}

tinygltf::Primitive addPrimitive(tinygltf::Model* model, const CornerVertices& v, int material) {
  tinygltf::Primitive primitive;
  const int position = addVec(model, v.positions, TINYGLTF_TYPE_VEC3, 3);
  tinygltf::Accessor& a = model->accessors[size_t(position)];  // glTF requires POSITION's bounds
  a.minValues.assign(3, INFINITY);
  a.maxValues.assign(3, -INFINITY);
  for (size_t i = 0; i < v.positions.size(); ++i) {
    a.minValues[i % 3] = std::min(a.minValues[i % 3], double(v.positions[i]));
    a.maxValues[i % 3] = std::max(a.maxValues[i % 3], double(v.positions[i]));
  }
  primitive.attributes["POSITION"] = position;
  if (!v.normals.empty()) primitive.attributes["NORMAL"] = addVec(model, v.normals, TINYGLTF_TYPE_VEC3, 3);
  if (!v.texcoords.empty()) primitive.attributes["TEXCOORD_0"] = addVec(model, v.texcoords, TINYGLTF_TYPE_VEC2, 2);
  const int indices =
      appendBufferView(model, v.indices.data(), v.indices.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  primitive.indices =
      addAccessor(model, indices, v.indices.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR);
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  return primitive;
}

// An unlit material; viewers without the extension fall back to a rough dielectric, as the
// extension's specification suggests.
int addUnlitMaterial(tinygltf::Model* model, const std::string& name, int texture) {
  tinygltf::Material material;
  material.name = name;
  if (texture >= 0)
    material.pbrMetallicRoughness.baseColorTexture.index = texture;
  else
    material.pbrMetallicRoughness.baseColorFactor = {0, 0, 0, 1};
  material.pbrMetallicRoughness.metallicFactor = 0;
  material.pbrMetallicRoughness.roughnessFactor = 0.9;
  material.extensions[kUnlit] = tinygltf::Value(tinygltf::Value::Object());
  model->materials.push_back(std::move(material));
  return int(model->materials.size() - 1);
}

// The PNG of atlas `id` as image, texture and material; returns the material.
Result<int> addAtlasMaterial(tinygltf::Model* model, const Atlas& atlas, uint32_t id) {
  const std::string name = "diffuse atlas " + std::to_string(id);
  LFM_ASSIGN_OR_RETURN(std::vector<uint8_t> png, encodePngBytes(name, bakeDiffuseTexture(atlas)));
  tinygltf::Image image;
  image.name = name;
  image.mimeType = "image/png";
  image.bufferView = appendBufferView(model, png.data(), png.size(), 0);
  model->images.push_back(std::move(image));
  tinygltf::Texture texture;
  texture.sampler = 0;
  texture.source = int(model->images.size() - 1);
  model->textures.push_back(texture);
  return addUnlitMaterial(model, name, int(model->textures.size() - 1));
}

// Triangles per diffuse atlas (index = atlas id), and those without a diffuse map.
struct TrianglesByAtlas {
  std::vector<std::vector<uint32_t>> by_atlas;
  std::vector<uint32_t> without_map;
};

TrianglesByAtlas groupTriangles(const LfmFile& file) {
  TrianglesByAtlas groups;
  groups.by_atlas.resize(file.atlases.size());
  for (uint32_t t = 0; t < file.geometry.triangleCount(); ++t) {
    const uint32_t atlas = file.diffuse[t].atlas;
    (atlas == kNoAtlas ? groups.without_map : groups.by_atlas[atlas]).push_back(t);
  }
  return groups;
}

// The quaternion (x, y, z, w) of the quarter or half turn that takes `up` to glTF's +Y.
std::vector<double> rotationToGltfUp(const UpAxis& up) {
  const double h = std::sqrt(0.5);
  if (up.axis == 1) return up.sign > 0 ? std::vector<double>{} : std::vector<double>{1, 0, 0, 0};  // ±y: about X
  if (up.axis == 2) return {-up.sign * h, 0, 0, h};  // ±z: a quarter turn about X
  return {0, 0, up.sign * h, h};                     // ±x: a quarter turn about Z
}

Result<tinygltf::Model> buildModel(const LfmFile& file) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "lightfieldmapping lfminfo --export-gltf";
  model.extensionsUsed = {kUnlit};
  model.buffers.emplace_back();
  tinygltf::Sampler sampler;
  // No mipmaps: averaging texels would mix neighbouring tiles of the atlas (docs/lfminfo.md).
  sampler.magFilter = sampler.minFilter = kLinear;
  sampler.wrapS = sampler.wrapT = kClampToEdge;
  model.samplers.push_back(sampler);
  const TrianglesByAtlas groups = groupTriangles(file);
  tinygltf::Mesh mesh;
  mesh.name = "lfm diffuse layer";
  for (uint32_t a = 0; a < groups.by_atlas.size(); ++a) {
    if (groups.by_atlas[a].empty()) continue;
    LFM_ASSIGN_OR_RETURN(int material, addAtlasMaterial(&model, file.atlases[a], a));
    mesh.primitives.push_back(
        addPrimitive(&model, cornerVertices(file, groups.by_atlas[a], &file.atlases[a]), material));
  }
  if (!groups.without_map.empty()) {
    const int black = addUnlitMaterial(&model, "no diffuse map", -1);
    mesh.primitives.push_back(addPrimitive(&model, cornerVertices(file, groups.without_map, nullptr), black));
  }
  // A .glb counts its length in a u32 (glTF 2.0, "GLB header").
  if (model.buffers[0].data.size() > (uint64_t(1) << 32) - 4096)
    return Status(StatusCode::Unsupported, "its mesh and diffuse textures need " +
                                               std::to_string(model.buffers[0].data.size()) +
                                               " bytes, beyond a .glb's 4 GiB");
  model.meshes.push_back(std::move(mesh));
  tinygltf::Node node;
  const UpAxis up = recordedUpAxis(file.metadata_json).axis;
  node.name = "lfm (" + upAxisName(up) + " up, turned to glTF's +y)";
  node.mesh = 0;
  node.rotation = rotationToGltfUp(up);  // the buffers keep world coordinates
  model.nodes.push_back(node);
  model.scenes.emplace_back().nodes = {0};
  model.defaultScene = 0;
  return model;
}

}  // namespace

Result<std::vector<uint8_t>> exportDiffuseGlb(const LfmFile& file) {
  LFM_RETURN_IF_ERROR(validateModel(file));
  bool any_map = false;
  for (const TileRef& ref : file.diffuse) any_map = any_map || !ref.isNone();
  if (!any_map)
    return Status(StatusCode::Unsupported,
                  file.diffuse.empty()
                      ? "has no diffuse layer (no DIFF chunk): a glTF export shows the diffuse layer only"
                      : "its diffuse layer (DIFF) maps no triangle: a glTF export would be all black");
  LFM_ASSIGN_OR_RETURN(const tinygltf::Model model, buildModel(file));
  return glbBytes(model);
}

}  // namespace lfm

#include "offline/capture/mesh_gltf.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "mesh_test_files.h"
#include "offline/capture/mesh_loader.h"

namespace lfm {
namespace {

using mesh_test::freshTempFolder;
using mesh_test::writeFile;
using nlohmann::json;

constexpr int kFloat = 5126, kUByte = 5121, kUShort = 5123, kUInt = 5125;
// Node transforms are applied in double and rounded to float once: a few float ulps at |p| ≈ 10.
constexpr float kTransformTolerance = 1e-5f;

// Assembles a glTF document and its one binary buffer by hand, the way other exporters lay it out.
struct GltfBuilder {
  json doc = {{"asset", {{"version", "2.0"}}}};
  std::string bin;

  int addView(const void* data, size_t bytes) {
    bin.resize((bin.size() + 3) / 4 * 4, '\0');
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
    bin.append(static_cast<const char*>(data), bytes);
    return int(doc["bufferViews"].size() - 1);
  }
  int addAccessor(json accessor) {
    doc["accessors"].push_back(std::move(accessor));
    return int(doc["accessors"].size() - 1);
  }
  int addFloats(const std::vector<float>& values, const char* type, int components) {
    const int view = addView(values.data(), values.size() * sizeof(float));
    return addAccessor({{"bufferView", view},
                        {"componentType", kFloat},
                        {"count", values.size() / size_t(components)},
                        {"type", type}});
  }
  template <typename T>
  int addIndices(const std::vector<T>& values, int component_type) {
    const int view = addView(values.data(), values.size() * sizeof(T));
    return addAccessor(
        {{"bufferView", view}, {"componentType", component_type}, {"count", values.size()}, {"type", "SCALAR"}});
  }
  std::string writeGltf(const std::string& folder, const std::string& name) {
    doc["buffers"] = json::array({{{"byteLength", bin.size()}, {"uri", name + ".bin"}}});
    writeFile(folder + name + ".bin", bin);
    return writeFile(folder + name + ".gltf", doc.dump());
  }
  std::string writeGlbContainer(const std::string& path) {
    doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
    std::string text = doc.dump();
    text.resize((text.size() + 3) / 4 * 4, ' ');
    std::string payload = bin;
    payload.resize((payload.size() + 3) / 4 * 4, '\0');
    std::string glb = "glTF";
    auto u32 = [&glb](uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + payload.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534A);  // "JSON"
    glb += text;
    u32(uint32_t(payload.size()));
    u32(0x004E4942);  // "BIN\0"
    glb += payload;
    return writeFile(path, glb);
  }
};

// One triangle in z = 0 whose (deliberately tilted) normals tell the inverse transpose apart
// from the plain matrix.
json tiltedTriangleMesh(GltfBuilder& b) {
  const float n = float(1 / std::sqrt(2.0));
  const int position = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  const int normal = b.addFloats({n, 0, n, n, 0, n, n, 0, n}, "VEC3", 3);
  const int indices = b.addIndices(std::vector<uint16_t>{0, 1, 2}, kUShort);
  return {{"primitives",
           json::array({{{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}, {"indices", indices}}})}};
}

void expectVec3Near(const std::vector<float>& values, uint32_t vertex, float x, float y, float z) {
  EXPECT_NEAR(values[vertex * 3], x, kTransformTolerance) << "vertex " << vertex;
  EXPECT_NEAR(values[vertex * 3 + 1], y, kTransformTolerance) << "vertex " << vertex;
  EXPECT_NEAR(values[vertex * 3 + 2], z, kTransformTolerance) << "vertex " << vertex;
}

TEST(MeshGltf, AppliesTrsNodeAndChildMatrixInDefaultSceneOnly) {
  GltfBuilder b;
  b.doc["meshes"] = json::array({tiltedTriangleMesh(b)});
  const double h = std::sqrt(0.5);
  b.doc["nodes"] = json::array({
      // translate (1,2,3) · rotate 90° about z · scale 2
      {{"mesh", 0}, {"translation", {1, 2, 3}}, {"rotation", {0, 0, h, h}}, {"scale", {2, 2, 2}}, {"children", {1}}},
      // column-major: scale x by 3, then translate z by 5
      {{"mesh", 0}, {"matrix", {3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}},
      {{"mesh", 0}},  // only in the second scene, which is not the default
  });
  b.doc["scenes"] = json::array({{{"nodes", {0}}}, {{"nodes", {2}}}});
  b.doc["scene"] = 0;
  const std::string path = b.writeGltf(freshTempFolder(), "scene");
  Result<TriangleMesh> mesh = readGltf(path);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  const TriangleMesh& m = mesh.value();
  ASSERT_EQ(m.vertexCount(), 6u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
  expectVec3Near(m.positions, 0, 1, 2, 3);
  expectVec3Near(m.positions, 1, 1, 4, 3);   // (1,0,0) → scale (2,0,0) → rotate (0,2,0) → + t
  expectVec3Near(m.positions, 2, -1, 2, 3);  // (0,1,0) → (0,2,0) → (-2,0,0) → + t
  expectVec3Near(m.positions, 4, 1, 8, 13);  // (1,0,0) → child (3,0,5) → parent (1, 8, 13)
  const float s2 = float(1 / std::sqrt(2.0)), s10 = float(1 / std::sqrt(10.0));
  expectVec3Near(m.normals, 0, 0, s2, s2);            // rotated about z
  expectVec3Near(m.normals, 3, 0, 1 * s10, 3 * s10);  // inverse transpose of scale x 3: (1/3, 0, 1) ∝ (1, 0, 3)
}

TEST(MeshGltf, ReadsGlbWithEveryIndexTypeAndNonIndexedPrimitives) {
  GltfBuilder b;
  const int position = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3", 3);
  const int soup = b.addFloats({5, 0, 0, 6, 0, 0, 5, 1, 0}, "VEC3", 3);
  json primitives = json::array();
  primitives.push_back(
      {{"attributes", {{"POSITION", position}}}, {"indices", b.addIndices(std::vector<uint8_t>{0, 1, 2}, kUByte)}});
  primitives.push_back(
      {{"attributes", {{"POSITION", position}}}, {"indices", b.addIndices(std::vector<uint16_t>{1, 3, 2}, kUShort)}});
  primitives.push_back(
      {{"attributes", {{"POSITION", position}}}, {"indices", b.addIndices(std::vector<uint32_t>{0, 3, 2}, kUInt)}});
  primitives.push_back({{"attributes", {{"POSITION", soup}}}});
  primitives.push_back({{"attributes", {{"POSITION", soup}}}, {"mode", 1}});  // lines: ignored
  b.doc["meshes"] = json::array({{{"primitives", primitives}}});
  b.doc["nodes"] = json::array({{{"mesh", 0}}});
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  const std::string path = b.writeGlbContainer(freshTempFolder() + "indices.glb");
  Result<TriangleMesh> mesh = readGltf(path);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  // The three indexed primitives share one vertex accessor, so they share its four vertices.
  EXPECT_EQ(mesh.value().vertexCount(), 7u);
  EXPECT_EQ(mesh.value().indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 0, 3, 2, 4, 5, 6}));
  EXPECT_EQ(mesh.value().positions[5 * 3], 6.0f);
  EXPECT_TRUE(mesh.value().normals.empty());
}

TEST(MeshGltf, ReadsMetallicRoughnessMaterialsPerPrimitive) {
  GltfBuilder b;
  const int position = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  const int indices = b.addIndices(std::vector<uint32_t>{0, 1, 2}, kUInt);
  b.doc["materials"] = json::array(
      {{{"name", "plain"}},
       {{"name", "gold"},
        {"pbrMetallicRoughness",
         {{"baseColorFactor", {1.0, 0.75, 0.25, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.125}}}}});
  b.doc["meshes"] = json::array(
      {{{"primitives", json::array({{{"attributes", {{"POSITION", position}}}, {"indices", indices}, {"material", 1}},
                                    {{"attributes", {{"POSITION", position}}}, {"indices", indices}, {"material", 0}},
                                    {{"attributes", {{"POSITION", position}}}, {"indices", indices}}})}}});
  b.doc["nodes"] = json::array({{{"mesh", 0}}});  // no scenes at all: parentless nodes are the roots
  Result<TriangleMesh> mesh = readGltf(b.writeGltf(freshTempFolder(), "materials"));
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  const TriangleMesh& m = mesh.value();
  ASSERT_EQ(m.materials.size(), 3u);
  EXPECT_EQ(m.material_of_triangle, (std::vector<uint32_t>{1, 0, 2}));
  EXPECT_EQ(m.materials[1].name, "gold");
  EXPECT_EQ(m.materials[1].base_color[1], 0.75f);
  EXPECT_EQ(m.materials[1].metallic, 1.0f);
  EXPECT_EQ(m.materials[1].roughness, 0.125f);
  EXPECT_EQ(m.materials[0].roughness, 1.0f);  // glTF's default, not MeshMaterial's
  EXPECT_EQ(m.materials[2].name, "default");
}

// A small open box as a Draco stream (sequential, so Draco keeps the vertex and face order),
// positions quantised to 14 bits and texcoords lossless.
std::string dracoBox(const std::vector<float>& positions, const std::vector<float>& texcoords,
                     const std::vector<uint32_t>& indices, int* position_id, int* texcoord_id) {
  draco::Mesh mesh;
  const uint32_t n = uint32_t(positions.size() / 3);
  mesh.set_num_points(n);
  auto add = [&](draco::GeometryAttribute::Type type, int components, const std::vector<float>& values) {
    draco::GeometryAttribute attribute;
    attribute.Init(type, nullptr, int8_t(components), draco::DT_FLOAT32, false, sizeof(float) * size_t(components), 0);
    const int id = mesh.AddAttribute(attribute, true, n);
    for (uint32_t v = 0; v < n; ++v)
      mesh.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(v), &values[size_t(v) * size_t(components)]);
    return int(mesh.attribute(id)->unique_id());
  };
  *position_id = add(draco::GeometryAttribute::POSITION, 3, positions);
  *texcoord_id = add(draco::GeometryAttribute::TEX_COORD, 2, texcoords);
  mesh.SetNumFaces(indices.size() / 3);
  for (uint32_t t = 0; t < indices.size() / 3; ++t) {
    draco::Mesh::Face face;
    for (int c = 0; c < 3; ++c) face[c] = draco::PointIndex(indices[t * 3 + size_t(c)]);
    mesh.SetFace(draco::FaceIndex(t), face);
  }
  draco::Encoder encoder;
  encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
  draco::EncoderBuffer buffer;
  EXPECT_TRUE(encoder.EncodeMeshToBuffer(mesh, &buffer).ok());
  return std::string(buffer.data(), buffer.size());
}

TEST(MeshGltf, DecodesDracoCompressedPrimitive) {
  const std::vector<float> positions = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0, 0, 0, 2, 2, 0, 2};
  const std::vector<float> texcoords = {0, 0, 1, 0, 1, 1, 0, 1, 0.25f, 0.5f, 0.75f, 0.5f};
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3, 0, 4, 5, 0, 5, 1};
  int position_id = 0, texcoord_id = 0;
  const std::string stream = dracoBox(positions, texcoords, indices, &position_id, &texcoord_id);
  GltfBuilder b;
  const int view = b.addView(stream.data(), stream.size());
  const int position = b.addAccessor({{"componentType", kFloat}, {"count", 6}, {"type", "VEC3"}});
  const int texcoord = b.addAccessor({{"componentType", kFloat}, {"count", 6}, {"type", "VEC2"}});
  const int index = b.addAccessor({{"componentType", kUInt}, {"count", 12}, {"type", "SCALAR"}});
  json draco_ext = {{"bufferView", view}, {"attributes", {{"POSITION", position_id}, {"TEXCOORD_0", texcoord_id}}}};
  b.doc["meshes"] =
      json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", position}, {"TEXCOORD_0", texcoord}}},
                                                 {"indices", index},
                                                 {"extensions", {{"KHR_draco_mesh_compression", draco_ext}}}}})}}});
  b.doc["nodes"] = json::array({{{"mesh", 0}, {"translation", {0, 0, 10}}}});
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  b.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  const std::string path = b.writeGlbContainer(freshTempFolder() + "draco.glb");
  Result<TriangleMesh> mesh = readGltf(path);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  const TriangleMesh& m = mesh.value();
  ASSERT_EQ(m.vertexCount(), 6u);
  EXPECT_EQ(m.indices, indices);
  EXPECT_EQ(m.texcoords, texcoords);
  // 14-bit quantisation of a 2-unit box: steps of 2 / 16383, so half a step is about 6e-5.
  for (size_t i = 0; i < positions.size(); ++i)
    EXPECT_NEAR(m.positions[i], positions[i] + (i % 3 == 2 ? 10.0f : 0.0f), 1e-4f) << "float " << i;
}

TriangleMesh awkwardMesh() {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1e-30f, 1, 0, 1, 1, 0.1f, 12.345678f, -3.25f, 7, 0.3f, 0.7f, -70.125f};
  m.normals = {0, 0, 1, 0, 0.6f, 0.8f, 1, 0, 0, 0, -1, 0, 0.48f, 0.6f, 0.64f};
  m.texcoords = {0, 0, 1, 0.1f, 0.5f, 0.25f, -2, 3, 1e-8f, 0.999999f};
  m.indices = {0, 1, 2, 2, 1, 3, 3, 4, 0, 4, 1, 0, 2, 3, 4};
  m.material_of_triangle = {0, 0, 1, 0, 2};
  m.materials = {
      MeshMaterial{.name = "a"},
      MeshMaterial{.name = "b", .base_color = {0.1f, 0.2f, 0.3f, 0.4f}, .metallic = 0.33f, .roughness = 0.77f},
      MeshMaterial{.name = "unused-by-none", .metallic = 1.0f}};
  return m;
}

TEST(MeshGltf, WriteGlbRoundTripsExactly) {
  const std::string folder = freshTempFolder();
  const TriangleMesh original = awkwardMesh();
  ASSERT_TRUE(writeGlb(folder + "round.glb", original).isOk());
  Result<TriangleMesh> back = readGltf(folder + "round.glb");
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back.value(), original);

  TriangleMesh bare = original;  // no normals, texcoords or materials
  bare.normals.clear();
  bare.texcoords.clear();
  bare.materials.clear();
  bare.material_of_triangle.clear();
  ASSERT_TRUE(writeGlb(folder + "bare.glb", bare).isOk());
  back = readGltf(folder + "bare.glb");
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back.value(), bare);
}

TEST(MeshGltf, AllMaterialZeroComesBackAsEmptyMaterialList) {
  TriangleMesh m = awkwardMesh();
  m.material_of_triangle.assign(m.triangleCount(), 0);
  const std::string path = freshTempFolder() + "zero.glb";
  ASSERT_TRUE(writeGlb(path, m).isOk());
  Result<TriangleMesh> back = readGltf(path);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_TRUE(back.value().material_of_triangle.empty());
  EXPECT_EQ(back.value().materials, m.materials);
}

TEST(MeshGltf, LoadedMeshSurvivesWriteAndReloadUnchanged) {
  const std::string folder = freshTempFolder();
  ASSERT_TRUE(writeGlb(folder + "in.glb", awkwardMesh()).isOk());
  Result<TriangleMesh> first = loadMesh(folder + "in.glb");
  ASSERT_TRUE(first.isOk()) << first.status().message();
  ASSERT_TRUE(writeGlb(folder + "again.GLB", first.value()).isOk());
  Result<TriangleMesh> second = loadMesh(folder + "again.GLB");
  ASSERT_TRUE(second.isOk()) << second.status().message();
  EXPECT_EQ(second.value(), first.value());
}

TEST(MeshGltf, EveryTruncatedGlbIsAnErrorNotACrash) {
  const std::string folder = freshTempFolder();
  ASSERT_TRUE(writeGlb(folder + "whole.glb", awkwardMesh()).isOk());
  std::ifstream in(folder + "whole.glb", std::ios::binary);
  const std::string whole{std::istreambuf_iterator<char>(in), {}};
  ASSERT_GT(whole.size(), 100u);
  for (size_t size = 0; size < whole.size(); size += 7) {
    Result<TriangleMesh> mesh = readGltf(writeFile(folder + "cut.glb", whole.substr(0, size)));
    EXPECT_FALSE(mesh.isOk()) << "size " << size;
  }
}

TEST(MeshGltf, MirroringNodeFlipsWindingBack) {
  GltfBuilder b;
  b.doc["meshes"] = json::array({tiltedTriangleMesh(b)});
  b.doc["nodes"] = json::array({{{"mesh", 0}, {"scale", {-1, 1, 1}}}});
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  Result<TriangleMesh> mesh = readGltf(b.writeGltf(freshTempFolder(), "mirror"));
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  EXPECT_EQ(mesh.value().indices, (std::vector<uint32_t>{0, 2, 1}));
  expectVec3Near(mesh.value().normals, 0, -float(1 / std::sqrt(2.0)), 0, float(1 / std::sqrt(2.0)));
}

TEST(MeshGltf, NoTrianglesIsAnErrorNamingTheFile) {
  GltfBuilder b;
  const int position = b.addFloats({0, 0, 0, 1, 0, 0}, "VEC3", 3);
  b.doc["meshes"] =
      json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", position}}}, {"mode", 1}}})}}});
  b.doc["nodes"] = json::array({{{"mesh", 0}}});
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  const std::string path = b.writeGltf(freshTempFolder(), "lines");
  Result<TriangleMesh> mesh = loadMesh(path);
  ASSERT_FALSE(mesh.isOk());
  EXPECT_NE(mesh.status().message().find("lines.gltf: no TRIANGLES primitive"), std::string::npos)
      << mesh.status().message();
}

TEST(MeshGltf, AccessorPastItsBufferIsAnErrorNamingTheAccessor) {
  GltfBuilder b;
  const int position = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  b.doc["accessors"][size_t(position)]["count"] = 4;
  b.doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", position}}}}})}}});
  b.doc["nodes"] = json::array({{{"mesh", 0}}});
  const std::string path = b.writeGlbContainer(freshTempFolder() + "short.glb");
  Result<TriangleMesh> mesh = readGltf(path);
  ASSERT_FALSE(mesh.isOk());
  EXPECT_NE(mesh.status().message().find("short.glb: mesh 0 primitive 0: POSITION accessor 0: 4 elements"),
            std::string::npos)
      << mesh.status().message();
}

TEST(MeshGltf, NodeCycleIsAnError) {
  GltfBuilder b;
  b.doc["meshes"] = json::array({tiltedTriangleMesh(b)});
  b.doc["nodes"] = json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}});
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  Result<TriangleMesh> mesh = readGltf(b.writeGltf(freshTempFolder(), "cycle"));
  ASSERT_FALSE(mesh.isOk());
  EXPECT_NE(mesh.status().message().find("cycle.gltf: node"), std::string::npos) << mesh.status().message();
}

TEST(MeshGltf, MalformedJsonIsAnError) {
  const std::string path = writeFile(freshTempFolder() + "broken.gltf", "{\"asset\": {\"version\": \"2.0\"");
  Result<TriangleMesh> mesh = readGltf(path);
  ASSERT_FALSE(mesh.isOk());
  EXPECT_NE(mesh.status().message().find("broken.gltf: glTF:"), std::string::npos) << mesh.status().message();
}

// A .glb container holding only a JSON chunk (padded to 4 bytes, as the format asks).
std::string glbWithJsonOnly(std::string text) {
  text.resize((text.size() + 3) / 4 * 4, ' ');
  std::string glb = "glTF";
  auto u32 = [&glb](uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(uint32_t(12 + 8 + text.size()));
  u32(uint32_t(text.size()));
  u32(0x4E4F534A);  // "JSON"
  return glb + text;
}

// Found through the mesh_loader fuzz harness (tests/fuzz/regressions/mesh_loader/): tinygltf
// converts extras recursively and the Draco rewrite prints the JSON again, so deep nesting
// overflowed the stack. It is refused before parsing, in .gltf text and in a .glb's JSON chunk.
TEST(MeshGltf, DeeplyNestedJsonIsAnErrorNotAStackOverflow) {
  const std::string text = R"({"asset": {"version": "2.0"}, "extras": )" + std::string(100000, '[') +
                           std::string(100000, ']') + R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0},
      "indices": 1, "extensions": {"KHR_draco_mesh_compression": {"bufferView": 0, "attributes": {"POSITION": 0}}}}]}]})";
  const std::string folder = freshTempFolder();
  for (const std::string& path :
       {writeFile(folder + "deep.gltf", text), writeFile(folder + "deep.glb", glbWithJsonOnly(text))}) {
    Result<TriangleMesh> mesh = readGltf(path);
    ASSERT_FALSE(mesh.isOk()) << path;
    EXPECT_NE(mesh.status().message().find(path + ": glTF: nested deeper than 64 levels"), std::string::npos)
        << mesh.status().message();
  }
}

TEST(MeshGltf, WriteGlbRejectsMeshWithoutTriangles) {
  TriangleMesh m;
  m.positions = {0, 0, 0};
  const std::string path = freshTempFolder() + "empty.glb";
  const Status status = writeGlb(path, m);
  ASSERT_FALSE(status.isOk());
  EXPECT_EQ(status.code(), StatusCode::InvalidArgument);
  EXPECT_NE(status.message().find("empty.glb"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace lfm

namespace {

// Debian's libdraco.so.7 exports its own tinygltf copy; the dynamic linker takes the first
// definition in load order, so a link line with draco before tinygltf silently routes glTF
// parsing into Draco's copy. Guard the order offline/CMakeLists.txt relies on.
TEST(MeshGltf, TinygltfSymbolsComeFromLibtinygltf) {
  const char* symbol =
      "_ZN8tinygltf8TinyGLTF20LoadBinaryFromMemoryEPNS_5ModelEPNSt7__cxx1112basic_stringIcSt11char_"
      "traitsIcESaIcEEES9_PKhjRKS8_j";
  void* address = dlsym(RTLD_DEFAULT, symbol);
  ASSERT_NE(address, nullptr);
  Dl_info info{};
  ASSERT_NE(dladdr(address, &info), 0);
  EXPECT_NE(std::string(info.dli_fname).find("libtinygltf"), std::string::npos) << info.dli_fname;
}

}  // namespace

// make_capture_corpus DIR: writes the binary seeds of the mesh_loader harness into DIR (the text
// seeds live in tests/fuzz/corpus/). Each seed starts with the harness's extension byte.

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "lfmformat/reader.h"
#include "offline/capture/mesh_gltf.h"

namespace {

constexpr char kPlySelector = '1', kGlbSelector = '3';

// A quad and a triangle sharing an edge, with normals and texcoords.
const std::vector<float> kPositions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5f, -1, 0.25f};
const std::vector<float> kTexcoords = {0, 0, 1, 0, 1, 1, 0, 1, 0.5f, 0};

bool writeSeed(const std::string& path, char selector, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.put(selector);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  return bool(out);
}

template <typename T>
void append(std::string* out, T value, bool big_endian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian) std::reverse(bytes, bytes + sizeof(T));
  out->append(bytes, sizeof(T));
}

// Binary PLY: float (little-endian) or double (big-endian) vertices with a skipped property, and
// faces as uchar-counted lists (a quad, a triangle, and a two-corner face the reader skips).
std::string binaryPly(bool big_endian) {
  const std::string real = big_endian ? "double" : "float";
  std::string ply = "ply\nformat " + std::string(big_endian ? "binary_big_endian" : "binary_little_endian") + " 1.0\n";
  ply += "element vertex 5\n";
  for (const char* axis : {"x", "y", "z"}) ply += "property " + real + " " + axis + "\n";
  ply += "property short skipped\nproperty float u\nproperty float v\n";
  ply += "element face 3\nproperty list uchar " + std::string(big_endian ? "uint" : "int") + " vertex_indices\n";
  ply += "end_header\n";
  for (size_t v = 0; v < 5; ++v) {
    for (int c = 0; c < 3; ++c) {
      if (big_endian)
        append(&ply, double(kPositions[v * 3 + c]), true);
      else
        append(&ply, kPositions[v * 3 + c], false);
    }
    append(&ply, int16_t(-7), big_endian);
    append(&ply, kTexcoords[v * 2], big_endian);
    append(&ply, kTexcoords[v * 2 + 1], big_endian);
  }
  const std::vector<std::vector<uint32_t>> faces = {{0, 1, 2, 3}, {0, 4, 1}, {2, 3}};
  for (const std::vector<uint32_t>& face : faces) {
    append(&ply, uint8_t(face.size()), big_endian);
    for (uint32_t index : face) append(&ply, index, big_endian);
  }
  return ply;
}

lfm::TriangleMesh twoMaterialMesh() {
  lfm::TriangleMesh mesh;
  mesh.positions = kPositions;
  mesh.texcoords = kTexcoords;
  mesh.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0.24f, 0.97f};
  mesh.indices = {0, 1, 2, 0, 2, 3, 0, 4, 1};
  mesh.materials = {lfm::MeshMaterial{.name = "grey"}, lfm::MeshMaterial{.name = "shiny", .metallic = 1}};
  mesh.material_of_triangle = {0, 0, 1};
  return mesh;
}

// The quad and triangle as one Draco-compressed primitive (KHR_draco_mesh_compression) in a .glb.
std::string dracoGlb() {
  draco::Mesh mesh;
  mesh.set_num_points(5);
  draco::GeometryAttribute attribute;
  attribute.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, 12, 0);
  const int position = mesh.AddAttribute(attribute, true, 5);
  for (uint32_t v = 0; v < 5; ++v)
    mesh.attribute(position)->SetAttributeValue(draco::AttributeValueIndex(v), &kPositions[v * 3]);
  const uint32_t indices[] = {0, 1, 2, 0, 2, 3, 0, 4, 1};
  for (uint32_t t = 0; t < 3; ++t) {
    draco::Mesh::Face face;
    for (int c = 0; c < 3; ++c) face[c] = draco::PointIndex(indices[t * 3 + c]);
    mesh.AddFace(face);
  }
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 11);
  draco::EncoderBuffer stream;
  if (!encoder.EncodeMeshToBuffer(mesh, &stream).ok()) return {};
  std::string bin(stream.data(), stream.size());
  bin.resize((bin.size() + 3) / 4 * 4, '\0');
  const nlohmann::json draco_ext = {{"bufferView", 0},
                                    {"attributes", {{"POSITION", mesh.attribute(position)->unique_id()}}}};
  const nlohmann::json doc = {{"asset", {{"version", "2.0"}}},
                              {"buffers", {{{"byteLength", bin.size()}}}},
                              {"bufferViews", {{{"buffer", 0}, {"byteLength", stream.size()}}}},
                              {"accessors",
                               {{{"componentType", 5126}, {"count", 5}, {"type", "VEC3"}},
                                {{"componentType", 5125}, {"count", 9}, {"type", "SCALAR"}}}},
                              {"meshes",
                               {{{"primitives",
                                  {{{"attributes", {{"POSITION", 0}}},
                                    {"indices", 1},
                                    {"extensions", {{"KHR_draco_mesh_compression", draco_ext}}}}}}}}},
                              {"nodes", {{{"mesh", 0}}}},
                              {"extensionsUsed", {"KHR_draco_mesh_compression"}},
                              {"extensionsRequired", {"KHR_draco_mesh_compression"}}};
  std::string text = doc.dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  std::string glb = "glTF";
  auto u32 = [&glb](uint32_t value) { append(&glb, value, false); };
  u32(2), u32(uint32_t(12 + 8 + text.size() + 8 + bin.size()));
  u32(uint32_t(text.size())), u32(0x4E4F534A);  // "JSON"
  glb += text;
  u32(uint32_t(bin.size())), u32(0x004E4942);  // "BIN\0"
  return glb + bin;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_capture_corpus DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  const std::string glb_path = dir + "/written.glb";
  if (!lfm::writeGlb(glb_path, twoMaterialMesh()).isOk()) return 1;
  lfm::Result<std::vector<uint8_t>> glb = lfm::readFileBytes(glb_path);
  std::remove(glb_path.c_str());
  const std::string draco = dracoGlb();
  if (!glb.isOk() || draco.empty()) return 1;
  const bool ok =
      writeSeed(dir + "/ply_binary_le.bin", kPlySelector, binaryPly(false)) &&
      writeSeed(dir + "/ply_binary_be.bin", kPlySelector, binaryPly(true)) &&
      writeSeed(dir + "/glb_written.bin", kGlbSelector, std::string(glb.value().begin(), glb.value().end())) &&
      writeSeed(dir + "/glb_draco.bin", kGlbSelector, draco);
  if (!ok) return 1;
  std::cout << "wrote 4 seeds to " << dir << "\n";
  return 0;
}

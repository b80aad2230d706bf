#pragma once
// The triangle mesh every offline stage works on, whatever file it came from. World space,
// right-handed, metres or whatever unit the capture uses (cameras share it).

#include <cstdint>
#include <string>
#include <vector>

namespace lfm {

// Metallic-roughness material (glTF 2.0 core); the ground-truth generator renders with it.
struct MeshMaterial {
  std::string name;
  float base_color[4] = {0.8f, 0.8f, 0.8f, 1.0f};  // linear RGB + alpha
  float metallic = 0.0f;
  float roughness = 0.5f;
  bool operator==(const MeshMaterial&) const = default;
};

struct TriangleMesh {
  std::vector<float> positions;                // #V × 3
  std::vector<float> normals;                  // #V × 3, unit length (computed when the file has none)
  std::vector<float> texcoords;                // #V × 2, or empty
  std::vector<uint32_t> indices;               // #T × 3, counter-clockwise seen from the front
  std::vector<uint32_t> material_of_triangle;  // #T, or empty (all material 0)
  std::vector<MeshMaterial> materials;         // may be empty (one default material)

  uint32_t vertexCount() const { return uint32_t(positions.size() / 3); }
  uint32_t triangleCount() const { return uint32_t(indices.size() / 3); }
  bool operator==(const TriangleMesh&) const = default;
};

}  // namespace lfm

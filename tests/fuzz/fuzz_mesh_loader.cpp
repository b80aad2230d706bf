// libFuzzer entry point for the mesh loaders. The first byte picks the extension the rest is
// written with ('0' .obj, '1' .ply, '2' .gltf, '3' .glb: the byte modulo 4, so that text seeds
// stay text). The file is removed after each load, so that an OBJ's mtllib or a glTF's uri cannot
// read an earlier input. A loaded mesh must be what mesh_cleanup.h promises, and cleaning it
// again must change nothing; every error must name the file.

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "fuzz_scratch_folder.h"
#include "offline/capture/mesh_loader.h"

namespace {

const std::filesystem::path& meshFolder() {
  static const std::filesystem::path folder = lfm::fuzz::scratchFolder("mesh_loader");
  return folder;
}

bool allFinite(const std::vector<float>& values) {
  for (float v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

// Indices in range with three distinct corners, and every vertex used by some triangle.
bool trianglesAreClean(const lfm::TriangleMesh& mesh) {
  std::vector<bool> used(mesh.vertexCount(), false);
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const uint32_t* corner = &mesh.indices[t * 3];
    if (corner[0] == corner[1] || corner[1] == corner[2] || corner[0] == corner[2]) return false;
    for (int c = 0; c < 3; ++c) {
      if (corner[c] >= mesh.vertexCount()) return false;
      used[corner[c]] = true;
    }
  }
  for (bool u : used)
    if (!u) return false;
  return true;
}

bool normalsAreUnit(const std::vector<float>& normals) {
  for (size_t i = 0; i + 2 < normals.size(); i += 3) {
    const double length = std::sqrt(double(normals[i]) * normals[i] + double(normals[i + 1]) * normals[i + 1] +
                                    double(normals[i + 2]) * normals[i + 2]);
    if (!(std::fabs(length - 1) < 1e-3)) return false;
  }
  return true;
}

bool materialsAreInRange(const lfm::TriangleMesh& mesh) {
  if (mesh.material_of_triangle.empty()) return true;
  if (mesh.material_of_triangle.size() != mesh.triangleCount()) return false;
  for (uint32_t id : mesh.material_of_triangle)
    if (mesh.materials.empty() ? id != 0 : id >= mesh.materials.size()) return false;
  return true;
}

void requireCleanMesh(const lfm::TriangleMesh& mesh) {
  const size_t v = mesh.vertexCount();
  if (mesh.positions.size() != v * 3 || mesh.indices.size() % 3 != 0 || mesh.triangleCount() == 0) std::abort();
  if (mesh.normals.size() != v * 3 || !(mesh.texcoords.empty() || mesh.texcoords.size() == v * 2)) std::abort();
  if (!allFinite(mesh.positions) || !allFinite(mesh.texcoords) || !normalsAreUnit(mesh.normals)) std::abort();
  if (!trianglesAreClean(mesh) || !materialsAreInRange(mesh)) std::abort();
  lfm::TriangleMesh again = mesh;
  if (!lfm::cleanupMesh("again", &again).isOk() || !(again == mesh)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".obj", ".ply", ".gltf", ".glb"};
  const std::filesystem::path path = meshFolder() / (std::string("mesh") + kExtensions[data[0] % 4]);
  lfm::fuzz::writeScratchFile(path, data + 1, size - 1);
  lfm::Result<lfm::TriangleMesh> mesh = lfm::loadMesh(path.string());
  std::filesystem::remove(path);
  if (!mesh.isOk()) {
    lfm::fuzz::requireNamesFile(mesh.status().message(), path.string());
    return 0;
  }
  requireCleanMesh(mesh.value());
  return 0;
}

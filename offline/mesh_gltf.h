#pragma once
// glTF 2.0 through tinygltf: reading (node transforms applied, KHR_draco_mesh_compression
// decoded) and writing a binary .glb with positions, normals, indices and metallic-roughness
// materials.

#include <string>

#include "lfmformat/status.h"
#include "offline/mesh.h"

namespace lfm {

// Raw mesh of every triangle primitive in the default scene, world space; no cleanup.
Result<TriangleMesh> readGltf(const std::string& path);

// Writes mesh as .glb (crash-safe). The result reads back through readGltf unchanged.
Status writeGlb(const std::string& path, const TriangleMesh& mesh);

}  // namespace lfm

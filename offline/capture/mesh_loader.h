#pragma once
// Loads a mesh from glTF 2.0 (.gltf/.glb), Wavefront OBJ or PLY (ASCII/binary), by extension,
// and cleans it up (mesh_cleanup.h). Errors name the file and what was wrong.

#include <string>

#include "lfmformat/status.h"
#include "offline/capture/mesh.h"
#include "offline/capture/mesh_cleanup.h"

namespace lfm {

// The cleaned mesh (mesh_cleanup.h: welded, no degenerate triangles or unused vertices, unit normals,
// at least one triangle). The extension picks the reader, in any letter case: .gltf/.glb
// (mesh_gltf.h), .obj (mesh_obj.h), .ply (mesh_ply.h); others are InvalidArgument. A file that
// cannot be read is IoError, a malformed one InvalidData. report (may be null) is filled on success.
Result<TriangleMesh> loadMesh(const std::string& path, MeshLoadReport* report = nullptr);

}  // namespace lfm

#pragma once
// Loads a mesh from glTF 2.0 (.gltf/.glb), Wavefront OBJ or PLY (ASCII/binary), by extension,
// and cleans it up (mesh_cleanup.h). Errors name the file and what was wrong.

#include <string>

#include "lfmformat/status.h"
#include "offline/capture/mesh.h"

namespace lfm {

// What loading changed, so the converter can report it.
struct MeshLoadReport {
  uint32_t polygons_triangulated = 0;         // faces with more than three corners
  uint32_t vertices_welded = 0;               // duplicates merged (same position, continuous normal)
  uint32_t degenerate_triangles_dropped = 0;  // repeated corners or zero area
  uint32_t unreferenced_vertices_dropped = 0;
  bool normals_computed = false;  // the file had none; smooth normals were computed
  uint32_t normals_repaired = 0;  // zero-length or non-finite normals in the file, replaced by smooth ones
};

// The cleaned mesh (mesh_cleanup.h: welded, no degenerate triangles or unused vertices, unit normals,
// at least one triangle). The extension picks the reader, in any letter case: .gltf/.glb
// (mesh_gltf.h), .obj (mesh_obj.h), .ply (mesh_ply.h); others are InvalidArgument. A file that
// cannot be read is IoError, a malformed one InvalidData. report (may be null) is filled on success.
Result<TriangleMesh> loadMesh(const std::string& path, MeshLoadReport* report = nullptr);

}  // namespace lfm

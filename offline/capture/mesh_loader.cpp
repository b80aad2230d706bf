#include "offline/capture/mesh_loader.h"

#include <algorithm>
#include <cctype>

#include "offline/capture/input_file.h"
#include "offline/capture/mesh_cleanup.h"
#include "offline/capture/mesh_gltf.h"
#include "offline/capture/mesh_obj.h"
#include "offline/capture/mesh_ply.h"

namespace lfm {
namespace {

// ".OBJ" and ".obj" alike; empty when the file name has no extension.
std::string lowerCaseExtension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

Result<TriangleMesh> readRawMesh(const std::string& path, MeshLoadReport* report) {
  LFM_RETURN_IF_ERROR(rejectFolder(path, "a mesh file"));
  const std::string extension = lowerCaseExtension(path);
  if (extension == ".gltf" || extension == ".glb") return readGltf(path);
  if (extension == ".obj") return readObj(path, &report->polygons_triangulated);
  if (extension == ".ply") return readPly(path, &report->polygons_triangulated);
  return invalidArgument(path + ": unknown mesh file extension '" + extension +
                         "', expected .gltf, .glb, .obj or .ply");
}

}  // namespace

Result<TriangleMesh> loadMesh(const std::string& path, MeshLoadReport* report) {
  MeshLoadReport local;
  LFM_ASSIGN_OR_RETURN(TriangleMesh mesh, readRawMesh(path, &local));
  LFM_RETURN_IF_ERROR(cleanupMesh(path, &mesh, &local));
  if (report) *report = local;
  return mesh;
}

}  // namespace lfm

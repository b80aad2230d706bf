#pragma once
// glTF 2.0 through tinygltf: reading (node transforms applied, KHR_draco_mesh_compression
// decoded) and writing a binary .glb with positions, normals, indices and metallic-roughness
// materials.

#include <string>

#include "lfmformat/status.h"
#include "offline/capture/mesh.h"

namespace lfm {

// Raw mesh of every triangle primitive in the default scene, world space; no cleanup.
// Scenes: the default one; all scenes' roots when none is the default; all parentless nodes when
// there are no scenes. Primitives: mode TRIANGLES only (points, lines, strips and fans are skipped);
// indexed (any unsigned type) or not; POSITION, NORMAL and TEXCOORD_0 (float or normalised
// integers); KHR_draco_mesh_compression decoded here. Node transforms (matrix or TRS) are applied,
// normals by the inverse transpose and renormalised; a mirroring transform flips the winding back.
// Vertices appear in primitive order; primitives of one node sharing vertex accessors share the
// vertices. normals/texcoords are empty when no primitive has them, else zero-filled where one lacks
// them. materials: every glTF material in file order, plus a "default" one when some primitive has
// none; empty when the file has none. material_of_triangle is empty when every triangle uses 0.
// Errors name the file and the mesh/primitive/accessor or node; a scene without any triangle is one.
Result<TriangleMesh> readGltf(const std::string& path);

// Writes mesh as .glb (crash-safe, lfmformat/atomic_file.h): one buffer, float32 POSITION (with
// bounds), NORMAL and TEXCOORD_0 when present, uint32 indices, one glTF material per MeshMaterial and
// one primitive per run of consecutive triangles with the same material, under an identity node.
// readGltf gives back an equal TriangleMesh (same vertex and triangle order, bit-exact floats),
// except that an all-zero material_of_triangle comes back empty. InvalidArgument when the mesh has
// no triangles or inconsistent sizes/indices; IoError when the file cannot be written.
Status writeGlb(const std::string& path, const TriangleMesh& mesh);

}  // namespace lfm

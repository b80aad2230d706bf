#pragma once
// PLY reader (ascii, binary_little_endian, binary_big_endian, format 1.0). Reads the "vertex"
// element's x y z (any numeric type), nx ny nz when all three are there, and a texcoord pair
// (s t, u v, texture_u texture_v or texture_s texture_t); the "face" element's vertex_indices (or
// vertex_index) list, polygons triangulated. Every other element and property, lists included, is
// skipped; comment and obj_info header lines are ignored.

#include <cstdint>
#include <string>

#include "lfmformat/status.h"
#include "offline/capture/mesh.h"

namespace lfm {

// Raw mesh, no cleanup: the vertices in file order, normals/texcoords empty when the file has none;
// no materials. polygons_triangulated (may be null) is added to. Faces with fewer than three corners
// are skipped. Counts are checked against the bytes left before anything is allocated. Errors name
// the file and the header line, or the element, item and property (and the byte or line).
Result<TriangleMesh> readPly(const std::string& path, uint32_t* polygons_triangulated = nullptr);

}  // namespace lfm

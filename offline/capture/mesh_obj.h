#pragma once
// Wavefront OBJ reader: v, vt, vn and f records (v, v/vt, v//vn, v/vt/vn corners, negative indices
// counting back from the latest record, polygons triangulated), usemtl → materials, Kd/d/Ns/Pr/Pm
// from mtllib files when they can be read. g, o, s, l, p and unknown records are ignored.

#include <cstdint>
#include <string>

#include "lfmformat/status.h"
#include "offline/capture/mesh.h"

namespace lfm {

// Raw mesh, no cleanup. A corner is one vertex per distinct (v, vt, vn) triple in first-use order;
// a file with neither vt nor vn keeps its v records as vertices, unreferenced ones included.
// normals/texcoords are empty when no corner has them, else zero where a corner lacks them.
// material_of_triangle and materials are empty when the file has no usemtl; faces before the first
// usemtl then get an extra material named "default". polygons_triangulated (may be null) is added to.
// Errors name the file and line: "mesh.obj:12: face index 40 out of range (file has 38 vertices)".
Result<TriangleMesh> readObj(const std::string& path, uint32_t* polygons_triangulated = nullptr);

}  // namespace lfm

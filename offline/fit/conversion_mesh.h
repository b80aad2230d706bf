#pragma once
// The mesh lfmconvert factorises on (stage 1, mesh preparation): vertices welded by position so
// every vertex's ring of triangles is complete, angle-weighted normals and the vertex frames of
// docs/light-field-maps.md, and each vertex's ring (the triangles its hat function covers).

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "offline/capture/mesh.h"

namespace lfm {

struct RingCorner {
  uint32_t triangle = 0;
  uint32_t corner = 0;  // 0, 1 or 2: which corner of the triangle the vertex is
};

struct ConversionMesh {
  Geometry geometry;                   // welded positions and triangles, in input order
  std::vector<VertexFrame> frames;     // per vertex
  std::vector<float> face_normals;     // #T × 3, unit, (0, 0, 0) for a zero-area triangle
  std::vector<uint32_t> ring_offsets;  // #V + 1: ring of vertex v = ring[ring_offsets[v] … ring_offsets[v+1])
  std::vector<RingCorner> ring;
  uint32_t vertices_welded = 0;    // input vertices merged into another at the same position
  uint32_t triangles_dropped = 0;  // triangles that welding collapsed (two corners at one vertex)

  uint32_t vertexCount() const { return geometry.vertexCount(); }
  uint32_t triangleCount() const { return geometry.triangleCount(); }
};

// Draco position quantisation of the converter's GEOM chunks. Draco's grid spans the mesh's
// bounding box: its step is the box's largest side / (2^bits − 1), so at 16 bits a vertex moves
// by at most 0.87 × side / 65535 ≈ 1.3e-5 × side. On the built-in scenes the finest surface-map
// texel (shortest triangle edge / surface_resolution) is ≥ 4.8e-4 × side (sphere) and a median
// one ≈ 5e-3 × side (chess), so that is ≤ 1/35 of the finest texel and ~1/400 of a typical one —
// and the converter fits to the snapped positions anyway (below), so nothing drawn differs from
// what was fitted. 0 = lossless float32.
inline constexpr uint32_t kConversionPositionBits = 16;

// Welds vertices at bit-identical positions (normals and texture coordinates ignored), drops
// triangles that welding collapsed and vertices no triangle uses, snaps the positions to the
// grid the .lfm file will store at position_bits (geometry.position_quantization_bits says what
// was used: 0 when Draco cannot hold them), and builds frames — the frames the file will store
// (storedFrame) — and rings. The surviving vertices and triangles keep their relative input
// order (deterministic).
ConversionMesh prepareConversionMesh(const TriangleMesh& mesh, uint32_t position_bits = kConversionPositionBits);

// The frame rule of docs/light-field-maps.md for a unit normal z (Duff et al. 2017).
VertexFrame frameFromNormal(const Vec3& z);

}  // namespace lfm

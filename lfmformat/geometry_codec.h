#pragma once
// The GEOM chunk: geometry as a Draco stream with sequential connectivity, so that decoding
// returns vertices and triangles in the order the writer had them (every other chunk indexes
// that order). Draco's own bool/Status results are translated into lfm::Status here.

#include "lfmformat/byte_cursor.h"
#include "lfmformat/chunk_codecs.h"
#include "lfmformat/model.h"

namespace lfm {

// Appends the GEOM body. geometry must hold ≥ 1 vertex and triangle with in-range indices.
Status encodeGeometry(const Geometry& geometry, ByteWriter& out);

// Decodes a GEOM body, checking Draco's counts and indices against the chunk header.
Status decodeGeometry(ByteReader& in, const ChunkDecodeContext& ctx, Geometry* out);

}  // namespace lfm

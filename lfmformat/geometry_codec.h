#pragma once
// The GEOM chunk: geometry as a Draco stream with sequential connectivity, so that decoding
// returns vertices and triangles in the order the writer had them (every other chunk indexes
// that order). Draco's own bool/Status results are translated into lfm::Status here.

#include "lfmformat/byte_cursor.h"
#include "lfmformat/chunk_codecs.h"
#include "lfmformat/model.h"

namespace lfm {

// Appends the GEOM body. geometry must hold ≥ 1 vertex and triangle with in-range indices.
// with_flags: write 1.2's flags (closed_oriented); false writes the field as 1.0/1.1's reserved 0.
Status encodeGeometry(const Geometry& geometry, ByteWriter& out, bool with_flags = true);

// Decodes a GEOM body, checking Draco's counts and indices against the chunk header.
Status decodeGeometry(ByteReader& in, const ChunkDecodeContext& ctx, Geometry* out);

}  // namespace lfm

namespace lfm {

// The geometry a reader gets back from a GEOM chunk written for `geometry` (at its
// position_quantization_bits): for 0 bits the same, else positions on Draco's grid. It is a
// fixed point: writing the result and reading it back gives it again bit for bit, so whoever
// fits maps to these positions (the converter) fits exactly what the renderer will draw, and
// re-writing a read file keeps its bytes. Fails (Unsupported) when Draco cannot hold the
// positions at that precision or no fixed point is reached.
Result<Geometry> storedGeometry(const Geometry& geometry);

}  // namespace lfm

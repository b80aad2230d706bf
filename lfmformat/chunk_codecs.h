#pragma once
// Encoders and decoders of the .lfm chunk bodies, one pair per chunk type (docs/lfm-format.md).
// Decoders check sizes and counts against the bytes that hold them before allocating, and check
// field ranges; rules that span chunks live in validate.h.

#include <string>
#include <vector>

#include "lfmformat/byte_cursor.h"
#include "lfmformat/model.h"

namespace lfm {

// newer_minor: the file's minor version is above this reader's, so reserved fields and trailing
// bytes may carry meaning and are tolerated.
// expected_*: the counts of GEOM and TERM, known when the 1.1 compact chunks are decoded (after
// every other chunk); 0 while unknown.
struct ChunkDecodeContext {
  bool newer_minor = false;
  bool compact_tables = false;  // the file is 1.1 or later: FRMC, DIFC, SRFC, VRFC may appear
  bool geometry_flags = false;  // the file is 1.2 or later: GEOM's u32 at offset 24 is its flags
  uint32_t expected_vertices = 0, expected_triangles = 0, expected_terms = 0;
};

Status decodeMeta(ByteReader& in, const ChunkDecodeContext& ctx, std::string* out);
void encodeMeta(const std::string& json, ByteWriter& out);

Status decodeFrames(ByteReader& in, const ChunkDecodeContext& ctx, std::vector<VertexFrame>* out);
void encodeFrames(const std::vector<VertexFrame>& frames, ByteWriter& out);

Status decodeSegments(ByteReader& in, const ChunkDecodeContext& ctx, std::vector<Segment>* out);
void encodeSegments(const std::vector<Segment>& segments, ByteWriter& out);

Status decodeTerms(ByteReader& in, const ChunkDecodeContext& ctx, std::vector<TermRecord>* out);
void encodeTerms(const std::vector<TermRecord>& terms, ByteWriter& out);

Status decodeAtlas(ByteReader& in, const ChunkDecodeContext& ctx, Atlas* out);
void encodeAtlas(const Atlas& atlas, ByteWriter& out);

// DIFF, SREF and VREF share one shape: two u32 counts, then rows of tile references.
// first_count / second_count name the counts ("triangle_count", …); expected_refs(a, b) is
// the number of references those counts imply.
struct TileRefTableShape {
  const char* first_count;
  const char* second_count;  // nullptr for DIFF, whose second u32 is reserved
  uint64_t refs_per_unit;    // DIFF 1 per triangle, SREF 3 per (term, triangle), VREF 1 per (term, vertex)
  const char* chunk = "";    // for errors: "SRFC"
};
Status decodeTileRefTable(ByteReader& in, const ChunkDecodeContext& ctx, const TileRefTableShape& shape,
                          uint32_t* first, uint32_t* second, std::vector<TileRef>* out);
void encodeTileRefTable(uint32_t first, uint32_t second, const std::vector<TileRef>& refs, ByteWriter& out);

}  // namespace lfm

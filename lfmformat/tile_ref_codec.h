#pragma once
// The compact tile-reference tables of .lfm 1.1 (DIFC, SRFC, VRFC): the same references as DIFF,
// SREF and VREF, split into an atlas plane (0 = no map, else atlas + 1) and a tile plane (the
// tile index, 0 for no map), each as the fewest whole bytes its largest value needs, stored as
// byte planes (all low bytes, then the next), the planes then compressed as one zstd frame.
//
// Decoding needs the table's counts from GEOM and TERM first (the reader decodes these chunks
// after all others): a compressed table's size says nothing about its counts, so the counts it
// declares must equal the trusted ones before anything is allocated.

#include <cstdint>
#include <vector>

#include "lfmformat/byte_cursor.h"
#include "lfmformat/chunk_codecs.h"
#include "lfmformat/model.h"

namespace lfm {

// Bits needed for values 0 … max_value (0 for max_value 0).
uint32_t bitsFor(uint64_t max_value);

// The table's header: first and second as in the 1.0 table (DIFC: second = 0, reserved).
void encodeTileRefTableCompact(uint32_t first, uint32_t second, const std::vector<TileRef>& refs, ByteWriter& out);

// expected_first / expected_second: the counts GEOM and TERM give (DIFC: triangles, unused);
// the references are expected_first × expected_second × shape.refs_per_unit.
Status decodeTileRefTableCompact(ByteReader& in, const ChunkDecodeContext& ctx, const TileRefTableShape& shape,
                                 uint32_t expected_first, uint32_t expected_second, std::vector<TileRef>* out);

}  // namespace lfm

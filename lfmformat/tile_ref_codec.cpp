#include "lfmformat/tile_ref_codec.h"

#include <algorithm>

#include "lfmformat/layout.h"
#include "lfmformat/zstd_frame.h"

namespace lfm {
namespace {

uint32_t bytesFor(uint32_t bits) { return (bits + 7) / 8; }

// A plane of values `bits` wide is ceil(bits / 8) byte planes: byte k of every value, k = 0 (the
// least significant) first. zstd codes bytes, so byte planes compress better than bit packing
// (12–30 % on the converter's files) while costing the same before compression.
void putPlane(const std::vector<uint32_t>& values, uint32_t bits, std::vector<uint8_t>& out) {
  for (uint32_t k = 0; k < bytesFor(bits); ++k)
    for (uint32_t v : values) out.push_back(uint8_t(v >> (8 * k)));
}

uint32_t getValue(const uint8_t* plane, uint64_t count, uint64_t index, uint32_t bits) {
  uint32_t v = 0;
  for (uint32_t k = 0; k < bytesFor(bits); ++k) v |= uint32_t(plane[k * count + index]) << (8 * k);
  return v;
}

}  // namespace

uint32_t bitsFor(uint64_t max_value) {
  uint32_t bits = 0;
  while (bits < 64 && (max_value >> bits) != 0) ++bits;
  return bits;
}

void encodeTileRefTableCompact(uint32_t first, uint32_t second, const std::vector<TileRef>& refs, ByteWriter& out) {
  std::vector<uint32_t> atlas(refs.size()), tile(refs.size());
  uint32_t max_atlas = 0, max_tile = 0;
  for (size_t i = 0; i < refs.size(); ++i) {
    if (refs[i].isNone()) continue;
    atlas[i] = refs[i].atlas + 1;
    tile[i] = refs[i].tile;
    max_atlas = std::max(max_atlas, atlas[i]);
    max_tile = std::max(max_tile, tile[i]);
  }
  const uint32_t atlas_bits = bitsFor(max_atlas), tile_bits = bitsFor(max_tile);
  std::vector<uint8_t> planes;
  putPlane(atlas, atlas_bits, planes);
  putPlane(tile, tile_bits, planes);
  const std::vector<uint8_t> packed = zstdCompress(planes);
  out.u32(first);
  out.u32(second);
  out.u32(layout::kTileRefEncodingBytePlanes);
  out.u32(atlas_bits | tile_bits << 8);  // u8 atlas_bits, u8 tile_bits, u8[2] reserved
  out.u64(planes.size());
  out.u64(packed.size());
  out.bytes(packed);
}

Status decodeTileRefTableCompact(ByteReader& in, const ChunkDecodeContext& ctx, const TileRefTableShape& shape,
                                 uint32_t expected_first, uint32_t expected_second, std::vector<TileRef>* out) {
  uint32_t first = 0, second = 0, encoding = 0;
  LFM_RETURN_IF_ERROR(in.readU32(shape.first_count, &first));
  if (first != expected_first)
    return in.error(shape.first_count, std::to_string(first) + ", expected " + std::to_string(expected_first));
  if (shape.second_count) {
    LFM_RETURN_IF_ERROR(in.readU32(shape.second_count, &second));
    if (second != expected_second)
      return in.error(shape.second_count, std::to_string(second) + ", expected " + std::to_string(expected_second));
  } else {
    expected_second = 1;
    LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", ctx.newer_minor));
  }
  LFM_RETURN_IF_ERROR(in.readU32("encoding", &encoding));
  if (encoding != layout::kTileRefEncodingBytePlanes)
    return in.error("encoding", std::to_string(encoding) + ", expected 1 (byte planes, zstd)");
  std::span<const uint8_t> widths;
  LFM_RETURN_IF_ERROR(in.readBytes("atlas_bits", 4, &widths));
  const uint32_t atlas_bits = widths[0], tile_bits = widths[1];
  if (atlas_bits > layout::kMaxAtlasCodeBits || tile_bits > layout::kMaxTileCodeBits)
    return in.error("atlas_bits", "atlas_bits " + std::to_string(atlas_bits) + " and tile_bits " +
                                      std::to_string(tile_bits) + ", expected at most 17 and 28");
  if ((widths[2] || widths[3]) && !ctx.newer_minor) return in.error("reserved", "expected zero");
  // Bounded: the counts equal GEOM's and TERM's (checked above), ≤ 64 × 2^26 × 3 references.
  const uint64_t count = uint64_t(expected_first) * expected_second * shape.refs_per_unit;
  const uint64_t atlas_bytes = count * bytesFor(atlas_bits);
  const uint64_t expected_packed = atlas_bytes + count * bytesFor(tile_bits);
  uint64_t packed_size = 0, compressed_size = 0;
  LFM_RETURN_IF_ERROR(in.readU64("packed_size", &packed_size));
  if (packed_size != expected_packed)
    return in.error("packed_size", std::to_string(packed_size) + ", expected " + std::to_string(expected_packed) +
                                       " for " + std::to_string(count) + " references of " +
                                       std::to_string(atlas_bits) + " + " + std::to_string(tile_bits) + " bits");
  LFM_RETURN_IF_ERROR(in.readU64("compressed_size", &compressed_size));
  if (compressed_size != in.remaining() && !(ctx.newer_minor && compressed_size < in.remaining()))
    return in.error("compressed_size", std::to_string(compressed_size) + ", expected the " +
                                           std::to_string(in.remaining()) + " bytes left in the chunk");
  const uint64_t data_offset = in.fileOffset();
  std::vector<uint8_t> planes;
  LFM_RETURN_IF_ERROR(zstdDecompressExact(in, "references", compressed_size, packed_size, &planes));
  auto where = [&](const std::string& what) {
    return invalidData(std::string(shape.chunk) + " at offset " + std::to_string(data_offset) +
                       " (zstd frame): " + what);
  };
  const uint8_t* atlas_plane = planes.data();
  const uint8_t* tile_plane = planes.data() + atlas_bytes;
  out->resize(count);
  uint32_t max_atlas = 0, max_tile = 0;
  for (uint64_t i = 0; i < count; ++i) {
    const uint32_t a = getValue(atlas_plane, count, i, atlas_bits), t = getValue(tile_plane, count, i, tile_bits);
    if (a == 0) {
      if (t != 0)
        return where("reference " + std::to_string(i) + ": no map (atlas code 0) but tile code " + std::to_string(t) +
                     ", expected 0");
      (*out)[i] = TileRef{};
      continue;
    }
    max_atlas = std::max(max_atlas, a);
    max_tile = std::max(max_tile, t);
    (*out)[i] = TileRef{a - 1, t};
  }
  // The widths are the fewest bits the values need, so that a table has one encoding.
  if (bitsFor(max_atlas) != atlas_bits || bitsFor(max_tile) != tile_bits)
    return where("atlas_bits " + std::to_string(atlas_bits) + " and tile_bits " + std::to_string(tile_bits) +
                 ", but the values need " + std::to_string(bitsFor(max_atlas)) + " and " +
                 std::to_string(bitsFor(max_tile)));
  return Status::ok();
}

}  // namespace lfm

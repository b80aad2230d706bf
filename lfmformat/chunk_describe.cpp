#include "lfmformat/chunk_describe.h"

#include "lfmformat/byte_cursor.h"
#include "lfmformat/layout.h"

namespace lfm {
namespace {

uint32_t u32At(std::span<const uint8_t> p, size_t at) { return at + 4 <= p.size() ? loadU32(p.data() + at) : 0; }
uint64_t u64At(std::span<const uint8_t> p, size_t at) { return at + 8 <= p.size() ? loadU64(p.data() + at) : 0; }

std::string zstdSizes(std::span<const uint8_t> p) {
  return "zstd " + std::to_string(u64At(p, 16)) + " B -> " + std::to_string(u64At(p, 24)) + " B";
}

}  // namespace

std::string describeChunkEncoding(uint32_t type, std::span<const uint8_t> p) {
  switch (type) {
    case layout::kTagMeta: return "JSON";
    case layout::kTagGeometry: {
      if (p.size() < layout::kGeometryHeaderSize) return "?";
      const uint32_t bits = u32At(p, 12);
      const bool closed = u32At(p, layout::kGeometryOffFlags) & layout::kGeometryFlagClosedOriented;
      return std::string("Draco sequential, ") + (bits ? std::to_string(bits) + "-bit positions" : "lossless f32") +
             (closed ? ", closed_oriented" : "");
    }
    case layout::kTagFrames: return "f32 x 9 (1.0)";
    case layout::kTagSegments:
    case layout::kTagTerms: return "records";
    case layout::kTagAtlas: {
      const uint32_t format = u32At(p, 4);
      return format == 1 ? "BC1" : format == 2 ? "RGBA8" : format == 3 ? "RGBA16F" : "?";
    }
    case layout::kTagDiffuse:
    case layout::kTagSurfaceRefs:
    case layout::kTagViewRefs: return "u32 atlas, u32 tile (1.0)";
    case layout::kTagFramesCompact:
      if (p.size() < layout::kCompactHeaderSize) return "?";
      return "octahedral u16 x 3, " + zstdSizes(p);
    case layout::kTagDiffuseCompact:
    case layout::kTagSurfaceRefsCompact:
    case layout::kTagViewRefsCompact:
      if (p.size() < layout::kCompactHeaderSize) return "?";
      return "byte planes " + std::to_string(p[12]) + "+" + std::to_string(p[13]) + " bits, " + zstdSizes(p);
    default: return "unknown";
  }
}

}  // namespace lfm

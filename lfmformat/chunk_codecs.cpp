#include "lfmformat/chunk_codecs.h"

#include "lfmformat/layout.h"

namespace lfm {
namespace {

// The bytes after the last field a 1.0 reader knows: tolerated only in files from a newer minor.
Status expectEnd(ByteReader& in, const ChunkDecodeContext& ctx) {
  if (in.remaining() != 0 && !ctx.newer_minor)
    return in.error("end of chunk", std::to_string(in.remaining()) + " unexpected trailing bytes");
  return Status::ok();
}

// count × record_size must be exactly the bytes left (more only from a newer minor version).
Status checkTableSize(ByteReader& in, const ChunkDecodeContext& ctx, const char* what, uint64_t count,
                      uint64_t record_size) {
  uint64_t bytes = 0;
  if (!checkedMul(count, record_size, &bytes) || bytes > in.remaining() ||
      (bytes != in.remaining() && !ctx.newer_minor))
    return in.error(what, std::to_string(count) + " records of " + std::to_string(record_size) +
                              " bytes do not match the " + std::to_string(in.remaining()) + " bytes left");
  return Status::ok();
}

Status readVec3(ByteReader& in, const char* field, Vec3* v) {
  LFM_RETURN_IF_ERROR(in.readFiniteF32(field, &v->x));
  LFM_RETURN_IF_ERROR(in.readFiniteF32(field, &v->y));
  return in.readFiniteF32(field, &v->z);
}
void writeVec3(ByteWriter& out, const Vec3& v) {
  out.f32(v.x);
  out.f32(v.y);
  out.f32(v.z);
}

Status readScaleBias(ByteReader& in, const char* field, ScaleBias* sb) {
  for (float& s : sb->scale) LFM_RETURN_IF_ERROR(in.readFiniteF32(field, &s));
  for (float& b : sb->bias) LFM_RETURN_IF_ERROR(in.readFiniteF32(field, &b));
  return Status::ok();
}
void writeScaleBias(ByteWriter& out, const ScaleBias& sb) {
  for (float s : sb.scale) out.f32(s);
  for (float b : sb.bias) out.f32(b);
}

// Reads a u32 enum field whose valid values are 0 … count-1 (or first … first+count-1).
template <typename Enum>
Status readEnum(ByteReader& in, const char* field, uint32_t first, uint32_t count, Enum* out) {
  uint32_t v = 0;
  LFM_RETURN_IF_ERROR(in.readU32(field, &v));
  if (v < first || v >= first + count) {
    return in.error(field, "is " + std::to_string(v) + ", expected " + std::to_string(first) + " … " +
                               std::to_string(first + count - 1));
  }
  *out = static_cast<Enum>(v);
  return Status::ok();
}

Status readRange(ByteReader& in, const char* field, uint32_t lo, uint32_t hi, uint32_t* out) {
  LFM_RETURN_IF_ERROR(in.readU32(field, out));
  if (*out < lo || *out > hi)
    return in.error(field,
                    "is " + std::to_string(*out) + ", expected " + std::to_string(lo) + " … " + std::to_string(hi));
  return Status::ok();
}

bool isValidUtf8(std::span<const uint8_t> s) {
  static const uint32_t kMinForLength[4] = {0, 0x80, 0x800, 0x10000};  // rejects overlong forms
  for (size_t i = 0; i < s.size();) {
    uint8_t c = s[i];
    size_t extra = 0;
    uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3, cp = c & 0x07;
    } else {
      return false;
    }
    if (extra >= s.size() - i) return false;
    for (size_t k = 1; k <= extra; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return false;
      cp = cp << 6 | (s[i + k] & 0x3F);
    }
    if (cp < kMinForLength[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += extra + 1;
  }
  return true;
}

}  // namespace

Status decodeMeta(ByteReader& in, const ChunkDecodeContext&, std::string* out) {
  std::span<const uint8_t> text;
  LFM_RETURN_IF_ERROR(in.readBytes("json", in.remaining(), &text));
  for (uint8_t c : text)
    if (c == 0) return in.error("json", "contains a NUL byte, expected UTF-8 JSON text");
  if (!isValidUtf8(text)) return in.error("json", "is not valid UTF-8");
  size_t first = 0, last = text.size();
  auto space = [](uint8_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (first < last && space(text[first])) ++first;
  while (last > first && space(text[last - 1])) --last;
  if (first == last || text[first] != '{' || text[last - 1] != '}')
    return in.error("json", "expected a JSON object ({ … })");
  out->assign(text.begin(), text.end());
  return Status::ok();
}

void encodeMeta(const std::string& json, ByteWriter& out) {
  out.bytes({reinterpret_cast<const uint8_t*>(json.data()), json.size()});
}

Status decodeFrames(ByteReader& in, const ChunkDecodeContext& ctx, std::vector<VertexFrame>* out) {
  uint32_t count = 0;
  LFM_RETURN_IF_ERROR(readRange(in, "vertex_count", 1, layout::kMaxVertices, &count));
  LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", ctx.newer_minor));
  LFM_RETURN_IF_ERROR(checkTableSize(in, ctx, "vertex_count", count, layout::kFrameFloats * 4));
  out->resize(count);
  for (VertexFrame& f : *out) {
    LFM_RETURN_IF_ERROR(readVec3(in, "tangent", &f.tangent));
    LFM_RETURN_IF_ERROR(readVec3(in, "bitangent", &f.bitangent));
    LFM_RETURN_IF_ERROR(readVec3(in, "normal", &f.normal));
  }
  return expectEnd(in, ctx);
}

void encodeFrames(const std::vector<VertexFrame>& frames, ByteWriter& out) {
  out.u32(static_cast<uint32_t>(frames.size()));
  out.u32(0);
  for (const VertexFrame& f : frames) {
    writeVec3(out, f.tangent);
    writeVec3(out, f.bitangent);
    writeVec3(out, f.normal);
  }
}

// A table of versioned records: count (1 … max_count), record_size (the size this version
// writes; larger only in a newer minor version's file), then count records. Each is read by
// read_record(record) and then skipped to its end, so a newer minor's extra fields are ignored.
template <typename Record, typename ReadRecord>
Status readRecordTable(ByteReader& in, const ChunkDecodeContext& ctx, const char* count_field, uint32_t max_count,
                       uint32_t current_record_size, std::vector<Record>* out, ReadRecord read_record) {
  uint32_t count = 0, record_size = 0;
  LFM_RETURN_IF_ERROR(readRange(in, count_field, 1, max_count, &count));
  LFM_RETURN_IF_ERROR(readRange(in, "record_size", current_record_size,
                                ctx.newer_minor ? 1u << 20 : current_record_size, &record_size));
  LFM_RETURN_IF_ERROR(checkTableSize(in, ctx, count_field, count, record_size));
  out->resize(count);
  for (Record& record : *out) {
    const uint64_t start = in.position();
    LFM_RETURN_IF_ERROR(read_record(record));
    LFM_RETURN_IF_ERROR(in.seek("record", start + record_size));
  }
  return expectEnd(in, ctx);
}

Status decodeSegments(ByteReader& in, const ChunkDecodeContext& ctx, std::vector<Segment>* out) {
  return readRecordTable(
      in, ctx, "segment_count", layout::kMaxTriangles, layout::kSegmentRecordSize, out, [&](Segment& s) {
        LFM_RETURN_IF_ERROR(in.readU32("first_triangle", &s.first_triangle));
        LFM_RETURN_IF_ERROR(readRange(in, "triangle_count", 1, layout::kMaxTriangles, &s.triangle_count));
        LFM_RETURN_IF_ERROR(readRange(in, "term_count", 0, layout::kMaxTerms, &s.term_count));
        LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", ctx.newer_minor));
        LFM_RETURN_IF_ERROR(readVec3(in, "bounds_min", &s.bounds_min));
        return readVec3(in, "bounds_max", &s.bounds_max);
      });
}

void encodeSegments(const std::vector<Segment>& segments, ByteWriter& out) {
  out.u32(static_cast<uint32_t>(segments.size()));
  out.u32(layout::kSegmentRecordSize);
  for (const Segment& s : segments) {
    out.u32(s.first_triangle);
    out.u32(s.triangle_count);
    out.u32(s.term_count);
    out.u32(0);
    writeVec3(out, s.bounds_min);
    writeVec3(out, s.bounds_max);
  }
}

Status decodeTerms(ByteReader& in, const ChunkDecodeContext& ctx, std::vector<TermRecord>* out) {
  return readRecordTable(in, ctx, "term_count", layout::kMaxTerms, layout::kTermRecordSize, out, [&](TermRecord& t) {
    LFM_RETURN_IF_ERROR(readEnum(in, "method", 0, 2, &t.method));
    LFM_RETURN_IF_ERROR(readEnum(in, "view_parameterisation", 0, 2, &t.view_parameterisation));
    LFM_RETURN_IF_ERROR(readEnum(in, "view_projection", 0, 3, &t.view_projection));
    LFM_RETURN_IF_ERROR(readRange(in, "view_resolution", 1, layout::kMaxMapResolution, &t.view_resolution));
    LFM_RETURN_IF_ERROR(readRange(in, "surface_resolution", 1, layout::kMaxMapResolution, &t.surface_resolution));
    LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", ctx.newer_minor));
    LFM_RETURN_IF_ERROR(readScaleBias(in, "surface scale/bias", &t.surface));
    return readScaleBias(in, "view scale/bias", &t.view);
  });
}

void encodeTerms(const std::vector<TermRecord>& terms, ByteWriter& out) {
  out.u32(static_cast<uint32_t>(terms.size()));
  out.u32(layout::kTermRecordSize);
  for (const TermRecord& t : terms) {
    out.u32(static_cast<uint32_t>(t.method));
    out.u32(static_cast<uint32_t>(t.view_parameterisation));
    out.u32(static_cast<uint32_t>(t.view_projection));
    out.u32(t.view_resolution);
    out.u32(t.surface_resolution);
    out.u32(0);
    writeScaleBias(out, t.surface);
    writeScaleBias(out, t.view);
  }
}

Status decodeAtlas(ByteReader& in, const ChunkDecodeContext& ctx, Atlas* out) {
  Atlas& a = *out;
  uint32_t scale_bias_count = 0;
  uint64_t texel_offset = 0, texel_bytes = 0, scale_bias_offset = 0;
  LFM_RETURN_IF_ERROR(readEnum(in, "usage", 0, 3, &a.usage));
  LFM_RETURN_IF_ERROR(readEnum(in, "format", 1, 3, &a.format));
  LFM_RETURN_IF_ERROR(readRange(in, "width", 1, layout::kMaxAtlasDimension, &a.width));
  LFM_RETURN_IF_ERROR(readRange(in, "height", 1, layout::kMaxAtlasDimension, &a.height));
  LFM_RETURN_IF_ERROR(readRange(in, "tile_width", 1, a.width, &a.tile_width));
  LFM_RETURN_IF_ERROR(readRange(in, "tile_height", 1, a.height, &a.tile_height));
  LFM_RETURN_IF_ERROR(readRange(in, "tile_count", 1, a.tileColumns() * (a.height / a.tile_height), &a.tile_count));
  LFM_RETURN_IF_ERROR(in.readU32("gutter", &a.gutter));
  LFM_RETURN_IF_ERROR(in.readU32("scale_bias_count", &scale_bias_count));
  if (scale_bias_count != 0 && scale_bias_count != a.tile_count)
    return in.error("scale_bias_count", "is " + std::to_string(scale_bias_count) + ", expected 0 or tile_count " +
                                            std::to_string(a.tile_count));
  LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", ctx.newer_minor));
  LFM_RETURN_IF_ERROR(in.readU64("texel_offset", &texel_offset));
  LFM_RETURN_IF_ERROR(in.readU64("texel_bytes", &texel_bytes));
  LFM_RETURN_IF_ERROR(in.readU64("scale_bias_offset", &scale_bias_offset));
  bool offset_ok = ctx.newer_minor ? texel_offset >= layout::kAtlasHeaderSize && texel_offset % 64 == 0
                                   : texel_offset == layout::kAtlasHeaderSize;
  if (!offset_ok) return in.error("texel_offset", "is " + std::to_string(texel_offset) + ", expected 64");
  uint64_t expected_texels = texelBytes(a.format, a.width, a.height);
  if (texel_bytes != expected_texels)
    return in.error("texel_bytes", "is " + std::to_string(texel_bytes) + ", expected " +
                                       std::to_string(expected_texels) + " for this format and size");
  if (scale_bias_offset != texel_offset + texel_bytes)
    return in.error("scale_bias_offset", "is " + std::to_string(scale_bias_offset) + ", expected " +
                                             std::to_string(texel_offset + texel_bytes));
  std::span<const uint8_t> texels;
  LFM_RETURN_IF_ERROR(in.seek("texel_offset", texel_offset));
  LFM_RETURN_IF_ERROR(in.readBytes("texels", texel_bytes, &texels));
  LFM_RETURN_IF_ERROR(checkTableSize(in, ctx, "scale_bias_count", scale_bias_count, layout::kScaleBiasSize));
  a.texels.assign(texels.begin(), texels.end());
  a.tile_scale_bias.resize(scale_bias_count);
  for (ScaleBias& sb : a.tile_scale_bias) LFM_RETURN_IF_ERROR(readScaleBias(in, "tile scale/bias", &sb));
  return expectEnd(in, ctx);
}

void encodeAtlas(const Atlas& a, ByteWriter& out) {
  out.u32(static_cast<uint32_t>(a.usage));
  out.u32(static_cast<uint32_t>(a.format));
  out.u32(a.width);
  out.u32(a.height);
  out.u32(a.tile_width);
  out.u32(a.tile_height);
  out.u32(a.tile_count);
  out.u32(a.gutter);
  out.u32(static_cast<uint32_t>(a.tile_scale_bias.size()));
  out.u32(0);
  out.u64(layout::kAtlasHeaderSize);
  out.u64(a.texels.size());
  out.u64(layout::kAtlasHeaderSize + a.texels.size());
  out.bytes(a.texels);
  for (const ScaleBias& sb : a.tile_scale_bias) writeScaleBias(out, sb);
}

Status decodeTileRefTable(ByteReader& in, const ChunkDecodeContext& ctx, const TileRefTableShape& shape,
                          uint32_t* first, uint32_t* second, std::vector<TileRef>* out) {
  LFM_RETURN_IF_ERROR(in.readU32(shape.first_count, first));
  if (shape.second_count) {
    LFM_RETURN_IF_ERROR(in.readU32(shape.second_count, second));
  } else {
    *second = 1;
    LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", ctx.newer_minor));
  }
  uint64_t count = 0;
  if (!checkedMul(uint64_t(*first) * *second, shape.refs_per_unit, &count))
    return in.error(shape.first_count, "reference count overflows");
  LFM_RETURN_IF_ERROR(checkTableSize(in, ctx, shape.first_count, count, layout::kTileRefSize));
  out->resize(count);
  for (TileRef& r : *out) {
    LFM_RETURN_IF_ERROR(in.readU32("atlas", &r.atlas));
    LFM_RETURN_IF_ERROR(in.readU32("tile", &r.tile));
  }
  return expectEnd(in, ctx);
}

void encodeTileRefTable(uint32_t first, uint32_t second, const std::vector<TileRef>& refs, ByteWriter& out) {
  out.u32(first);
  out.u32(second);
  for (const TileRef& r : refs) {
    out.u32(r.atlas);
    out.u32(r.tile);
  }
}

}  // namespace lfm

#include "lfmformat/writer.h"

#include <algorithm>

#include "lfmformat/byte_cursor.h"
#include "lfmformat/chunk_codecs.h"
#include "lfmformat/crc32.h"
#include "lfmformat/frame_codec.h"
#include "lfmformat/geometry_codec.h"
#include "lfmformat/layout.h"
#include "lfmformat/tile_ref_codec.h"
#include "lfmformat/validate.h"

namespace lfm {
namespace {

struct PendingChunk {
  uint32_t type;
  bool required;
  std::vector<uint8_t> payload;
};

template <typename Encode>
void addChunk(std::vector<PendingChunk>& chunks, uint32_t type, bool required, Encode encode) {
  ByteWriter w;
  encode(w);
  chunks.push_back({type, required, std::move(w.buffer())});
}

// Chunk order puts what a viewer needs first (geometry, diffuse) ahead of term data, so a
// progressive loader can show the object early.
Status encodeChunks(const LfmFile& f, bool legacy, uint16_t minor, std::vector<PendingChunk>* chunks) {
  const uint32_t terms = uint32_t(f.terms.size()), vertices = f.geometry.vertexCount();
  const uint32_t triangles = f.geometry.triangleCount();
  if (!f.metadata_json.empty())
    addChunk(*chunks, layout::kTagMeta, false, [&](ByteWriter& w) { encodeMeta(f.metadata_json, w); });
  ByteWriter geometry;
  // GEOM's flags exist from 1.2 on; an older file keeps the field reserved (0).
  LFM_RETURN_IF_ERROR(encodeGeometry(f.geometry, geometry, minor >= layout::kGeometryFlagsMinorVersion));
  chunks->push_back({layout::kTagGeometry, true, std::move(geometry.buffer())});
  // The tables in 1.1's compact encodings, or (legacy) 1.0's.
  auto table = [&](uint32_t tag_1_0, uint32_t tag_1_1, uint32_t first, uint32_t second,
                   const std::vector<TileRef>& refs) {
    if (legacy)
      addChunk(*chunks, tag_1_0, true, [&](ByteWriter& w) { encodeTileRefTable(first, second, refs, w); });
    else
      addChunk(*chunks, tag_1_1, true, [&](ByteWriter& w) { encodeTileRefTableCompact(first, second, refs, w); });
  };
  if (!f.frames.empty()) {
    // FRMC only when it holds every frame exactly, so that writing never changes a model: frames
    // from the converter are stored frames already; others (a 1.0 file's) stay f32.
    const bool exact = std::all_of(f.frames.begin(), f.frames.end(),
                                   [](const VertexFrame& frame) { return storedFrame(frame) == frame; });
    if (legacy || !exact)
      addChunk(*chunks, layout::kTagFrames, true, [&](ByteWriter& w) { encodeFrames(f.frames, w); });
    else
      addChunk(*chunks, layout::kTagFramesCompact, true, [&](ByteWriter& w) { encodeFramesCompact(f.frames, w); });
  }
  if (!f.segments.empty())
    addChunk(*chunks, layout::kTagSegments, true, [&](ByteWriter& w) { encodeSegments(f.segments, w); });
  if (!f.diffuse.empty()) table(layout::kTagDiffuse, layout::kTagDiffuseCompact, triangles, 0, f.diffuse);
  if (!f.terms.empty()) {
    addChunk(*chunks, layout::kTagTerms, true, [&](ByteWriter& w) { encodeTerms(f.terms, w); });
    table(layout::kTagSurfaceRefs, layout::kTagSurfaceRefsCompact, terms, triangles, f.surface_refs);
    table(layout::kTagViewRefs, layout::kTagViewRefsCompact, terms, vertices, f.view_refs);
  }
  for (const Atlas& a : f.atlases)
    addChunk(*chunks, layout::kTagAtlas, true, [&](ByteWriter& w) { encodeAtlas(a, w); });
  return Status::ok();
}

uint64_t alignUp(uint64_t v) {
  return (v + layout::kChunkAlignment - 1) / layout::kChunkAlignment * layout::kChunkAlignment;
}

}  // namespace

Result<std::vector<uint8_t>> serializeLfm(const LfmFile& file, const WriteOptions& options) {
  LFM_RETURN_IF_ERROR(validateModel(file));
  const uint16_t minor = options.minor_version_override ? options.minor_version_override
                         : options.legacy_1_0           ? uint16_t(0)
                                                        : layout::kMinorVersion;
  std::vector<PendingChunk> chunks;
  LFM_RETURN_IF_ERROR(encodeChunks(file, options.legacy_1_0, minor, &chunks));
  for (const ExtraChunk& extra : options.extra_chunks) chunks.push_back({extra.type, extra.required, extra.payload});
  if (chunks.size() > layout::kMaxChunkCount) return invalidArgument("more than 65536 chunks");

  // Layout: header, directory, then each chunk at the next multiple of 64.
  const uint64_t directory_offset = layout::kHeaderSize;
  std::vector<uint64_t> offsets;
  uint64_t end = directory_offset + chunks.size() * layout::kEntrySize;
  for (const PendingChunk& c : chunks) {
    offsets.push_back(alignUp(end));
    end = offsets.back() + c.payload.size();
  }
  std::vector<uint8_t> out(end, 0);
  for (size_t i = 0; i < chunks.size(); ++i) {
    uint8_t* entry = &out[directory_offset + i * layout::kEntrySize];
    storeU32(entry + layout::kEntOffType, chunks[i].type);
    storeU32(entry + layout::kEntOffFlags, chunks[i].required ? layout::kChunkFlagRequired : 0);
    storeU64(entry + layout::kEntOffOffset, offsets[i]);
    storeU64(entry + layout::kEntOffSize, chunks[i].payload.size());
    storeU32(entry + layout::kEntOffCrc, crc32(chunks[i].payload));
    std::copy(chunks[i].payload.begin(), chunks[i].payload.end(), out.begin() + offsets[i]);
  }
  std::copy(layout::kMagic.begin(), layout::kMagic.end(), out.begin());
  const uint32_t versions = uint32_t(layout::kMajorVersion) | uint32_t(minor) << 16;
  storeU32(&out[layout::kOffMajor], versions);
  storeU32(&out[layout::kOffHeaderSize], layout::kHeaderSize);
  storeU32(&out[layout::kOffEntrySize], layout::kEntrySize);
  storeU32(&out[layout::kOffChunkCount], uint32_t(chunks.size()));
  storeU64(&out[layout::kOffDirectoryOffset], directory_offset);
  storeU64(&out[layout::kOffFileSize], end);
  storeU32(&out[layout::kOffDirectoryCrc], crc32({out.data() + directory_offset, chunks.size() * layout::kEntrySize}));
  storeU32(&out[layout::kOffHeaderCrc], crc32({out.data(), layout::kOffHeaderCrc}));
  return out;
}

Status writeLfmFile(const std::string& path, const LfmFile& file, const WriteOptions& options,
                    const WriteFaultInjection* fault) {
  LFM_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, serializeLfm(file, options));
  return writeFileAtomically(path, bytes, fault);
}

}  // namespace lfm

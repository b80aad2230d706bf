#include "lfmformat/reader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>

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

Status headerError(const std::string& what) { return invalidData("header: " + what); }

Status checkHeader(std::span<const uint8_t> file, const ReadOptions& options, FileDirectory* dir, uint32_t* entry_size,
                   uint64_t* directory_offset, uint32_t* directory_crc) {
  if (file.size() < layout::kHeaderSize)
    return headerError("file is " + std::to_string(file.size()) + " bytes, shorter than the 64-byte header");
  if (std::memcmp(file.data(), layout::kMagic.data(), layout::kMagic.size()) != 0)
    return headerError("offset 0: bad magic, not an .lfm file (or mangled by a text-mode transfer)");
  ByteReader in(file.subspan(0, layout::kHeaderSize), 0, "header");
  uint32_t header_size = 0, chunk_count = 0, header_crc = 0;
  LFM_RETURN_IF_ERROR(in.seek("magic", layout::kOffMajor));
  LFM_RETURN_IF_ERROR(in.readU16("major_version", &dir->major_version));
  LFM_RETURN_IF_ERROR(in.readU16("minor_version", &dir->minor_version));
  // The version decides how to read the rest, so it is judged before the CRC: a future
  // major version may have moved the CRC itself.
  if (dir->major_version != layout::kMajorVersion)
    return {StatusCode::Unsupported, "header at offset 8: file is .lfm version " + std::to_string(dir->major_version) +
                                         "." + std::to_string(dir->minor_version) +
                                         "; this reader supports major version 1 (1.0 and later minor versions)"};
  const bool newer_minor = dir->minor_version > layout::kMinorVersion;
  uint32_t stored_header_crc = loadU32(file.data() + layout::kOffHeaderCrc);
  if (options.verify_checksums && crc32(file.subspan(0, layout::kOffHeaderCrc)) != stored_header_crc)
    return headerError("offset 60: header_crc32 does not match the header bytes (corrupt header)");
  LFM_RETURN_IF_ERROR(in.readU32("header_size", &header_size));
  LFM_RETURN_IF_ERROR(in.readU32("directory_entry_size", entry_size));
  LFM_RETURN_IF_ERROR(in.readU32("chunk_count", &chunk_count));
  LFM_RETURN_IF_ERROR(in.readU64("directory_offset", directory_offset));
  LFM_RETURN_IF_ERROR(in.readU64("file_size", &dir->file_size));
  LFM_RETURN_IF_ERROR(in.readReservedU32("flags", newer_minor));
  LFM_RETURN_IF_ERROR(in.readU32("directory_crc32", directory_crc));
  for (int i = 0; i < 3; ++i) LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", newer_minor));
  LFM_RETURN_IF_ERROR(in.readU32("header_crc32", &header_crc));
  if (header_size < layout::kHeaderSize || (header_size != layout::kHeaderSize && !newer_minor))
    return headerError("offset 12: header_size " + std::to_string(header_size) + ", expected 64");
  if (*entry_size < layout::kEntrySize || (*entry_size != layout::kEntrySize && !newer_minor) || *entry_size > 4096)
    return headerError("offset 16: directory_entry_size " + std::to_string(*entry_size) + ", expected 32");
  if (chunk_count < 1 || chunk_count > layout::kMaxChunkCount)
    return headerError("offset 20: chunk_count " + std::to_string(chunk_count) + ", expected 1 … 65536");
  if (dir->file_size != file.size())
    return headerError("offset 32: file_size says " + std::to_string(dir->file_size) + " bytes but the file has " +
                       std::to_string(file.size()) + " (truncated or padded)");
  uint64_t directory_bytes = uint64_t(chunk_count) * *entry_size, directory_end = 0;
  if (*directory_offset < header_size || *directory_offset % 8 ||
      !checkedAdd(*directory_offset, directory_bytes, &directory_end) || directory_end > file.size())
    return headerError("offset 24: directory_offset " + std::to_string(*directory_offset) + " with " +
                       std::to_string(chunk_count) + " entries does not fit between the header and the end of file");
  dir->chunks.resize(chunk_count);  // bounded: chunk_count × entry_size bytes exist in the file
  return Status::ok();
}

Status checkZeros(std::span<const uint8_t> file, uint64_t from, uint64_t to, const char* what) {
  for (uint64_t i = from; i < to; ++i)
    if (file[i] != 0)
      return invalidData("padding at offset " + std::to_string(i) + " " + what + ": expected zero bytes");
  return Status::ok();
}

Status readEntries(std::span<const uint8_t> file, const ReadOptions& options, uint32_t entry_size,
                   uint64_t directory_offset, uint32_t directory_crc, FileDirectory* dir) {
  const bool newer_minor = dir->minor_version > layout::kMinorVersion;
  const uint64_t directory_bytes = uint64_t(dir->chunks.size()) * entry_size;
  std::span<const uint8_t> bytes = file.subspan(directory_offset, directory_bytes);
  if (options.verify_checksums && crc32(bytes) != directory_crc)
    return invalidData("directory at offset " + std::to_string(directory_offset) +
                       ": directory_crc32 does not match the directory bytes (corrupt directory)");
  LFM_RETURN_IF_ERROR(checkZeros(file, layout::kHeaderSize, directory_offset, "before the directory"));
  uint64_t previous_end = directory_offset + directory_bytes;
  for (size_t i = 0; i < dir->chunks.size(); ++i) {
    ChunkEntry& e = dir->chunks[i];
    ByteReader in(bytes.subspan(i * entry_size, entry_size), directory_offset + i * entry_size,
                  "directory entry " + std::to_string(i));
    LFM_RETURN_IF_ERROR(in.readU32("type", &e.type));
    LFM_RETURN_IF_ERROR(in.readU32("flags", &e.flags));
    if (e.flags & ~layout::kChunkFlagRequired && !newer_minor)
      return in.error("flags", "unknown flag bits " + std::to_string(e.flags) + " (only bit 0, required, is defined)");
    LFM_RETURN_IF_ERROR(in.readU64("offset", &e.offset));
    LFM_RETURN_IF_ERROR(in.readU64("size", &e.size));
    LFM_RETURN_IF_ERROR(in.readU32("crc32", &e.crc32));
    LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", newer_minor));
    uint64_t end = 0;
    if (e.offset % layout::kChunkAlignment || e.offset < previous_end || !checkedAdd(e.offset, e.size, &end) ||
        end > file.size())
      return in.error("offset", "chunk " + e.typeName() + " at " + std::to_string(e.offset) + " size " +
                                    std::to_string(e.size) + ": expected a 64-byte aligned offset at or after " +
                                    std::to_string(previous_end) + " and an end within the " +
                                    std::to_string(file.size()) + "-byte file");
    LFM_RETURN_IF_ERROR(checkZeros(file, previous_end, e.offset, ("before chunk " + e.typeName()).c_str()));
    previous_end = end;
  }
  return checkZeros(file, previous_end, file.size(), "after the last chunk");
}

// The counts a DIFF, SREF or VREF header declares, checked against GEOM and TERM once all
// chunks are in (a product check alone would let (2 terms, 8 triangles) pass as (8, 2)).
struct DeclaredCounts {
  uint32_t first = 0, second = 0;
};

// Decoded chunks and where they were, gathered before the cross-chunk checks.
struct Decoded {
  LfmFile file;
  ChunkOffsets offsets;
  std::set<uint32_t> seen;
  DeclaredCounts diffuse, surface_refs, view_refs;
  // 1.1 compact chunks, decoded once GEOM and TERM are in (their counts bound the allocation).
  std::vector<std::pair<ChunkEntry, std::span<const uint8_t>>> compact;
};

bool isCompactTag(uint32_t type) {
  return type == layout::kTagFramesCompact || type == layout::kTagDiffuseCompact ||
         type == layout::kTagSurfaceRefsCompact || type == layout::kTagViewRefsCompact;
}

// A table's 1.0 form and its 1.1 compact form are one table: at most one of them per file.
uint32_t tableOf(uint32_t type) {
  switch (type) {
    case layout::kTagFramesCompact: return layout::kTagFrames;
    case layout::kTagDiffuseCompact: return layout::kTagDiffuse;
    case layout::kTagSurfaceRefsCompact: return layout::kTagSurfaceRefs;
    case layout::kTagViewRefsCompact: return layout::kTagViewRefs;
    default: return type;
  }
}

Status expectCount(const char* chunk, uint64_t offset, const char* field, uint32_t declared, uint64_t expected) {
  if (declared == expected) return Status::ok();
  return invalidData(std::string(chunk) + " at offset " + std::to_string(offset) + ": " + field + " " +
                     std::to_string(declared) + ", expected " + std::to_string(expected));
}

Status checkDeclaredCounts(const Decoded& d) {
  const LfmFile& f = d.file;
  const ChunkOffsets& o = d.offsets;
  const uint32_t triangles = f.geometry.triangleCount(), vertices = f.geometry.vertexCount();
  if (d.seen.count(layout::kTagDiffuse))
    LFM_RETURN_IF_ERROR(expectCount("DIFF", o.diffuse, "triangle_count", d.diffuse.first, triangles));
  if (d.seen.count(layout::kTagSurfaceRefs)) {
    LFM_RETURN_IF_ERROR(expectCount("SREF", o.surface_refs, "term_count", d.surface_refs.first, f.terms.size()));
    LFM_RETURN_IF_ERROR(expectCount("SREF", o.surface_refs + 4, "triangle_count", d.surface_refs.second, triangles));
  }
  if (d.seen.count(layout::kTagViewRefs)) {
    LFM_RETURN_IF_ERROR(expectCount("VREF", o.view_refs, "term_count", d.view_refs.first, f.terms.size()));
    LFM_RETURN_IF_ERROR(expectCount("VREF", o.view_refs + 4, "vertex_count", d.view_refs.second, vertices));
  }
  return Status::ok();
}

Status decodeChunk(const ChunkEntry& e, std::span<const uint8_t> payload, const ChunkDecodeContext& ctx, Decoded* d) {
  ByteReader in(payload, e.offset, e.typeName());
  LfmFile& f = d->file;
  if (e.type != layout::kTagAtlas && !d->seen.insert(tableOf(e.type)).second)
    return in.error("type", "chunk " + e.typeName() + " appears twice (or with its 1.0 or 1.1 twin); expected once");
  if (isCompactTag(e.type)) {
    if (!ctx.compact_tables)
      return in.error("type", "chunk " + e.typeName() + " is an .lfm 1.1 encoding, but the file says 1.0");
    d->compact.emplace_back(e, payload);
    return Status::ok();
  }
  switch (e.type) {
    case layout::kTagMeta: return decodeMeta(in, ctx, &f.metadata_json);
    case layout::kTagGeometry: d->offsets.geometry = e.offset; return decodeGeometry(in, ctx, &f.geometry);
    case layout::kTagFrames: d->offsets.frames = e.offset; return decodeFrames(in, ctx, &f.frames);
    case layout::kTagSegments: d->offsets.segments = e.offset; return decodeSegments(in, ctx, &f.segments);
    case layout::kTagTerms: d->offsets.terms = e.offset; return decodeTerms(in, ctx, &f.terms);
    case layout::kTagAtlas:
      d->offsets.atlases.push_back(e.offset);
      f.atlases.emplace_back();
      return decodeAtlas(in, ctx, &f.atlases.back());
    case layout::kTagDiffuse:
      d->offsets.diffuse = e.offset;
      return decodeTileRefTable(in, ctx, {"triangle_count", nullptr, 1}, &d->diffuse.first, &d->diffuse.second,
                                &f.diffuse);
    case layout::kTagSurfaceRefs:
      d->offsets.surface_refs = e.offset;
      return decodeTileRefTable(in, ctx, {"term_count", "triangle_count", 3}, &d->surface_refs.first,
                                &d->surface_refs.second, &f.surface_refs);
    case layout::kTagViewRefs:
      d->offsets.view_refs = e.offset;
      return decodeTileRefTable(in, ctx, {"term_count", "vertex_count", 1}, &d->view_refs.first, &d->view_refs.second,
                                &f.view_refs);
    default:
      if (e.required())
        return {StatusCode::Unsupported, "chunk " + e.typeName() + " at offset " + std::to_string(e.offset) +
                                             " is marked required, but this reader (.lfm 1." +
                                             std::to_string(layout::kMinorVersion) + ") does not know it"};
      return Status::ok();  // unknown optional chunk: skipped
  }
}

// The compact chunks, with the counts of GEOM and TERM: a declared count that differs is refused
// before the chunk's zstd frame is sized, so a tiny chunk cannot claim a huge table.
Status decodeCompactChunks(ChunkDecodeContext ctx, Decoded* d) {
  LfmFile& f = d->file;
  ctx.expected_vertices = f.geometry.vertexCount();
  ctx.expected_triangles = f.geometry.triangleCount();
  ctx.expected_terms = uint32_t(f.terms.size());
  const uint32_t terms = ctx.expected_terms, triangles = ctx.expected_triangles, vertices = ctx.expected_vertices;
  for (const auto& [e, payload] : d->compact) {
    ByteReader in(payload, e.offset, e.typeName());
    switch (e.type) {
      case layout::kTagFramesCompact:
        d->offsets.frames = e.offset;
        LFM_RETURN_IF_ERROR(decodeFramesCompact(in, ctx, &f.frames));
        break;
      case layout::kTagDiffuseCompact:
        d->offsets.diffuse = e.offset;
        d->diffuse = {triangles, 1};
        LFM_RETURN_IF_ERROR(
            decodeTileRefTableCompact(in, ctx, {"triangle_count", nullptr, 1, "DIFC"}, triangles, 0, &f.diffuse));
        break;
      case layout::kTagSurfaceRefsCompact:
        d->offsets.surface_refs = e.offset;
        d->surface_refs = {terms, triangles};
        LFM_RETURN_IF_ERROR(decodeTileRefTableCompact(in, ctx, {"term_count", "triangle_count", 3, "SRFC"}, terms,
                                                      triangles, &f.surface_refs));
        break;
      case layout::kTagViewRefsCompact:
        d->offsets.view_refs = e.offset;
        d->view_refs = {terms, vertices};
        LFM_RETURN_IF_ERROR(decodeTileRefTableCompact(in, ctx, {"term_count", "vertex_count", 1, "VRFC"}, terms,
                                                      vertices, &f.view_refs));
        break;
      default: break;
    }
  }
  return Status::ok();
}

}  // namespace

std::string ChunkEntry::typeName() const {
  std::string name;
  for (int i = 0; i < 4; ++i) {
    char c = char((type >> (8 * i)) & 0xFF);
    if (c >= 0x20 && c < 0x7F) {
      name += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", unsigned(uint8_t(c)));
      name += hex;
    }
  }
  return name;
}

Result<FileDirectory> readDirectory(std::span<const uint8_t> file, const ReadOptions& options) {
  FileDirectory dir;
  uint32_t entry_size = 0, directory_crc = 0;
  uint64_t directory_offset = 0;
  LFM_RETURN_IF_ERROR(checkHeader(file, options, &dir, &entry_size, &directory_offset, &directory_crc));
  LFM_RETURN_IF_ERROR(readEntries(file, options, entry_size, directory_offset, directory_crc, &dir));
  return dir;
}

Result<LfmFile> readLfm(std::span<const uint8_t> file, const ReadOptions& options) {
  LFM_ASSIGN_OR_RETURN(FileDirectory dir, readDirectory(file, options));
  ChunkDecodeContext ctx;
  ctx.newer_minor = dir.minor_version > layout::kMinorVersion;
  ctx.compact_tables = dir.minor_version >= 1;
  ctx.geometry_flags = dir.minor_version >= layout::kGeometryFlagsMinorVersion;
  Decoded d;
  d.offsets.from_file = true;
  for (const ChunkEntry& e : dir.chunks) {
    std::span<const uint8_t> payload = file.subspan(e.offset, e.size);
    if (options.verify_checksums && crc32(payload) != e.crc32)
      return invalidData("chunk " + e.typeName() + " at offset " + std::to_string(e.offset) +
                         ": crc32 does not match its " + std::to_string(e.size) + " bytes (corrupt chunk)");
    LFM_RETURN_IF_ERROR(decodeChunk(e, payload, ctx, &d));
  }
  if (!d.seen.count(layout::kTagGeometry)) return invalidData("file has no GEOM chunk; every .lfm needs geometry");
  LFM_RETURN_IF_ERROR(decodeCompactChunks(ctx, &d));
  LFM_RETURN_IF_ERROR(checkDeclaredCounts(d));
  LFM_RETURN_IF_ERROR(validateModel(d.file, d.offsets));
  return std::move(d.file);
}

Result<std::vector<uint8_t>> readFileBytes(const std::string& path) {
  std::FILE* fp = std::fopen(path.c_str(), "rb");
  if (!fp) return ioError(path + ": cannot open: " + std::strerror(errno));
  std::vector<uint8_t> bytes;
  uint8_t buffer[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, fp)) > 0) bytes.insert(bytes.end(), buffer, buffer + n);
  const bool failed = std::ferror(fp);
  std::fclose(fp);
  if (failed) return ioError(path + ": read failed");
  return bytes;
}

Result<LfmFile> readLfmFile(const std::string& path, const ReadOptions& options) {
  LFM_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, readFileBytes(path));
  Result<LfmFile> file = readLfm(bytes, options);
  if (!file.isOk()) return Status(file.status().code(), path + ": " + file.status().message());
  return file;
}

}  // namespace lfm

namespace lfm {

Result<std::string> readMetadataJson(std::span<const uint8_t> file, const FileDirectory& directory) {
  for (const ChunkEntry& e : directory.chunks) {
    if (e.type != layout::kTagMeta) continue;
    std::span<const uint8_t> payload = file.subspan(e.offset, e.size);
    if (crc32(payload) != e.crc32)
      return invalidData("chunk META at offset " + std::to_string(e.offset) + ": crc32 does not match (corrupt chunk)");
    ByteReader in(payload, e.offset, "META");
    std::string json;
    LFM_RETURN_IF_ERROR(decodeMeta(in, {}, &json));
    return json;
  }
  return std::string();
}

}  // namespace lfm

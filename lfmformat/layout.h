#pragma once
// On-disk layout constants of .lfm 1.2 (docs/lfm-format.md; 1.0's and 1.1's files are still read): the
// one place where byte offsets, sizes, tags and limits live. Reader, writer and tests use them.

#include <array>
#include <cstdint>
#include <string_view>

namespace lfm::layout {

inline constexpr std::array<uint8_t, 8> kMagic = {0x89, 'L', 'F', 'M', 0x0D, 0x0A, 0x1A, 0x0A};
inline constexpr uint16_t kMajorVersion = 1;
inline constexpr uint16_t kMinorVersion = 2;

inline constexpr uint32_t kChunkAlignment = 64;

// Header.
inline constexpr uint32_t kHeaderSize = 64;
inline constexpr uint32_t kOffMagic = 0;
inline constexpr uint32_t kOffMajor = 8;
inline constexpr uint32_t kOffMinor = 10;
inline constexpr uint32_t kOffHeaderSize = 12;
inline constexpr uint32_t kOffEntrySize = 16;
inline constexpr uint32_t kOffChunkCount = 20;
inline constexpr uint32_t kOffDirectoryOffset = 24;
inline constexpr uint32_t kOffFileSize = 32;
inline constexpr uint32_t kOffFlags = 40;
inline constexpr uint32_t kOffDirectoryCrc = 44;
inline constexpr uint32_t kOffHeaderReserved = 48;
inline constexpr uint32_t kOffHeaderCrc = 60;
inline constexpr uint32_t kMaxChunkCount = 65536;

// Directory entry.
inline constexpr uint32_t kEntrySize = 32;
inline constexpr uint32_t kEntOffType = 0;
inline constexpr uint32_t kEntOffFlags = 4;
inline constexpr uint32_t kEntOffOffset = 8;
inline constexpr uint32_t kEntOffSize = 16;
inline constexpr uint32_t kEntOffCrc = 24;
inline constexpr uint32_t kEntOffReserved = 28;
inline constexpr uint32_t kChunkFlagRequired = 1u << 0;

// Chunk tags as little-endian u32 of their four ASCII letters.
constexpr uint32_t tag(std::string_view s) {
  return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 |
         uint32_t(uint8_t(s[3])) << 24;
}
inline constexpr uint32_t kTagMeta = tag("META");
inline constexpr uint32_t kTagGeometry = tag("GEOM");
inline constexpr uint32_t kTagFrames = tag("FRAM");
inline constexpr uint32_t kTagSegments = tag("SEGM");
inline constexpr uint32_t kTagTerms = tag("TERM");
inline constexpr uint32_t kTagAtlas = tag("ATLS");
inline constexpr uint32_t kTagDiffuse = tag("DIFF");
inline constexpr uint32_t kTagSurfaceRefs = tag("SREF");
inline constexpr uint32_t kTagViewRefs = tag("VREF");
// 1.1: the same tables in compact encodings (new types, so a 1.0 reader rejects them cleanly as
// unknown required chunks instead of misreading them). A file has a table in one form or the other.
inline constexpr uint32_t kTagFramesCompact = tag("FRMC");
inline constexpr uint32_t kTagDiffuseCompact = tag("DIFC");
inline constexpr uint32_t kTagSurfaceRefsCompact = tag("SRFC");
inline constexpr uint32_t kTagViewRefsCompact = tag("VRFC");

// Chunk bodies.
inline constexpr uint32_t kGeometryHeaderSize = 32;
inline constexpr uint32_t kGeometryEncodingDracoSequential = 1;
// 1.2: GEOM's u32 flags at offset 24 (reserved before). Bit 0: the mesh is closed and outwardly
// oriented (mesh_closure.h), so a renderer may cull back faces.
inline constexpr uint32_t kGeometryOffFlags = 24;
inline constexpr uint32_t kGeometryFlagClosedOriented = 1u << 0;
inline constexpr uint32_t kGeometryKnownFlags = kGeometryFlagClosedOriented;
inline constexpr uint16_t kGeometryFlagsMinorVersion = 2;
inline constexpr uint32_t kMaxVertices = 1u << 26;
inline constexpr uint32_t kMaxTriangles = 1u << 26;
// Finer grids than this are below float32 resolution for typical coordinates, and re-quantising
// decoded positions would then drift them by an ulp on every re-save.
inline constexpr uint32_t kMaxQuantizationBits = 20;
inline constexpr uint32_t kFrameFloats = 9;
inline constexpr uint32_t kSegmentRecordSize = 40;
inline constexpr uint32_t kTermRecordSize = 72;
inline constexpr uint32_t kMaxTerms = 64;
inline constexpr uint32_t kMaxMapResolution = 4096;
inline constexpr uint32_t kAtlasHeaderSize = 64;
inline constexpr uint32_t kMaxAtlasDimension = 16384;
inline constexpr uint32_t kScaleBiasSize = 24;
inline constexpr uint32_t kTileRefSize = 8;
inline constexpr uint32_t kTableHeaderSize = 8;  // DIFF, SREF, VREF, FRAM: two u32 counts
inline constexpr float kFrameTolerance = 1e-3f;

// 1.1 compact chunks (FRMC, DIFC, SRFC, VRFC): a 32-byte header, then one zstd frame.
inline constexpr uint32_t kCompactHeaderSize = 32;
inline constexpr uint32_t kFrameEncodingOctahedral16 = 1;  // FRMC: normal 2 × u16 octahedral, tangent u16 diamond
inline constexpr uint32_t kFrameCodeBytes = 6;             // per vertex, in three u16 planes
inline constexpr uint32_t kTileRefEncodingBytePlanes = 1;   // DIFC/SRFC/VRFC: atlas and tile byte planes
// Widest planes a valid file can need: atlas code = atlas + 1 ≤ 65536 (the chunk limit) fits
// 17 bits; a tile index < (16384 / 1)² = 2^28 fits 28.
inline constexpr uint32_t kMaxAtlasCodeBits = 17;
inline constexpr uint32_t kMaxTileCodeBits = 28;

}  // namespace lfm::layout

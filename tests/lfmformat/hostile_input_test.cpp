// The reader on broken and hostile files: every truncation, every flipped bit, absurd counts and
// sizes, and random mutations behind valid checksums. Each must end in an error Status (or, for
// mutations, a model that is itself valid), never a crash or a large allocation.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "lfm_test_files.h"
#include "lfmformat/byte_cursor.h"
#include "lfmformat/layout.h"
#include "lfmformat/reader.h"
#include "lfmformat/sample_file.h"

// Allocation probe for this test binary: while tracking, records the largest single request and
// the total requested, so that tests can prove hostile sizes are rejected before allocating.
namespace {
std::atomic<bool> g_tracking{false};
std::atomic<size_t> g_largest{0};
std::atomic<size_t> g_total{0};
}  // namespace

// GCC 12 flags free() in a replaced operator delete as a mismatch; that pairing is the point.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static void* trackedAllocate(std::size_t n) {
  if (g_tracking.load(std::memory_order_relaxed)) {
    g_total += n;
    size_t previous = g_largest.load();
    while (n > previous && !g_largest.compare_exchange_weak(previous, n)) {
    }
  }
  return std::malloc(n ? n : 1);
}
// Every plain and array form is replaced, so that no allocation comes from a sanitizer's own
// operator new and is then released here with free() (ASan reports that mismatch).
void* operator new(std::size_t n) {
  if (void* p = trackedAllocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return trackedAllocate(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return trackedAllocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

using lfm::layout::kTagAtlas;
using lfm::layout::kTagDiffuse;
using lfm::layout::kTagFrames;
using lfm::layout::kTagGeometry;
using lfm::layout::kTagSegments;
using lfm::layout::kTagSurfaceRefs;
using lfm::layout::kTagTerms;
using lfm::layout::kTagViewRefs;

struct AllocationReport {
  bool ok;
  size_t largest, total;
};

AllocationReport readTracked(const std::vector<uint8_t>& bytes) {
  g_largest = 0;
  g_total = 0;
  g_tracking = true;
  bool ok = lfm::readLfm(bytes).isOk();
  g_tracking = false;
  return {ok, g_largest.load(), g_total.load()};
}

// Current files (compact FRMC, DIFC, SRFC, VRFC), one with GEOM's closed_oriented flag (1.2),
// and the sample as a 1.0 file (FRAM, DIFF, SREF, VREF).
std::vector<std::vector<uint8_t>> referenceFiles() {
  lfm::LfmFile no_terms = lfm::makeSampleLfm();
  no_terms.terms.clear(), no_terms.surface_refs.clear(), no_terms.view_refs.clear();
  for (lfm::Segment& s : no_terms.segments) s.term_count = 0;
  lfm::LfmFile closed = lfm::makeSampleLfm();
  closed.geometry.closed_oriented = true;  // the octahedron is closed and outward-wound
  lfm::WriteOptions legacy;
  legacy.legacy_1_0 = true;
  return {lfm::test::bytesOf(lfm::makeSampleLfm()), lfm::test::bytesOf(lfm::test::minimalLfm()),
          lfm::test::bytesOf(no_terms), lfm::test::bytesOf(closed), lfm::test::bytesOf(lfm::makeSampleLfm(), legacy)};
}

std::vector<uint8_t> legacySample() {
  lfm::WriteOptions legacy;
  legacy.legacy_1_0 = true;
  return lfm::test::bytesOf(lfm::makeSampleLfm(), legacy);
}

TEST(HostileInput, EveryTruncationIsRejected) {
  for (const std::vector<uint8_t>& file : referenceFiles()) {
    ASSERT_TRUE(lfm::readLfm(file).isOk());
    for (size_t n = 0; n < file.size(); ++n) {
      std::vector<uint8_t> prefix(file.begin(), file.begin() + n);
      ASSERT_FALSE(lfm::readLfm(prefix).isOk()) << "prefix " << n << " of " << file.size();
      // The same prefix with a header that agrees with it must fail further in.
      if (n >= lfm::layout::kHeaderSize) {
        lfm::test::patchU64(prefix, lfm::layout::kOffFileSize, n);
        lfm::test::resealHeader(prefix);
        ASSERT_FALSE(lfm::readLfm(prefix).isOk()) << "resealed prefix " << n << " of " << file.size();
      }
    }
  }
}

// Every bit of every reference file is covered by a CRC or by the zero-padding rule.
TEST(HostileInput, EveryBitFlipIsDetected) {
  for (const std::vector<uint8_t>& file : referenceFiles()) {
    std::vector<uint8_t> copy = file;
    for (size_t i = 0; i < copy.size(); ++i) {
      for (int bit = 0; bit < 8; ++bit) {
        copy[i] ^= uint8_t(1 << bit);
        lfm::Result<lfm::LfmFile> r = lfm::readLfm(copy);
        copy[i] ^= uint8_t(1 << bit);
        ASSERT_FALSE(r.isOk()) << "flip of bit " << bit << " at byte " << i << " of " << file.size();
      }
    }
  }
}

TEST(HostileInput, CorruptionMessagesNameChunkAndOffset) {
  std::vector<uint8_t> file = lfm::test::bytesOf(lfm::makeSampleLfm());
  const lfm::test::RawChunk terms = lfm::test::rawChunk(file, kTagTerms);
  file[terms.offset + 28] ^= 0x40;  // the first record's reserved field
  lfm::Result<lfm::LfmFile> r = lfm::readLfm(file);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("TERM at offset " + std::to_string(terms.offset)), std::string::npos)
      << r.status().message();
  lfm::test::resealChecksums(file);
  r = lfm::readLfm(file);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("TERM at offset " + std::to_string(terms.offset + 28)), std::string::npos)
      << r.status().message();
}

// Table headers whose counts multiply to the right size but name the wrong shape are caught.
TEST(HostileInput, TableCountsMustMatchGeometryAndTerms) {
  const std::vector<uint8_t> legacy = legacySample(), compact = lfm::test::bytesOf(lfm::makeSampleLfm());
  struct Case {
    uint32_t type, first, second;
  } cases[] = {{kTagSurfaceRefs, 8, 2},
               {kTagViewRefs, 6, 2},
               {kTagViewRefs, 1, 12},
               {lfm::layout::kTagSurfaceRefsCompact, 8, 2},
               {lfm::layout::kTagSurfaceRefsCompact, 2, 9},
               {lfm::layout::kTagViewRefsCompact, 6, 2},
               {lfm::layout::kTagViewRefsCompact, 1, 12},
               {lfm::layout::kTagDiffuseCompact, 9, 0},
               {lfm::layout::kTagFramesCompact, 7, 0}};
  for (const Case& c : cases) {
    const bool is_compact = c.type == lfm::layout::kTagSurfaceRefsCompact ||
                            c.type == lfm::layout::kTagViewRefsCompact || c.type == lfm::layout::kTagDiffuseCompact ||
                            c.type == lfm::layout::kTagFramesCompact;
    std::vector<uint8_t> bad = is_compact ? compact : legacy;
    const lfm::test::RawChunk chunk = lfm::test::rawChunk(bad, c.type);
    lfm::test::patchU32(bad, chunk.offset, c.first);
    lfm::test::patchU32(bad, chunk.offset + 4, c.second);
    lfm::test::resealChecksums(bad);
    lfm::Result<lfm::LfmFile> r = lfm::readLfm(bad);
    ASSERT_FALSE(r.isOk()) << c.first << " x " << c.second;
    EXPECT_NE(r.status().message().find("expected"), std::string::npos) << r.status().message();
  }
}

struct Field {
  const char* name;
  uint64_t offset;
  bool is_u64;
};

// Size and count fields of the header, the directory and every chunk body of the sample.
std::vector<Field> sizeFields(const std::vector<uint8_t>& file) {
  namespace L = lfm::layout;
  std::vector<Field> fields = {{"header_size", L::kOffHeaderSize, false},
                               {"directory_entry_size", L::kOffEntrySize, false},
                               {"chunk_count", L::kOffChunkCount, false},
                               {"directory_offset", L::kOffDirectoryOffset, true},
                               {"file_size", L::kOffFileSize, true}};
  for (const lfm::test::RawChunk& c : lfm::test::rawChunks(file)) {
    fields.push_back({"entry offset", c.entry_offset + L::kEntOffOffset, true});
    fields.push_back({"entry size", c.entry_offset + L::kEntOffSize, true});
    auto body = [&](const char* name, uint64_t at, bool wide = false) {
      fields.push_back({name, c.offset + at, wide});
    };
    switch (c.type) {
      case kTagGeometry: body("vertex_count", 0), body("triangle_count", 4), body("draco_size", 16, true); break;
      case kTagFrames: body("frames vertex_count", 0); break;
      case kTagSegments: body("segment_count", 0), body("segment record_size", 4); break;
      case kTagTerms: body("term_count", 0), body("term record_size", 4); break;
      case kTagDiffuse: body("diffuse triangle_count", 0); break;
      case kTagSurfaceRefs: body("sref term_count", 0), body("sref triangle_count", 4); break;
      case kTagViewRefs: body("vref term_count", 0), body("vref vertex_count", 4); break;
      case lfm::layout::kTagFramesCompact:
      case lfm::layout::kTagDiffuseCompact:
      case lfm::layout::kTagSurfaceRefsCompact:
      case lfm::layout::kTagViewRefsCompact:
        // Counts, the plane widths (one u32 of parameters), the decompressed and compressed sizes,
        // and the zstd frame header's content size (its first bytes after the magic).
        body("compact first count", 0), body("compact second count", 4), body("compact parameters", 12);
        body("compact packed_size", 16, true), body("compact compressed_size", 24, true);
        body("zstd frame header", 32 + 4);
        break;
      case kTagAtlas:
        body("width", 8), body("height", 12), body("tile_width", 16), body("tile_height", 20);
        body("tile_count", 24), body("scale_bias_count", 32);
        body("texel_offset", 40, true), body("texel_bytes", 48, true), body("scale_bias_offset", 56, true);
        break;
      default: break;
    }
  }
  return fields;
}

void expectHostileSizesRejected(const std::vector<uint8_t>& file) {
  const AllocationReport baseline = readTracked(file);
  ASSERT_TRUE(baseline.ok);
  const uint64_t values[] = {0, 1, (1ull << 31) - 1, (1ull << 32) - 1, (1ull << 63) - 1};
  size_t cases = 0;
  for (const Field& field : sizeFields(file)) {
    for (uint64_t value : values) {
      if (!field.is_u64 && value > 0xFFFFFFFFull) continue;
      std::vector<uint8_t> bad = file;
      uint64_t original = field.is_u64 ? lfm::loadU64(&bad[field.offset]) : lfm::loadU32(&bad[field.offset]);
      if (value == original) continue;
      if (field.is_u64)
        lfm::test::patchU64(bad, field.offset, value);
      else
        lfm::test::patchU32(bad, field.offset, uint32_t(value));
      if (field.offset < lfm::layout::kHeaderSize)
        lfm::test::resealHeader(bad);
      else
        lfm::test::resealChecksums(bad);
      const AllocationReport r = readTracked(bad);
      EXPECT_FALSE(r.ok) << field.name << " = " << value;
      // The honest file's own reading is the yardstick: a hostile count may not make the reader
      // ask for more than it does (plus slack for longer error strings).
      EXPECT_LE(r.largest, baseline.largest + 4096) << field.name << " = " << value;
      EXPECT_LE(r.total, baseline.total + 65536) << field.name << " = " << value;
      ++cases;
    }
  }
  EXPECT_GT(cases, 150u);
}

TEST(HostileInput, HostileSizesAreRejectedBeforeAllocating) {
  expectHostileSizesRejected(lfm::test::bytesOf(lfm::makeSampleLfm()));
  expectHostileSizesRejected(legacySample());
  lfm::LfmFile closed = lfm::makeSampleLfm();
  closed.geometry.closed_oriented = true;
  expectHostileSizesRejected(lfm::test::bytesOf(closed));
}

// Random byte changes behind valid checksums reach every decoder. Whatever the reader accepts
// must be a model the writer accepts again and that reads back identically.
TEST(HostileInput, RandomMutationsNeverCrashAndAcceptedModelsAreConsistent) {
  std::mt19937 rng(12345);
  size_t accepted = 0;
  for (const std::vector<uint8_t>& file : referenceFiles()) {
    for (int trial = 0; trial < 1500; ++trial) {
      std::vector<uint8_t> bad = file;
      const int edits = 1 + int(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        size_t at = rng() % bad.size();
        switch (rng() % 3) {
          case 0: bad[at] ^= uint8_t(1 << (rng() % 8)); break;
          case 1: bad[at] = uint8_t(rng()); break;
          default: bad[at] = (rng() & 1) ? 0xFF : 0x00; break;
        }
      }
      if (rng() % 2) lfm::test::resealChecksums(bad);
      lfm::Result<lfm::LfmFile> r = lfm::readLfm(bad);
      if (!r.isOk()) continue;
      ++accepted;
      std::vector<uint8_t> again = lfm::test::bytesOf(r.value());
      lfm::Result<lfm::LfmFile> back = lfm::readLfm(again);
      ASSERT_TRUE(back.isOk()) << back.status().toString();
      ASSERT_TRUE(back.value() == r.value());
    }
  }
  RecordProperty("accepted_mutations", int(accepted));
}

}  // namespace

// The BC1 atlas of the sample file (a VQ+BC1 file's kind of chunk: BC1 blocks, then a per-tile
// scale/bias table): cut inside its texels or its table, or damaged and resealed, it is refused
// with the chunk named.
TEST(HostileInput, CompressedAtlasChunksTruncatedOrCorruptedAreRejected) {
  const std::vector<uint8_t> file = lfm::test::bytesOf(lfm::makeSampleLfm());
  std::vector<lfm::test::RawChunk> atlases;
  for (const lfm::test::RawChunk& c : lfm::test::rawChunks(file))
    if (c.type == kTagAtlas) atlases.push_back(c);
  ASSERT_EQ(atlases.size(), 3u);
  const lfm::test::RawChunk bc1 = atlases[1];  // 32 × 32 BC1 (64 blocks), 16 tiles with scale/bias
  const uint64_t texels = bc1.offset + 64, table = texels + 64 * 8;
  ASSERT_EQ(table + 16 * 24, bc1.offset + bc1.size);
  for (const uint64_t cut : {texels + 5, table - 1, table + 30, bc1.offset + bc1.size - 4}) {
    // The chunk's size shrinks to the cut, checksums resealed: only the layout can catch it.
    std::vector<uint8_t> truncated = file;
    lfm::test::patchU64(truncated, bc1.entry_offset + 8 + 8, cut - bc1.offset);  // the entry's size field
    lfm::test::resealChecksums(truncated);
    lfm::Result<lfm::LfmFile> r = lfm::readLfm(truncated);
    ASSERT_FALSE(r.isOk()) << "cut at " << cut;
    EXPECT_NE(r.status().message().find("ATLS"), std::string::npos) << r.status().message();
  }
  std::vector<uint8_t> flipped = file;
  flipped[texels + 3] ^= 0x10;  // one BC1 endpoint bit: only the checksum sees it
  lfm::Result<lfm::LfmFile> r = lfm::readLfm(flipped);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("ATLS"), std::string::npos) << r.status().message();
  std::vector<uint8_t> nan_scale = file;
  lfm::test::patchU32(nan_scale, table + 24 * 5, 0x7FC00000u);  // tile 5's red scale = NaN
  lfm::test::resealChecksums(nan_scale);
  r = lfm::readLfm(nan_scale);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("scale/bias"), std::string::npos) << r.status().message();
}

// Unknown chunks and version numbers behave as docs/lfm-format.md says: optional unknown chunks
// are skipped, required ones rejected, a newer minor version is read, a newer major is not.

#include <gtest/gtest.h>

#include <set>

#include "lfm_test_files.h"
#include "lfmformat/layout.h"
#include "lfmformat/reader.h"
#include "lfmformat/sample_file.h"

namespace {

using lfm::layout::tag;

lfm::WriteOptions withExtraChunk(bool required) {
  lfm::WriteOptions options;
  options.extra_chunks.push_back({tag("XTRA"), required, {1, 2, 3, 4, 5}});
  return options;
}

TEST(Versioning, UnknownOptionalChunkIsSkipped) {
  const lfm::LfmFile model = lfm::makeSampleLfm();
  std::vector<uint8_t> bytes = lfm::test::bytesOf(model, withExtraChunk(false));
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_TRUE(back.isOk()) << back.status().toString();
  EXPECT_TRUE(back.value() == model);
}

TEST(Versioning, UnknownRequiredChunkIsRejected) {
  std::vector<uint8_t> bytes = lfm::test::bytesOf(lfm::makeSampleLfm(), withExtraChunk(true));
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_FALSE(back.isOk());
  EXPECT_EQ(back.status().code(), lfm::StatusCode::Unsupported);
  EXPECT_NE(back.status().message().find("XTRA"), std::string::npos) << back.status().message();
  EXPECT_NE(back.status().message().find("required"), std::string::npos);
}

TEST(Versioning, SkippedChunksStillHaveTheirChecksumVerified) {
  std::vector<uint8_t> bytes = lfm::test::bytesOf(lfm::makeSampleLfm(), withExtraChunk(false));
  bytes[lfm::test::rawChunk(bytes, tag("XTRA")).offset] ^= 1;
  EXPECT_FALSE(lfm::readLfm(bytes).isOk());
}

TEST(Versioning, KnownChunkTwiceIsRejected) {
  lfm::WriteOptions options;
  options.extra_chunks.push_back({lfm::layout::kTagMeta, false, {'{', '}'}});
  std::vector<uint8_t> bytes = lfm::test::bytesOf(lfm::makeSampleLfm(), options);
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_FALSE(back.isOk());
  EXPECT_NE(back.status().message().find("appears twice"), std::string::npos) << back.status().message();
}

// A 1.1 file may use reserved fields and grow records; a 1.0 reader reads what it knows.
TEST(Versioning, NewerMinorVersionIsRead) {
  lfm::WriteOptions options = withExtraChunk(false);
  options.minor_version_override = 7;
  const lfm::LfmFile model = lfm::makeSampleLfm();
  std::vector<uint8_t> bytes = lfm::test::bytesOf(model, options);
  // Give the header's flags and a segment record's reserved field a (future) meaning.
  lfm::test::patchU32(bytes, lfm::layout::kOffFlags, 0x10);
  lfm::test::patchU32(bytes, lfm::test::rawChunk(bytes, lfm::layout::kTagSegments).offset + 8 + 12, 99);
  lfm::test::resealChecksums(bytes);
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_TRUE(back.isOk()) << back.status().toString();
  EXPECT_TRUE(back.value() == model);
  lfm::Result<lfm::FileDirectory> dir = lfm::readDirectory(bytes);
  ASSERT_TRUE(dir.isOk());
  EXPECT_EQ(dir.value().minor_version, 7);

  // The same bytes claiming to be 1.0 break the reserved-is-zero rule.
  lfm::test::patchU32(bytes, lfm::layout::kOffMajor, 1);
  lfm::test::resealChecksums(bytes);
  EXPECT_FALSE(lfm::readLfm(bytes).isOk());
}

TEST(Versioning, NewerMajorVersionIsRejectedClearly) {
  std::vector<uint8_t> bytes = lfm::test::bytesOf(lfm::makeSampleLfm());
  lfm::test::patchU32(bytes, lfm::layout::kOffMajor, 2 | 3 << 16);
  lfm::test::resealChecksums(bytes);
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_FALSE(back.isOk());
  EXPECT_EQ(back.status().code(), lfm::StatusCode::Unsupported);
  EXPECT_NE(back.status().message().find("version 2.3"), std::string::npos) << back.status().message();
  EXPECT_NE(back.status().message().find("supports major version 1"), std::string::npos);
}

TEST(Versioning, OlderMajorVersionZeroIsRejected) {
  std::vector<uint8_t> bytes = lfm::test::bytesOf(lfm::makeSampleLfm());
  lfm::test::patchU32(bytes, lfm::layout::kOffMajor, 0);
  lfm::test::resealChecksums(bytes);
  EXPECT_FALSE(lfm::readLfm(bytes).isOk());
}

// 1.0 files (FRAM, DIFF, SREF, VREF) and 1.1 files (FRMC, DIFC, SRFC, VRFC) of one model read to
// the identical model; re-writing what was read gives the 1.1 bytes again.
TEST(Versioning, OneModelAs10And11ReadsIdentically) {
  const lfm::LfmFile model = lfm::makeSampleLfm();
  lfm::WriteOptions legacy;
  legacy.legacy_1_0 = true;
  const std::vector<uint8_t> old_bytes = lfm::test::bytesOf(model, legacy), new_bytes = lfm::test::bytesOf(model);
  std::set<uint32_t> old_types, new_types;
  for (const lfm::test::RawChunk& c : lfm::test::rawChunks(old_bytes)) old_types.insert(c.type);
  for (const lfm::test::RawChunk& c : lfm::test::rawChunks(new_bytes)) new_types.insert(c.type);
  namespace L = lfm::layout;
  for (uint32_t t : {L::kTagFrames, L::kTagDiffuse, L::kTagSurfaceRefs, L::kTagViewRefs}) {
    EXPECT_TRUE(old_types.count(t));
    EXPECT_FALSE(new_types.count(t));
  }
  for (uint32_t t : {L::kTagFramesCompact, L::kTagDiffuseCompact, L::kTagSurfaceRefsCompact, L::kTagViewRefsCompact}) {
    EXPECT_FALSE(old_types.count(t));
    EXPECT_TRUE(new_types.count(t));
  }
  EXPECT_EQ(lfm::readDirectory(old_bytes).value().minor_version, 0);
  EXPECT_EQ(lfm::readDirectory(new_bytes).value().minor_version, lfm::layout::kMinorVersion);
  lfm::Result<lfm::LfmFile> from_old = lfm::readLfm(old_bytes), from_new = lfm::readLfm(new_bytes);
  ASSERT_TRUE(from_old.isOk()) << from_old.status().toString();
  ASSERT_TRUE(from_new.isOk()) << from_new.status().toString();
  EXPECT_TRUE(from_old.value() == model);
  EXPECT_TRUE(from_new.value() == from_old.value());
  EXPECT_EQ(lfm::test::bytesOf(from_old.value()), new_bytes);  // 1.0 → 1.1 upgrade by re-writing
  EXPECT_EQ(lfm::test::bytesOf(from_new.value()), new_bytes);
  EXPECT_LT(new_bytes.size(), old_bytes.size());
}

// The compact chunks are 1.1's: a file that says 1.0 may not hold them.
TEST(Versioning, CompactChunkInA10FileIsRejected) {
  std::vector<uint8_t> bytes = lfm::test::bytesOf(lfm::makeSampleLfm());
  lfm::test::patchU32(bytes, lfm::layout::kOffMajor, 1);  // major 1, minor 0
  lfm::test::resealChecksums(bytes);
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_FALSE(back.isOk());
  EXPECT_NE(back.status().message().find("1.1 encoding"), std::string::npos) << back.status().message();
}

// A table in both forms is one table twice.
TEST(Versioning, TableIn10And11FormsAtOnceIsRejected) {
  lfm::WriteOptions legacy;
  legacy.legacy_1_0 = true;
  const std::vector<uint8_t> old_bytes = lfm::test::bytesOf(lfm::makeSampleLfm(), legacy);
  const lfm::test::RawChunk sref = lfm::test::rawChunk(old_bytes, lfm::layout::kTagSurfaceRefs);
  lfm::WriteOptions both;
  both.extra_chunks.push_back(
      {lfm::layout::kTagSurfaceRefs, true,
       std::vector<uint8_t>(old_bytes.begin() + sref.offset, old_bytes.begin() + sref.offset + sref.size)});
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(lfm::test::bytesOf(lfm::makeSampleLfm(), both));
  ASSERT_FALSE(back.isOk());
  EXPECT_NE(back.status().message().find("appears twice"), std::string::npos) << back.status().message();
}

// A newer minor's file may give the compact chunks' reserved fields a meaning and append bytes
// after their zstd frames; this reader reads what it knows. Claiming 1.1, the same bytes are refused.
TEST(Versioning, NewerMinorExtrasInCompactChunksAreTolerated) {
  const lfm::LfmFile model = lfm::makeSampleLfm();
  lfm::WriteOptions options = withExtraChunk(false);
  options.minor_version_override = lfm::layout::kMinorVersion + 1;
  const std::vector<uint8_t> plain = lfm::test::bytesOf(model, options);
  // Rebuild the file with each compact chunk grown by 8 bytes after its frame and a reserved
  // byte set, through the extra-chunk path: drop the model's tables and append edited copies.
  lfm::LfmFile without_tables = model;
  without_tables.frames.clear(), without_tables.diffuse.clear();
  without_tables.terms.clear(), without_tables.surface_refs.clear(), without_tables.view_refs.clear();
  without_tables.segments.clear();
  lfm::WriteOptions rebuilt = options;
  namespace L = lfm::layout;
  for (const lfm::test::RawChunk& c : lfm::test::rawChunks(plain)) {
    const bool compact = c.type == L::kTagFramesCompact || c.type == L::kTagDiffuseCompact ||
                         c.type == L::kTagSurfaceRefsCompact || c.type == L::kTagViewRefsCompact;
    if (!compact && c.type != L::kTagTerms && c.type != L::kTagSegments) continue;
    std::vector<uint8_t> payload(plain.begin() + c.offset, plain.begin() + c.offset + c.size);
    if (compact) {
      payload[14] = 0x5A;  // reserved parameter byte (FRMC: the reserved parameters u32)
      payload.insert(payload.end(), 8, 0xEE);
    }
    rebuilt.extra_chunks.push_back({c.type, true, payload});
  }
  std::vector<uint8_t> bytes = lfm::test::bytesOf(without_tables, rebuilt);
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_TRUE(back.isOk()) << back.status().toString();
  EXPECT_TRUE(back.value() == model);

  lfm::test::patchU32(bytes, L::kOffMajor, 1 | 1 << 16);
  lfm::test::resealChecksums(bytes);
  EXPECT_FALSE(lfm::readLfm(bytes).isOk());
}

}  // namespace

// Unknown chunks and version numbers behave as docs/lfm-format.md says: optional unknown chunks
// are skipped, required ones rejected, a newer minor version is read, a newer major is not.

#include <gtest/gtest.h>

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

}  // namespace

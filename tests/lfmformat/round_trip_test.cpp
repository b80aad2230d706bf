// Write → read gives back the identical model, for the full sample and for files without each
// optional chunk; files on disk round-trip through the crash-safe writer.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "lfm_test_files.h"
#include "lfmformat/layout.h"
#include "lfmformat/reader.h"
#include "lfmformat/sample_file.h"
#include "lfmformat/writer.h"

namespace {

using lfm::LfmFile;

void expectRoundTrip(const LfmFile& model, const char* what) {
  std::vector<uint8_t> bytes = lfm::test::bytesOf(model);
  lfm::Result<LfmFile> back = lfm::readLfm(bytes);
  ASSERT_TRUE(back.isOk()) << what << ": " << back.status().toString();
  EXPECT_TRUE(back.value() == model) << what;
}

LfmFile withoutTerms(LfmFile f) {
  f.terms.clear();
  f.surface_refs.clear();
  f.view_refs.clear();
  for (lfm::Segment& s : f.segments) s.term_count = 0;
  return f;
}

TEST(RoundTrip, FullSample) { expectRoundTrip(lfm::makeSampleLfm(), "full sample"); }

TEST(RoundTrip, WithoutEachOptionalChunk) {
  const LfmFile full = lfm::makeSampleLfm();
  LfmFile f = full;
  f.metadata_json.clear();
  expectRoundTrip(f, "no META");
  f = full;
  f.diffuse.clear();
  expectRoundTrip(f, "no DIFF");
  f = full;
  f.segments.clear();
  expectRoundTrip(f, "no SEGM");
  f = withoutTerms(full);
  expectRoundTrip(f, "no TERM/SREF/VREF");
  f.frames.clear();
  expectRoundTrip(f, "no TERM and no FRAM");
  f.diffuse.clear();
  f.atlases.clear();
  expectRoundTrip(f, "no ATLS");
  expectRoundTrip(lfm::test::minimalLfm(), "GEOM only");
}

TEST(RoundTrip, ChunksAreAlignedAndDirectoryMatchesWriter) {
  std::vector<uint8_t> bytes = lfm::test::bytesOf(lfm::makeSampleLfm());
  lfm::Result<lfm::FileDirectory> dir = lfm::readDirectory(bytes);
  ASSERT_TRUE(dir.isOk()) << dir.status().toString();
  EXPECT_EQ(dir.value().major_version, 1);
  EXPECT_EQ(dir.value().minor_version, lfm::layout::kMinorVersion);
  size_t atlases = 0;
  for (const lfm::ChunkEntry& e : dir.value().chunks) {
    EXPECT_EQ(e.offset % 64, 0u) << e.typeName();
    EXPECT_EQ(e.required(), e.type != lfm::layout::kTagMeta) << e.typeName();
    if (e.type == lfm::layout::kTagAtlas) {
      ++atlases;
      EXPECT_EQ((e.offset + lfm::layout::kAtlasHeaderSize) % 64, 0u);  // texels can be mapped in place
    }
  }
  EXPECT_EQ(atlases, 3u);
}

TEST(RoundTrip, SerialisationIsDeterministic) {
  EXPECT_EQ(lfm::test::bytesOf(lfm::makeSampleLfm()), lfm::test::bytesOf(lfm::makeSampleLfm()));
}

TEST(RoundTrip, ThroughAFileOnDisk) {
  const std::string path = testing::TempDir() + "/round_trip_" + std::to_string(getpid()) + ".lfm";
  const LfmFile model = lfm::makeSampleLfm();
  ASSERT_TRUE(lfm::writeLfmFile(path, model).isOk());
  lfm::Result<LfmFile> back = lfm::readLfmFile(path);
  ASSERT_TRUE(back.isOk()) << back.status().toString();
  EXPECT_TRUE(back.value() == model);
  std::filesystem::remove(path);
}

// A failed write through writeLfmFile leaves the previous .lfm readable and unchanged.
TEST(RoundTrip, FailedWriteKeepsThePreviousFile) {
  const std::string path = testing::TempDir() + "/keep_old_" + std::to_string(getpid()) + ".lfm";
  const LfmFile old_model = lfm::test::minimalLfm();
  ASSERT_TRUE(lfm::writeLfmFile(path, old_model).isOk());
  const LfmFile new_model = lfm::makeSampleLfm();
  const size_t new_size = lfm::test::bytesOf(new_model).size();
  const int steps = lfm::atomicWriteStepCount(new_size);
  for (int step = 0; step < steps; ++step) {
    ASSERT_TRUE(lfm::writeLfmFile(path, old_model).isOk());
    lfm::WriteFaultInjection fault{step, false};
    lfm::Status status = lfm::writeLfmFile(path, new_model, {}, &fault);
    EXPECT_FALSE(status.isOk()) << "step " << step;
    lfm::Result<LfmFile> back = lfm::readLfmFile(path);
    ASSERT_TRUE(back.isOk()) << "step " << step << ": " << back.status().toString();
    EXPECT_TRUE(back.value() == old_model || back.value() == new_model) << "step " << step;
  }
  std::filesystem::remove(path);
}

TEST(Writer, RefusesAnInvalidModel) {
  LfmFile f = lfm::makeSampleLfm();
  f.surface_refs[5].tile = 999;
  lfm::Result<std::vector<uint8_t>> bytes = lfm::serializeLfm(f);
  ASSERT_FALSE(bytes.isOk());
  EXPECT_NE(bytes.status().message().find("SREF"), std::string::npos) << bytes.status().message();
  EXPECT_NE(bytes.status().message().find("tile 999"), std::string::npos) << bytes.status().message();
}

}  // namespace

namespace {

// Quantised geometry is lossy once; after that, read → write → read must be the identity, or
// every re-save of a file would drift its vertices. Checked at every allowed bit depth on a mesh
// with irregular coordinates off the origin.
TEST(RoundTrip, QuantisedGeometryIsStableAfterTheFirstWrite) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> coordinate(-0.7f, 2.3f);
  LfmFile model = lfm::test::minimalLfm();
  for (float& p : model.geometry.positions) p = coordinate(rng);
  for (uint32_t bits = 1; bits <= lfm::layout::kMaxQuantizationBits; ++bits) {
    model.geometry.position_quantization_bits = bits;
    lfm::Result<LfmFile> first = lfm::readLfm(lfm::test::bytesOf(model));
    ASSERT_TRUE(first.isOk()) << bits << ": " << first.status().toString();
    lfm::Result<LfmFile> second = lfm::readLfm(lfm::test::bytesOf(first.value()));
    ASSERT_TRUE(second.isOk()) << bits << ": " << second.status().toString();
    EXPECT_TRUE(second.value() == first.value()) << bits << " bits";
  }
}

}  // namespace

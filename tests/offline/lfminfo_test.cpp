// lfminfo and lfmsample as a user runs them: real processes, exit codes and output.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lfmformat/byte_cursor.h"
#include "lfmformat/crc32.h"
#include "lfmformat/layout.h"
#include "lfmformat/reader.h"
#include "lfmformat/sample_file.h"
#include "lfmformat/writer.h"

namespace {

struct ProcessResult {
  int exit_code;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

ProcessResult run(const std::string& args) {
  const std::string dir = testing::TempDir();
  const std::string out = dir + "/lfminfo_out_" + std::to_string(getpid());
  const std::string err = out + ".err";
  int status = std::system((args + " >" + out + " 2>" + err).c_str());
  ProcessResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

class LfmInfoTest : public testing::Test {
 protected:
  void SetUp() override {
    path_ = testing::TempDir() + "/lfminfo_sample_" + std::to_string(getpid()) + ".lfm";
    ProcessResult made = run(std::string(LFMSAMPLE_PATH) + " " + path_);
    ASSERT_EQ(made.exit_code, 0) << made.err;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string path_;
};

TEST_F(LfmInfoTest, PrintsVersionChunksAndMetadata) {
  ProcessResult r = run(std::string(LFMINFO_PATH) + " " + path_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(".lfm 1.2"), std::string::npos) << r.out;
  for (const char* type : {"META", "GEOM", "FRMC", "SEGM", "DIFC", "TERM", "SRFC", "VRFC", "ATLS"})
    EXPECT_NE(r.out.find(type), std::string::npos) << type;
  // The encoding column names how each table is stored.
  for (const char* encoding : {"Draco sequential", "octahedral u16 x 3, zstd", "byte planes", "BC1"})
    EXPECT_NE(r.out.find(encoding), std::string::npos) << encoding << "\n" << r.out;
  EXPECT_NE(r.out.find("\"provenance\""), std::string::npos) << r.out;
}

TEST_F(LfmInfoTest, JsonValidateReportsSummary) {
  ProcessResult r = run(std::string(LFMINFO_PATH) + " --json --validate " + path_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["version"]["major"], 1);
  EXPECT_EQ(report["valid"], true);
  EXPECT_EQ(report["summary"]["triangles"], 8);
  EXPECT_EQ(report["summary"]["terms"], 2);
  EXPECT_EQ(report["chunks"].size(), 11u);
  EXPECT_EQ(report["bytes"], std::filesystem::file_size(path_));
}

// The acceptance check: --validate rejects a corrupted file naming chunk and offset.
TEST_F(LfmInfoTest, ValidateRejectsCorruptChunkNamingChunkAndOffset) {
  lfm::Result<std::vector<uint8_t>> bytes = lfm::readFileBytes(path_);
  ASSERT_TRUE(bytes.isOk());
  lfm::Result<lfm::FileDirectory> dir = lfm::readDirectory(bytes.value());
  ASSERT_TRUE(dir.isOk());
  uint64_t sref_offset = 0;
  for (const lfm::ChunkEntry& e : dir.value().chunks)
    if (e.type == lfm::layout::kTagSurfaceRefsCompact) sref_offset = e.offset;
  ASSERT_NE(sref_offset, 0u);
  {
    std::fstream f(path_, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(sref_offset + 40));
    f.put('\x7f');
  }
  ProcessResult plain = run(std::string(LFMINFO_PATH) + " " + path_);
  EXPECT_EQ(plain.exit_code, 0) << "without --validate only the header and directory are checked";
  ProcessResult r = run(std::string(LFMINFO_PATH) + " --validate " + path_);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("SRFC at offset " + std::to_string(sref_offset)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("crc32"), std::string::npos) << r.err;
}

// GEOM's closed_oriented flag (1.2): shown in the chunk table and the summary, and a file whose
// mesh does not bear it out fails --validate (the renderer would drop visible faces).
TEST_F(LfmInfoTest, ClosedFlagIsShownAndALyingOneFailsValidation) {
  lfm::LfmFile closed;
  closed.geometry = lfm::makeSampleLfm().geometry;  // the octahedron: closed, outward
  closed.geometry.closed_oriented = true;
  ASSERT_TRUE(lfm::writeLfmFile(path_, closed).isOk());
  ProcessResult text = run(std::string(LFMINFO_PATH) + " " + path_);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find(", closed_oriented"), std::string::npos) << text.out;
  ProcessResult r = run(std::string(LFMINFO_PATH) + " --json --validate " + path_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["summary"]["closed_oriented"], true);

  // The same flag over an octahedron with one face missing: patched in, checksums redone.
  lfm::LfmFile open = closed;
  open.geometry.closed_oriented = false;
  open.geometry.indices.resize(open.geometry.indices.size() - 3);
  lfm::Result<std::vector<uint8_t>> bytes = lfm::serializeLfm(open);
  ASSERT_TRUE(bytes.isOk());
  std::vector<uint8_t> lying = bytes.value();
  lfm::Result<lfm::FileDirectory> dir = lfm::readDirectory(lying);
  ASSERT_TRUE(dir.isOk());
  const lfm::ChunkEntry& geom = dir.value().chunks.front();
  ASSERT_EQ(geom.type, lfm::layout::kTagGeometry);
  lfm::storeU32(&lying[geom.offset + lfm::layout::kGeometryOffFlags], lfm::layout::kGeometryFlagClosedOriented);
  const uint32_t crc = lfm::crc32({lying.data() + geom.offset, geom.size});
  lfm::storeU32(&lying[lfm::layout::kHeaderSize + lfm::layout::kEntOffCrc], crc);
  lfm::storeU32(
      &lying[lfm::layout::kOffDirectoryCrc],
      lfm::crc32({lying.data() + lfm::layout::kHeaderSize, dir.value().chunks.size() * lfm::layout::kEntrySize}));
  lfm::storeU32(&lying[lfm::layout::kOffHeaderCrc], lfm::crc32({lying.data(), lfm::layout::kOffHeaderCrc}));
  ASSERT_TRUE(lfm::writeFileAtomically(path_, lying).isOk());
  ProcessResult bad = run(std::string(LFMINFO_PATH) + " --validate " + path_);
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_NE(bad.err.find("GEOM at offset " + std::to_string(geom.offset + lfm::layout::kGeometryOffFlags)),
            std::string::npos)
      << bad.err;
  EXPECT_NE(bad.err.find("flags say closed_oriented, but the decoded mesh is not"), std::string::npos) << bad.err;
}

// The format defines view mappings lfmview does not render (docs/lfm-format.md, TERM): such a
// file is valid, and --validate says so; only the evaluators refuse it.
TEST_F(LfmInfoTest, ValidateAcceptsViewMappingsTheRendererRefuses) {
  lfm::LfmFile file = lfm::makeSampleLfm();
  file.terms[0].view_parameterisation = lfm::ViewParameterisation::ReflectedAboutNormal;
  file.terms[1].view_projection = lfm::ViewProjection::Concentric;
  ASSERT_TRUE(lfm::writeLfmFile(path_, file).isOk());
  ProcessResult r = run(std::string(LFMINFO_PATH) + " --json --validate " + path_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["valid"], true);
}

TEST_F(LfmInfoTest, BadArgumentsAndMissingFiles) {
  EXPECT_EQ(run(std::string(LFMINFO_PATH)).exit_code, 2);
  EXPECT_EQ(run(std::string(LFMINFO_PATH) + " --bogus " + path_).exit_code, 2);
  ProcessResult missing = run(std::string(LFMINFO_PATH) + " /nonexistent/x.lfm");
  EXPECT_EQ(missing.exit_code, 4);
  EXPECT_NE(missing.err.find("/nonexistent/x.lfm"), std::string::npos) << missing.err;
  ProcessResult help = run(std::string(LFMINFO_PATH) + " --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--validate"), std::string::npos);
  ProcessResult version = run(std::string(LFMINFO_PATH) + " --version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out, "lfminfo " LFM_PROJECT_VERSION " (reads .lfm 1.2)\n");
  ProcessResult two_files = run(std::string(LFMINFO_PATH) + " " + path_ + " " + path_);
  EXPECT_EQ(two_files.exit_code, 2);
  EXPECT_EQ(two_files.err, "lfminfo: unexpected argument '" + path_ + "'\nsee lfminfo --help\n");
  ProcessResult not_lfm = run(std::string(LFMINFO_PATH) + " " + std::string(LFMINFO_PATH));
  EXPECT_EQ(not_lfm.exit_code, 3);
  EXPECT_NE(not_lfm.err.find("bad magic"), std::string::npos) << not_lfm.err;
}

TEST_F(LfmInfoTest, SampleWriterFailsCleanlyOnUnwritableFolder) {
  ProcessResult r = run(std::string(LFMSAMPLE_PATH) + " /nonexistent/folder/out.lfm");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.err.find("/nonexistent/folder/out.lfm"), std::string::npos) << r.err;
}

}  // namespace

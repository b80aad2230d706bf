// lfminfo and lfmsample as a user runs them: real processes, exit codes and output.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lfmformat/byte_cursor.h"
#include "lfmformat/layout.h"
#include "lfmformat/reader.h"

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
  EXPECT_NE(r.out.find(".lfm 1.1"), std::string::npos) << r.out;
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
  EXPECT_EQ(version.out, "lfminfo " LFM_PROJECT_VERSION " (reads .lfm 1.1)\n");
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

#include "lfmformat/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace lfm {
namespace {

namespace fs = std::filesystem;

constexpr int kCrashExitCode = 86;
constexpr size_t kMiB = size_t{1} << 20;

// A fresh folder per test, so stray temp files of one test cannot mask or fail another.
class AtomicFileTest : public testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::path(testing::TempDir()) / "atomic_file_test.XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(dir_, error);
  }

  fs::path dir_;
};

std::vector<uint8_t> pattern(size_t size, uint8_t seed) {
  std::vector<uint8_t> bytes(size);
  for (size_t i = 0; i < size; ++i) bytes[i] = static_cast<uint8_t>((i * 131 + seed) ^ (i >> 12));
  return bytes;
}

std::vector<uint8_t> readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return {};
  std::vector<uint8_t> bytes(static_cast<size_t>(in.tellg()));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

void writePlain(const fs::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

std::vector<std::string> tempFilesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) names.push_back(name);
  }
  return names;
}

mode_t permissionsOf(const fs::path& path) {
  struct stat file_stat {};
  EXPECT_EQ(::stat(path.c_str(), &file_stat), 0) << path;
  return file_stat.st_mode & 07777;
}

// The contract is "old or new, never a mix"; this implementation also promises which one: the old bytes
// until the rename step has succeeded. Byte-compares rather than EXPECT_EQ on vectors, so a failure does
// not print megabytes.
void expectOldOrNew(const fs::path& path, const std::vector<uint8_t>& old_bytes, const std::vector<uint8_t>& new_bytes,
                    int step, int rename_step) {
  const std::vector<uint8_t> actual = readFile(path);
  EXPECT_TRUE(actual == old_bytes || actual == new_bytes)
      << "step " << step << ": target has " << actual.size() << " bytes, a mix of old (" << old_bytes.size()
      << ") and new (" << new_bytes.size() << ")";
  EXPECT_TRUE(actual == (step <= rename_step ? old_bytes : new_bytes)) << "step " << step;
}

TEST_F(AtomicFileTest, WritesNewFile) {
  const fs::path target = dir_ / "model.lfm";
  const std::vector<uint8_t> bytes = pattern(3 * kMiB + 17, 1);
  const Status status = writeFileAtomically(target.string(), bytes);
  ASSERT_TRUE(status.isOk()) << status.toString();
  EXPECT_TRUE(readFile(target) == bytes);
  EXPECT_EQ(permissionsOf(target), mode_t{0644});
  EXPECT_TRUE(tempFilesIn(dir_).empty());
}

TEST_F(AtomicFileTest, WritesEmptyFile) {
  const fs::path target = dir_ / "empty.lfm";
  EXPECT_EQ(atomicWriteStepCount(0), 6);
  const Status status = writeFileAtomically(target.string(), {});
  ASSERT_TRUE(status.isOk()) << status.toString();
  EXPECT_TRUE(fs::exists(target));
  EXPECT_EQ(fs::file_size(target), 0u);
}

TEST_F(AtomicFileTest, OverwritesExistingFileAndKeepsItsPermissions) {
  const fs::path target = dir_ / "model.lfm";
  writePlain(target, pattern(5000, 2));
  ASSERT_EQ(::chmod(target.c_str(), 0600), 0);
  const std::vector<uint8_t> bytes = pattern(100, 3);
  const Status status = writeFileAtomically(target.string(), bytes);
  ASSERT_TRUE(status.isOk()) << status.toString();
  EXPECT_TRUE(readFile(target) == bytes);
  EXPECT_EQ(permissionsOf(target), mode_t{0600});
  EXPECT_TRUE(tempFilesIn(dir_).empty());
}

TEST_F(AtomicFileTest, MissingFolderFailsAndNamesThePath) {
  const std::string target = (dir_ / "no_such_folder" / "model.lfm").string();
  const Status status = writeFileAtomically(target, pattern(10, 4));
  ASSERT_FALSE(status.isOk());
  EXPECT_EQ(status.code(), StatusCode::IoError);
  EXPECT_NE(status.message().find(target), std::string::npos) << status.message();
}

TEST_F(AtomicFileTest, PathWithoutFileNameIsInvalidArgument) {
  EXPECT_EQ(writeFileAtomically("", pattern(10, 5)).code(), StatusCode::InvalidArgument);
  EXPECT_EQ(writeFileAtomically(dir_.string() + "/", pattern(10, 5)).code(), StatusCode::InvalidArgument);
}

TEST(AtomicWriteStepCount, CountsOneStepPerMiBPiece) {
  EXPECT_EQ(atomicWriteStepCount(1), 7);
  EXPECT_EQ(atomicWriteStepCount(kMiB), 7);
  EXPECT_EQ(atomicWriteStepCount(kMiB + 1), 8);
  EXPECT_EQ(atomicWriteStepCount(5 * kMiB / 2), 9);
}

// Every step fails in turn; whatever step it is, a reader must find old or new bytes and no litter.
TEST_F(AtomicFileTest, InjectedFailureAtEveryStepLeavesOldOrNewAndNoTempFile) {
  const std::vector<uint8_t> old_bytes = pattern(3 * kMiB / 2, 6);
  const std::vector<uint8_t> new_bytes = pattern(5 * kMiB / 2, 7);
  const int step_count = atomicWriteStepCount(new_bytes.size());
  const int rename_step = step_count - 3;
  for (int step = 0; step < step_count; ++step) {
    const fs::path target = dir_ / "model.lfm";
    writePlain(target, old_bytes);
    const WriteFaultInjection fault{.fail_at_step = step, .crash = false};
    const Status status = writeFileAtomically(target.string(), new_bytes, &fault);
    ASSERT_FALSE(status.isOk()) << "step " << step;
    EXPECT_EQ(status.code(), StatusCode::IoError);
    EXPECT_NE(status.message().find(target.string()), std::string::npos) << status.message();
    EXPECT_NE(status.message().find("step " + std::to_string(step)), std::string::npos) << status.message();
    expectOldOrNew(target, old_bytes, new_bytes, step, rename_step);
    EXPECT_TRUE(tempFilesIn(dir_).empty()) << "step " << step << " left " << tempFilesIn(dir_).front();
  }
}

// A crash skips all cleanup, so it runs in a child process; the parent then plays the next reader.
TEST_F(AtomicFileTest, CrashAtEveryStepLeavesOldOrNew) {
  const std::vector<uint8_t> old_bytes = pattern(3 * kMiB / 2, 8);
  const std::vector<uint8_t> new_bytes = pattern(5 * kMiB / 2, 9);
  const int step_count = atomicWriteStepCount(new_bytes.size());
  const int rename_step = step_count - 3;
  for (int step = 0; step < step_count; ++step) {
    const fs::path folder = dir_ / ("step_" + std::to_string(step));  // stale temp files stay apart
    ASSERT_TRUE(fs::create_directory(folder));
    const fs::path target = folder / "model.lfm";
    writePlain(target, old_bytes);
    const WriteFaultInjection fault{.fail_at_step = step, .crash = true};
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const Status status = writeFileAtomically(target.string(), new_bytes, &fault);
      _exit(status.isOk() ? 0 : 1);  // reaching here means the crash step was never reached
    }
    int wait_status = 0;
    ASSERT_EQ(::waitpid(child, &wait_status, 0), child);
    ASSERT_TRUE(WIFEXITED(wait_status)) << "step " << step;
    EXPECT_EQ(WEXITSTATUS(wait_status), kCrashExitCode) << "step " << step;
    expectOldOrNew(target, old_bytes, new_bytes, step, rename_step);
  }
}

// A run's outputs commit together: until the first rename, a failure at any step leaves every target
// as it was; after the renames, both hold the new bytes. Never a temp file left.
TEST_F(AtomicFileTest, BatchFailureBeforeTheRenamesLeavesEveryOutputOld) {
  const fs::path lfm = dir_ / "model.lfm", report = dir_ / "report.json";
  const std::vector<uint8_t> old_lfm = pattern(3000, 10), old_report = pattern(200, 11);
  const std::vector<uint8_t> new_lfm = pattern(kMiB + 5, 12), new_report = pattern(300, 13);
  // create, 2 pieces, fsync, close; create, 1 piece, fsync, close; 2 renames; 2 × (open + fsync folder)
  const int step_count = (4 + 1) + (3 + 1) + 2 + 2 * 2;
  const int first_rename = 9;
  for (int step = 0; step < step_count; ++step) {
    writePlain(lfm, old_lfm);
    writePlain(report, old_report);
    const WriteFaultInjection fault{.fail_at_step = step, .crash = false};
    Status status;
    {
      OutputBatch batch(&fault);
      status = batch.add(lfm.string(), new_lfm);
      if (status.isOk()) status = batch.add(report.string(), new_report);
      if (status.isOk()) status = batch.commit();
    }
    ASSERT_FALSE(status.isOk()) << "step " << step;
    EXPECT_NE(status.message().find("step " + std::to_string(step)), std::string::npos) << status.message();
    if (step < first_rename) {
      EXPECT_TRUE(readFile(lfm) == old_lfm) << "step " << step;
      EXPECT_TRUE(readFile(report) == old_report) << "step " << step;
    }
    if (step > first_rename + 1) {
      EXPECT_TRUE(readFile(lfm) == new_lfm) << "step " << step;
      EXPECT_TRUE(readFile(report) == new_report) << "step " << step;
    }
    EXPECT_TRUE(tempFilesIn(dir_).empty()) << "step " << step << " left " << tempFilesIn(dir_).front();
  }
  writePlain(lfm, old_lfm);
  OutputBatch batch;
  ASSERT_TRUE(batch.add(lfm.string(), new_lfm).isOk());
  ASSERT_TRUE(batch.add(report.string(), new_report).isOk());
  EXPECT_TRUE(readFile(lfm) == old_lfm) << "nothing is renamed before commit";
  ASSERT_TRUE(batch.commit().isOk());
  EXPECT_TRUE(readFile(lfm) == new_lfm);
  EXPECT_TRUE(readFile(report) == new_report);
  EXPECT_TRUE(tempFilesIn(dir_).empty());
}

TEST_F(AtomicFileTest, ABatchThatIsNeverCommittedChangesNothing) {
  const fs::path target = dir_ / "model.lfm";
  writePlain(target, pattern(100, 14));
  {
    OutputBatch batch;
    ASSERT_TRUE(batch.add(target.string(), pattern(50, 15)).isOk());
  }
  EXPECT_TRUE(readFile(target) == pattern(100, 14));
  EXPECT_TRUE(tempFilesIn(dir_).empty());
}

TEST_F(AtomicFileTest, TempFilesNameTheirTargetAndWriter) {
  const fs::path target = dir_ / "model.lfm";
  OutputBatch batch;
  ASSERT_TRUE(batch.add(target.string(), pattern(50, 16)).isOk());
  const std::vector<std::string> temps = tempFilesIn(dir_);
  ASSERT_EQ(temps.size(), 1u);
  EXPECT_EQ(temps[0].rfind("model.lfm.tmp." + std::to_string(::getpid()) + ".", 0), 0u) << temps[0];
}

}  // namespace
}  // namespace lfm

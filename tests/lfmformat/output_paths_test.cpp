// Output paths checked before any work, and the temps of killed writers (lfmformat/cli/output_paths.h,
// lfmformat/atomic_file.h).

#include "lfmformat/cli/output_paths.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace lfm::cli {
namespace {

namespace fs = std::filesystem;

class OutputPathsTest : public testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::path(testing::TempDir()) / "output_paths_test.XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
    write(dir_ / "mesh.obj", "v 0 0 0\n");
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(dir_, error);
  }
  static void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<NamedPath> mesh() const { return {{"--mesh", at("mesh.obj")}}; }

  fs::path dir_;
};

TEST_F(OutputPathsTest, AFreshFileInAnExistingFolderIsFine) {
  EXPECT_TRUE(checkOutputPaths({{"--out", at("a.lfm")}, {"--report", at("r.json")}}, mesh()).isOk());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1) << "the probe file stayed";
}

TEST_F(OutputPathsTest, AnOutputThatIsAnInputIsRefusedHoweverItIsSpelt) {
  fs::create_directory(dir_ / "sub");
  fs::create_hard_link(dir_ / "mesh.obj", dir_ / "hard.obj");
  fs::create_symlink(dir_ / "mesh.obj", dir_ / "soft.obj");
  for (const std::string& spelling : {at("mesh.obj"), at("sub/../mesh.obj"), at("./mesh.obj"), at("hard.obj"),
                                      at("soft.obj")}) {
    const Status status = checkOutputPaths({{"--out", spelling}}, mesh());
    EXPECT_EQ(status.code(), StatusCode::InvalidArgument) << spelling;
    EXPECT_NE(status.message().find("--mesh"), std::string::npos) << status.message();
  }
}

TEST_F(OutputPathsTest, TwoOutputsThatAreOneFileAreRefusedEvenBeforeTheyExist) {
  fs::create_directory(dir_ / "sub");
  const Status status = checkOutputPaths({{"--out", at("new.lfm")}, {"--report", at("sub/../new.lfm")}}, mesh());
  EXPECT_EQ(status.code(), StatusCode::InvalidArgument);
  EXPECT_NE(status.message().find("--report"), std::string::npos) << status.message();
}

TEST_F(OutputPathsTest, FoldersDevicesAndMissingFoldersAreIoErrors) {
  fs::create_directory(dir_ / "sub");
  for (const std::string& path : {at("sub"), at("sub/"), std::string("/dev/null"), at("missing/a.lfm"),
                                  at("mesh.obj/a.lfm"), std::string()}) {
    const Status status = checkOutputPaths({{"--out", path}}, {});
    EXPECT_EQ(status.code(), StatusCode::IoError) << "'" << path << "': " << status.toString();
  }
}

TEST_F(OutputPathsTest, InputsThatDoNotExistAreLeftToTheirLoaders) {
  EXPECT_TRUE(checkOutputPaths({{"--out", at("a.lfm")}}, {{"--mesh", at("none.obj")}}).isOk());
}

// Root ignores permission bits, so an unwritable folder is a read-only mount (or, failing that, a
// folder that the unprivileged user "nobody" may not write, checked in a child running as nobody).
TEST_F(OutputPathsTest, AFolderThatTakesNoFilesIsFoundBeforeAnyWork) {
  const fs::path folder = dir_ / "ro";
  fs::create_directory(folder);
  const std::string mount = "mount -t tmpfs -o ro,size=64k tmpfs '" + folder.string() + "' 2>/dev/null";
  if (::geteuid() == 0 && std::system(mount.c_str()) == 0) {
    const Status status = checkOutputPaths({{"--out", (folder / "a.lfm").string()}}, {});
    EXPECT_EQ(status.code(), StatusCode::IoError) << status.toString();
    EXPECT_NE(status.message().find("Read-only"), std::string::npos) << status.message();
    EXPECT_EQ(std::system(("umount '" + folder.string() + "'").c_str()), 0);
    return;
  }
  if (::geteuid() == 0) {
    ASSERT_EQ(::chmod(dir_.c_str(), 0755), 0);  // nobody must reach the folder, not write it
    ASSERT_EQ(::chmod(folder.c_str(), 0555), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) _exit(77);
      const Status status = checkOutputPaths({{"--out", (folder / "a.lfm").string()}}, {});
      _exit(status.code() == StatusCode::IoError ? 0 : 1);
    }
    int wait_status = 0;
    ASSERT_EQ(::waitpid(child, &wait_status, 0), child);
    ASSERT_TRUE(WIFEXITED(wait_status));
    if (WEXITSTATUS(wait_status) == 77) GTEST_SKIP() << "neither a read-only mount nor user nobody is available";
    EXPECT_EQ(WEXITSTATUS(wait_status), 0);
    return;
  }
  ASSERT_EQ(::chmod(folder.c_str(), 0555), 0);
  EXPECT_EQ(checkOutputPaths({{"--out", (folder / "a.lfm").string()}}, {}).code(), StatusCode::IoError);
}

// A pid that belonged to a process that has exited (reaped), so no process has it now.
pid_t deadPid() {
  const pid_t child = ::fork();
  if (child == 0) _exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST_F(OutputPathsTest, OnlyTempsOfDeadWritersOfTheSameTargetAreRemoved) {
  const std::string target = at("out.lfm");
  const std::string dead = tempPrefixFor(target, deadPid()) + "Ab12Cd";
  const std::string live = tempPrefixFor(target, ::getpid()) + "Ab12Cd";
  const std::string other_target = tempPrefixFor(at("other.lfm"), deadPid()) + "Ab12Cd";
  const std::string old_style = target + ".tmp.Ab12Cd";  // before temps named their owner: unknown
  for (const std::string& path : {dead, live, other_target, old_style}) write(path, "x");
  const std::vector<std::string> lines = removeOrphanTempsOf({{"--out", target}});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find(dead), std::string::npos) << lines[0];
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other_target));
  EXPECT_TRUE(fs::exists(old_style));
}

TEST_F(OutputPathsTest, AKilledWriteLeavesATempThatTheNextRunRemoves) {
  const std::string target = at("out.lfm");
  write(target, "old");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const WriteFaultInjection fault{.fail_at_step = 1, .crash = true, .kill = true};
    const std::string bytes(5000, 'n');
    (void)writeFileAtomically(target, {reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()}, &fault);
    _exit(0);
  }
  int wait_status = 0;
  ASSERT_EQ(::waitpid(child, &wait_status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(wait_status));
  EXPECT_EQ(WTERMSIG(wait_status), SIGKILL);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 3) << "mesh, target, temp";
  EXPECT_EQ(removeOrphanTempsOf({{"--out", target}}).size(), 1u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);
  std::ifstream in(target);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "old");
}

TEST(WriteFaultFromEnvironment, UnsetMeansNoFault) {
  if (std::getenv("LFM_TEST_KILL_AT_WRITE_STEP") != nullptr) GTEST_SKIP() << "the variable is set for this run";
  EXPECT_EQ(writeFaultFromEnvironment(), nullptr);
}

}  // namespace
}  // namespace lfm::cli

// A GoogleTest global environment for app_window_tests: when DISPLAY is unset or cannot be
// opened, it starts `Xvfb :N -screen 0 1280x1024x24 -nolisten tcp` on a free display number,
// waits until the server accepts connections, points DISPLAY at it, and stops it at the end.

#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>

extern char** environ;

namespace {

constexpr int kFirstDisplay = 90, kLastDisplay = 140;
constexpr auto kStartTimeout = std::chrono::seconds(15);
constexpr auto kStopTimeout = std::chrono::seconds(5);

// Whether GLFW can open the current DISPLAY (it opens the X connection in glfwInit).
bool displayOpens() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return false;
  glfwSetErrorCallback(nullptr);
  const bool ok = glfwInit() == GLFW_TRUE;
  if (ok) glfwTerminate();
  return ok;
}

bool acceptsConnections(int display) {
  const std::string path = "/tmp/.X11-unix/X" + std::to_string(display);
  const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
  const bool connected = connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
  close(fd);
  return connected;
}

// The pid in display's lock file (/tmp/.X<N>-lock, the server's pid as text), or −1. Two test
// processes can pick the same free number at once; the one whose server lost the race must not
// take the winner's socket for its own (the winner stops it when its tests end).
pid_t lockOwner(int display) {
  std::FILE* lock = std::fopen(("/tmp/.X" + std::to_string(display) + "-lock").c_str(), "r");
  if (!lock) return -1;
  long pid = -1;
  if (std::fscanf(lock, "%ld", &pid) != 1) pid = -1;
  std::fclose(lock);
  return pid_t(pid);
}

// Waits for `pid` at most `timeout`; true when it exited.
bool waitForExit(pid_t pid, std::chrono::steady_clock::duration timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

class XvfbEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    if (displayOpens()) return;
    for (int display = kFirstDisplay; display <= kLastDisplay; ++display) {
      // A lock file or socket means another server has (or had) this number.
      if (std::filesystem::exists("/tmp/.X" + std::to_string(display) + "-lock") ||
          std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(display)))
        continue;
      if (start(display)) {
        setenv("DISPLAY", (":" + std::to_string(display)).c_str(), 1);
        std::printf("xvfb_environment: started Xvfb on :%d (pid %d)\n", display, int(pid_));
        return;
      }
    }
    GTEST_FAIL() << "could not start Xvfb on any display :" << kFirstDisplay << " … :" << kLastDisplay
                 << " (is the xvfb package installed?)";
  }

  void TearDown() override {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    if (!waitForExit(pid_, kStopTimeout)) {
      kill(pid_, SIGKILL);
      waitForExit(pid_, kStopTimeout);
    }
    pid_ = -1;
  }

 private:
  // Spawns Xvfb on `display` and waits until it accepts connections; false (and the process
  // reaped) when it exits first or does not come up in time.
  bool start(int display) {
    const std::string name = ":" + std::to_string(display);
    const char* argv[] = {"Xvfb", name.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp", nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = -1;
    const int spawned = posix_spawnp(&pid, "Xvfb", &actions, nullptr, const_cast<char* const*>(argv), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return false;
    const auto deadline = std::chrono::steady_clock::now() + kStartTimeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (acceptsConnections(display) && lockOwner(display) == pid) {
        pid_ = pid;
        return true;
      }
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) return false;  // e.g. the display was taken meanwhile
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGKILL);
    waitForExit(pid, kStopTimeout);
    return false;
  }

  pid_t pid_ = -1;
};

// Registered before main() runs (gtest_main); GoogleTest owns and deletes the environment.
[[maybe_unused]] ::testing::Environment* const kXvfbEnvironment =
    ::testing::AddGlobalTestEnvironment(new XvfbEnvironment);

}  // namespace

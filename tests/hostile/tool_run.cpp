#include "tool_run.h"

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <thread>

#include "lfmformat/crc32.h"

namespace lfm::hostile {

namespace fs = std::filesystem;

ToolRun runTool(const std::string& tool, const std::vector<std::string>& args, const RunSettings& settings) {
  const fs::path err_path = settings.folder.parent_path() / (settings.folder.filename().string() + ".stderr");
  std::vector<std::string> argv_text{tool};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  const pid_t child = ::fork();
  if (child == 0) {
    ::setpgid(0, 0);  // its own group, so a hang can be killed with whatever it started
    const int null_fd = ::open("/dev/null", O_WRONLY);
    const int err_fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (null_fd < 0 || err_fd < 0 || ::dup2(null_fd, 1) < 0 || ::dup2(err_fd, 2) < 0) _exit(120);
    if (::chdir(settings.folder.c_str()) != 0) _exit(121);
    for (const std::string& variable : settings.environment) ::putenv(const_cast<char*>(variable.c_str()));
    if (settings.as_nobody && (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0)) _exit(kExitCannotDropPrivileges);
    std::vector<char*> argv;
    for (std::string& arg : argv_text) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(tool.c_str(), argv.data());
    _exit(kExitCannotExec);
  }
  ToolRun run;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(settings.seconds);
  while (::waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-child, SIGKILL);
      ::waitpid(child, &status, 0);
      run.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  run.exited = !run.timed_out && WIFEXITED(status);
  if (run.exited) run.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  std::ifstream err(err_path);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  fs::remove(err_path);
  return run;
}

Snapshot snapshotFolder(const fs::path& folder) {
  Snapshot files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(folder)) {
    const std::string name = fs::relative(entry.path(), folder).string();
    if (entry.is_symlink()) {
      files[name] = "link to " + fs::read_symlink(entry.path()).string();
    } else if (entry.is_regular_file()) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string bytes(std::istreambuf_iterator<char>(in), {});
      files[name] = std::to_string(bytes.size()) + " bytes, crc " +
                    std::to_string(crc32({reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()}));
    } else if (entry.is_directory()) {
      files[name] = "folder";
    }
  }
  return files;
}

std::vector<std::string> tempFilesUnder(const fs::path& folder) {
  std::vector<std::string> temps;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.path().filename().string().find(".tmp.") != std::string::npos)
      temps.push_back(fs::relative(entry.path(), folder).string());
  }
  return temps;
}

}  // namespace lfm::hostile

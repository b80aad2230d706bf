#include "offline/tools/progress.h"

#include <unistd.h>

namespace lfm {

ProgressPrinter::ProgressPrinter(std::string tool, bool quiet)
    : tool_(std::move(tool)), quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1) {}

void ProgressPrinter::finishBar() {
  if (bar_open_) std::fputc('\n', stderr);
  bar_open_ = false;
}

void ProgressPrinter::update(const std::string& stage, size_t done, size_t total) {
  if (quiet_ || total == 0) return;
  if (stage != stage_) {
    finishBar();
    stage_ = stage;
    last_tenth_ = -1;
    stage_start_ = std::chrono::steady_clock::now();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_start_).count();
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = int(kWidth * done / total);
    std::fprintf(stderr, "\r%s: %-24s [%s%s] %zu/%zu %.1f s", tool_.c_str(), stage.c_str(),
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done, total, seconds);
    bar_open_ = true;
    if (done == total) finishBar();
  } else {
    const int tenth = int(10 * done / total);
    if (tenth == last_tenth_) return;
    last_tenth_ = tenth;
    std::fprintf(stderr, "%s: %s %zu/%zu (%.1f s)\n", tool_.c_str(), stage.c_str(), done, total, seconds);
  }
  std::fflush(stderr);
}

void ProgressPrinter::message(const std::string& text) {
  finishBar();
  std::fprintf(stderr, "%s: %s\n", tool_.c_str(), text.c_str());
}

}  // namespace lfm

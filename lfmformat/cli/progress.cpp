#include "lfmformat/cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace lfm {

std::string durationText(double seconds) {
  char text[48];
  const long whole = std::lround(std::max(seconds, 0.0));
  if (whole < 1) return "under 1 s";
  if (whole < 60) {
    std::snprintf(text, sizeof text, "%ld s", whole);
  } else if (whole < 3600) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", whole / 60, whole % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld h %02ld min", whole / 3600, whole / 60 % 60);
  }
  return text;
}

double secondsLeft(double elapsed, size_t done, size_t total) {
  if (done == 0 || total < done || elapsed < kEtaMinSeconds) return -1;
  return elapsed * double(total - done) / double(done);
}

ProgressPrinter::ProgressPrinter(std::string tool, bool quiet, std::vector<std::string> stages)
    : ProgressPrinter(std::move(tool), quiet, std::move(stages), ProgressSink{stderr, isatty(STDERR_FILENO) == 1}) {}

ProgressPrinter::ProgressPrinter(std::string tool, bool quiet, std::vector<std::string> stages, ProgressSink sink)
    : tool_(std::move(tool)), quiet_(quiet), stages_(std::move(stages)), sink_(sink) {}

void ProgressPrinter::finishBar() {
  if (bar_open_) std::fputc('\n', sink_.stream);
  bar_open_ = false;
}

std::string ProgressPrinter::stageLabel(const std::string& stage) const {
  auto it = std::find(stages_.begin(), stages_.end(), stage);
  if (it == stages_.end()) return stage;
  return "[" + std::to_string(it - stages_.begin() + 1) + "/" + std::to_string(stages_.size()) + "] " + stage;
}

void ProgressPrinter::update(const std::string& stage, size_t done, size_t total) {
  if (quiet_ || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  auto [it, first] = state_.try_emplace(stage, StageState{now, -1});
  StageState& state = it->second;
  if (stage != stage_) {
    finishBar();
    stage_ = stage;
    if (!first && done < total && state.last_tenth >= 10) state = StageState{now, -1};  // the stage runs again
  }
  const double seconds = std::chrono::duration<double>(now - state.start).count();
  const double left = done < total ? secondsLeft(seconds, done, total) : -1;
  const std::string eta = left < 0 ? "" : left < 0.5 ? ", under 1 s left" : ", about " + durationText(left) + " left";
  const std::string label = stageLabel(stage);
  if (sink_.terminal) {
    constexpr int kWidth = 30;
    const int filled = int(kWidth * std::min(done, total) / total);
    // Trailing blanks wipe what a longer earlier line left on the terminal.
    std::fprintf(sink_.stream, "\r%s: %-30s [%s%s] %zu/%zu %.1f s%s      ", tool_.c_str(), label.c_str(),
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done, total, seconds,
                 eta.c_str());
    bar_open_ = true;
    state.last_tenth = int(10 * std::min(done, total) / total);
    if (done >= total) finishBar();
  } else {
    const int tenth = int(10 * std::min(done, total) / total);
    if (tenth == state.last_tenth) return;
    state.last_tenth = tenth;
    std::fprintf(sink_.stream, "%s: %s %zu/%zu (%.1f s%s)\n", tool_.c_str(), label.c_str(), done, total, seconds,
                 eta.c_str());
  }
  std::fflush(sink_.stream);
}

void ProgressPrinter::message(const std::string& text) {
  finishBar();
  std::fprintf(sink_.stream, "%s: %s\n", tool_.c_str(), text.c_str());
  std::fflush(sink_.stream);
}

}  // namespace lfm

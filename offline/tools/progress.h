#pragma once
// Progress of long stages on stderr: a redrawn bar when stderr is a terminal, a plain line per
// tenth of the work otherwise (logs stay short), no progress when quiet. Messages (warnings, files
// removed) are not progress: they print even when quiet.

#include <chrono>
#include <cstdio>
#include <string>

namespace lfm {

class ProgressPrinter {
 public:
  ProgressPrinter(std::string tool, bool quiet);
  // Thread-compatible: callers serialise calls (ConvertOptions::progress already does).
  void update(const std::string& stage, size_t done, size_t total);
  void message(const std::string& text);  // a line of its own, e.g. a warning

 private:
  void finishBar();

  std::string tool_;
  bool quiet_ = false;
  bool terminal_ = false;
  std::string stage_;
  int last_tenth_ = -1;
  bool bar_open_ = false;
  std::chrono::steady_clock::time_point stage_start_;
};

}  // namespace lfm

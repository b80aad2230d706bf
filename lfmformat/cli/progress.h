#pragma once
// Progress of long work on stderr, the one mechanism of every tool (lfmconvert, lfmsynth, lfmview's
// benchmark): a redrawn bar when stderr is a terminal, a plain line per tenth of a stage
// otherwise (logs stay short), nothing when quiet. Each line names the stage, its place among the
// tool's stages ("[3/7]") when the tool listed them, the work done and the time, and once a
// stage has run long enough to tell, an estimate of the time it has left. Messages (warnings,
// files removed) are not progress: they print even when quiet.

#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace lfm {

// A stage's estimate needs this much of it behind it: earlier, start-up costs (allocation, the
// first images decoded) dominate and the extrapolation swings.
inline constexpr double kEtaMinSeconds = 1.0;

// "42 s", "3 min 05 s", "1 h 02 min": seconds as a person reads them.
std::string durationText(double seconds);
// The time a stage has left when done of total took elapsed seconds, extrapolated linearly;
// negative when there is nothing to go on yet (done 0, or elapsed under kEtaMinSeconds).
double secondsLeft(double elapsed, size_t done, size_t total);

struct ProgressSink {
  std::FILE* stream = stderr;
  bool terminal = false;  // redraw one bar instead of printing lines
};

class ProgressPrinter {
 public:
  // stages: the names update() will see, in order, for the "[i/n]" of each line; a stage not in
  // it prints without one. The sink is stderr, a bar when it is a terminal.
  ProgressPrinter(std::string tool, bool quiet, std::vector<std::string> stages = {});
  ProgressPrinter(std::string tool, bool quiet, std::vector<std::string> stages, ProgressSink sink);
  // Thread-compatible: callers serialise calls (ConvertOptions::progress already does).
  void update(const std::string& stage, size_t done, size_t total);
  void message(const std::string& text);  // a line of its own, e.g. a warning

 private:
  void finishBar();
  std::string stageLabel(const std::string& stage) const;

  std::string tool_;
  bool quiet_ = false;
  std::vector<std::string> stages_;
  ProgressSink sink_;
  // Per stage, so that a stage run inside another (VQ inside each allocation of --quality auto)
  // leaves the outer one's clock and lines as they were.
  struct StageState {
    std::chrono::steady_clock::time_point start;
    int last_tenth = -1;
  };
  std::map<std::string, StageState> state_;
  std::string stage_;
  bool bar_open_ = false;
};

}  // namespace lfm

#pragma once
// What a converter stage cost: wall time and the process's peak memory when it ended.

#include <chrono>
#include <cstdint>
#include <string>

namespace lfm {

struct StageReport {
  std::string name;
  double seconds = 0;           // wall clock
  uint64_t peak_rss_bytes = 0;  // process peak resident memory at the end of the stage
};

// Process peak resident set size so far, bytes.
uint64_t peakRssBytes();

// Times consecutive stages: lap() ends the stage running since construction (or the last lap or
// restart) and starts the next one.
struct StageClock {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  StageReport lap(std::string name);
  void restart() { start = std::chrono::steady_clock::now(); }
  double seconds() const;  // since start
};

}  // namespace lfm

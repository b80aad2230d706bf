#include "offline/convert/stage_clock.h"

#include <sys/resource.h>

namespace lfm {

uint64_t peakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return uint64_t(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

double StageClock::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

StageReport StageClock::lap(std::string name) {
  StageReport stage{std::move(name), seconds(), peakRssBytes()};
  restart();
  return stage;
}

}  // namespace lfm

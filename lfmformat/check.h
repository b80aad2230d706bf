#pragma once
// The programmer-error channel: an invariant that must hold in every build, release included
// (RelWithDebInfo defines NDEBUG, which turns assert() off). A failed check prints
// "file:line: check failed: <expression>[: <message>]" on stderr and aborts; expected failures
// (bad files, bad arguments, a missing GPU feature) are a Status instead (lfmformat/status.h).
// Not for hot inner loops where the branch would cost measurable time.

namespace lfm {

// LFM_CHECK's slow path. message may be null.
[[noreturn]] void checkFailed(const char* file, int line, const char* expression, const char* message);

}  // namespace lfm

#define LFM_CHECK(condition)                                       \
  do {                                                             \
    if (!(condition)) [[unlikely]]                                 \
      ::lfm::checkFailed(__FILE__, __LINE__, #condition, nullptr); \
  } while (false)

// message: a const char* saying what the broken invariant means.
#define LFM_CHECK_MSG(condition, message)                            \
  do {                                                               \
    if (!(condition)) [[unlikely]]                                   \
      ::lfm::checkFailed(__FILE__, __LINE__, #condition, (message)); \
  } while (false)

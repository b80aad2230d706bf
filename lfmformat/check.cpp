#include "lfmformat/check.h"

#include <cstdio>
#include <cstdlib>

namespace lfm {

void checkFailed(const char* file, int line, const char* expression, const char* message) {
  if (message)
    std::fprintf(stderr, "%s:%d: check failed: %s: %s\n", file, line, expression, message);
  else
    std::fprintf(stderr, "%s:%d: check failed: %s\n", file, line, expression);
  std::fflush(stderr);
  std::abort();
}

}  // namespace lfm

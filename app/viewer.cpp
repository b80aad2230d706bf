#include "app/viewer.h"

#include <cstdio>

namespace lfm::app {

int runViewerCommand(int, char**) {
  std::fprintf(stderr, "lfmview: the window viewer is being written\n");
  return 1;
}

std::string viewerUsage() { return "  (viewer options: being written)\n"; }

}  // namespace lfm::app

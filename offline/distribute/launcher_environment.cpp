#include "offline/distribute/launcher_environment.h"

#include <cstdlib>
#include <initializer_list>

namespace lfm {

bool launchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

}  // namespace lfm

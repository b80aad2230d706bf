#include "offline/vector_quantizer.h"

namespace lfm {

Result<VqResult> quantizeVectors(const float*, size_t, size_t, const VqOptions&) {
  return invalidArgument("quantizeVectors: not implemented yet");
}

}  // namespace lfm

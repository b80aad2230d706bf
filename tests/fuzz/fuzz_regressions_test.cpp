// The .lfm reader's harness over its stored inputs (fuzz_stored_inputs.h).

#include "fuzz_stored_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

TEST(FuzzRegressions, EveryStoredInputPassesTheHarness) {
  lfm::fuzz::expectEveryStoredInputPasses("lfm_reader", LLVMFuzzerTestOneInput);
}

}  // namespace

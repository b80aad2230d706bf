// libFuzzer entry point for the .lfm reader. The first byte picks the mode: checksums verified
// (what users get) or skipped, so that mutations reach the chunk decoders and Draco behind the
// CRCs. Any accepted model must serialise again and read back identically.

#include <cstdint>
#include <cstdlib>
#include <span>

#include "lfmformat/reader.h"
#include "lfmformat/writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  lfm::ReadOptions options;
  options.verify_checksums = (data[0] & 1) == 0;
  std::span<const uint8_t> file(data + 1, size - 1);
  lfm::Result<lfm::LfmFile> model = lfm::readLfm(file, options);
  if (!model.isOk()) return 0;
  lfm::Result<std::vector<uint8_t>> again = lfm::serializeLfm(model.value());
  if (!again.isOk()) std::abort();  // the reader accepted what the writer refuses
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(again.value());
  if (!back.isOk() || !(back.value() == model.value())) std::abort();
  return 0;
}

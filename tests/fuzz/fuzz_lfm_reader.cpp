// libFuzzer entry point for the .lfm reader. The first byte picks the mode: checksums verified
// (what users get) or skipped, so that mutations reach the chunk decoders and Draco behind the
// CRCs. Any accepted model must serialise again and read back identically (for quantised
// geometry: identically but for positions, which may move within the 1.5-step slack the
// validator allows, since re-quantising grids with absurd ranges is not exact).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "lfmformat/reader.h"
#include "lfmformat/writer.h"

static bool sameModel(const lfm::LfmFile& a, const lfm::LfmFile& b) {
  if (a.geometry.position_quantization_bits == 0) return a == b;
  lfm::LfmFile a_rest = a, b_rest = b;
  a_rest.geometry.positions.clear();
  b_rest.geometry.positions.clear();
  if (!(a_rest == b_rest) || a.geometry.positions.size() != b.geometry.positions.size()) return false;
  float lo = INFINITY, hi = -INFINITY;
  for (float p : a.geometry.positions) lo = std::min(lo, p), hi = std::max(hi, p);
  const float step = (hi - lo) / float((1u << a.geometry.position_quantization_bits) - 1);
  for (size_t i = 0; i < a.geometry.positions.size(); ++i)
    if (!(std::fabs(a.geometry.positions[i] - b.geometry.positions[i]) <= 1.5f * step)) return false;
  return true;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  lfm::ReadOptions options;
  options.verify_checksums = (data[0] & 1) == 0;
  std::span<const uint8_t> file(data + 1, size - 1);
  lfm::Result<lfm::LfmFile> model = lfm::readLfm(file, options);
  if (!model.isOk()) return 0;
  lfm::Result<std::vector<uint8_t>> again = lfm::serializeLfm(model.value());
  // The writer may refuse only quantised positions Draco cannot store faithfully (its self-check).
  if (!again.isOk() && model.value().geometry.position_quantization_bits > 0 &&
      again.status().code() == lfm::StatusCode::Unsupported)
    return 0;
  if (!again.isOk()) std::abort();  // the reader accepted what the writer refuses
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(again.value());
  if (!back.isOk() || !sameModel(back.value(), model.value())) std::abort();
  return 0;
}

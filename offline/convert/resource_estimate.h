#pragma once
// What a conversion will need, estimated from its options and input sizes before the work starts,
// so that a run that cannot fit is refused in a second (exit 2, with the estimate) instead of
// growing for minutes until the machine kills it (docs/lfmconvert.md, "Memory").

#include <cstdint>
#include <string>

#include "lfmformat/status.h"
#include "offline/convert/convert.h"

namespace lfm {

struct ResourceInputs {
  uint64_t image_pixels = 0;  // training and test views
  uint32_t vertices = 0, triangles = 0;
  int surface_resolution = 0;  // S, resolved
};

// Bytes. The maps are counted as if every vertex got K terms, since the options allow that (a glossy
// capture, or --max-error 0, gets it): the estimate is for the worst case the options permit.
struct ResourceEstimate {
  uint64_t images = 0;     // the photographs as float RGBA
  uint64_t maps = 0;       // light-field maps as floats: diffuse, surface and view maps at K terms
  uint64_t workspace = 0;  // fitting workspace, all threads
  uint64_t peak = 0;       // estimated peak resident memory of the whole run
};

ResourceEstimate estimateConversion(const ResourceInputs& inputs, const ConvertOptions& options);
// The images and the process alone: what a run needs before any map exists.
ResourceEstimate estimateImages(uint64_t image_pixels);

// The memory a run may use: options.max_memory_bytes, else the machine's physical memory or its
// control group's limit when that is lower.
uint64_t memoryLimit(const ConvertOptions& options);

// InvalidArgument when the estimate is above the limit, with the estimate, its parts and what to
// change; ok otherwise.
Status checkMemory(const ResourceEstimate& estimate, uint64_t limit, const std::string& when);

// The maps' tiles must fit an atlas (map resolution + gutters ≤ --max-atlas-size); an explicit S and
// N are checked before any work, an automatic S once it is known. InvalidArgument names the option.
Status checkTileSizes(const ConvertOptions& options, int surface_resolution);

std::string gibText(uint64_t bytes);  // "3.2 GiB", "512 MiB"

}  // namespace lfm

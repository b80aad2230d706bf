#include "offline/convert/resource_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <thread>

#include "offline/fit/light_field.h"

namespace lfm {
namespace {

// The peak over the run, in units of the worst-case maps' float bytes: the fits, the maps gathered
// from them, and the compression stage's copies (VQ training sets, atlases, BC1 blocks, the
// serialised file). Measured (docs/lfmconvert.md, "Memory"), peak minus process and images over
// the worst-case maps: 2.4-3.9 with VQ, 2.7-5.1 with atlases of every map (bc1, none); the
// factors sit 15 % above the largest measured.
constexpr double kPeakOverMapsWithVq = 4.5;
constexpr double kPeakOverMapsWithoutVq = 6.0;
constexpr uint64_t kProcessBytes = uint64_t(128) << 20;  // code, libraries, Embree, allocator pools
constexpr uint64_t kBytesPerImagePixel = 16;             // float RGBA (capture/image.h)

uint64_t cgroupLimit() {
  std::ifstream in("/sys/fs/cgroup/memory.max");  // cgroup v2; "max" means none
  uint64_t limit = 0;
  if (in >> limit) return limit;
  std::ifstream v1("/sys/fs/cgroup/memory/memory.limit_in_bytes");
  if (v1 >> limit) return limit;
  return 0;
}

}  // namespace

std::string gibText(uint64_t bytes) {
  char text[32];
  if (bytes >= (uint64_t(1) << 30))
    std::snprintf(text, sizeof text, "%.1f GiB", double(bytes) / double(uint64_t(1) << 30));
  else
    std::snprintf(text, sizeof text, "%.0f MiB", double(bytes) / double(uint64_t(1) << 20));
  return text;
}

ResourceEstimate estimateConversion(const ResourceInputs& in, const ConvertOptions& options) {
  // Doubles: the options allow products far beyond 64 bits (N = 4096, S = 4096, a million vertices).
  const double nodes = surfaceNodeCount(in.surface_resolution);
  const double grid = double(options.view_resolution) * options.view_resolution;
  const double k = options.max_terms;
  const double floats_per_rgb = 3 * 4;
  // Diffuse maps per triangle; surface maps per term and triangle corner; view maps per term and vertex.
  const double maps = floats_per_rgb * (in.triangles * nodes + k * 3.0 * in.triangles * nodes + k * in.vertices * grid);
  // Per thread: every channel's K view and surface factors while a vertex is fitted, twice over
  // (the factorisation's own and the copy it returns); a ring of about six triangles.
  const unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  const double per_thread = 2.0 * floats_per_rgb * std::max(1.0, k) * (grid + 6.0 * nodes);
  const bool vq = options.compression.vq && !options.compression.compare;
  const double factor = vq ? kPeakOverMapsWithVq : kPeakOverMapsWithoutVq;
  const double images = double(in.image_pixels) * kBytesPerImagePixel;
  const double peak = double(kProcessBytes) + images + threads * per_thread + factor * maps;
  auto bytes = [](double x) { return x >= 1.8e19 ? UINT64_MAX : uint64_t(x); };
  return {.images = bytes(images), .maps = bytes(maps), .workspace = bytes(threads * per_thread), .peak = bytes(peak)};
}

ResourceEstimate estimateImages(uint64_t image_pixels) {
  const double images = double(image_pixels) * kBytesPerImagePixel;
  const double peak = double(kProcessBytes) + images;
  return {.images = uint64_t(std::min(images, 1.8e19)), .peak = uint64_t(std::min(peak, 1.8e19))};
}

uint64_t memoryLimit(const ConvertOptions& options) {
  if (options.max_memory_bytes) return options.max_memory_bytes;
  const uint64_t physical = uint64_t(::sysconf(_SC_PHYS_PAGES)) * uint64_t(::sysconf(_SC_PAGE_SIZE));
  const uint64_t group = cgroupLimit();
  return group ? std::min(physical, group) : physical;
}

Status checkMemory(const ResourceEstimate& estimate, uint64_t limit, const std::string& when) {
  if (estimate.peak <= limit) return Status::ok();
  std::string parts = "images " + gibText(estimate.images);
  if (estimate.maps) {
    parts += ", light-field maps with --terms at every vertex " + gibText(estimate.maps) +
             " and the copies the stages make of them, fitting workspace " + gibText(estimate.workspace);
  }
  return invalidArgument(when + " this conversion would need about " + gibText(estimate.peak) + " of memory (" + parts +
                         "), more than the " + gibText(limit) +
                         " this run may use (--max-memory, default the machine's memory). Lower "
                         "--view-resolution, --surface-resolution or --terms, or raise --max-memory");
}

Status checkTileSizes(const ConvertOptions& options, int surface_resolution) {
  const uint32_t atlas = options.compression.max_atlas_size;
  // Gutters of one texel each side, widened to the next multiple of 4 for BC1 blocks.
  auto tile = [&](int resolution) {
    const uint32_t side = uint32_t(resolution) + 2;
    return options.compression.bc1 || options.compression.compare ? (side + 3) / 4 * 4 : side;
  };
  if (tile(options.view_resolution) > atlas) {
    return invalidArgument("--view-resolution " + std::to_string(options.view_resolution) + " needs tiles of " +
                           std::to_string(tile(options.view_resolution)) + " texels, more than --max-atlas-size " +
                           std::to_string(atlas));
  }
  if (surface_resolution && tile(surface_resolution) > atlas) {
    return invalidArgument("--surface-resolution " + std::to_string(surface_resolution) + " needs tiles of " +
                           std::to_string(tile(surface_resolution)) + " texels, more than --max-atlas-size " +
                           std::to_string(atlas));
  }
  return Status::ok();
}

}  // namespace lfm

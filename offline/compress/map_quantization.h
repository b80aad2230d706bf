#pragma once
// Vector quantisation of an object's light-field maps (dissertation §6.1): every map is a
// vector; maps of one kind and term form a group with a codebook of its own (the diffuse layer;
// per term k its surface maps and its view maps). The codebook becomes the group's map pool and
// every reference names a code vector, so the atlases the packer builds are the codebooks.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"
#include "offline/compress/vector_quantizer.h"
#include "offline/fit/light_field.h"

namespace lfm {

// Price-mode runs kept across quantizeMaps calls that differ in nothing but the price (a price
// search): a group whose split gain a kept run's VqResult::same_result_gains holds reuses that
// run, which quantizeVectors would return again exactly. Per group name, the latest runs made.
struct VqRunCache {
  std::map<std::string, std::vector<VqResult>> runs;
};

struct MapVqOptions {
  // Distortion-driven (when > 0): each group's codebook is the smallest that brings the group's
  // RMS quantisation error, measured on what it contributes to the radiance, to this value
  // (linear radiance units, like --max-error). A surface map's error counts multiplied by the
  // RMS of its term's view maps and a view map's by the RMS of its term's surface maps, so
  // terms that carry less energy get smaller codebooks by themselves.
  double target_rms = 0.004;
  // Ratio-driven (when ≥ 1 and target_rms is 0): every group gets ⌈maps / ratio⌉ code vectors.
  double ratio = 0;
  uint32_t max_codewords = 4096;  // per group, every mode
  // Rate–distortion mode (when price > 0; target_rms and ratio are then ignored): a group's
  // codebook grows only while each new code vector removes at least `price` × its bytes of
  // weighted error energy (Σ over the vertex light-field matrices' entries of squared error,
  // each vertex's weighted by vertex_weight). A group whose codebook reaches max_codewords
  // while that rule still asks for more is stored unquantised (every map its own code vector)
  // when the error the cap leaves costs more than price × the bytes that saves.
  double price = 0;
  const std::vector<double>* vertex_weight = nullptr;  // per vertex (price mode; null = all 1)
  const std::vector<uint32_t>* indices = nullptr;      // the maps' triangles (#T × 3; price mode, required)
  double texel_bytes = 0.5;                            // bytes a code vector's texels are stored with (BC1)
  uint64_t seed = 1;
  unsigned threads = 0;
  // Price mode: runs to reuse and to keep, when every call given it quantises the same maps with
  // the same options but the price (the results are the same as without it). May be null.
  VqRunCache* run_cache = nullptr;
  // progress(groups done, groups), after each group, from the calling thread; may be empty.
  std::function<void(size_t, size_t)> progress;
};

struct MapVqGroup {
  std::string name;   // "diffuse", "surface k", "view k" (k from 1)
  uint32_t maps = 0;  // distinct maps the group's references use
  uint32_t codewords = 0;
  double rms = 0;           // RMS quantisation error of the maps themselves
  double weighted_rms = 0;  // the same, as contributed to radiance (what target_rms bounds)
  int lloyd_iterations = 0;
  double lloyd_seconds = 0;
  // Price mode: false when the group is stored unquantised; why, in words; and the weighted
  // error energy its quantisation leaves (as the price counts it).
  bool quantized = true;
  std::string choice;
  double weighted_energy = 0;
  double weight_sum = 0;  // Σ over the group's maps of what a unit of a map's squared error costs
  bool reused = false;    // price mode: the codebook is a kept run's (MapVqOptions::run_cache)
};

struct MapVqReport {
  std::vector<MapVqGroup> groups;
  double seconds = 0;
};

// maps: as assembled for geometry (diffuse_map may be empty). Returns maps whose pools are the
// codebooks, sized and referenced the same way. Errors (InvalidArgument): neither or invalid
// targets; whatever quantizeVectors rejects.
Result<LightFieldMaps> quantizeMaps(const LightFieldMaps& maps, uint32_t triangle_count, uint32_t vertex_count,
                                    const MapVqOptions& options, MapVqReport* report);

}  // namespace lfm

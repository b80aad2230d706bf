#pragma once
// Vector quantisation of an object's light-field maps (dissertation §6.1): every map is a
// vector; maps of one kind and term form a group with a codebook of its own (the diffuse layer;
// per term k its surface maps and its view maps). The codebook becomes the group's map pool and
// every reference names a code vector, so the atlases the packer builds are the codebooks.

#include <cstdint>
#include <string>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"
#include "offline/fit/light_field.h"

namespace lfm {

struct MapVqOptions {
  // Distortion-driven (when > 0): each group's codebook is the smallest that brings the group's
  // RMS quantisation error, measured on what it contributes to the radiance, to this value
  // (linear radiance units, like --max-error). A surface map's error counts multiplied by the
  // RMS of its term's view maps and a view map's by the RMS of its term's surface maps, so
  // terms that carry less energy get smaller codebooks by themselves.
  double target_rms = 0.004;
  // Ratio-driven (when ≥ 1 and target_rms is 0): every group gets ⌈maps / ratio⌉ code vectors.
  double ratio = 0;
  uint32_t max_codewords = 4096;  // per group, either mode
  uint64_t seed = 1;
  unsigned threads = 0;
};

struct MapVqGroup {
  std::string name;   // "diffuse", "surface k", "view k" (k from 1)
  uint32_t maps = 0;  // distinct maps the group's references use
  uint32_t codewords = 0;
  double rms = 0;           // RMS quantisation error of the maps themselves
  double weighted_rms = 0;  // the same, as contributed to radiance (what target_rms bounds)
  int lloyd_iterations = 0;
  double lloyd_seconds = 0;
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

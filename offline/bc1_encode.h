#pragma once
// BC1 (S3TC DXT1) compression of atlases (dissertation §6.2). Quality: libsquish's cluster fit
// is the reference; range fit (libsquish) and stb_dxt are faster modes for previews.
//
// Map values are signed and unbounded (PCA) while BC1 stores UNORM [0, 1], so every tile gets
// its own scale and bias per channel, chosen from the tile's range: the 5:6:5 endpoints are
// spent on the values the tile really has.

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

enum class Bc1Quality {
  ClusterFit,  // libsquish kColourClusterFit: the reference quality
  RangeFit,    // libsquish kColourRangeFit: fast
  StbDxt,      // stb_dxt high-quality mode: fast
};

// Encodes width × height RGBA8 texels (row-major, alpha ignored; width and height multiples of
// 4) into BC1 blocks, row-major, 8 bytes each; parallel over block rows (threads 0 = all cores).
std::vector<uint8_t> encodeBc1(const uint8_t* rgba, uint32_t width, uint32_t height, Bc1Quality quality,
                               unsigned threads);

struct Bc1AtlasStats {
  double rms = 0;        // RMS error over every texel of every tile, RGB, in decoded units
  double peak = 0;       // largest absolute decoded value in the input tiles (PSNR's peak)
  double psnr_db = 0;    // 20·log10(peak / rms); +inf-free: capped at 200 dB for rms 0
  double max_error = 0;  // largest absolute decoded error of one channel
};

// The BC1 version of an RGBA16F, RGBA8 or BC1 atlas, decoded with the atlas's per-tile
// scale/bias or else `term` (the term record's scale/bias; identity for diffuse atlases).
// Every tile gets a per-tile scale/bias; width, height and tile sizes must be multiples of 4.
// Errors (InvalidArgument): sizes not multiples of 4, unsupported input format.
Result<Atlas> compressAtlasBc1(const Atlas& atlas, const ScaleBias& term, Bc1Quality quality, unsigned threads,
                               Bc1AtlasStats* stats);

}  // namespace lfm

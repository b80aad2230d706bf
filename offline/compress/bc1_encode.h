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
  ClusterFit,  // libsquish kColourClusterFit: the reference quality (iterative cluster fit
               // measured ≤ 0.4% lower RMS for 1.2–2× the time: not worth it)
  RangeFit,    // libsquish kColourRangeFit: ~50× faster, 12–45% higher RMS (measured)
  StbDxt,      // stb_dxt high-quality mode: fastest, 1–8% higher RMS than cluster fit
};

// Encodes width × height RGBA8 texels (row-major) into ⌈width / 4⌉ × ⌈height / 4⌉ BC1 blocks,
// row-major, 8 bytes each (texelBytes(Bc1Rgb, …)); partial edge blocks repeat the last row and
// column. Alpha is ignored: every block is opaque BC1_RGB, in the 4-colour or the 3-colour mode
// (never using the 3-colour mode's black entry). Channels are weighted equally. Each block is
// encoded in the channel-complemented mirror image that suits the encoders best (see the .cpp;
// squish and stb_dxt otherwise fail on colours varying orthogonally to grey). Parallel over
// block rows (threads 0 = all cores); the output is the same for every thread count.
std::vector<uint8_t> encodeBc1(const uint8_t* rgba, uint32_t width, uint32_t height, Bc1Quality quality,
                               unsigned threads);

// Errors of the BC1 atlas against the input, both decoded (stored × scale + bias) in float the
// way a renderer does, BC1 through decodeBc1ToRgba8.
struct Bc1AtlasStats {
  double rms = 0;        // RMS error over every texel of every tile (gutters included), RGB, in decoded units
  double peak = 0;       // largest absolute decoded value in the input tiles (PSNR's peak)
  double psnr_db = 0;    // 20·log10(peak / rms); +inf-free: capped at 200 dB for rms 0
  double max_error = 0;  // largest absolute decoded error of one channel
};

// The BC1 version of an RGBA16F, RGBA8 or BC1 atlas, decoded with the atlas's per-tile
// scale/bias or else `term` (the term record's scale/bias; identity for diffuse atlases).
// Per tile (gutter included: it is sampled) and channel: bias = min, scale = max − min, values
// quantised to 8 bits, encoded, then scale/bias refitted by least squares to what the blocks
// decode to (kept only where that lowers the tile's error). A constant channel gets scale 0 and
// bias = its value, so it decodes exactly (solid tiles are exact). The result keeps usage,
// sizes, tiles and gutter, has format Bc1Rgb and tile_count tile_scale_bias entries (all
// finite; validateModel accepts scale 0); texels outside every tile are black. Parallel over
// tiles (over block rows when there are fewer tiles than threads); the output and stats are
// the same for every thread count. `stats` may be null.
// Errors (InvalidArgument, naming the field or tile): width, height, tile_width or tile_height
// not a positive multiple of 4, tiles larger than the atlas, tile_count outside 1 … the grid,
// texel bytes or tile_scale_bias count not matching, an unknown format, a non-finite decoded
// value, or a tile whose range overflows float.
Result<Atlas> compressAtlasBc1(const Atlas& atlas, const ScaleBias& term, Bc1Quality quality, unsigned threads,
                               Bc1AtlasStats* stats);

}  // namespace lfm

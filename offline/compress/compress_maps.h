#pragma once
// lfmconvert's compression stage (dissertation chapters 5.3 and 6): an object's light-field
// maps → a renderable .lfm model, through segmentation, vector quantisation (VQ) and BC1, with
// what each configuration costs and what error it leaves (Table 6.2).
//
//   maps only: RGBA16F atlases per segment (Algorithm 5.3's V_k^i and S_k^{i_j})
//   VQ:        codebook atlases per term for the whole object, RGBA16F
//   BC1:       the per-segment atlases in BC1 with per-tile scale/bias
//   VQ+BC1:    the codebooks in BC1 (the default)

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"
#include "offline/capture/capture_views.h"
#include "offline/compress/bc1_encode.h"
#include "offline/compress/map_quantization.h"
#include "offline/fit/light_field.h"

namespace lfm {

struct CompressionOptions {
  bool vq = true;
  bool bc1 = true;
  MapVqOptions vq_options;  // target_rms or ratio; seed and threads are set from the converter's
  Bc1Quality bc1_quality = Bc1Quality::ClusterFit;
  // Atlas side in texels; the segment budget follows from it (a segment's maps of one kind and
  // term fit one atlas).
  uint32_t max_atlas_size = 2048;
  bool compare = false;  // also build and measure the other three configurations
  // Rendered error against these views (all terms, CPU reference renderer), when not null.
  const std::vector<CaptureView>* test_views = nullptr;
  unsigned threads = 0;
  // progress(stage, done, total), from the calling thread; may be empty.
  std::function<void(const std::string&, size_t, size_t)> progress;
  // Rate–distortion mode (when energy_budget > 0; vq, bc1, vq_options' targets and compare are
  // then the allocator's): the fewest bytes whose added error, weighted per vertex and summed
  // over the vertex matrices' entries, is at most energy_budget, and whose serialised model
  // (without META) is at most max_bytes (0 = no limit; when both cannot hold, the bytes win).
  // Per map group it chooses the codebook size (a code vector must remove `price` × its bytes
  // of error), VQ or unquantised, and BC1 or RGBA8 (BC1 when the error it adds costs less than
  // price × the bytes it saves), and searches the price. With energy_budget 0, vertex_weight,
  // factor_energy and entries (when given) only add the sRGB figure to each configuration.
  struct RateTarget {
    double energy_budget = 0;
    uint64_t max_bytes = 0;
    const std::vector<double>* vertex_weight = nullptr;  // per vertex of the maps' geometry; required
    double factor_energy = 0;  // the weighted factorisation error, for the PSNR figures
    double entries = 0;        // Σ of the vertex matrices' entries, for the PSNR figures
    double start_price = 0;    // the search's first price (0: from the budget)
    double fixed_price = 0;    // > 0: one allocation at this price, no search (--quality auto's steps)
  } rate;
};

// One allocation the rate–distortion search built.
struct RatePoint {
  double price = 0;
  uint64_t file_bytes = 0;      // serialised model without META
  double added_energy = 0;      // weighted error the compression adds
  double psnr_db = 0;           // of factorisation + compression, 10·log10(entries / energy)
  bool meets_quality = false, within_bytes = false;
  // --quality auto: the bytes one more dB costs here, as a fraction of the file (0: not measured)
  double cost_per_db = 0;
};

// The form the allocator chose for one map group.
struct GroupForm {
  std::string name;  // "diffuse", "surface k", "view k"
  bool vq = true;
  TexelFormat format = TexelFormat::Bc1Rgb;
  uint32_t codewords = 0, maps = 0;
  uint64_t atlas_bytes = 0;
  std::string why;
};

struct CompressionConfig {
  std::string name;  // "maps", "VQ", "BC1", "VQ+BC1"
  bool vq = false, bc1 = false;
  uint32_t atlases = 0;
  uint64_t atlas_bytes = 0;       // texels and scale/bias tables, as stored
  uint64_t map_texel_bytes = 0;   // the maps' own texels at 3 bytes (RGB8), as the dissertation counts
  uint64_t file_bytes = 0;        // the serialised model without META
  double compression_energy = 0;  // squared error the compression adds on the vertex matrices
  // The --quality measure (8-bit sRGB units, factorisation + compression), when rate.vertex_weight
  // and rate.entries are given; 0 otherwise.
  double srgb_psnr_db = 0;
  double bc1_min_psnr_db = 0, bc1_median_psnr_db = 0;  // per atlas, BC1 against its input atlas
  double test_psnr_db = 0, test_ape = 0;               // rendered against the test views (if any)
  double seconds = 0;                                  // building this configuration (VQ counted once)
};

struct CompressionReport {
  uint32_t segments = 0;
  uint32_t vertices_after_segmentation = 0;  // with border vertices copied per segment
  uint32_t max_triangles_per_segment = 0, max_vertices_per_segment = 0;
  MapVqReport vq;
  double entries = 0;                      // vertex-matrix entries the energies are over
  std::vector<CompressionConfig> configs;  // the written one first
  // Rate–distortion mode: every allocation tried, in order, and the written one.
  std::vector<RatePoint> rate_points;
  int chosen_point = -1;
  std::vector<GroupForm> forms;
};

// geometry/frames/maps: the converter's (welded mesh, one frame per vertex). Returns the model
// of the configuration options.vq / options.bc1 ask for (metadata_json empty).
Result<LfmFile> compressLightFieldMaps(const Geometry& geometry, const std::vector<VertexFrame>& frames,
                                       const LightFieldMaps& maps, const CompressionOptions& options,
                                       CompressionReport* report);

// The segment budget for an atlas of `max_atlas_size` texels: as many triangles as fit three
// surface tiles each, and as many vertices as fit one view tile each (tile sizes with BC1
// alignment).
struct SegmentBudget {
  uint32_t max_triangles = 0, max_vertices = 0;
};
SegmentBudget segmentBudget(uint32_t max_atlas_size, int surface_resolution, int view_resolution);

}  // namespace lfm

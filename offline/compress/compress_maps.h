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
};

struct CompressionConfig {
  std::string name;  // "maps", "VQ", "BC1", "VQ+BC1"
  bool vq = false, bc1 = false;
  uint32_t atlases = 0;
  uint64_t atlas_bytes = 0;       // texels and scale/bias tables, as stored
  uint64_t map_texel_bytes = 0;   // the maps' own texels at 3 bytes (RGB8), as the dissertation counts
  uint64_t file_bytes = 0;        // the serialised model without META
  double compression_energy = 0;  // squared error the compression adds on the vertex matrices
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

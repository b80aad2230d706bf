#pragma once
// Steps that both of compressLightFieldMaps' modes (fixed configurations, rate–distortion) use;
// internal to offline/compress.

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"
#include "offline/capture/capture_views.h"
#include "offline/compress/compress_maps.h"
#include "offline/compress/segmentation.h"

namespace lfm {

// A mesh within one segment's budget keeps its triangle and vertex order (its .lfm indexes the
// converter's mesh directly); anything larger is segmented breadth first.
Result<SegmentedMesh> segmentMeshUnlessItFits(const Geometry& geometry, const SegmentationOptions& options);

// Texels and scale/bias tables of every atlas, as stored.
uint64_t storedAtlasBytes(const LfmFile& file);

// Rendered error against the test views, all terms, pooled over their foreground pixels.
Status measureTestViews(const LfmFile& file, const std::vector<CaptureView>& views, CompressionConfig* config);

// The rate–distortion mode of compressLightFieldMaps (options.rate.energy_budget > 0), on the
// segmented mesh; `reference` is the maps as factorised, moved onto it.
Result<LfmFile> compressToBudget(const SegmentedMesh& segmented, const std::vector<VertexFrame>& segmented_frames,
                                 const Geometry& geometry, const LightFieldMaps& maps, const LightFieldMaps& reference,
                                 const CompressionOptions& options, CompressionReport* report);

}  // namespace lfm

#pragma once
// Small .lfm files for the renderer's tests, built in code with packLightFieldMaps (no capture):
// a wavy grid with Duff frames and smooth analytic maps whose PCA-like terms go negative in
// places, split into several segments and several atlases per term so that the texture-centric
// traversal has more than one draw per term.

#include <cstdint>

#include "lfmformat/model.h"
#include "lfmformat/status.h"
#include "offline/capture/camera.h"
#include "renderer/view_camera.h"

namespace lfm::render_testing {

struct WavyGridOptions {
  int quads = 6;                 // n × n quads over [-1, 1]², two triangles each
  int surface_resolution = 5;    // S
  int view_resolution = 8;       // N
  int terms = 3;                 // K
  int segments = 4;              // row bands of triangles
  uint32_t max_atlas_size = 64;  // small, so that terms span several atlases
  bool partial_terms = true;     // the last term only on some corners (segments with fewer terms)
};

LfmFile makeWavyGrid(const WavyGridOptions& options = {});

// A closed, outward-wound, non-convex mesh (a sphere of radius 1 ± 0.2 with lumps, its poles on
// ±z, options.quads rings) with the grid's maps; closed_oriented is left false for the caller to
// set (an open grid is the contrast). options.segments bands from pole to pole.
LfmFile makeLumpySphere(const WavyGridOptions& options = {});

// The file with every atlas re-encoded as RGBA8 with per-tile scale/bias (each tile's range
// mapped onto 0 … 255), which the reference decoder and the renderer must read alike.
LfmFile toRgba8Atlases(const LfmFile& file);

// The file with every atlas BC1-compressed by lfmconvert's encoder (compressAtlasBc1, range fit:
// the fast mode; per-tile scale/bias). Tiles and atlases must be multiples of 4 texels
// (surface_resolution 6 and view_resolution 10 or 14 give that); errors are the encoder's.
Result<LfmFile> toBc1Atlases(const LfmFile& file);

// `file` with its last term's view maps scaled by `factor` (scale and bias, per term or per
// tile): a weak trailing term, as a PCA file has, for the term LOD tests.
LfmFile withWeakLastTerm(LfmFile file, float factor);

// A camera at `eye` looking at the origin, size × size pixels, 40° field of view.
Camera cameraLookingAtOrigin(const std::array<double, 3>& eye, uint32_t size);
renderer::ViewCamera toViewCamera(const Camera& camera);

}  // namespace lfm::render_testing

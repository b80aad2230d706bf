#pragma once
// Small .lfm files for the renderer's tests, built in code with packLightFieldMaps (no capture):
// a wavy grid with Duff frames and smooth analytic maps whose PCA-like terms go negative in
// places, split into several segments and several atlases per term so that the texture-centric
// traversal has more than one draw per term.

#include <cstdint>

#include "lfmformat/model.h"
#include "offline/camera.h"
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

// The file with every atlas re-encoded as RGBA8 with per-tile scale/bias (each tile's range
// mapped onto 0 … 255), which the reference decoder and the renderer must read alike.
LfmFile toRgba8Atlases(const LfmFile& file);

// toRgba8Atlases with every atlas then BC1-compressed by a crude encoder (per block the
// per-channel min and max as endpoints, nearest of the four palette entries): lossy, but what
// matters is that the renderer's two BC1 upload paths read the same blocks.
LfmFile toBc1Atlases(const LfmFile& file);

// A camera at `eye` looking at the origin, size × size pixels, 40° field of view.
Camera cameraLookingAtOrigin(const std::array<double, 3>& eye, uint32_t size);
renderer::ViewCamera toViewCamera(const Camera& camera);

}  // namespace lfm::render_testing

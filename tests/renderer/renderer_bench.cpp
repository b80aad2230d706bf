// Hand-run frame timing of the renderer (not a test): a wavy grid of 2 × 32² triangles filling a
// 1024 × 768 view, for 0 … 3 terms, multi-pass vs fused, RGBA16F vs RGBA8 vs BC1 atlases (BC1
// sampled natively and decoded to RGBA8 at upload).
// Usage: renderer_bench [device name substring]
#include <cstdio>
#include <vector>

#include "renderer/render_test_scenes.h"
#include "renderer/renderer.h"

using namespace lfm;

int main(int argc, char** argv) {
  renderer::RendererOptions options;
  if (argc > 1) options.device.name = argv[1];
  auto created = renderer::Renderer::create(options);
  if (!created.isOk()) {
    std::fprintf(stderr, "%s\n", created.status().toString().c_str());
    return renderer::exitCodeFor(created.status().code());
  }
  renderer::Renderer& r = *created.value();
  std::printf("device: %s\n", r.device().properties.deviceName);
  render_testing::WavyGridOptions grid;
  grid.quads = 32;
  grid.surface_resolution = 6;  // tiles of 8 and 16 texels: multiples of 4, as BC1 needs
  grid.view_resolution = 14;
  grid.max_atlas_size = 4096;
  grid.partial_terms = false;
  const LfmFile float_file = render_testing::makeWavyGrid(grid);
  const LfmFile rgba8_file = render_testing::toRgba8Atlases(float_file);
  const LfmFile bc1_file = render_testing::toBc1Atlases(float_file);
  Camera camera = render_testing::cameraLookingAtOrigin({0.3, -0.2, 2.2}, 768);
  camera.intrinsics.width = 1024;
  camera.intrinsics.cx = 512;
  const renderer::ViewCamera view = render_testing::toViewCamera(camera);
  struct Variant {
    const char* name;
    const LfmFile* file;
    renderer::Bc1Upload bc1;
  };
  const bool bc1 = r.device().capabilities.bc1_sampling;
  std::vector<Variant> variants = {{"RGBA16F", &float_file, renderer::Bc1Upload::Auto},
                                   {"RGBA8", &rgba8_file, renderer::Bc1Upload::Auto},
                                   {"BC1->8", &bc1_file, renderer::Bc1Upload::DecodeToRgba8}};
  if (bc1) variants.push_back({"BC1", &bc1_file, renderer::Bc1Upload::Native});
  for (const auto& [name, file, upload] : variants) {
    r.setBc1Upload(upload);
    const renderer::RenderStatus loaded = r.loadScene(*file);
    if (!loaded.isOk()) {
      std::fprintf(stderr, "%s\n", loaded.toString().c_str());
      return renderer::exitCodeFor(loaded.code());
    }
    for (renderer::RenderMode mode : {renderer::RenderMode::MultiPass, renderer::RenderMode::Fused})
      for (uint32_t terms = 0; terms <= 3; ++terms) {
        renderer::FrameSettings settings;
        settings.mode = mode;
        settings.term_count = terms;
        settings.readback = false;
        double total = 0;
        const int frames = 3;
        for (int i = 0; i <= frames; ++i) {
          auto frame = r.render(view, settings);
          if (!frame.isOk()) {
            std::fprintf(stderr, "%s\n", frame.status().toString().c_str());
            return renderer::exitCodeFor(frame.status().code());
          }
          if (i > 0) total += frame.value().seconds;  // the first frame warms caches
        }
        std::printf("%-8s %-10s %u terms: %7.2f ms/frame (1024x768)\n", name,
                    mode == renderer::RenderMode::Fused ? "fused" : "multi-pass", terms, 1000 * total / frames);
      }
  }
  return 0;
}

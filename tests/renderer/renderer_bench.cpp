// Hand-run frame timing of the renderer (not a test): a wavy grid of 2 × 32² triangles at
// 1024 × 768, seen from two cameras ("third": the object covers about a third of the frame, the
// product's target case; "full": it fills the frame), for 0 … 3 terms, RGBA16F vs RGBA8 vs BC1
// atlases (BC1 decoded to RGBA8 at upload, and sampled natively where the device can), multi-pass
// (and, with --fused, the fused mode, which is seconds per frame on lavapipe).
//
// Each number is the median wall time (submission to fence) of --frames frames after one warm-up
// frame, and the median CPU time of the process over the same frames (lavapipe's rasteriser
// threads included): on a loaded 2-core machine the CPU time is the steadier measure of the work,
// the wall time is what a viewer sees. Per-pass costs come from differences of medians: the diffuse pass is "0 terms"
// minus the clear-and-resolve baseline, term k is "k terms" minus "k − 1 terms"; "per fetch" divides a term's cost by
// its 6 bilinear fetches per pixel (3 corners × surface and view map) and the diffuse pass's by its 1.
//
// Usage: renderer_bench [--frames N] [--fused] [--camera third|full|both] [--format NAME]
//                       [device name substring]
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "lfmformat/cli/exit_codes.h"
#include "renderer/render_test_scenes.h"
#include "renderer/renderer.h"

using namespace lfm;

namespace {

struct BenchOptions {
  int frames = 7;
  bool fused = false;
  std::string camera = "both";
  std::string format;  // empty: all
  std::string device;
};

struct BenchCamera {
  const char* name;
  std::array<double, 3> eye;
};

// Eyes looking at the grid's centre with cameraLookingAtOrigin's 40° field of view; the coverage
// each gives is measured and printed.
const BenchCamera kCameras[] = {{"third", {0.45, -0.3, 3.9}}, {"full", {0.3, -0.2, 2.2}}};

struct Variant {
  const char* name;
  const LfmFile* file;
  renderer::Bc1Upload bc1;
};

bool parse(int argc, char** argv, BenchOptions* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) {
      o->frames = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--fused") {
      o->fused = true;
    } else if (a == "--camera" && i + 1 < argc) {
      o->camera = argv[++i];
    } else if (a == "--format" && i + 1 < argc) {
      o->format = argv[++i];
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return false;
    } else {
      o->device = a;
    }
  }
  return true;
}

renderer::ViewCamera benchView(const std::array<double, 3>& eye) {
  Camera camera = render_testing::cameraLookingAtOrigin(eye, 768);
  camera.intrinsics.width = 1024;
  camera.intrinsics.cx = 512;
  return render_testing::toViewCamera(camera);
}

struct Timing {
  double wall_ms = -1, cpu_ms = -1;  // < 0: the frame failed
};

double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Medians of `frames` frames after a warm-up frame (which fills caches); failures are printed.
Timing measure(renderer::Renderer& r, const renderer::ViewCamera& view, const renderer::FrameSettings& settings,
               int frames) {
  std::vector<double> wall, cpu;
  for (int i = 0; i <= frames; ++i) {
    const double cpu_start = processCpuMs();
    auto frame = r.render(view, settings);
    if (!frame.isOk()) {
      std::fprintf(stderr, "%s\n", frame.status().toString().c_str());
      return {};
    }
    if (i == 0) continue;
    wall.push_back(1000.0 * frame.value().seconds);
    cpu.push_back(processCpuMs() - cpu_start);
  }
  return {median(wall), median(cpu)};
}

double coverage(renderer::Renderer& r, const renderer::ViewCamera& view) {
  auto frame = r.render(view, {});
  if (!frame.isOk()) return 0;
  const std::vector<float>& a = frame.value().accumulation;
  size_t covered = 0;
  for (size_t p = 3; p < a.size(); p += 4) covered += a[p] > 0.5f;
  return double(covered) / double(a.size() / 4);
}

void printPasses(const char* variant, const char* camera, const char* clock, double base, const double* ms) {
  const double diffuse = ms[0] - base;
  std::printf(
      "%-7s %-5s %s per pass ms: clear+resolve %6.2f  diffuse %6.2f  term 0 %6.2f  term 1 %6.2f  term 2 %6.2f;"
      "  term/diffuse per fetch %4.2f %4.2f %4.2f\n",
      variant, camera, clock, base, diffuse, ms[1] - ms[0], ms[2] - ms[1], ms[3] - ms[2], (ms[1] - ms[0]) / 6 / diffuse,
      (ms[2] - ms[1]) / 6 / diffuse, (ms[3] - ms[2]) / 6 / diffuse);
}

// One variant (file and upload) at one camera: baseline, multi-pass 0 … 3 terms, per-pass costs.
bool benchVariant(renderer::Renderer& r, const Variant& v, const BenchCamera& cam, const BenchOptions& o) {
  const renderer::ViewCamera view = benchView(cam.eye);
  renderer::FrameSettings settings;
  settings.readback = false;
  settings.draw_scene = false;
  const Timing base = measure(r, view, settings, o.frames);
  if (base.wall_ms < 0) return false;
  settings.draw_scene = true;
  double wall[4], cpu[4];
  for (uint32_t terms = 0; terms <= 3; ++terms) {
    settings.term_count = terms;
    const Timing t = measure(r, view, settings, o.frames);
    if (t.wall_ms < 0) return false;
    wall[terms] = t.wall_ms;
    cpu[terms] = t.cpu_ms;
  }
  std::printf(
      "%-7s %-5s cover %4.1f%%  multi-pass wall ms: 0 terms %6.2f  1 %6.2f  2 %6.2f  3 %6.2f"
      "  (%5.1f / %5.1f FPS at 1 / 3 terms); cpu ms: %6.2f %6.2f %6.2f %6.2f\n",
      v.name, cam.name, 100 * coverage(r, view), wall[0], wall[1], wall[2], wall[3], 1000 / wall[1], 1000 / wall[3],
      cpu[0], cpu[1], cpu[2], cpu[3]);
  printPasses(v.name, cam.name, "wall", base.wall_ms, wall);
  printPasses(v.name, cam.name, "cpu ", base.cpu_ms, cpu);
  if (o.fused) {
    settings.mode = renderer::RenderMode::Fused;
    std::printf("%-7s %-5s fused wall ms:", v.name, cam.name);
    for (uint32_t terms = 0; terms <= 3; ++terms) {
      settings.term_count = terms;
      const Timing fused = measure(r, view, settings, std::min(o.frames, 3));
      if (fused.wall_ms < 0) return false;
      std::printf("  %u terms %7.1f", terms, fused.wall_ms);
    }
    std::printf("\n");
  }
  std::fflush(stdout);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  BenchOptions o;
  if (!parse(argc, argv, &o)) return 2;
  renderer::RendererOptions options;
  options.device.name = o.device;
  auto created = renderer::Renderer::create(options);
  if (!created.isOk()) {
    std::fprintf(stderr, "%s\n", created.status().toString().c_str());
    return exitCodeFor(created.status());
  }
  renderer::Renderer& r = *created.value();
  std::printf("device: %s; 1024x768, median of %d frames, LP_NUM_THREADS=%s\n", r.device().properties.deviceName,
              o.frames, std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "(default)");
  render_testing::WavyGridOptions grid;
  grid.quads = 32;
  grid.surface_resolution = 6;  // tiles of 8 and 16 texels: multiples of 4, as BC1 needs
  grid.view_resolution = 14;
  grid.max_atlas_size = 4096;
  grid.partial_terms = false;
  const LfmFile float_file = render_testing::makeWavyGrid(grid);
  const LfmFile rgba8_file = render_testing::toRgba8Atlases(float_file);
  Result<LfmFile> bc1 = render_testing::toBc1Atlases(float_file);
  if (!bc1.isOk()) {
    std::fprintf(stderr, "%s\n", bc1.status().toString().c_str());
    return 1;
  }
  const LfmFile& bc1_file = bc1.value();
  std::vector<Variant> variants = {{"RGBA16F", &float_file, renderer::Bc1Upload::Auto},
                                   {"RGBA8", &rgba8_file, renderer::Bc1Upload::Auto},
                                   {"BC1->8", &bc1_file, renderer::Bc1Upload::DecodeToRgba8}};
  if (r.device().capabilities.bc1_sampling) variants.push_back({"BC1", &bc1_file, renderer::Bc1Upload::Native});
  for (const Variant& v : variants) {
    if (!o.format.empty() && o.format != v.name) continue;
    r.setBc1Upload(v.bc1);
    const Status loaded = r.loadScene(*v.file);
    if (!loaded.isOk()) {
      std::fprintf(stderr, "%s\n", loaded.toString().c_str());
      return exitCodeFor(loaded);
    }
    for (const BenchCamera& cam : kCameras) {
      if (o.camera != "both" && o.camera != cam.name) continue;
      if (!benchVariant(r, v, cam, o)) return 1;
    }
  }
  return 0;
}

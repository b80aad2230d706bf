// lfmsynth: renders a ground-truth capture (mesh + calibrated photographs in the NeRF layout) of a
// built-in procedural scene or a mesh file.

#include <charconv>
#include <cstdio>
#include <iostream>
#include <string>

#include "lfmformat/cli/exit_codes.h"
#include "offline/synth/synth_dataset.h"

namespace {

const char* kUsage =
    "usage: lfmsynth --scene chess|sphere|torus|PATH.glb --out DIR [options]\n"
    "\n"
    "Renders a synthetic ground-truth capture (direct lighting, Embree) into DIR:\n"
    "mesh.glb, train/r_<i>.png, transforms_train.json, test/r_<i>.png, transforms_test.json.\n"
    "\n"
    "  --scene NAME|PATH   chess, sphere, torus, or a mesh file (.glb/.gltf/.obj/.ply)  [chess]\n"
    "  --out DIR           output folder, created if missing                          (required)\n"
    "  --views N           training views                                             [64]\n"
    "  --test-views N      novel test views, none coinciding with a training view     [8]\n"
    "  --size WxH          image size in pixels                                       [128x128]\n"
    "  --spp N             samples per pixel (a square such as 16 gives an n x n grid) [16]\n"
    "  --segments N        built-in scenes: facets around the axis (chess ~154 tris each) [64]\n"
    "  --layout L          hemisphere | sphere | ring (30 degrees elevation)          [hemisphere]\n"
    "  --seed S            random seed; the same seed gives the same images           [1]\n"
    "  --threads N         render threads, 0 = all cores                              [0]\n"
    "  --quiet             no progress lines on stderr\n"
    "  --help              this text\n"
    "\n"
    "Exit codes: 0 ok, 1 internal error, 2 bad arguments, 3 invalid input mesh, 4 I/O error.\n";

bool parseUnsigned(const std::string& text, uint64_t max, uint64_t* out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return ec == std::errc() && ptr == end && !text.empty() && *out <= max;
}

bool parseSize(const std::string& text, uint32_t* width, uint32_t* height) {
  size_t x = text.find('x');
  uint64_t w = 0, h = 0;
  if (x == std::string::npos || !parseUnsigned(text.substr(0, x), 16384, &w) ||
      !parseUnsigned(text.substr(x + 1), 16384, &h) || w == 0 || h == 0) {
    return false;
  }
  *width = uint32_t(w), *height = uint32_t(h);
  return true;
}

bool parseLayout(const std::string& text, lfm::CameraLayout* layout) {
  if (text == "hemisphere")
    *layout = lfm::CameraLayout::Hemisphere;
  else if (text == "sphere")
    *layout = lfm::CameraLayout::Sphere;
  else if (text == "ring")
    *layout = lfm::CameraLayout::Ring;
  else
    return false;
  return true;
}

int usageError(const std::string& message) {
  std::cerr << "lfmsynth: " << message << "\n" << kUsage;
  return lfm::kExitUsage;
}

struct Arguments {
  lfm::SynthDatasetOptions options;
  std::string out_dir;
  bool help = false;
};

// Returns "" on success, else what was wrong.
std::string parseArguments(int argc, char** argv, Arguments* args) {
  lfm::SynthDatasetOptions& o = args->options;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      args->help = true;
      return "";
    }
    if (arg == "--quiet") {
      o.quiet = true;
      continue;
    }
    if (i + 1 >= argc) return "option '" + arg + "' needs a value (or is unknown)";
    std::string value = argv[++i];
    uint64_t n = 0;
    if (arg == "--scene")
      o.scene = value;
    else if (arg == "--out")
      args->out_dir = value;
    else if (arg == "--views" && parseUnsigned(value, 100000, &n) && n > 0)
      o.train_views = uint32_t(n);
    else if (arg == "--test-views" && parseUnsigned(value, 100000, &n))
      o.test_views = uint32_t(n);
    else if (arg == "--spp" && parseUnsigned(value, 65536, &n) && n > 0)
      o.samples_per_pixel = uint32_t(n);
    else if (arg == "--seed" && parseUnsigned(value, UINT64_MAX, &n))
      o.seed = n;
    else if (arg == "--segments" && parseUnsigned(value, 4096, &n) && n >= 3)
      o.detail.segments = uint32_t(n);
    else if (arg == "--threads" && parseUnsigned(value, 1024, &n))
      o.threads = uint32_t(n);
    else if (arg == "--size" && parseSize(value, &o.width, &o.height))
      continue;
    else if (arg == "--layout" && parseLayout(value, &o.layout))
      continue;
    else
      return "bad value '" + value + "' for '" + arg + "', or unknown option";
  }
  if (args->out_dir.empty()) return "--out DIR is required";
  if (o.scene.empty()) return "--scene is empty";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  std::string error = parseArguments(argc, argv, &args);
  if (args.help) {
    std::cout << kUsage;
    return lfm::kExitOk;
  }
  if (!error.empty()) return usageError(error);
  lfm::Result<lfm::SynthDatasetReport> report = lfm::writeSynthDataset(args.out_dir, args.options, &std::cerr);
  if (!report.isOk()) {
    std::cerr << "lfmsynth: " << report.status().toString() << "\n";
    return lfm::exitCodeFor(report.status());
  }
  const lfm::SynthDatasetReport& r = report.value();
  const lfm::SynthDatasetOptions& o = args.options;
  char line[512];
  std::snprintf(
      line, sizeof line,
      "lfmsynth: %s: %u views (%u train, %u test) %ux%u at %u spp in %.2f s, %.1f M rays, %.2f Mrays/s -> %s\n",
      o.scene.c_str(), r.views, o.train_views, r.views - o.train_views, o.width, o.height, o.samples_per_pixel,
      r.seconds, double(r.rays.totalRays()) * 1e-6, r.megaRaysPerSecond(), args.out_dir.c_str());
  std::cout << line;
  return lfm::kExitOk;
}

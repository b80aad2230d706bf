// lfmconvert: mesh + calibrated photographs → .lfm light-field maps.

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "lfmformat/atomic_file.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/layout.h"
#include "lfmformat/writer.h"
#include "offline/capture/cameras_colmap.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/capture/capture_views.h"
#include "offline/capture/mesh_loader.h"
#include "offline/convert/convert.h"
#include "offline/convert/convert_report.h"
#include "offline/convert/run_conversion.h"
#include "offline/tools/progress.h"

namespace {

const char* kUsage =
    "usage: lfmconvert --mesh MESH --cameras transforms.json --out scene.lfm [options]\n"
    "       lfmconvert --mesh MESH --colmap sparse/0 --images images/ --out scene.lfm [options]\n"
    "\n"
    "Resamples the photographs onto the mesh (vertex light fields), factorises them into light-field\n"
    "maps (PCA or NMF), segments the mesh, compresses the maps (VQ codebooks, BC1) and writes a\n"
    "renderable .lfm. Prints a summary table on stdout; progress goes to stderr.\n"
    "\n"
    "  --mesh PATH             .glb/.gltf/.obj/.ply, same world frame as the cameras         (required)\n"
    "  --cameras PATH          NeRF transforms.json (images relative to it)\n"
    "  --colmap DIR            COLMAP text model folder (cameras.txt, images.txt) ...\n"
    "  --images DIR            ... and the folder its image names are relative to\n"
    "  --out PATH              the .lfm to write (replaced atomically)                       (required)\n"
    "  --terms K               most terms a vertex may get, 0-64                             [3]\n"
    "  --method pca|nmf        factorisation                                                 [pca]\n"
    "  --max-error E           per-vertex RMS target over its light-field matrix, linear     [0.002]\n"
    "                          radiance (0.002 = 54 dB); a vertex gets the fewest terms that\n"
    "                          reach it, so matte regions pay for none. 0 = always K terms\n"
    "  --min-term-gain G       a term must remove this fraction of the vertex's remaining   [0.05]\n"
    "                          error energy, else it is fitting noise and is not added\n"
    "  --surface-resolution S  nodes along a triangle edge, 2-4096; auto = about one pixel   [auto]\n"
    "                          apart in the view that sees a median triangle largest (2-16)\n"
    "  --view-resolution N     view maps are N x N over the XY map, 2-4096                   [32]\n"
    "  --compression C         vq+bc1 | vq | bc1 | none (RGBA16F atlases)                     [vq+bc1]\n"
    "  --vq-distortion E       VQ by distortion: each codebook (diffuse; per term surface,    [0.004]\n"
    "                          view) is the smallest whose RMS error in radiance is <= E;\n"
    "                          weaker terms get smaller codebooks\n"
    "  --vq-ratio R            VQ by ratio instead: ceil(maps / R) code vectors per codebook\n"
    "  --vq-max-codewords N    largest codebook, 1-65536                                     [4096]\n"
    "  --bc1-quality Q         cluster (libsquish cluster fit) | range | stb (faster)        [cluster]\n"
    "  --max-atlas-size N      atlas side in texels, 64-16384; sets the segment budget       [2048]\n"
    "  --compare-compression   also build maps / VQ / BC1 / VQ+BC1 and report each (Table 6.2)\n"
    "  --test-cameras PATH     NeRF transforms of held-out views: report the rendered PSNR of\n"
    "                          each configuration against them (CPU reference renderer)\n"
    "  --report PATH           write the JSON report (stages, sizes, errors per term count)\n"
    "  --baseline-svd          also time a randomised truncated SVD of every matrix (report)\n"
    "  --compare-methods       also factorise with the other method, for its error curve\n"
    "  --threads N             worker threads, 0 = all cores                                 [0]\n"
    "  --seed S                seed of the factorisations' start vectors                     [1]\n"
    "  --quiet                 no progress on stderr\n"
    "  --help                  this text\n"
    "\n"
    "Exit codes: 0 ok, 1 internal error, 2 bad arguments, 3 invalid input data, 4 I/O error.\n";
// kUsage states the surface and view resolution limit as text.
static_assert(lfm::layout::kMaxMapResolution == 4096);

bool parseUnsigned(const std::string& text, uint64_t max, uint64_t* out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return ec == std::errc() && ptr == end && !text.empty() && *out <= max;
}

bool parseDouble(const std::string& text, double* out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return ec == std::errc() && ptr == end && !text.empty() && std::isfinite(*out);
}

struct Arguments {
  lfm::ConvertOptions options;
  std::string mesh, cameras, colmap, images, out, report, test_cameras;
  bool quiet = false;
  bool help = false;
};

std::string parseArguments(int argc, char** argv, Arguments* args) {
  lfm::ConvertOptions& o = args->options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      args->help = true;
      return "";
    }
    if (arg == "--quiet") {
      args->quiet = true;
      continue;
    }
    if (arg == "--baseline-svd") {
      o.baseline_svd = true;
      continue;
    }
    if (arg == "--compare-methods") {
      o.compare_methods = true;
      continue;
    }
    if (arg == "--compare-compression") {
      o.compression.compare = true;
      continue;
    }
    if (i + 1 >= argc) return "option '" + arg + "' needs a value (or is unknown)";
    const std::string value = argv[++i];
    uint64_t n = 0;
    double x = 0;
    if (arg == "--mesh")
      args->mesh = value;
    else if (arg == "--cameras")
      args->cameras = value;
    else if (arg == "--colmap")
      args->colmap = value;
    else if (arg == "--images")
      args->images = value;
    else if (arg == "--out")
      args->out = value;
    else if (arg == "--report")
      args->report = value;
    else if (arg == "--terms" && parseUnsigned(value, 64, &n))
      o.max_terms = int(n);
    else if (arg == "--method" && (value == "pca" || value == "nmf"))
      o.method = value == "pca" ? lfm::TermMethod::Pca : lfm::TermMethod::Nmf;
    else if (arg == "--max-error" && parseDouble(value, &x) && x >= 0)
      o.max_error = x;
    else if (arg == "--min-term-gain" && parseDouble(value, &x) && x >= 0 && x < 1)
      o.min_term_gain = x;
    else if (arg == "--surface-resolution" && value == "auto")
      o.surface_resolution = 0;
    else if (arg == "--surface-resolution" && parseUnsigned(value, lfm::layout::kMaxMapResolution, &n) && n >= 2)
      o.surface_resolution = int(n);
    else if (arg == "--view-resolution" && parseUnsigned(value, lfm::layout::kMaxMapResolution, &n) && n >= 2)
      o.view_resolution = int(n);
    else if (arg == "--test-cameras")
      args->test_cameras = value;
    else if (arg == "--compression" && (value == "vq+bc1" || value == "vq" || value == "bc1" || value == "none")) {
      o.compression.vq = value == "vq+bc1" || value == "vq";
      o.compression.bc1 = value == "vq+bc1" || value == "bc1";
    } else if (arg == "--vq-distortion" && parseDouble(value, &x) && x > 0) {
      o.compression.vq_options.target_rms = x;
      o.compression.vq_options.ratio = 0;
    } else if (arg == "--vq-ratio" && parseDouble(value, &x) && x >= 1) {
      o.compression.vq_options.ratio = x;
      o.compression.vq_options.target_rms = 0;
    } else if (arg == "--vq-max-codewords" && parseUnsigned(value, 65536, &n) && n >= 1)
      o.compression.vq_options.max_codewords = uint32_t(n);
    else if (arg == "--bc1-quality" && (value == "cluster" || value == "range" || value == "stb"))
      o.compression.bc1_quality = value == "cluster" ? lfm::Bc1Quality::ClusterFit
                                  : value == "range" ? lfm::Bc1Quality::RangeFit
                                                     : lfm::Bc1Quality::StbDxt;
    else if (arg == "--max-atlas-size" && parseUnsigned(value, 16384, &n) && n >= 64)
      o.compression.max_atlas_size = uint32_t(n);
    else if (arg == "--threads" && parseUnsigned(value, 1024, &n))
      o.threads = unsigned(n);
    else if (arg == "--seed" && parseUnsigned(value, UINT64_MAX, &n))
      o.seed = n;
    else
      return "bad value '" + value + "' for '" + arg + "', or unknown option";
  }
  if (args->mesh.empty()) return "--mesh is required";
  if (args->out.empty()) return "--out is required";
  if (args->cameras.empty() == args->colmap.empty()) return "give exactly one of --cameras or --colmap";
  if (!args->colmap.empty() && args->images.empty()) return "--colmap needs --images";
  if (!args->cameras.empty() && !args->images.empty()) return "--images goes with --colmap, not --cameras";
  return "";
}

int fail(const lfm::Status& status) {
  std::cerr << "lfmconvert: " << status.toString() << "\n";
  return lfm::exitCodeFor(status);
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  const std::string error = parseArguments(argc, argv, &args);
  if (args.help) {
    std::cout << kUsage;
    return lfm::kExitOk;
  }
  if (!error.empty()) {
    std::cerr << "lfmconvert: " << error << "\n" << kUsage;
    return lfm::kExitUsage;
  }
  lfm::ProgressPrinter printer("lfmconvert", args.quiet);
  args.options.progress = [&](const std::string& stage, size_t done, size_t total) {
    printer.update(stage, done, total);
  };
  args.options.warning = [&](const std::string& text) { printer.message(text); };
  const lfm::ConvertInputs inputs{.mesh = args.mesh,
                                  .cameras = args.cameras,
                                  .colmap = args.colmap,
                                  .images = args.images,
                                  .test_cameras = args.test_cameras,
                                  .out = args.out,
                                  .report = args.report};
  const lfm::Result<lfm::ConvertRun> run = lfm::runConversion(inputs, args.options);
  if (!run.isOk()) return fail(run.status());
  std::cout << lfm::convertReportTable(run.value().report, run.value().totals) << "wrote " << args.out << "\n";
  return lfm::kExitOk;
}

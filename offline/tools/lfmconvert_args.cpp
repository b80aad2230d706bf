#include "offline/tools/lfmconvert_args.h"

#include <cstdio>
#include <limits>
#include <string>

#include "lfmformat/layout.h"
#include "offline/capture/capture_views.h"
#include "offline/convert/quality_auto.h"
#include "offline/distribute/process_group.h"

namespace lfm::tools {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const char* kDescription =
    "usage: lfmconvert --mesh MESH --cameras transforms.json --out scene.lfm [options]\n"
    "       lfmconvert --mesh MESH --colmap sparse/0 --images images/ --out scene.lfm [options]\n"
    "\n"
    "Resamples the photographs onto the mesh (vertex light fields), factorises them into light-field\n"
    "maps (PCA or NMF), segments the mesh, compresses the maps (VQ codebooks, BC1) and writes a\n"
    "renderable .lfm. Prints a summary table on stdout; progress goes to stderr. Options take their\n"
    "value as --opt VALUE or --opt=VALUE; [defaults] in brackets.\n";

std::string footer() {
  return std::string("Distributed: mpirun -np N lfmconvert ... splits the fitting between N processes and\n"
                     "writes the same bytes as one process (as root add --allow-run-as-root; more ranks\n"
                     "than cores need --oversubscribe; ranks sharing a machine want --bind-to none);\n"
                     "docs/lfmconvert.md \"Distributed conversion\".\n"
                     "This build ") +
         (processGroupHasMpi() ? "has MPI.\n" : "has no MPI (LFM_MPI off or no libopenmpi-dev when built).\n") +
         "Exit codes: 0 ok, 1 internal error, 2 bad arguments, 3 invalid input data, 4 I/O error.\n";
}

void addInputOptions(CLI::App& app, Arguments* args) {
  app.add_option("--mesh", args->mesh, ".glb/.gltf/.obj/.ply, same world frame as the cameras (required)")
      ->option_text("PATH")
      ->required();
  app.add_option("--cameras", args->cameras, "NeRF transforms.json (images relative to it)")->option_text("PATH");
  app.add_option("--colmap", args->colmap, "COLMAP model folder (cameras+images .txt, or .bin) ...")
      ->option_text("DIR");
  app.add_option("--images", args->images, "... and the folder its image names are relative to\n[<model>/../images, else <model>/../../images]")->option_text("DIR");
  app.add_option("--masks", args->masks,
                 "... and foreground masks: NAME.png or STEM.png per image NAME,\nwhite = object (docs/conventions.md)")
      ->option_text("DIR");
  app.add_option_function<std::string>(
         "--pose-keys",
         [args](const std::string& text) {
           Result<PoseKeys> keys = parsePoseKeys(text);
           if (!keys.isOk()) throw CLI::ValidationError(keys.status().message());
           args->pose_keys = keys.value();
         },
         "transforms.json's applied_transform/scale/offset: reject, ignore\n(the mesh is in the poses' frame) or "
         "undo (the mesh is in the frame\nbefore applied_transform) [reject]")
      ->option_text("reject|ignore|undo");
  app.add_option("--max-image-size", args->max_image_size,
                 "longest side of every training image in pixels, " + std::to_string(kMinMaxImageSize) + "-" +
                     std::to_string(kMaxMaxImageSize) +
                     ", for quick\n"
                     "previews: larger images (and masks) are downsized on load with\n"
                     "filtering, their cameras scaled to match; --test-cameras views keep\n"
                     "their size. 0 = no limit [0]")
      ->option_text("N")
      ->check(cli::wholeNumber(kMinMaxImageSize, kMaxMaxImageSize, {"0"}));
  app.add_option("--out", args->out, "the .lfm to write (replaced atomically) (required)")
      ->option_text("PATH")
      ->required();
}

// The options that choose by fixed thresholds instead of --quality.
const char* const kThresholdOptions[] = {"--max-error", "--compression", "--vq-distortion", "--vq-ratio",
                                         "--compare-compression"};

void addQualityOptions(CLI::App& app, ConvertOptions* o) {
  o->quality_auto = true;  // lfmconvert's default; the library's is the thresholds
  char automatic[200];
  std::snprintf(automatic, sizeof automatic,
                "auto = the point of the capture's own rate-distortion curve where one\n"
                "more dB would cost %g %% more bytes (past it, bytes buy the photographs'\n"
                "noise);",
                100 * kAutoCostPerDb);
  app.add_option_function<std::string>(
         "--quality",
         [o](const std::string& v) {
           o->quality_auto = v == "auto";
           o->quality_db = v == "off" || v == "auto" ? 0.0 : std::stod(v);
         },
         std::string("target PSNR in dB, 8-bit sRGB units, of the stored light field\n"
                     "against the resampled one (what the converter fits, so noise and\n"
                     "resampling cannot make it unreachable); the fewest bytes that reach\n"
                     "it: terms per vertex, codebooks and BC1/RGBA8 chosen together. 10-80;\n"
                     ) + automatic + std::string(" off = the fixed\n"
                     "thresholds (--max-error, --compression, --vq-distortion; giving one\n"
                     "of those implies off); with --max-bytes, auto keeps to the budget [auto]"))
      ->option_text("DB|auto|off")
      ->check(cli::realNumberOr(10, 80, {"auto", "off"}));
  app.add_option_function<std::string>(
         "--max-bytes", [o](const std::string& v) { o->max_bytes = *cli::byteSize(v, 1024); },
         "size budget of the .lfm without its META chunk, bytes or with K/M/G\n"
         "(500K, 2M); with --quality, the smallest file that meets the quality\n"
         "within it, else the budget wins and the report says by how much the\n"
         "quality is missed [none]")
      ->option_text("SIZE")
      ->check(cli::byteSizeCheck(1024));
}

// --quality (on by default) and the fixed thresholds exclude each other: naming a threshold
// option turns the default off; naming both is an error.
Status resolveQualityMode(const CLI::App& app, ConvertOptions* o) {
  std::string named;
  for (const char* option : kThresholdOptions)
    if (app.count(option) > 0) named = option;
  if (named.empty()) {
    if (o->rateMode() && app.count("--terms") == 0) o->max_terms = kQualityMaxTerms;
    // The allocator encodes every atlas with BC1 once per allocation it tries; cluster fit is
    // ~45× slower than stb_dxt for ~1 dB on the atlases (tests/bench/bc1_bench.cpp).
    if (o->rateMode() && app.count("--bc1-quality") == 0) o->compression.bc1_quality = Bc1Quality::StbDxt;
    return Status::ok();
  }
  if (app.count("--quality") > 0 && o->rateMode())
    return invalidArgument("--quality chooses what " + named + " sets by threshold: give one of them (or --quality off)");
  if (app.count("--max-bytes") > 0)
    return invalidArgument("--max-bytes needs --quality; " + named + " selects the fixed thresholds");
  o->quality_db = 0;
  o->quality_auto = false;
  return Status::ok();
}

void addFactorOptions(CLI::App& app, ConvertOptions* o) {
  app.add_option("--terms", o->max_terms,
                 "most terms a vertex may get, 0-64; --quality gives each vertex only\n"
                 "what it needs [" + std::to_string(kQualityMaxTerms) + "; 3 with the fixed thresholds]")
      ->option_text("K")
      ->check(cli::wholeNumber(0, 64));
  app.add_option_function<std::string>(
         "--method", [o](const std::string& v) { o->method = v == "pca" ? TermMethod::Pca : TermMethod::Nmf; },
         "factorisation [pca]")
      ->option_text("pca|nmf")
      ->check(cli::oneOf({"pca", "nmf"}));
  app.add_option("--max-error", o->max_error,
                 "per-vertex RMS target over its light-field matrix, linear radiance\n"
                 "(0.002 = 54 dB); a vertex gets the fewest terms that reach it, so\n"
                 "matte regions pay for none. 0 = always K terms [0.002]")
      ->option_text("E")
      ->check(cli::realNumber(0, kInf));
  app.add_option("--min-term-gain", o->min_term_gain,
                 "a term must remove this fraction (0 <= G < 1) of the vertex's remaining\n"
                 "error energy, else it is fitting noise and is not added [0.05]")
      ->option_text("G")
      ->check(cli::realNumber(0, 1, false, true));
  app.add_option_function<std::string>(
         "--surface-resolution", [o](const std::string& v) { o->surface_resolution = v == "auto" ? 0 : std::stoi(v); },
         "nodes along a triangle edge, 2-" + std::to_string(layout::kMaxMapResolution) +
             "; auto = about one pixel apart in\n"
             "the view that sees a median triangle largest (2-16) [auto]")
      ->option_text("S")
      ->check(cli::wholeNumber(2, layout::kMaxMapResolution, {"auto"}));
  app.add_option("--view-resolution", o->view_resolution,
                 "view maps are N x N over the XY map, 2-" + std::to_string(layout::kMaxMapResolution) + " [32]")
      ->option_text("N")
      ->check(cli::wholeNumber(2, layout::kMaxMapResolution));
}

void addCompressionOptions(CLI::App& app, CompressionOptions* c) {
  app.add_option_function<std::string>(
         "--compression",
         [c](const std::string& v) {
           c->vq = v == "vq+bc1" || v == "vq";
           c->bc1 = v == "vq+bc1" || v == "bc1";
         },
         "vq+bc1 | vq | bc1 | none (RGBA16F atlases) [vq+bc1]")
      ->option_text("C")
      ->check(cli::oneOf({"vq+bc1", "vq", "bc1", "none"}));
  // The last of --vq-distortion and --vq-ratio wins, so their callbacks run as they are read.
  app.add_option_function<double>(
         "--vq-distortion",
         [c](double x) {
           c->vq_options.target_rms = x;
           c->vq_options.ratio = 0;
         },
         "VQ by distortion: each codebook (diffuse; per term surface, view) is\n"
         "the smallest whose RMS error in radiance is <= E (> 0); weaker terms\n"
         "get smaller codebooks [0.004]")
      ->option_text("E")
      ->check(cli::realNumber(0, kInf, true))
      ->trigger_on_parse();
  app.add_option_function<double>(
         "--vq-ratio",
         [c](double x) {
           c->vq_options.ratio = x;
           c->vq_options.target_rms = 0;
         },
         "VQ by ratio instead: ceil(maps / R) code vectors per codebook, R >= 1")
      ->option_text("R")
      ->check(cli::realNumber(1, kInf))
      ->trigger_on_parse();
  app.add_option("--vq-max-codewords", c->vq_options.max_codewords, "largest codebook, 1-65536 [4096]")
      ->option_text("N")
      ->check(cli::wholeNumber(1, 65536));
  app.add_option_function<std::string>(
         "--bc1-quality",
         [c](const std::string& v) {
           c->bc1_quality = v == "cluster" ? Bc1Quality::ClusterFit
                            : v == "range" ? Bc1Quality::RangeFit
                                           : Bc1Quality::StbDxt;
         },
         "cluster (libsquish cluster fit) | range | stb (~45x faster, ~1 dB\n"
         "lower on the atlases) [stb with --quality; cluster with the fixed thresholds]")
      ->option_text("Q")
      ->check(cli::oneOf({"cluster", "range", "stb"}));
  app.add_option("--max-atlas-size", c->max_atlas_size,
                 "atlas side in texels, 64-16384; sets the segment budget [2048]")
      ->option_text("N")
      ->check(cli::wholeNumber(64, 16384));
  app.add_flag("--compare-compression", c->compare, "also build maps / VQ / BC1 / VQ+BC1 and report each (Table 6.2)");
}

void addReportOptions(CLI::App& app, Arguments* args) {
  ConvertOptions* o = &args->options;
  app.add_option("--test-cameras", args->test_cameras,
                 "NeRF transforms of held-out views: report the rendered PSNR of each\n"
                 "configuration against them (CPU reference renderer)")
      ->option_text("PATH");
  app.add_option("--report", args->report, "write the JSON report (stages, sizes, errors per term count)")
      ->option_text("PATH");
  app.add_flag("--baseline-svd", o->baseline_svd, "also time a randomised truncated SVD of every matrix (report)");
  app.add_flag("--compare-methods", o->compare_methods, "also factorise with the other method, for its error curve");
  app.add_option("--min-seen-fraction", o->min_seen_fraction,
                 "fail (exit 3, nothing written) when fewer of the vertices than this\n"
                 "are seen by any view, 0-1; below 0.5 a warning [0.05]")
      ->option_text("F")
      ->check(cli::realNumber(0, 1));
  app.add_option_function<std::string>(
         "--max-memory", [o](const std::string& v) { o->max_memory_bytes = *cli::byteSize(v); },
         "refuse (exit 2, before the work) a run whose estimated peak memory is\n"
         "above SIZE, bytes or with K/M/G/T (512M, 24G) [the machine's memory]")
      ->option_text("SIZE")
      ->check(cli::byteSizeCheck());
  app.add_option("--threads", o->threads, "worker threads, 0-1024, 0 = all cores [0]")
      ->option_text("N")
      ->check(cli::wholeNumber(0, 1024));
  app.add_option("--seed", o->seed, "seed of the factorisations' start vectors [1]")
      ->option_text("S")
      ->check(cli::wholeNumber(0, UINT64_MAX));
  app.add_flag("--quiet", args->quiet, "no progress on stderr");
}

Status checkInputs(const Arguments& args) {
  if (args.cameras.empty() == args.colmap.empty()) return invalidArgument("give exactly one of --cameras or --colmap");
  if (!args.cameras.empty() && !args.images.empty())
    return invalidArgument("--images goes with --colmap, not --cameras");
  if (!args.cameras.empty() && !args.masks.empty())
    return invalidArgument("--masks goes with --colmap; transforms.json gives each frame's mask_path");
  return Status::ok();
}

}  // namespace

Result<cli::Parsed> parseArguments(const std::vector<std::string>& argv, Arguments* args) {
  CLI::App app("", "lfmconvert");
  cli::configureApp(&app, cli::versionText("lfmconvert", "writes"), kDescription, footer());
  addInputOptions(app, args);
  addQualityOptions(app, &args->options);
  addFactorOptions(app, &args->options);
  addCompressionOptions(app, &args->options.compression);
  addReportOptions(app, args);
  LFM_ASSIGN_OR_RETURN(cli::Parsed parsed, cli::parse(app, argv));
  if (parsed.request == cli::Request::Run) {
    LFM_RETURN_IF_ERROR(checkInputs(*args));
    LFM_RETURN_IF_ERROR(resolveQualityMode(app, &args->options));
  }
  return parsed;
}

}  // namespace lfm::tools

// lfmsynth: renders a ground-truth capture (mesh + calibrated photographs in the NeRF layout) of a
// built-in procedural scene or a mesh file.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "lfmformat/cli/args.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/cli/output_paths.h"
#include "lfmformat/cli/progress.h"
#include "offline/synth/synth_dataset.h"

namespace {

const char* kDescription =
    "usage: lfmsynth --scene chess|sphere|torus|rough|textured|photo|mirror|PATH.glb --out DIR\n"
    "       [options]\n"
    "\n"
    "Renders a synthetic ground-truth capture (direct lighting, Embree) into DIR:\n"
    "mesh.glb, train/r_<i>.png (.jpg with --format jpg), transforms_train.json,\n"
    "test/r_<i>.png, transforms_test.json.\n"
    "Scenes: chess (glossy textured piece on felt, 9,856 triangles), sphere (metal, mirror to\n"
    "matte), torus (brushed metal), rough (dark rough rubber knot, albedo 0.045, 9,216 tris:\n"
    "use --albedo-scale 4 and 16 for brighter versions of the same material), textured (bumpy\n"
    "blob with a checker + stripes + noise albedo texture, 3,968 tris), photo (the photo-like\n"
    "capture: the textured blob at 15,104 tris; its defaults are --views 10 --size 2832x2128\n"
    "--spp 4 --background --noise 2 --format jpg --test-views 4 --test-size 708x532\n"
    "--test-spp 256, each overridden by the option given), mirror (mirror-polished chrome\n"
    "vase with twisted flutes, 7,296 tris, under a detailed skyline environment: buildings\n"
    "with windows, coloured and striped panels, a skylight frame, a checkered floor).\n"
    "Training views are the capture (--spp, --background, --noise, --format); test views are\n"
    "the held-out references: PNG, alpha = coverage, no noise, --test-spp and --test-size.\n"
    "Options take their value as --opt VALUE or --opt=VALUE; [defaults] in brackets.\n";

const char* kFooter = "Exit codes: 0 ok, 1 internal error, 2 bad arguments, 3 invalid input mesh, 4 I/O error.\n";

// "WxH", each side 1 ... 16384.
bool parseSize(const std::string& text, uint32_t* width, uint32_t* height) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return false;
  lfm::Result<uint64_t> w = lfm::cli::parseWholeNumber("", text.substr(0, x), 1, 16384);
  lfm::Result<uint64_t> h = lfm::cli::parseWholeNumber("", text.substr(x + 1), 1, 16384);
  if (!w.isOk() || !h.isOk()) return false;
  *width = uint32_t(w.value()), *height = uint32_t(h.value());
  return true;
}

const CLI::Validator kSizeCheck(
    [](std::string& text) {
      uint32_t w = 0, h = 0;
      return parseSize(text, &w, &h) ? "" : "'" + text + "' is not WxH with W and H whole numbers in 1 ... 16384";
    },
    "");

lfm::CameraLayout layoutNamed(const std::string& name) {
  return name == "sphere" ? lfm::CameraLayout::Sphere
         : name == "ring" ? lfm::CameraLayout::Ring
                          : lfm::CameraLayout::Hemisphere;
}

struct Arguments {
  lfm::SynthDatasetOptions options;
  std::string out_dir;
};

void addOptions(CLI::App& app, Arguments* args) {
  lfm::SynthDatasetOptions* o = &args->options;
  app.add_option("--scene", o->scene,
                 "chess, sphere, torus, rough, textured, photo, mirror, or a mesh\nfile (.glb/.gltf/.obj/.ply) [chess]")
      ->option_text("NAME|PATH");
  app.add_option("--out", args->out_dir, "output folder, created if missing (required)")
      ->option_text("DIR")
      ->required();
  app.add_option("--views", o->train_views, "training views, 1-100000 [64]")
      ->option_text("N")
      ->check(lfm::cli::wholeNumber(1, 100000));
  app.add_option("--test-views", o->test_views, "novel test views, none coinciding with a training view, 0-100000\n[8; photo 4]")
      ->option_text("N")
      ->check(lfm::cli::wholeNumber(0, 100000));
  app.add_option_function<std::string>(
         "--size", [o](const std::string& v) { parseSize(v, &o->width, &o->height); },
         "image size in pixels, each side 1-16384 [128x128]")
      ->option_text("WxH")
      ->check(kSizeCheck);
  app.add_option("--spp", o->samples_per_pixel,
                 "training views' samples per pixel (a square such as 16 gives an\n"
                 "n x n grid), "
                 "1-65536 [16]")
      ->option_text("N")
      ->check(lfm::cli::wholeNumber(1, 65536));
  app.add_option("--test-spp", o->test_samples_per_pixel,
                 "test views' samples per pixel, so the references are nearly\n"
                 "noise-free, 1-65536 [1024; photo 256]")
      ->option_text("N")
      ->check(lfm::cli::wholeNumber(1, 65536));
  app.add_option_function<std::string>(
         "--test-size", [o](const std::string& v) { parseSize(v, &o->test_width, &o->test_height); },
         "test views' image size, each side 1-16384 [--size; photo 708x532]")
      ->option_text("WxH")
      ->check(kSizeCheck);
  app.add_option("--albedo-scale", o->albedo_scale,
                 "multiplies every material's albedo (base colour); a scale that\n"
                 "takes any albedo above 1 is refused, naming the scene's limit,\n"
                 "(0, 1000] [1]")
      ->option_text("F")
      ->check(lfm::cli::realNumber(0, 1000, true));
  app.add_flag("--background", o->background,
               "training views show the environment behind the object, alpha 1\n"
               "everywhere, like photographs [off; photo on]");
  app.add_flag_callback(
         "--no-background", [o] { o->background = false; }, "transparent background (alpha = coverage), for photo");
  app.add_option("--noise", o->noise_sigma,
                 "training views: Gaussian sensor noise, standard deviation in 8-bit\n"
                 "sRGB code values (added before rounding), seeded by --seed, 0-255\n"
                 "[0; photo 2]")
      ->option_text("SIGMA")
      ->check(lfm::cli::realNumber(0, 255));
  app.add_option_function<std::string>(
         "--format",
         [o](const std::string& v) { o->format = v == "jpg" ? lfm::ImageFormat::Jpeg : lfm::ImageFormat::Png; },
         "training images: png | jpg (quality 90, needs --background) [png; photo jpg]")
      ->option_text("F")
      ->check(lfm::cli::oneOf({"png", "jpg"}));
  app.add_option("--segments", o->detail.segments,
                 "built-in scenes: facets around the axis (chess ~154 tris each), 3-4096 [64]")
      ->option_text("N")
      ->check(lfm::cli::wholeNumber(3, 4096));
  app.add_option_function<std::string>(
         "--layout", [o](const std::string& v) { o->layout = layoutNamed(v); },
         "hemisphere | sphere | ring (30 degrees elevation) [hemisphere]")
      ->option_text("L")
      ->check(lfm::cli::oneOf({"hemisphere", "sphere", "ring"}));
  app.add_option("--seed", o->seed, "random seed; the same seed gives the same images [1]")
      ->option_text("S")
      ->check(lfm::cli::wholeNumber(0, UINT64_MAX));
  app.add_option("--threads", o->threads, "render threads, 0-1024, 0 = all cores [0]")
      ->option_text("N")
      ->check(lfm::cli::wholeNumber(0, 1024));
  app.add_flag("--quiet", o->quiet, "no progress lines on stderr");
}

// The scene's capture defaults (sceneCaptureDefaults) for every option not given.
void applySceneDefaults(const CLI::App& app, lfm::SynthDatasetOptions* o) {
  const lfm::SynthDatasetOptions d = lfm::sceneCaptureDefaults(o->scene);
  auto given = [&](const char* name) { return app.count(name) > 0; };
  if (!given("--views")) o->train_views = d.train_views;
  if (!given("--test-views")) o->test_views = d.test_views;
  if (!given("--size")) o->width = d.width, o->height = d.height;
  if (!given("--spp")) o->samples_per_pixel = d.samples_per_pixel;
  if (!given("--test-spp")) o->test_samples_per_pixel = d.test_samples_per_pixel;
  if (!given("--test-size")) o->test_width = d.test_width, o->test_height = d.test_height;
  if (!given("--background") && !given("--no-background")) o->background = d.background;
  if (!given("--noise")) o->noise_sigma = d.noise_sigma;
  if (!given("--format")) o->format = d.format;
}

lfm::Result<lfm::cli::Parsed> parseArguments(int argc, char** argv, Arguments* args) {
  CLI::App app("", "lfmsynth");
  lfm::cli::configureApp(&app, lfm::cli::versionText("lfmsynth", ""), kDescription, kFooter);
  addOptions(app, args);
  LFM_ASSIGN_OR_RETURN(lfm::cli::Parsed parsed, lfm::cli::parse(app, lfm::cli::arguments(argc, argv)));
  if (parsed.request != lfm::cli::Request::Run) return parsed;
  if (args->options.scene.empty()) return lfm::invalidArgument("--scene is empty");
  if (app.count("--background") > 0 && app.count("--no-background") > 0)
    return lfm::invalidArgument("--background and --no-background contradict each other: give one");
  applySceneDefaults(app, &args->options);
  if (args->options.format == lfm::ImageFormat::Jpeg && !args->options.background)
    return lfm::invalidArgument("--format jpg needs --background: JPEG has no alpha to mark the object");
  return parsed;
}

// Every file lfmsynth writes (writeSynthDataset's layout), for removing the temps of killed runs.
std::vector<lfm::cli::NamedPath> outputsOf(const Arguments& args) {
  const std::filesystem::path root(args.out_dir);
  std::vector<lfm::cli::NamedPath> outputs;
  for (const char* name : {"mesh.glb", "transforms_train.json", "transforms_test.json"})
    outputs.push_back({"--out", (root / name).string()});
  for (const auto& [split, count, extension] :
       {std::tuple{"train", args.options.train_views, lfm::imageExtension(args.options.format)},
        {"test", args.options.test_views, "png"}}) {
    for (uint32_t i = 0; i < count; ++i)
      outputs.push_back({"--out", (root / split / ("r_" + std::to_string(i) + "." + extension)).string()});
  }
  return outputs;
}

// A mesh given as --scene may sit in the output folder (a capture re-rendered in place): the files
// lfmsynth writes there must not be it. A folder that does not exist yet holds no input.
lfm::Status checkOutputsSpareTheMesh(const Arguments& args) {
  if (!std::filesystem::is_directory(args.out_dir) || !std::filesystem::exists(args.options.scene)) return {};
  std::vector<lfm::cli::NamedPath> outputs;
  for (const char* name : {"mesh.glb", "transforms_train.json", "transforms_test.json"})
    outputs.push_back({"--out", (std::filesystem::path(args.out_dir) / name).string()});
  return lfm::cli::checkOutputPaths(outputs, {{"--scene", args.options.scene}});
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  args.options = lfm::sceneCaptureDefaults(args.options.scene);
  if (std::optional<int> exit = lfm::cli::answer("lfmsynth", parseArguments(argc, argv, &args))) return *exit;
  if (lfm::Status status = checkOutputsSpareTheMesh(args); !status.isOk()) {
    std::cerr << "lfmsynth: " << status.toString() << "\n";
    return lfm::exitCodeFor(status);
  }
  for (const std::string& line : lfm::cli::removeOrphanTempsOf(outputsOf(args))) std::cerr << "lfmsynth: " << line << "\n";
  lfm::ProgressPrinter printer("lfmsynth", args.options.quiet, {"train", "test"});
  lfm::Result<lfm::SynthDatasetReport> report = lfm::writeSynthDataset(
      args.out_dir, args.options,
      [&printer](const std::string& split, size_t done, size_t total) { printer.update(split, done, total); });
  if (!report.isOk()) {
    std::cerr << "lfmsynth: " << report.status().toString() << "\n";
    return lfm::exitCodeFor(report.status());
  }
  const lfm::SynthDatasetReport& r = report.value();
  const lfm::SynthDatasetOptions& o = args.options;
  char line[512];
  std::snprintf(
      line, sizeof line,
      "lfmsynth: %s: %u views (%u train %ux%u at %u spp, %u test %ux%u at %u spp) in %.2f s, %.1f M rays, "
      "%.2f Mrays/s -> %s\n",
      o.scene.c_str(), r.views, o.train_views, o.width, o.height, o.samples_per_pixel, r.views - o.train_views,
      o.test_width ? o.test_width : o.width, o.test_width ? o.test_height : o.height,
      o.test_samples_per_pixel ? o.test_samples_per_pixel : o.samples_per_pixel,
      r.seconds, double(r.rays.totalRays()) * 1e-6, r.megaRaysPerSecond(), args.out_dir.c_str());
  std::cout << line;
  return lfm::kExitOk;
}

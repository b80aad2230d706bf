#include "app/benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <numbers>
#include <optional>

#include "app/bench_plot.h"
#include "app/bench_references.h"
#include "app/capture_cameras.h"
#include "app/png_io.h"
#include "lfmformat/atomic_file.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/cli/progress.h"
#include "lfmformat/reader.h"
#include "offline/capture/image_error.h"
#include "renderer/frame_targets.h"

namespace lfm::app {
namespace {

constexpr uint32_t kMaxSide = 16384;     // the renderer's targets; larger is a typo
constexpr uint32_t kCoverageFrames = 4;  // read back to count the pixels each layer shades (see below)

void describeDevice(const renderer::Device& device, BenchmarkReport* report) {
  VkPhysicalDeviceDriverProperties driver{};
  driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
  VkPhysicalDeviceProperties2 properties{};
  properties.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
  properties.pNext = &driver;
  vkGetPhysicalDeviceProperties2(device.physical, &properties);
  report->device_name = device.properties.deviceName;
  report->device_driver = std::string(driver.driverName) + " " + driver.driverInfo;
  report->device_type = renderer::deviceTypeName(device.properties.deviceType);
}

// Linear interpolation between order statistics; values must not be empty.
double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const double position = fraction * double(values.size() - 1);
  const size_t below = size_t(std::floor(position));
  const size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (values[above] - values[below]) * (position - double(below));
}

// A texture format the benchmark measures: how the file's atlases reach the GPU.
struct FormatChoice {
  std::string name;
  renderer::Bc1Upload upload = renderer::Bc1Upload::Auto;
};

const char* texelFormatName(TexelFormat format) {
  switch (format) {
    case TexelFormat::Bc1Rgb: return "bc1";
    case TexelFormat::Rgba8: return "rgba8";
    case TexelFormat::Rgba16f: return "rgba16f";
  }
  return "unknown";
}

// BC1 files: the requested formats among bc1 (native) and rgba8 (decoded at upload). Other files
// have one way to upload, named by their atlas format ("rgba16f").
std::vector<FormatChoice> formatChoices(const LfmFile& file, const BenchmarkOptions& options,
                                        std::vector<std::string>* notes) {
  bool has_bc1 = false;
  std::string native;
  for (const Atlas& atlas : file.atlases) {
    has_bc1 = has_bc1 || atlas.format == TexelFormat::Bc1Rgb;
    const std::string name = texelFormatName(atlas.format);
    if (native.find(name) == std::string::npos) native += (native.empty() ? "" : "+") + name;
  }
  if (!has_bc1) {
    if (options.formats_given)
      notes->push_back("--formats ignored: the file has no BC1 atlases; measured its " + native);
    return {{native.empty() ? "none" : native, renderer::Bc1Upload::Auto}};
  }
  std::vector<FormatChoice> choices;
  for (const std::string& name : options.formats) {
    if (name == "bc1") choices.push_back({name, renderer::Bc1Upload::Native});
    if (name == "rgba8") choices.push_back({name, renderer::Bc1Upload::DecodeToRgba8});
  }
  return choices;
}

// Every frame size the run renders, checked before any work on the device, so that a size the
// device cannot take is refused at once rather than skipped or timed out after minutes.
Status checkFrameSizes(const renderer::Device& device, const BenchmarkOptions& options, const References* references) {
  const Status timed = renderer::checkFrameSize(device, options.width, options.height);
  if (!timed.isOk()) return Status(timed.code(), "--width/--height: " + timed.message());
  for (size_t i = 0; references && i < references->views.size(); ++i) {
    const renderer::ViewCamera& camera = references->views[i].camera;
    const Status view = renderer::checkFrameSize(device, camera.width, camera.height);
    if (!view.isOk()) return Status(view.code(), "--reference " + references->views[i].name + ": " + view.message());
  }
  return Status::ok();
}

// CPU time of the whole process (lavapipe's threads included), in seconds.
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct FrameTimes {
  std::vector<double> wall_ms, gpu_ms;  // gpu_ms empty when the device has no timestamps
  std::vector<double> cpu_ms;           // the process's CPU time around each render
  double segments_drawn = 0;            // mean over the timed frames
  double chunks_culled = 0;             // likewise
  double back_faces_culled = 0;         // fraction of the timed frames
  double mean_terms_drawn = 0;          // likewise (FrameImages::mean_terms_drawn)
  double segments_reduced = 0;          // likewise
  double draws = 0;                     // likewise
};

// `warmup` discarded frames, then `frames` timed ones, along the orbit.
Result<FrameTimes> timeFrames(renderer::Renderer& renderer, const BenchOrbit& orbit, const BenchmarkOptions& options,
                              renderer::FrameSettings settings) {
  settings.readback = false;  // the copy back is not part of drawing a frame
  FrameTimes times;
  bool gpu = true;
  for (uint32_t i = 0; i < options.warmup + options.frames; ++i) {
    const renderer::ViewCamera camera = orbitCamera(orbit, options.width, options.height, i % kOrbitStops);
    const double cpu_start = processCpuSeconds();
    LFM_ASSIGN_OR_RETURN(renderer::FrameImages frame, renderer.render(camera, settings));
    const double cpu_seconds = processCpuSeconds() - cpu_start;
    if (i < options.warmup) continue;
    times.cpu_ms.push_back(1000 * cpu_seconds);
    times.segments_drawn += double(frame.segments_drawn) / options.frames;
    times.chunks_culled += double(frame.chunks_culled) / options.frames;
    times.back_faces_culled += double(frame.back_faces_culled) / options.frames;
    times.mean_terms_drawn += frame.mean_terms_drawn / options.frames;
    times.segments_reduced += double(frame.segments_reduced) / options.frames;
    times.draws += double(frame.draws) / options.frames;
    times.wall_ms.push_back(1000 * frame.seconds);
    gpu = gpu && frame.gpu_seconds >= 0;
    times.gpu_ms.push_back(1000 * frame.gpu_seconds);
  }
  if (!gpu) times.gpu_ms.clear();
  return times;
}

// Per pass, the median GPU time over up to kMaxPassTimingFrames frames of the orbit with a
// timestamp after every pass; empty when the device has no timestamps.
Result<std::vector<PassMs>> timePasses(renderer::Renderer& renderer, const BenchOrbit& orbit,
                                       const BenchmarkOptions& options, renderer::FrameSettings settings) {
  settings.readback = false;
  settings.pass_timestamps = true;
  std::vector<std::vector<double>> ms;  // [pass][frame]
  std::vector<PassMs> passes;
  for (uint32_t i = 0; i < std::min(options.frames, kMaxPassTimingFrames); ++i) {
    const renderer::ViewCamera camera = orbitCamera(orbit, options.width, options.height, i % kOrbitStops);
    LFM_ASSIGN_OR_RETURN(renderer::FrameImages frame, renderer.render(camera, settings));
    if (frame.gpu_passes.empty()) return std::vector<PassMs>{};
    if (passes.empty()) {
      for (const renderer::GpuPassTime& p : frame.gpu_passes) passes.push_back({p.name, 0});
      ms.resize(passes.size());
    }
    for (size_t p = 0; p < passes.size() && p < frame.gpu_passes.size(); ++p)
      ms[p].push_back(1000 * frame.gpu_passes[p].seconds);
  }
  for (size_t p = 0; p < passes.size(); ++p) passes[p].ms = ms[p].empty() ? NAN : percentile(ms[p], 0.5);
  return passes;
}

// The pixels each layer shades, as means over up to kCoverageFrames stops spread over the timed
// frames' stops (frame time is a mean over the path, so its pixel count should be too).
// pixels[0]: covered pixels (output alpha > 0), which the diffuse pass shades; pixels[k]: those
// term k adds to. Counted once per run on a copy of the file whose surface and view maps all
// decode to 1, so term k adds 1 per corner it covers wherever it is drawn: counting the real
// maps' changes would miss pixels where a weak term rounds away in the RGBA16F accumulation.
struct LayerPixels {
  std::vector<double> pixels;  // K + 1 entries
};

LfmFile withUnitTermMaps(const LfmFile& file) {
  LfmFile copy = file;
  const ScaleBias unit{{0, 0, 0}, {1, 1, 1}};  // stored × 0 + 1
  for (TermRecord& term : copy.terms) term.surface = term.view = unit;
  for (Atlas& atlas : copy.atlases) {
    if (atlas.usage != AtlasUsage::Diffuse) std::fill(atlas.tile_scale_bias.begin(), atlas.tile_scale_bias.end(), unit);
  }
  return copy;
}

Result<LayerPixels> countLayerPixels(renderer::Renderer& renderer, const LfmFile& file, const BenchOrbit& orbit,
                                     const BenchmarkOptions& options) {
  renderer.setBc1Upload(renderer::Bc1Upload::DecodeToRgba8);  // every device can; the maps' values do not matter
  LFM_RETURN_IF_ERROR(renderer.loadScene(withUnitTermMaps(file)));
  const uint32_t term_count = renderer.sceneTermCount();
  const uint32_t used = std::min(options.frames, kOrbitStops);
  const uint32_t stops = std::min(kCoverageFrames, used);
  LayerPixels counted;
  counted.pixels.assign(term_count + 1, 0.0);
  for (uint32_t s = 0; s < stops; ++s) {
    const renderer::ViewCamera camera = orbitCamera(orbit, options.width, options.height, s * used / stops);
    std::vector<float> previous;
    for (uint32_t k = 0; k <= term_count; ++k) {
      renderer::FrameSettings settings;
      settings.term_count = k;
      LFM_ASSIGN_OR_RETURN(renderer::FrameImages frame, renderer.render(camera, settings));
      const size_t pixel_count = size_t(frame.width) * frame.height;
      for (size_t p = 0; p < pixel_count; ++p) {
        // A corner adds 1 to each channel; half of that tells drawn from not drawn.
        const bool shaded = k == 0 ? frame.output[p * 4 + 3] > 0 : frame.accumulation[p * 4] - previous[p * 4] > 0.5f;
        counted.pixels[k] += shaded ? 1 : 0;
      }
      previous = std::move(frame.accumulation);
    }
  }
  for (double& value : counted.pixels) value /= stops;
  return counted;
}

// Renders every reference view at its own intrinsics and pools the foreground error.
Result<ImageErrorSums> referenceError(renderer::Renderer& renderer, const References& references,
                                      renderer::FrameSettings settings) {
  settings.readback = true;
  ImageErrorSums pooled;
  for (size_t i = 0; i < references.views.size(); ++i) {
    LFM_ASSIGN_OR_RETURN(renderer::FrameImages frame, renderer.render(references.views[i].camera, settings));
    const Rgba8Image render{frame.width, frame.height, std::move(frame.output)};
    Result<ImageErrorSums> sums = foregroundError(render, references.images[i]);
    if (!sums.isOk()) return Status(StatusCode::Internal, sums.status().message());
    pooled += sums.value();
  }
  return pooled;
}

// The error term LOD costs: up to kCoverageFrames stops spread over the timed frames' stops, each
// rendered with `settings` (LOD on) and again with LOD off, pooled over the pixels the full frames
// cover (their alpha marks the foreground, as a reference's does).
Result<double> psnrAgainstFullRender(renderer::Renderer& renderer, const BenchOrbit& orbit,
                                     const BenchmarkOptions& options, renderer::FrameSettings settings) {
  settings.readback = true;
  renderer::FrameSettings full = settings;
  full.term_lod = false;
  const uint32_t used = std::min(options.frames, kOrbitStops);
  const uint32_t stops = std::min(kCoverageFrames, used);
  ImageErrorSums pooled;
  for (uint32_t s = 0; s < stops; ++s) {
    const renderer::ViewCamera camera = orbitCamera(orbit, options.width, options.height, s * used / stops);
    LFM_ASSIGN_OR_RETURN(renderer::FrameImages lod, renderer.render(camera, settings));
    LFM_ASSIGN_OR_RETURN(renderer::FrameImages reference, renderer.render(camera, full));
    const Rgba8Image lod_image{lod.width, lod.height, std::move(lod.output)};
    const Rgba8Image full_image{reference.width, reference.height, std::move(reference.output)};
    Result<ImageErrorSums> sums = foregroundError(lod_image, full_image);
    if (!sums.isOk()) return Status(StatusCode::Internal, sums.status().message());
    pooled += sums.value();
  }
  return psnrDb(pooled);
}

struct RowPlan {
  uint32_t terms = 0;
  bool culling = true;
  bool backface = true;
  bool term_lod = false;
  renderer::RenderMode mode = renderer::RenderMode::MultiPass;
  const char* mode_name = "multipass";
  const FormatChoice* format = nullptr;
};

Result<BenchmarkRow> measureRow(renderer::Renderer& renderer, const BenchOrbit& orbit, const BenchmarkOptions& options,
                                const References* references, const LayerPixels& layers, const RowPlan& plan) {
  renderer::FrameSettings settings;
  settings.mode = plan.mode;
  settings.term_count = plan.terms;
  settings.cull_segments = plan.culling;
  settings.back_face_culling = plan.backface ? renderer::BackFaceCulling::WhereSafe : renderer::BackFaceCulling::Off;
  settings.term_lod = plan.term_lod;
  settings.term_lod_limits = options.term_lod_limits;
  LFM_ASSIGN_OR_RETURN(FrameTimes times, timeFrames(renderer, orbit, options, settings));
  BenchmarkRow row;
  row.terms = plan.terms;
  row.culling = plan.culling;
  row.term_lod = plan.term_lod;
  row.mean_terms_drawn = times.mean_terms_drawn;
  row.segments_reduced = times.segments_reduced;
  if (plan.term_lod) {
    LFM_ASSIGN_OR_RETURN(row.psnr_vs_full_db, psnrAgainstFullRender(renderer, orbit, options, settings));
  }
  row.segments_drawn = times.segments_drawn;
  row.chunks_culled = times.chunks_culled;
  row.draws = times.draws;
  row.backface = plan.backface;
  row.back_faces_culled = times.back_faces_culled;
  LFM_ASSIGN_OR_RETURN(row.gpu_ms_per_pass, timePasses(renderer, orbit, options, settings));
  row.mode = plan.mode_name;
  row.format = plan.format->name;
  row.frames = options.frames;
  row.frame_ms_median = percentile(times.wall_ms, 0.5);
  row.frame_ms_p10 = percentile(times.wall_ms, 0.1);
  row.frame_ms_p90 = percentile(times.wall_ms, 0.9);
  row.fps = 1000 / row.frame_ms_median;
  if (!times.gpu_ms.empty()) row.gpu_ms_median = percentile(times.gpu_ms, 0.5);
  row.cpu_ms_median = percentile(times.cpu_ms, 0.5);
  row.gpu_bytes = renderer.sceneTextureBytes();
  row.buffer_bytes = renderer.sceneBufferBytes();
  row.covered_pixels = layers.pixels[0];
  row.layer_pixels = plan.terms < layers.pixels.size() ? layers.pixels[plan.terms] : 0;
  row.mpixel_terms_per_s = row.covered_pixels * plan.terms / (row.frame_ms_median / 1000) / 1e6;
  if (references) {
    LFM_ASSIGN_OR_RETURN(ImageErrorSums sums, referenceError(renderer, *references, settings));
    row.psnr_db = psnrDb(sums);
    row.ape = averagePixelError(sums);
  }
  return row;
}

// A mode the device or file cannot render is skipped with a note (a missing feature, a file with
// more atlases than the fused mode binds, a size beyond the device's limits); GPU failures are
// errors.
bool isSkippable(const Status& status) {
  switch (status.code()) {
    case StatusCode::MissingFeature:
    case StatusCode::Unsupported:
    case StatusCode::InvalidArgument:
    case StatusCode::InvalidData: return true;
    default: return false;
  }
}

// One line per row, which carries the row's result as well as the progress, so it is not a
// ProgressPrinter bar; its time left comes from the same rule (lfmformat/cli/progress.h).
struct Progress {
  bool quiet = false;
  size_t done = 0, total = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  void row(const BenchmarkRow& r) {
    ++done;
    if (quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = done < total ? secondsLeft(elapsed, done, total) : -1;
    const std::string eta = left >= 0 ? " (about " + durationText(left) + " left)" : "";
    std::fprintf(stderr, "lfmview: [%zu/%zu] %s %s%s%s%s %u terms: %.3f ms median%s\n", done, total, r.format.c_str(),
                 r.mode.c_str(), r.culling ? "" : " (no culling)", r.term_lod ? " (term LOD)" : "",
                 r.backface ? "" : " (no back-face culling)", r.terms, r.frame_ms_median, eta.c_str());
  }
};

// kFailAfterRowsVariable's failure, when it is set and `rows` have been measured.
Status injectedFailure(size_t rows) {
  const char* value = std::getenv(kFailAfterRowsVariable);
  if (!value || !*value) return Status::ok();
  char* end = nullptr;
  const unsigned long long after = std::strtoull(value, &end, 10);
  if (*end != '\0' || rows < after) return Status::ok();
  return Status(StatusCode::Timeout, std::string("simulated GPU timeout after ") + std::to_string(rows) + " rows (" +
                                         kFailAfterRowsVariable + " is set)");
}

// Every row of one uploaded format: each mode, culling, term LOD and back-face choice, 0 … K terms.
Status measureFormat(renderer::Renderer& renderer, const BenchOrbit& orbit, const BenchmarkOptions& options,
                     const References* references, const LayerPixels& layers, const FormatChoice& format,
                     Progress* progress, BenchmarkReport* report) {
  for (const std::string& mode_name : options.modes) {
    if (mode_name == "fused")
      report->notes.push_back(format.name + " fused: " +
                              (renderer.sceneFusedDirect() ? "direct bindings (one atlas per term and kind)"
                                                           : "every atlas bound, a switch per fetch"));
    for (const std::string& culling : options.culling)
      for (const std::string& term_lod : options.term_lod)
        for (const std::string& backface : options.backface) {
          RowPlan plan;
          plan.format = &format;
          plan.mode = mode_name == "fused" ? renderer::RenderMode::Fused : renderer::RenderMode::MultiPass;
          plan.mode_name = mode_name == "fused" ? "fused" : "multipass";
          plan.culling = culling == "on";
          plan.term_lod = term_lod == "on";
          plan.backface = backface == "on";
          for (uint32_t terms = 0; terms <= renderer.sceneTermCount(); ++terms) {
            plan.terms = terms;
            LFM_RETURN_IF_ERROR(injectedFailure(report->rows.size()));
            Result<BenchmarkRow> row = measureRow(renderer, orbit, options, references, layers, plan);
            if (!row.isOk() && terms == 0 && isSkippable(row.status())) {
              report->notes.push_back(format.name + " " + mode_name + " skipped: " + row.status().toString());
              progress->total -= renderer.sceneTermCount() + 1;
              break;
            }
            if (!row.isOk()) return row.status();
            progress->row(row.value());
            report->rows.push_back(std::move(row).value());
          }
        }
  }
  return Status::ok();
}

Result<double> measureBaseline(renderer::Renderer& renderer, const BenchOrbit& orbit, const BenchmarkOptions& options) {
  renderer::FrameSettings settings;
  settings.draw_scene = false;
  LFM_ASSIGN_OR_RETURN(FrameTimes times, timeFrames(renderer, orbit, options, settings));
  return percentile(times.wall_ms, 0.5);
}

Status measureAll(renderer::Renderer& renderer, const LfmFile& file, const BenchmarkOptions& options,
                  const References* references, BenchmarkReport* report) {
  const std::vector<FormatChoice> formats = formatChoices(file, options, &report->notes);
  const size_t rows_per_format = options.modes.size() * options.culling.size() * options.term_lod.size() *
                                 options.backface.size() * (file.terms.size() + 1);
  Progress progress{options.common.quiet, 0, formats.size() * rows_per_format};
  const UpChoice up = chooseUpAxis(options.up, file);
  report->up_axis = upAxisName(up.axis);
  report->up_axis_source = up.source;
  BenchOrbit orbit = frameOrbit(file, options.width, options.height, up.axis);
  orbit.half_outside = options.orbit == "half-out";
  if (options.orbit == "far") orbit = farOrbit(orbit, options.height);
  report->orbit_distance = orbit.distance;
  report->orbit_coverage = orbit.coverage;
  report->orbit_sphere_fraction = orbit.sphere_fraction;
  LFM_ASSIGN_OR_RETURN(const LayerPixels layers, countLayerPixels(renderer, file, orbit, options));
  bool baseline_done = false;
  for (const FormatChoice& format : formats) {
    renderer.setBc1Upload(format.upload);
    const Status loaded = renderer.loadScene(file);
    if (!loaded.isOk() && format.upload == renderer::Bc1Upload::Native && loaded.code() == StatusCode::MissingFeature) {
      report->notes.push_back("bc1 skipped: the device cannot sample BC1 (" + loaded.message() + ")");
      progress.total -= rows_per_format;
      continue;
    }
    LFM_RETURN_IF_ERROR(loaded);
    if (!baseline_done) {
      LFM_ASSIGN_OR_RETURN(report->baseline_ms, measureBaseline(renderer, orbit, options));
      baseline_done = true;
      if (!options.common.quiet) std::fprintf(stderr, "lfmview: baseline %.3f ms median\n", report->baseline_ms);
    }
    LFM_RETURN_IF_ERROR(measureFormat(renderer, orbit, options, references, layers, format, &progress, report));
  }
  return Status::ok();
}

std::vector<cli::NamedPath> outputsOf(const BenchmarkOptions& options) {
  std::vector<cli::NamedPath> outputs;
  if (!options.json_path.empty()) outputs.push_back({"--json", options.json_path});
  if (!options.csv_path.empty()) outputs.push_back({"--csv", options.csv_path});
  if (!options.plot_path.empty()) outputs.push_back({"--plot", options.plot_path});
  return outputs;
}

// The input files named on the command line (the reference images come later, from --reference).
std::vector<cli::NamedPath> commandLineInputsOf(const BenchmarkOptions& options) {
  std::vector<cli::NamedPath> inputs{{"the scene", options.scene}};
  for (const cli::NamedPath& file : captureCameraFiles("--reference", options.reference)) inputs.push_back(file);
  return inputs;
}

std::vector<uint8_t> bytesOf(const std::string& text) { return {text.begin(), text.end()}; }

// The outputs commit together: a failure on any of them leaves every existing one as it was.
Status writeOutputs(const BenchmarkOptions& options, const BenchmarkReport& report) {
  OutputBatch batch(cli::writeFaultFromEnvironment());
  if (!options.json_path.empty()) LFM_RETURN_IF_ERROR(batch.add(options.json_path, bytesOf(formatJson(report))));
  if (!options.csv_path.empty()) LFM_RETURN_IF_ERROR(batch.add(options.csv_path, bytesOf(formatCsv(report))));
  if (!options.plot_path.empty()) {
    Result<std::vector<uint8_t>> plot = encodePng(drawBenchmarkPlot(report));
    if (!plot.isOk()) return Status(plot.status().code(), options.plot_path + ": " + plot.status().message());
    LFM_RETURN_IF_ERROR(batch.add(options.plot_path, plot.value()));
  }
  return batch.commit();
}

// An option taking on, off, on,off or off,on: a benchmark row series for each value, in the order
// given. One rule and one error message ("'x' is not one of on, off") for every such option.
void addOnOffList(CLI::App& app, const std::string& name, const std::string& help, std::vector<std::string>* values) {
  const std::vector<std::string> allowed = {"on", "off"};
  // The check runs before the callback, so the parse cannot fail there.
  app.add_option_function<std::string>(
         name, [values, allowed](const std::string& v) { *values = cli::parseNameList("", v, allowed).value(); }, help)
      ->option_text("LIST")
      ->check(cli::nameList(allowed));
}

void addBenchmarkOptions(CLI::App& app, BenchmarkOptions* o) {
  app.add_option("--reference", o->reference,
                 "also render every view of this transforms.json (or COLMAP model\n"
                 "folder, text or binary) at its own size and report PSNR/APE over the\n"
                 "foreground (alpha, the frame's mask_path or --masks > 0.5), pooled over\n"
                 "views; references without either count every pixel (said so)")
      ->option_text("PATH");
  app.add_option("--images", o->images,
                 "a COLMAP --reference's image folder [<model>/../images, else\n<model>/../../images]")
      ->option_text("DIR");
  app.add_option("--masks", o->masks,
                 "a COLMAP --reference's masks: NAME.png or STEM.png per image NAME,\nwhite = object (lfmconvert --masks' rules)")
      ->option_text("DIR");
  app.add_flag("--accept-distortion", o->accept_distortion,
               "measure references with lens distortion, drawn as pinhole cameras\n"
               "(their error then includes the lens; said in the notes) [refused]");
  app.add_option("--width", o->width, "timed frame width, 1-16384 [1024]")
      ->option_text("W")
      ->check(cli::wholeNumber(1, kMaxSide));
  app.add_option("--height", o->height, "timed frame height, 1-16384 [768]")
      ->option_text("H")
      ->check(cli::wholeNumber(1, kMaxSide));
  app.add_option("--frames", o->frames, "timed frames per row, 1-10000 [24]")
      ->option_text("N")
      ->check(cli::wholeNumber(1, 10000));
  app.add_option("--warmup", o->warmup, "frames discarded before them (shader compilation), 0-1000 [3]")
      ->option_text("W")
      ->check(cli::wholeNumber(0, 1000));
  app.add_option_function<std::string>(
         "--modes",
         [o](const std::string& v) {
           o->modes = cli::parseNameList("", v, {"multipass", "fused"}).value();
         },
         "multipass, fused (direct bindings on a file with one atlas per term and kind, said in the notes); "
         "one the device or file cannot do is skipped [both]")
      ->option_text("LIST")
      ->check(cli::nameList({"multipass", "fused"}));
  app.add_option_function<std::string>(
         "--formats",
         [o](const std::string& v) {
           o->formats = cli::parseNameList("", v, {"bc1", "rgba8"}).value();
           o->formats_given = true;
         },
         "BC1 files: bc1 (sampled natively), rgba8 (decoded at upload) [both]\n"
         "other files are measured in their atlas format (e.g. rgba16f)")
      ->option_text("LIST")
      ->check(cli::nameList({"bc1", "rgba8"}));
  addOnOffList(app, "--culling",
               "frustum culling of segments: on, off, or on,off for a row of each\n(the images are identical) [on]",
               &o->culling);
  addOnOffList(app, "--backface",
               "back-face culling where the file marks its mesh closed and outward-oriented\n"
               "(and the eye is outside its box): on, off, or on,off for a row of each\n(the images are identical "
               "but for rare silhouette pixels) [on]",
               &o->backface);
  app.add_option("--orbit", o->orbit,
                 "framed: the object in the middle of the frame; half-out: its centre\n"
                 "on the frame's left edge, about half of it outside (to measure culling);\n"
                 "far: the framed orbit at " +
                     std::to_string(int(kFarOrbitDistanceScale)) + "x the distance (a small, distant object) [framed]")
      ->option_text("NAME")
      ->check(cli::oneOf({"framed", "half-out", "far"}));
  addOnOffList(app, "--term-lod",
               "terms by need: each segment drops the trailing terms its projected size\n"
               "makes invisible; off, on, or off,on for a row of each; LOD rows also\n"
               "give psnr_vs_full_db against the same frames without LOD [off]",
               &o->term_lod);
  app.add_option("--term-lod-pixel-steps", o->term_lod_limits.pixel_steps,
                 "term LOD: 8-bit sRGB levels a segment's dropped terms may add up to\n"
                 "over its projected box [" + std::to_string(int(o->term_lod_limits.pixel_steps)) + "]")
      ->option_text("X")
      ->check(CLI::Range(0.0, 1e12));
  app.add_option("--term-lod-max-steps", o->term_lod_limits.max_steps,
                 "term LOD: levels they may add per pixel [1]")
      ->option_text("X")
      ->check(CLI::Range(0.0, 255.0));
  addPoseKeysOption(app, &o->pose_keys);
  app.add_option("--up", o->up, kUpOptionHelp)->option_text("AXIS")->check(cli::oneOf(upOptionNames()));
  app.add_option("--gpu-timeout-ms", o->gpu_timeout_ms,
                 "longest wait for one GPU submission, 1-86400000 ms [auto: 20000 x the\n"
                 "largest frame's pixels / (1024 x 768) x (K + 1) / 4, each factor at least 1]")
      ->option_text("MS")
      ->check(cli::wholeNumber(1, 86'400'000));
  app.add_option("--json", o->json_path, "machine-readable rows (JSON: null where a value does not exist)")
      ->option_text("PATH");
  app.add_option("--csv", o->csv_path, "the same rows as CSV")->option_text("PATH");
  app.add_option("--plot", o->plot_path, "PNG of frame time against PSNR (or against terms without reference)")
      ->option_text("PATH");
}

}  // namespace

std::string benchmarkUsage() {
  BenchmarkOptions unused;
  return "lfmview --benchmark scene.lfm [--reference transforms_test.json|COLMAP_DIR [--images DIR] [--masks DIR]]\n"
         "        [--accept-distortion] [--width 1024 --height 768]\n"
         "        [--frames N] [--warmup W] [--modes multipass,fused] [--formats bc1,rgba8] [--up AXIS]\n"
         "        [--culling on|off|on,off] [--orbit framed|half-out|far] [--term-lod off|on|off,on]\n"
         "        [--backface on|off|on,off]\n"
         "        [--json bench.json] [--csv bench.csv] [--plot bench.png] [common options]\n"
         "  Times offscreen frames for every term count 0...K, render mode and texture format on an\n"
         "  orbit of 24 cameras around the up axis (--up; world +Z unless the file records another; 30 deg\n"
         "  elevation, 40 deg vertical field of\n"
         "  view, at the distance where the object covers about a third of the frame, but never so close\n"
         "  that it is cut off at any stop). Frame times are\n"
         "  the wall clock around a fenced submit (and GPU timestamps where the device has them),\n"
         "  median/p10/p90 over the timed frames; a clear + resolve baseline gives each layer's cost.\n"
         "  GPU time per pass (diffuse, each term, resolve) comes from up to 8 more frames per row with\n"
         "  a timestamp after every pass.\n" +
         commandOptionsHelp("Benchmark options", [&](CLI::App& app) { addBenchmarkOptions(app, &unused); });
}

Result<BenchmarkOptions> parseBenchmarkArguments(const std::vector<std::string>& args) {
  BenchmarkOptions o;
  std::vector<std::string> scenes;
  CLI::App app("", "lfmview");
  configureCommand(&app);
  app.add_flag_callback(
      "--benchmark", [] {}, "this command");
  addBenchmarkOptions(app, &o);
  addCommonOptions(app, &o.common);
  app.add_option("scene", scenes, "the .lfm");
  LFM_RETURN_IF_ERROR(parseCommand(app, args, &o.common));
  if (o.common.request != cli::Request::Run) return o;
  LFM_RETURN_IF_ERROR(takeScene(scenes, "--benchmark needs a scene file (lfmview --benchmark scene.lfm)", &o.scene));
  if (o.reference.empty() && (!o.images.empty() || o.accept_distortion))
    return invalidArgument(std::string(o.images.empty() ? "--accept-distortion" : "--images") +
                           " goes with --reference");
  return o;
}

uint64_t gpuTimeoutMs(uint32_t given, uint64_t largest_frame_pixels, uint32_t term_count) {
  if (given) return given;
  constexpr double kBaseMs = 20000, kBasePixels = 1024.0 * 768, kBaseLayers = 4, kMostMs = 3600e3;
  const double scale =
      std::max(1.0, double(largest_frame_pixels) / kBasePixels) * std::max(1.0, (double(term_count) + 1) / kBaseLayers);
  return uint64_t(std::min(kMostMs, kBaseMs * scale));
}

namespace {

// The largest frame the run renders: the timed ones or a reference view.
uint64_t largestFramePixels(const BenchmarkOptions& options, const References* references) {
  uint64_t largest = uint64_t(options.width) * options.height;
  for (size_t i = 0; references && i < references->views.size(); ++i)
    largest = std::max(largest, uint64_t(references->views[i].camera.width) * references->views[i].camera.height);
  return largest;
}

// What the run ends with once measuring stopped: the table and outputs of the rows there are
// (marked incomplete when `measured` failed), and the exit code of the first failure.
int finishReport(const BenchmarkOptions& options, const Status& measured, BenchmarkReport* report) {
  if (!measured.isOk()) {
    report->complete = false;
    report->error = measured.toString();
  }
  computeLayerCosts(report);
  std::fputs(formatTable(*report).c_str(), stdout);
  std::fflush(stdout);
  const Status written = writeOutputs(options, *report);
  if (measured.isOk()) return written.isOk() ? kExitOk : reportFailure(written);
  const int code = reportFailure(measured);
  if (written.isOk() && !outputsOf(options).empty()) {
    std::fprintf(stderr, "lfmview: wrote the %zu rows measured before the failure, marked incomplete\n",
                 report->rows.size());
  } else if (!written.isOk()) {
    reportFailure(written);
  }
  return code;
}

}  // namespace

int runBenchmark(const BenchmarkOptions& options) {
  const std::vector<cli::NamedPath> outputs = outputsOf(options);
  const Status outputs_checked = prepareOutputs(outputs, commandLineInputsOf(options));
  if (!outputs_checked.isOk()) return reportFailure(outputs_checked);
  Result<LfmFile> file = readLfmFile(options.scene);
  if (!file.isOk()) return reportFailure(file.status());
  std::error_code error;
  BenchmarkReport report;
  report.file = options.scene;
  report.file_bytes = std::filesystem::file_size(options.scene, error);
  if (error) report.file_bytes = 0;
  report.term_count = uint32_t(file.value().terms.size());
  report.width = options.width;
  report.height = options.height;
  report.frames = options.frames;
  report.warmup = options.warmup;
  report.fov_y_degrees = kOrbitFovYDegrees;
  report.elevation_degrees = kOrbitElevationDegrees;
  report.path_stops = kOrbitStops;
  report.orbit = options.orbit;
  report.pass_frames = std::min(options.frames, kMaxPassTimingFrames);
  std::optional<References> references;
  if (!options.reference.empty()) {
    Result<References> loaded = loadReferences(options, outputs, &report.notes);
    if (!loaded.isOk()) return reportFailure(loaded.status());
    references = std::move(loaded).value();
    report.reference = options.reference;
    describeReferences(*references, &report);
  }
  Result<RenderSession> session = createRenderSession(options.common);
  if (!session.isOk()) return reportFailure(session.status());
  renderer::Renderer& renderer = *session.value().renderer;
  describeDevice(renderer.device(), &report);
  const Status fits = checkFrameSizes(renderer.device(), options, references ? &*references : nullptr);
  if (!fits.isOk()) return finishRenderSession(&session.value(), reportFailure(fits));
  report.gpu_timeout_ms = double(gpuTimeoutMs(
      options.gpu_timeout_ms, largestFramePixels(options, references ? &*references : nullptr), report.term_count));
  renderer.setFenceTimeout(uint64_t(report.gpu_timeout_ms) * 1'000'000ull);
  const Status measured = measureAll(renderer, file.value(), options, references ? &*references : nullptr, &report);
  // Nothing measured: no outputs to write, whatever stopped the run.
  if (!measured.isOk() && report.rows.empty()) return finishRenderSession(&session.value(), reportFailure(measured));
  if (report.rows.empty()) {
    for (const std::string& note : report.notes) std::fprintf(stderr, "lfmview: %s\n", note.c_str());
    const Status nothing(StatusCode::MissingFeature, "no requested mode/format can be rendered");
    return finishRenderSession(&session.value(), reportFailure(nothing));
  }
  return finishRenderSession(&session.value(), finishReport(options, measured, &report));
}

}  // namespace lfm::app

// Hand-run timing of frustum culling (not a test), in pairs: on the benchmark's orbit (lfmview
// --benchmark's 24 stops, 1024 × 768, multi-pass, BC1 decoded to RGBA8), each stop is rendered
// twice back to back, in alternating order, by the two sides being compared:
//   --compare culling  culling on against off (one renderer);
//   --compare order    the clustered triangle order against the converter's, culling on (two
//                      renderers, renderer/scene_tables.h's TriangleOrder);
//   --compare backface back faces culled where the file allows it against never culled
//                      (FrameSettings::back_face_culling WhereSafe against Off), frustum culling on.
// Per term count it prints the median over the pairs of the ratio of the second side's wall time
// to the first's (off / on, converter / clustered, not culled / culled), and each side's median. A shared machine's
// load drifts over seconds, which moves the benchmark's culled and unculled row series (timed one
// after the other) by ±40 % against each other; within a pair the drift cancels.
//
// Usage: culling_bench FILE.lfm [--orbit half-out|framed] [--rounds N] [--compare culling|order|backface]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "app/bench_orbit.h"
#include "lfmformat/reader.h"
#include "renderer/renderer.h"

using namespace lfm;

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? NAN : values[values.size() / 2];
}

std::unique_ptr<renderer::Renderer> loadedRenderer(const LfmFile& file, renderer::TriangleOrder order) {
  auto created = renderer::Renderer::create({});
  if (!created.isOk()) {
    std::fprintf(stderr, "culling_bench: %s\n", created.status().toString().c_str());
    return nullptr;
  }
  std::unique_ptr<renderer::Renderer> r = std::move(created).value();
  r->setBc1Upload(renderer::Bc1Upload::DecodeToRgba8);  // the benchmark's --formats rgba8
  r->setTriangleOrder(order);
  const Status loaded = r->loadScene(file);
  if (!loaded.isOk()) {
    std::fprintf(stderr, "culling_bench: %s\n", loaded.toString().c_str());
    return nullptr;
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: culling_bench FILE.lfm [--orbit half-out|framed] [--rounds N] [--compare culling|order|backface]\n");
    return 2;
  }
  std::string orbit_name = "half-out", compare = "culling";
  int rounds = 2;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string option = argv[i], value = argv[i + 1];
    if (option == "--orbit" && (value == "half-out" || value == "framed")) {
      orbit_name = value;
    } else if (option == "--rounds" && std::atoi(value.c_str()) > 0) {
      rounds = std::atoi(value.c_str());
    } else if (option == "--compare" && (value == "culling" || value == "order" || value == "backface")) {
      compare = value;
    } else {
      std::fprintf(stderr, "culling_bench: bad option %s %s\n", option.c_str(), value.c_str());
      return 2;
    }
  }
  auto file = readLfmFile(argv[1]);
  if (!file.isOk()) {
    std::fprintf(stderr, "culling_bench: %s\n", file.status().toString().c_str());
    return 1;
  }
  // Side 0 is the reference (culling on, clustered order); side 1 what it is compared with.
  const bool by_order = compare == "order", by_backface = compare == "backface";
  std::unique_ptr<renderer::Renderer> sides[2];
  sides[0] = loadedRenderer(file.value(), renderer::TriangleOrder::Clustered);
  if (!sides[0]) return 1;
  if (by_order) {
    sides[1] = loadedRenderer(file.value(), renderer::TriangleOrder::Converter);
    if (!sides[1]) return 1;
  }
  app::BenchOrbit orbit = app::frameOrbit(file.value(), 1024, 768);
  orbit.half_outside = orbit_name == "half-out";
  std::printf("%s, %s orbit, %s: per term count, median of %d pairs\n", argv[1], orbit_name.c_str(),
              by_order ? "converter / clustered order" : by_backface ? "back faces drawn / culled" : "culling off / on", rounds * int(app::kOrbitStops));
  for (uint32_t terms = 0; terms <= sides[0]->sceneTermCount(); ++terms) {
    std::vector<double> ratios, ms[2], draws[2];
    for (int round = 0; round < rounds; ++round)
      for (uint32_t stop = 0; stop < app::kOrbitStops; ++stop) {
        const renderer::ViewCamera camera = app::orbitCamera(orbit, 1024, 768, stop);
        double seconds[2] = {0, 0};
        for (uint32_t k = 0; k < 2; ++k) {
          const uint32_t side = (k + stop + uint32_t(round)) % 2;  // alternate which goes first
          renderer::FrameSettings settings;
          settings.term_count = terms;
          settings.readback = false;
          settings.cull_segments = by_order || by_backface || side == 0;
          if (by_backface && side == 1) settings.back_face_culling = renderer::BackFaceCulling::Off;
          auto frame = (by_order ? sides[side] : sides[0])->render(camera, settings);
          if (!frame.isOk()) {
            std::fprintf(stderr, "culling_bench: %s\n", frame.status().toString().c_str());
            return 1;
          }
          seconds[side] = frame.value().seconds;
          draws[side].push_back(frame.value().draws);
        }
        ratios.push_back(seconds[1] / seconds[0]);
        for (int side = 0; side < 2; ++side) ms[side].push_back(1000 * seconds[side]);
      }
    std::printf("  %u terms: ratio %.3f; %.1f ms / %.1f ms; draws %.0f / %.0f\n", terms, median(ratios),
                median(ms[1]), median(ms[0]), median(draws[1]), median(draws[0]));
  }
  return 0;
}

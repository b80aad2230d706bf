#include "offline/convert/convert.h"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>

#include "offline/fit/factor_nmf.h"
#include "offline/fit/factor_pca.h"
#include "offline/compress/map_atlas.h"
#include "offline/fit/map_precision.h"
#include "offline/capture/parallel_for.h"
#include "offline/fit/randomized_svd.h"
#include "offline/fit/resample.h"
#include "offline/fit/visibility.h"

namespace lfm {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Everything the map assembly needs from one vertex, colour channels interleaved (RGB).
struct VertexResult {
  int rows = 0;
  int terms = 0;
  std::vector<float> base;           // rows × 3
  std::vector<float> u;              // terms × rows × 3
  std::vector<float> v;              // terms × N² × 3
  std::vector<double> energy;        // error energy with 0 … K terms, all channels
  std::vector<double> other_energy;  // the same for the other method (compare_methods)
  double entries = 0;                // 3 × rows × N²
  bool seen = false;
};

uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Fewest terms meeting the error target, adding a term only while it pays (ConvertOptions).
int chooseTermCount(const std::vector<double>& energy, double entries, const ConvertOptions& options) {
  const double target_energy = options.max_error * options.max_error * entries;
  int k = 0;
  while (k + 1 < int(energy.size())) {
    if (energy[k] <= target_energy) break;
    const double gain = energy[k] - energy[k + 1];
    if (!(gain > options.min_term_gain * energy[k])) break;
    ++k;
  }
  return k;
}

struct ChannelSet {
  std::array<ChannelFactors, 3> channel;
};

ChannelSet factorVertex(const VertexLightField& field, int terms, uint32_t vertex, const ConvertOptions& options) {
  ChannelSet out;
  for (int c = 0; c < 3; ++c) {
    const uint64_t seed = splitmix64(options.seed ^ splitmix64(uint64_t(vertex) * 3 + c));
    if (options.method == TermMethod::Pca) {
      PcaOptions pca;
      pca.max_terms = terms;
      pca.precision = options.precision;
      pca.seed = seed;
      out.channel[c] = factorPca(field.samples[c], field.interpolation, pca);
    } else {
      NmfOptions nmf;
      nmf.terms = terms;
      nmf.precision = options.precision;
      nmf.seed = seed;
      out.channel[c] = factorNmf(field.samples[c], field.interpolation, nmf);
    }
  }
  return out;
}

// Total error energy of the three channels with k terms.
double channelEnergy(const ChannelSet& set, int k) {
  double total = 0;
  for (const ChannelFactors& f : set.channel) {
    if (f.error_energy.empty()) continue;
    total += f.error_energy[std::min<size_t>(k, f.error_energy.size() - 1)];
  }
  return total;
}

void storeFactors(const ChannelSet& set, int terms, int grid, VertexResult* out) {
  const int rows = out->rows;
  out->terms = terms;
  out->base.assign(size_t(rows) * 3, 0.0f);
  out->u.assign(size_t(terms) * rows * 3, 0.0f);
  out->v.assign(size_t(terms) * grid * 3, 0.0f);
  for (int c = 0; c < 3; ++c) {
    const ChannelFactors& f = set.channel[c];
    for (int r = 0; r < rows && r < f.base.size(); ++r) out->base[size_t(r) * 3 + c] = f.base[r];
    for (int k = 0; k < terms && k < int(f.u.size()); ++k) {
      for (int r = 0; r < rows; ++r) out->u[(size_t(k) * rows + r) * 3 + c] = f.u[k][r];
      for (int n = 0; n < grid; ++n) out->v[(size_t(k) * grid + n) * 3 + c] = f.v[k][n];
    }
  }
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct CpuAccumulator {
  std::atomic<int64_t> nanoseconds{0};
  void add(double seconds) { nanoseconds += int64_t(seconds * 1e9); }
  double seconds() const { return 1e-9 * double(nanoseconds.load()); }
};

// Error energies with 0 … K terms; for NMF each k is its own factorisation.
std::vector<double> energyCurve(const VertexLightField& field, uint32_t vertex, ConvertOptions options,
                                TermMethod method, std::vector<ChannelSet>* sets) {
  options.method = method;
  std::vector<double> energy;
  if (method == TermMethod::Pca) {
    sets->push_back(factorVertex(field, options.max_terms, vertex, options));
    for (int k = 0; k <= options.max_terms; ++k) energy.push_back(channelEnergy(sets->back(), k));
  } else {
    // The base layer (row minimum) is the same for every K.
    for (int k = 1; k <= std::max(1, options.max_terms); ++k) sets->push_back(factorVertex(field, k, vertex, options));
    energy.push_back(channelEnergy((*sets)[0], 0));
    for (int k = 1; k <= options.max_terms; ++k) energy.push_back(channelEnergy((*sets)[k - 1], k));
  }
  return energy;
}

// Resamples and factorises one vertex.
VertexResult processVertex(const ConversionMesh& mesh, const std::vector<CaptureView>& views,
                           const TriangleVisibility& visibility, uint32_t vertex, const ConvertOptions& options,
                           int surface_resolution, ViewSetKind* kind, size_t* view_count, CpuAccumulator* resample_cpu,
                           CpuAccumulator* factor_cpu, CpuAccumulator* svd_cpu) {
  const int grid = options.view_resolution * options.view_resolution;
  VertexResult result;
  result.rows = int(mesh.ring_offsets[vertex + 1] - mesh.ring_offsets[vertex]) * surfaceNodeCount(surface_resolution);
  std::vector<uint32_t> usable = usableViews(mesh, visibility, vertex);
  *view_count = usable.size();
  *kind = ViewSetKind::Empty;
  if (usable.empty()) {
    result.base.assign(size_t(result.rows) * 3, 0.0f);
    return result;
  }
  double start = threadCpuSeconds();
  ResampleOptions resample;
  resample.surface_resolution = surface_resolution;
  resample.view_resolution = options.view_resolution;
  ResampledVertex resampled = resampleVertex(mesh, vertex, views, std::move(usable), resample);
  *kind = resampled.kind;
  double now = threadCpuSeconds();
  resample_cpu->add(now - start);
  start = now;

  result.seen = true;
  result.entries = 3.0 * result.rows * grid;
  const int max_terms = options.max_terms;
  std::vector<ChannelSet> sets;
  result.energy = energyCurve(resampled.field, vertex, options, options.method, &sets);
  const int chosen = chooseTermCount(result.energy, result.entries, options);
  // PCA is progressive: its one K-term set serves every k. NMF has one set per k ≥ 1.
  const ChannelSet& kept = options.method == TermMethod::Pca ? sets[0] : sets[std::max(0, chosen - 1)];
  storeFactors(kept, chosen, grid, &result);
  now = threadCpuSeconds();
  factor_cpu->add(now - start);
  if (options.compare_methods) {
    std::vector<ChannelSet> other_sets;
    const TermMethod other = options.method == TermMethod::Pca ? TermMethod::Nmf : TermMethod::Pca;
    result.other_energy = energyCurve(resampled.field, vertex, options, other, &other_sets);
  }

  if (options.baseline_svd) {
    start = threadCpuSeconds();
    for (int c = 0; c < 3; ++c) {
      Eigen::MatrixXf dense = denseMatrix(resampled.field.samples[c], resampled.field.interpolation);
      dense.colwise() -= dense.rowwise().mean();
      TruncatedSvd svd = randomizedSvd(dense, std::max(1, max_terms), 5, 2, options.seed + vertex);
      (void)svd;
    }
    svd_cpu->add(threadCpuSeconds() - start);
  }
  return result;
}

// Where each (triangle, corner) sits in its vertex's rows: ring position × node count.
std::vector<uint32_t> ringPositionOfCorner(const ConversionMesh& mesh) {
  std::vector<uint32_t> position(size_t(mesh.triangleCount()) * 3);
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    for (uint32_t r = mesh.ring_offsets[v]; r < mesh.ring_offsets[v + 1]; ++r) {
      position[size_t(mesh.ring[r].triangle) * 3 + mesh.ring[r].corner] = r - mesh.ring_offsets[v];
    }
  }
  return position;
}

LightFieldMaps assembleMaps(const ConversionMesh& mesh, const std::vector<VertexResult>& results,
                            const ConvertOptions& options, int surface_resolution) {
  const int nodes = surfaceNodeCount(surface_resolution);
  const int grid = options.view_resolution * options.view_resolution;
  const uint32_t triangles = mesh.triangleCount(), vertices = mesh.vertexCount();
  LightFieldMaps maps;
  maps.method = options.method;
  maps.surface_resolution = surface_resolution;
  maps.view_resolution = options.view_resolution;
  maps.precision = options.precision;
  for (const VertexResult& r : results) maps.term_count = std::max(maps.term_count, r.terms);
  const int terms = maps.term_count;

  const std::vector<uint32_t> ring_position = ringPositionOfCorner(mesh);
  maps.diffuse.assign(size_t(triangles) * nodes * 3, 0.0f);
  maps.surface_map.assign(size_t(terms) * triangles * 3, -1);
  maps.view_map.assign(size_t(terms) * vertices, -1);
  for (uint32_t t = 0; t < triangles; ++t) {
    for (uint32_t c = 0; c < 3; ++c) {
      const VertexResult& r = results[mesh.geometry.indices[size_t(t) * 3 + c]];
      const size_t row0 = size_t(ring_position[size_t(t) * 3 + c]) * nodes;
      for (size_t i = 0; i < size_t(nodes) * 3; ++i) maps.diffuse[size_t(t) * nodes * 3 + i] += r.base[row0 * 3 + i];
    }
  }
  // Sums of rounded corner bases are rounded again: the diffuse atlas stores them at map precision.
  for (float& value : maps.diffuse) value = roundToPrecision(value, options.precision);
  for (int k = 0; k < terms; ++k) {
    for (uint32_t t = 0; t < triangles; ++t) {
      for (uint32_t c = 0; c < 3; ++c) {
        const VertexResult& r = results[mesh.geometry.indices[size_t(t) * 3 + c]];
        if (k >= r.terms) continue;
        const size_t row0 = size_t(ring_position[size_t(t) * 3 + c]) * nodes;
        maps.surface_map[(size_t(k) * triangles + t) * 3 + c] =
            int32_t(maps.surface_texels.size() / (size_t(nodes) * 3));
        const float* src = &r.u[(size_t(k) * r.rows + row0) * 3];
        maps.surface_texels.insert(maps.surface_texels.end(), src, src + size_t(nodes) * 3);
      }
    }
    for (uint32_t v = 0; v < vertices; ++v) {
      const VertexResult& r = results[v];
      if (k >= r.terms) continue;
      maps.view_map[size_t(k) * vertices + v] = int32_t(maps.view_texels.size() / (size_t(grid) * 3));
      const float* src = &r.v[size_t(k) * grid * 3];
      maps.view_texels.insert(maps.view_texels.end(), src, src + size_t(grid) * 3);
    }
  }
  return maps;
}

// Radiance at a seen vertex: its base layer at a corner node of its ring, where its hat is 1.
std::array<float, 3> radianceAtVertex(const ConversionMesh& mesh, const VertexResult& r, uint32_t v, int s) {
  const RingCorner& corner = mesh.ring[mesh.ring_offsets[v]];
  const int node = surfaceNodeIndex(corner.corner == 1 ? s - 1 : 0, corner.corner == 2 ? s - 1 : 0, s);
  return {r.base[size_t(node) * 3], r.base[size_t(node) * 3 + 1], r.base[size_t(node) * 3 + 2]};
}

// Vertices no view saw get a diffuse layer of the mean radiance of their already-known
// neighbours, spreading outwards breadth first from the seen ones, so an unseen patch (the
// underside of an object standing on a table) shows its surroundings' colour instead of black
// holes whose darkening would also bleed into the seen triangles around them. Returns how many
// vertices were filled; unseen components with no seen vertex stay black.
uint32_t fillUnseenVertices(const ConversionMesh& mesh, int s, std::vector<VertexResult>* results) {
  const uint32_t vertex_count = mesh.vertexCount();
  std::vector<std::array<float, 3>> colour(vertex_count);
  std::vector<char> known(vertex_count, 0);
  std::vector<uint32_t> frontier;
  for (uint32_t v = 0; v < vertex_count; ++v) {
    if (!(*results)[v].seen) continue;
    colour[v] = radianceAtVertex(mesh, (*results)[v], v, s);
    known[v] = 1;
    frontier.push_back(v);
  }
  auto forEachNeighbour = [&](uint32_t v, auto&& fn) {
    for (uint32_t r = mesh.ring_offsets[v]; r < mesh.ring_offsets[v + 1]; ++r) {
      const uint32_t* tri = &mesh.geometry.indices[size_t(mesh.ring[r].triangle) * 3];
      for (int k = 0; k < 3; ++k) {
        if (tri[k] != v) fn(tri[k]);
      }
    }
  };
  uint32_t filled = 0;
  const int nodes = surfaceNodeCount(s);
  while (!frontier.empty()) {
    // The next layer: unknown vertices next to known ones, in vertex order (deterministic).
    std::vector<uint32_t> layer;
    for (uint32_t v : frontier)
      forEachNeighbour(v, [&](uint32_t u) {
        if (!known[u]) layer.push_back(u);
      });
    std::sort(layer.begin(), layer.end());
    layer.erase(std::unique(layer.begin(), layer.end()), layer.end());
    for (uint32_t v : layer) {
      std::array<double, 3> sum{0, 0, 0};
      int count = 0;
      forEachNeighbour(v, [&](uint32_t u) {
        if (known[u] != 1) return;
        for (int c = 0; c < 3; ++c) sum[c] += colour[u][c];
        ++count;
      });
      for (int c = 0; c < 3; ++c) colour[v][c] = float(sum[c] / count);
    }
    for (uint32_t v : layer) {
      known[v] = 1;
      VertexResult& r = (*results)[v];
      for (uint32_t ring = mesh.ring_offsets[v]; ring < mesh.ring_offsets[v + 1]; ++ring) {
        const uint32_t corner = mesh.ring[ring].corner;
        const size_t row0 = size_t(ring - mesh.ring_offsets[v]) * nodes;
        for (int j = 0; j < s; ++j) {
          for (int i = 0; i + j < s; ++i) {
            const double bary[3] = {1.0 - double(i + j) / (s - 1), double(i) / (s - 1), double(j) / (s - 1)};
            const size_t row = row0 + surfaceNodeIndex(i, j, s);
            for (int c = 0; c < 3; ++c) r.base[row * 3 + c] = float(bary[corner] * colour[v][c]);
          }
        }
      }
      ++filled;
    }
    frontier = std::move(layer);
  }
  return filled;
}

ErrorPoint errorPoint(int terms, double energy, double entries) {
  ErrorPoint point;
  point.terms = terms;
  point.rms = entries > 0 ? std::sqrt(std::max(0.0, energy) / entries) : 0.0;
  point.psnr_db = point.rms > 0 ? 20.0 * std::log10(1.0 / point.rms) : INFINITY;
  return point;
}

}  // namespace

uint64_t peakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return uint64_t(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

int autoSurfaceResolution(const ConversionMesh& mesh, const std::vector<CaptureView>& views, unsigned threads,
                          double* median_edge_px) {
  const uint32_t triangles = mesh.triangleCount();
  std::vector<float> longest(triangles, 0.0f);
  const float* p = mesh.geometry.positions.data();
  parallelFor(triangles, threads, [&](size_t t) {
    const uint32_t* tri = &mesh.geometry.indices[t * 3];
    const float* n = &mesh.face_normals[t * 3];
    for (const CaptureView& view : views) {
      double uv[3][2];
      bool inside = true;
      double facing = 0;
      for (int c = 0; c < 3 && inside; ++c) {
        const float* q = p + size_t(tri[c]) * 3;
        const std::array<double, 3> world{q[0], q[1], q[2]};
        inside = projectToPixel(view.camera, world, &uv[c][0], &uv[c][1]) && uv[c][0] >= 0 && uv[c][1] >= 0 &&
                 uv[c][0] <= view.camera.intrinsics.width && uv[c][1] <= view.camera.intrinsics.height;
        for (int k = 0; k < 3; ++k) facing += n[k] * (view.camera.position[k] - q[k]);
      }
      if (!inside || !(facing > 0)) continue;
      for (int c = 0; c < 3; ++c) {
        const double du = uv[c][0] - uv[(c + 1) % 3][0], dv = uv[c][1] - uv[(c + 1) % 3][1];
        longest[t] = std::max(longest[t], float(std::sqrt(du * du + dv * dv)));
      }
    }
  });
  std::vector<float> seen;
  for (float edge : longest) {
    if (edge > 0) seen.push_back(edge);
  }
  double median = 0;
  if (!seen.empty()) {
    std::nth_element(seen.begin(), seen.begin() + seen.size() / 2, seen.end());
    median = seen[seen.size() / 2];
  }
  if (median_edge_px) *median_edge_px = median;
  return std::clamp(int(std::ceil(median)) + 1, 2, 16);
}

Result<LfmFile> convertCapture(const TriangleMesh& input_mesh, const std::vector<CaptureView>& views,
                               const ConvertOptions& options, ConvertReport* report) {
  if (options.max_terms < 0 || options.max_terms > 64) {
    return invalidArgument("terms must be 0 … 64, got " + std::to_string(options.max_terms));
  }
  if (options.view_resolution < 2 || options.view_resolution > 4096) {
    return invalidArgument("view resolution must be 2 … 4096, got " + std::to_string(options.view_resolution));
  }
  if (options.surface_resolution != 0 && (options.surface_resolution < 2 || options.surface_resolution > 4094)) {
    return invalidArgument("surface resolution must be 2 … 4094 (or 0 for automatic), got " +
                           std::to_string(options.surface_resolution));
  }
  if (!(options.max_error >= 0) || !(options.min_term_gain >= 0) || !(options.min_term_gain < 1)) {
    return invalidArgument("max error must be ≥ 0 and min term gain in [0, 1)");
  }
  if (views.empty()) return invalidArgument("the capture has no views");
  ConvertReport local_report;
  ConvertReport& rep = report ? *report : local_report;
  auto progress = [&](const std::string& stage, size_t done, size_t total) {
    if (options.progress) options.progress(stage, done, total);
  };

  // 1. Mesh preparation.
  Clock::time_point stage_start = Clock::now();
  const ConversionMesh mesh = prepareConversionMesh(input_mesh);
  if (mesh.triangleCount() == 0) return invalidData("the mesh has no triangle left after welding");
  rep.vertices = mesh.vertexCount();
  rep.triangles = mesh.triangleCount();
  rep.vertices_welded = mesh.vertices_welded;
  rep.triangles_dropped = mesh.triangles_dropped;
  rep.views = uint32_t(views.size());
  for (const CaptureView& view : views) {
    const uint64_t pixels = uint64_t(view.image.width) * view.image.height;
    rep.input_image_bytes += 3 * pixels;
    for (size_t p = 3; p < view.image.rgba.size(); p += 4)
      rep.input_foreground_bytes += 3 * (view.image.rgba[p] > 0.5f);
  }
  rep.view_resolution = options.view_resolution;
  int s = options.surface_resolution;
  rep.surface_resolution_auto = s == 0;
  {
    double median = 0;
    const int automatic = autoSurfaceResolution(mesh, views, options.threads, &median);
    rep.median_projected_edge_px = median;
    if (s == 0) s = automatic;
  }
  const bool uses_bc1 = options.compression.bc1 || options.compression.compare;
  if (uses_bc1 && s % 2) {
    if (options.surface_resolution != 0)
      return invalidArgument("BC1 needs an even surface resolution (tiles of whole 4×4 blocks), got " +
                             std::to_string(s));
    ++s;
  }
  if (uses_bc1 && options.view_resolution % 2)
    return invalidArgument("BC1 needs an even view resolution (tiles of whole 4×4 blocks), got " +
                           std::to_string(options.view_resolution));
  rep.surface_resolution = s;
  rep.stages.push_back({"mesh preparation", secondsSince(stage_start), peakRssBytes()});

  // 2. Visibility.
  stage_start = Clock::now();
  VisibilityOptions visibility_options;
  visibility_options.surface_resolution = s;
  visibility_options.threads = options.threads;
  LFM_ASSIGN_OR_RETURN(TriangleVisibility visibility,
                       computeTriangleVisibility(mesh, views, visibility_options, [&](size_t done, size_t total) {
                         progress("visibility", done, total);
                       }));
  rep.stages.push_back({"visibility", secondsSince(stage_start), peakRssBytes()});

  // 3–5. Resampling and factorisation, vertex by vertex.
  stage_start = Clock::now();
  const uint32_t vertex_count = mesh.vertexCount();
  std::vector<VertexResult> results(vertex_count);
  std::vector<ViewSetKind> kinds(vertex_count, ViewSetKind::Empty);
  std::vector<size_t> view_counts(vertex_count, 0);
  CpuAccumulator resample_cpu, factor_cpu, svd_cpu;
  std::atomic<size_t> done{0};
  std::mutex progress_mutex;
  parallelFor(vertex_count, options.threads, [&](size_t v) {
    results[v] = processVertex(mesh, views, visibility, uint32_t(v), options, s, &kinds[v], &view_counts[v],
                               &resample_cpu, &factor_cpu, &svd_cpu);
    const size_t finished = ++done;
    if (options.progress && (finished % 64 == 0 || finished == vertex_count)) {
      std::lock_guard lock(progress_mutex);
      progress("resample and factorise", finished, vertex_count);
    }
  });
  rep.resample_cpu_seconds = resample_cpu.seconds();
  rep.factor_cpu_seconds = factor_cpu.seconds();
  rep.baseline_svd_cpu_seconds = svd_cpu.seconds();
  rep.stages.push_back({"resample and factorise", secondsSince(stage_start), peakRssBytes()});

  // Statistics over vertices.
  const int grid = options.view_resolution * options.view_resolution;
  const int nodes = surfaceNodeCount(s);
  double total_views = 0;
  std::vector<double> energy(options.max_terms + 1, 0.0), other_energy(options.max_terms + 1, 0.0);
  double entries = 0, selected_energy = 0;
  rep.term_histogram.assign(options.max_terms + 1, 0);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    const VertexResult& r = results[v];
    total_views += double(view_counts[v]);
    if (view_counts[v] == 0) ++rep.vertices_without_views;
    if (view_counts[v] < 3) ++rep.vertices_under_three_views;
    ++rep.view_set_kinds[size_t(kinds[v])];
    if (!r.seen) continue;
    ++rep.term_histogram[r.terms];
    entries += r.entries;
    rep.vertex_matrix_bytes += uint64_t(3) * r.rows * grid;
    // NMF energies exist for every k too (one factorisation per k).
    for (int k = 0; k <= options.max_terms; ++k) energy[k] += r.energy[k];
    for (size_t k = 0; k < r.other_energy.size(); ++k) other_energy[k] += r.other_energy[k];
    selected_energy += r.energy[r.terms];
  }
  rep.mean_views_per_vertex = vertex_count ? total_views / vertex_count : 0;
  for (int k = 0; k <= options.max_terms; ++k) {
    rep.error_curve.push_back(errorPoint(k, energy[k], entries));
    if (options.compare_methods) rep.other_method_error_curve.push_back(errorPoint(k, other_energy[k], entries));
  }
  rep.selected = errorPoint(-1, selected_energy, entries);
  rep.factor_error_energy = selected_energy;
  rep.matrix_entries = entries;
  rep.resampled_bytes = uint64_t(3) * mesh.triangleCount() * nodes * grid;

  // 6. Maps → atlases → the .lfm model.
  stage_start = Clock::now();
  rep.vertices_filled = fillUnseenVertices(mesh, s, &results);
  const LightFieldMaps maps = assembleMaps(mesh, results, options, s);
  results.clear();
  results.shrink_to_fit();
  rep.map_bytes =
      uint64_t(3) * (maps.diffuse.size() / 3 + maps.surface_texels.size() / 3 + maps.view_texels.size() / 3);
  rep.stages.push_back({"maps", secondsSince(stage_start), peakRssBytes()});

  // 7. Segmentation, VQ, BC1.
  stage_start = Clock::now();
  CompressionOptions compression = options.compression;
  compression.threads = options.threads;
  compression.vq_options.seed = options.seed;
  LFM_ASSIGN_OR_RETURN(LfmFile file,
                       compressLightFieldMaps(mesh.geometry, mesh.frames, maps, compression, &rep.compression));
  rep.stages.push_back({"compression", secondsSince(stage_start), peakRssBytes()});
  return file;
}

}  // namespace lfm

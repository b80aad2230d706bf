#include "offline/compress/map_quantization.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "offline/compress/vector_quantizer.h"

namespace lfm {

namespace {

// The maps one group's references use, gathered as VQ input vectors.
struct GroupInput {
  std::vector<int32_t> map_of_vector;  // vector i is pool map map_of_vector[i]
  std::vector<int32_t> vector_of_map;  // per pool map, -1 when unused
  std::vector<float> vectors;          // count × dimension
};

GroupInput gatherGroup(const std::vector<float>& pool, size_t dimension, const int32_t* ids, size_t id_count) {
  GroupInput g;
  g.vector_of_map.assign(pool.size() / dimension, -1);
  for (size_t i = 0; i < id_count; ++i) {
    const int32_t id = ids[i];
    if (id < 0 || g.vector_of_map[size_t(id)] >= 0) continue;
    g.vector_of_map[size_t(id)] = int32_t(g.map_of_vector.size());
    g.map_of_vector.push_back(id);
    g.vectors.insert(g.vectors.end(), pool.begin() + std::ptrdiff_t(size_t(id) * dimension),
                     pool.begin() + std::ptrdiff_t(size_t(id + 1) * dimension));
  }
  return g;
}

double meanSquare(const std::vector<float>& values) {
  double sum = 0;
  for (const float v : values) sum += double(v) * v;
  return values.empty() ? 0 : sum / double(values.size());
}

struct Codebook {
  std::vector<float> code_vectors;
  std::vector<int32_t> code_of_vector;
};

// Quantises one group; `weight_square` converts the maps' squared error into the squared error
// they contribute to radiance.
Result<Codebook> quantizeGroup(const std::string& name, const GroupInput& input, size_t dimension, double weight_square,
                               const MapVqOptions& options, MapVqReport* report) {
  MapVqGroup group;
  group.name = name;
  group.maps = uint32_t(input.map_of_vector.size());
  Codebook book;
  if (group.maps == 0) {
    report->groups.push_back(group);
    return book;
  }
  VqOptions vq;
  vq.seed = options.seed;
  vq.threads = options.threads;
  vq.max_codewords = options.max_codewords;
  if (options.target_rms > 0) {
    // A group that contributes nothing (weight 0) needs a single code vector.
    vq.target_distortion = weight_square > 0 ? options.target_rms * options.target_rms / weight_square : 1e300;
  } else {
    vq.max_codewords =
        uint32_t(std::clamp(std::ceil(double(group.maps) / options.ratio), 1.0, double(options.max_codewords)));
  }
  LFM_ASSIGN_OR_RETURN(VqResult result, quantizeVectors(input.vectors.data(), group.maps, dimension, vq));
  group.codewords = result.codewords();
  group.rms = std::sqrt(result.distortion);
  group.weighted_rms = std::sqrt(result.distortion * weight_square);
  group.lloyd_iterations = result.lloyd_iterations;
  group.lloyd_seconds = result.lloyd_seconds;
  report->groups.push_back(group);
  book.code_vectors = std::move(result.codebook);
  book.code_of_vector = std::move(result.assignment);
  return book;
}

// Appends the codebook to `pool` and points every id of the group at its code vector.
void applyCodebook(const Codebook& book, const GroupInput& input, size_t dimension, std::vector<float>* pool,
                   int32_t* ids, size_t id_count) {
  const int32_t first = int32_t(pool->size() / dimension);
  pool->insert(pool->end(), book.code_vectors.begin(), book.code_vectors.end());
  for (size_t i = 0; i < id_count; ++i)
    if (ids[i] >= 0) ids[i] = first + book.code_of_vector[size_t(input.vector_of_map[size_t(ids[i])])];
}

}  // namespace

Result<LightFieldMaps> quantizeMaps(const LightFieldMaps& maps, uint32_t triangle_count, uint32_t vertex_count,
                                    const MapVqOptions& options, MapVqReport* report) {
  if (!(options.target_rms > 0) && !(options.ratio >= 1))
    return invalidArgument("quantizeMaps: give a target RMS > 0 or a ratio ≥ 1");
  if (!std::isfinite(options.target_rms) || !std::isfinite(options.ratio) || options.max_codewords == 0)
    return invalidArgument("quantizeMaps: targets must be finite and max_codewords ≥ 1");
  const auto start = std::chrono::steady_clock::now();
  MapVqReport local;
  MapVqReport& rep = report ? *report : local;
  const size_t surface_dim = size_t(surfaceNodeCount(maps.surface_resolution)) * 3;
  const size_t view_dim = size_t(maps.view_resolution) * maps.view_resolution * 3;

  LightFieldMaps out = maps;
  out.diffuse.clear();
  out.surface_texels.clear();
  out.view_texels.clear();
  if (out.diffuse_map.empty()) {
    out.diffuse_map.resize(triangle_count);
    for (uint32_t t = 0; t < triangle_count; ++t) out.diffuse_map[t] = int32_t(t);
  }
  {
    const GroupInput input = gatherGroup(maps.diffuse, surface_dim, out.diffuse_map.data(), triangle_count);
    LFM_ASSIGN_OR_RETURN(Codebook book, quantizeGroup("diffuse", input, surface_dim, 1.0, options, &rep));
    applyCodebook(book, input, surface_dim, &out.diffuse, out.diffuse_map.data(), triangle_count);
  }
  const size_t surface_ids = size_t(triangle_count) * 3;
  for (int k = 0; k < maps.term_count; ++k) {
    int32_t* surface = &out.surface_map[size_t(k) * surface_ids];
    int32_t* view = &out.view_map[size_t(k) * vertex_count];
    const GroupInput surface_input = gatherGroup(maps.surface_texels, surface_dim, surface, surface_ids);
    const GroupInput view_input = gatherGroup(maps.view_texels, view_dim, view, vertex_count);
    // Each map's error reaches radiance multiplied by its partner maps.
    const double surface_power = meanSquare(surface_input.vectors), view_power = meanSquare(view_input.vectors);
    const std::string term = std::to_string(k + 1);
    LFM_ASSIGN_OR_RETURN(Codebook surface_book,
                         quantizeGroup("surface " + term, surface_input, surface_dim, view_power, options, &rep));
    LFM_ASSIGN_OR_RETURN(Codebook view_book,
                         quantizeGroup("view " + term, view_input, view_dim, surface_power, options, &rep));
    applyCodebook(surface_book, surface_input, surface_dim, &out.surface_texels, surface, surface_ids);
    applyCodebook(view_book, view_input, view_dim, &out.view_texels, view, vertex_count);
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace lfm

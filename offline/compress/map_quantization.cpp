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

// Price mode: what one map's squared error (Σ over its components) costs in weighted error
// energy over the vertex matrices, per vector of the group (a map referenced twice counts twice).
using VectorWeights = std::vector<double>;

double squaredNorm(const float* values, size_t n) {
  double sum = 0;
  for (size_t i = 0; i < n; ++i) sum += double(values[i]) * values[i];
  return sum;
}

// The bytes one code vector's tile takes: the map plus the smallest gutter that BC1's 4×4 blocks
// allow (map_atlas.h), at options.texel_bytes per texel.
double codewordBytes(int resolution, const MapVqOptions& options) {
  const double side = double((resolution + 2 + 3) / 4 * 4);
  return side * side * options.texel_bytes;
}

// The identity "codebook": every map its own code vector (a group stored unquantised).
Codebook identityCodebook(const GroupInput& input) {
  Codebook book;
  book.code_vectors = input.vectors;
  book.code_of_vector.resize(input.map_of_vector.size());
  for (size_t i = 0; i < book.code_of_vector.size(); ++i) book.code_of_vector[i] = int32_t(i);
  return book;
}

double weightedError(const GroupInput& input, const Codebook& book, size_t dimension, const VectorWeights& weights) {
  double energy = 0;
  for (size_t i = 0; i < input.map_of_vector.size(); ++i) {
    const float* x = &input.vectors[i * dimension];
    const float* c = &book.code_vectors[size_t(book.code_of_vector[i]) * dimension];
    double sum = 0;
    for (size_t d = 0; d < dimension; ++d) sum += (double(x[d]) - c[d]) * (double(x[d]) - c[d]);
    energy += sum * weights[i];
  }
  return energy;
}

// Runs kept per group, the latest: a price search's next prices lie near its last ones, and a
// run (codebook and assignment) is as large as its group's maps at the cap.
constexpr size_t kKeptRunsPerGroup = 2;

// quantizeVectors on the group's vectors, or the kept run it would return again.
Result<VqResult> priceRun(MapVqGroup& group, const GroupInput& input, size_t dimension, const VqOptions& vq,
                          VqRunCache* cache) {
  std::vector<VqResult>* kept = cache ? &cache->runs[group.name] : nullptr;
  if (kept)
    for (const VqResult& run : *kept)
      if (run.dimension == dimension && run.assignment.size() == group.maps &&
          run.same_result_gains.contains(vq.min_split_gain)) {
        group.reused = true;
        return run;
      }
  LFM_ASSIGN_OR_RETURN(VqResult result, quantizeVectors(input.vectors.data(), group.maps, dimension, vq));
  if (kept) {
    if (kept->size() >= kKeptRunsPerGroup) kept->erase(kept->begin());
    kept->push_back(result);
  }
  return result;
}

// Price mode for one group: the codebook the price asks for, or the maps unquantised when the
// cap stops it short and the error left costs more than the bytes saved.
Result<Codebook> priceGroup(MapVqGroup& group, const GroupInput& input, size_t dimension, int resolution,
                            const VectorWeights& weights, const MapVqOptions& options) {
  double mean_weight = 0;
  for (const double w : weights) mean_weight += w;
  group.weight_sum = mean_weight;
  mean_weight /= double(weights.size());
  const double bytes = codewordBytes(resolution, options);
  if (!(mean_weight > 0)) {  // contributes nothing: one code vector
    group.choice = "1 code vector: the group adds no error wherever it is used";
    VqOptions one;
    one.max_codewords = 1;
    one.seed = options.seed;
    one.threads = options.threads;
    LFM_ASSIGN_OR_RETURN(VqResult r, quantizeVectors(input.vectors.data(), group.maps, dimension, one));
    return Codebook{std::move(r.codebook), std::move(r.assignment)};
  }
  VqOptions vq;
  vq.seed = options.seed;
  vq.threads = options.threads;
  vq.max_codewords = std::min(options.max_codewords, group.maps);
  vq.target_distortion = 0;  // grow until the price rule stops it
  vq.min_split_gain = options.price * bytes / mean_weight;
  LFM_ASSIGN_OR_RETURN(VqResult result, priceRun(group, input, dimension, vq, options.run_cache));
  group.lloyd_iterations = result.lloyd_iterations;
  group.lloyd_seconds = result.lloyd_seconds;
  const bool capped = result.capped;
  Codebook book{std::move(result.codebook), std::move(result.assignment)};
  const double energy = weightedError(input, book, dimension, weights);
  const uint32_t codewords = uint32_t(book.code_vectors.size() / dimension);
  const double saved = bytes * double(group.maps - codewords);
  if (capped && energy > options.price * saved) {
    group.quantized = false;
    group.choice = "unquantised: the " + std::to_string(options.max_codewords) +
                   "-vector cap left more error than the bytes it saves are worth";
    return identityCodebook(input);
  }
  group.weighted_energy = energy;
  group.choice = capped ? "VQ at the cap (" + std::to_string(options.max_codewords) + "): cheaper than unquantised"
                        : "VQ: grown while a code vector earned its bytes";
  return book;
}

// Quantises one group; `weight_square` converts the maps' squared error into the squared error
// they contribute to radiance.
Result<Codebook> quantizeGroup(const std::string& name, const GroupInput& input, size_t dimension, double weight_square,
                               int resolution, const VectorWeights& weights, const MapVqOptions& options,
                               MapVqReport* report) {
  MapVqGroup group;
  group.name = name;
  group.maps = uint32_t(input.map_of_vector.size());
  Codebook book;
  if (group.maps == 0) {
    report->groups.push_back(group);
    return book;
  }
  if (options.price > 0) {
    LFM_ASSIGN_OR_RETURN(book, priceGroup(group, input, dimension, resolution, weights, options));
    group.codewords = uint32_t(book.code_vectors.size() / dimension);
    double error = 0;
    const VectorWeights unit(weights.size(), 1.0);
    error = weightedError(input, book, dimension, unit);
    group.rms = std::sqrt(error / double(input.vectors.size()));
    group.weighted_rms = std::sqrt(error * weight_square / double(input.vectors.size()));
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

// Per vector of a group: Σ over the references that use it of weight_of_ref(reference index).
template <class WeightOfRef>
VectorWeights referenceWeights(const GroupInput& input, const int32_t* ids, size_t id_count, WeightOfRef weight_of_ref) {
  VectorWeights weights(input.map_of_vector.size(), 0.0);
  for (size_t i = 0; i < id_count; ++i)
    if (ids[i] >= 0) weights[size_t(input.vector_of_map[size_t(ids[i])])] += weight_of_ref(i);
  return weights;
}

}  // namespace

Result<LightFieldMaps> quantizeMaps(const LightFieldMaps& maps, uint32_t triangle_count, uint32_t vertex_count,
                                    const MapVqOptions& options, MapVqReport* report) {
  if (!(options.price > 0) && !(options.target_rms > 0) && !(options.ratio >= 1))
    return invalidArgument("quantizeMaps: give a target RMS > 0 or a ratio ≥ 1");
  if (!std::isfinite(options.target_rms) || !std::isfinite(options.ratio) || options.max_codewords == 0)
    return invalidArgument("quantizeMaps: targets must be finite and max_codewords ≥ 1");
  if (options.price > 0 && (!std::isfinite(options.price) || !options.indices ||
                            options.indices->size() != size_t(triangle_count) * 3 ||
                            (options.vertex_weight && options.vertex_weight->size() != vertex_count)))
    return invalidArgument("quantizeMaps: price mode needs a finite price, the #T × 3 indices and one weight per vertex");
  const auto start = std::chrono::steady_clock::now();
  MapVqReport local;
  MapVqReport& rep = report ? *report : local;
  const size_t surface_dim = size_t(surfaceNodeCount(maps.surface_resolution)) * 3;
  const size_t view_dim = size_t(maps.view_resolution) * maps.view_resolution * 3;
  const double n2 = double(maps.view_resolution) * maps.view_resolution;
  auto weight = [&](uint32_t v) { return options.vertex_weight ? (*options.vertex_weight)[v] : 1.0; };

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
    VectorWeights weights;
    if (options.price > 0)
      weights = referenceWeights(input, out.diffuse_map.data(), triangle_count, [&](size_t t) {
        const uint32_t* corner = &(*options.indices)[t * 3];
        return n2 * (weight(corner[0]) + weight(corner[1]) + weight(corner[2])) / 3.0;
      });
    LFM_ASSIGN_OR_RETURN(Codebook book, quantizeGroup("diffuse", input, surface_dim, 1.0, maps.surface_resolution,
                                                      weights, options, &rep));
    applyCodebook(book, input, surface_dim, &out.diffuse, out.diffuse_map.data(), triangle_count);
  }
  const size_t groups = 1 + 2 * size_t(maps.term_count);
  if (options.progress) options.progress(1, groups);
  const size_t surface_ids = size_t(triangle_count) * 3;
  for (int k = 0; k < maps.term_count; ++k) {
    int32_t* surface = &out.surface_map[size_t(k) * surface_ids];
    int32_t* view = &out.view_map[size_t(k) * vertex_count];
    const GroupInput surface_input = gatherGroup(maps.surface_texels, surface_dim, surface, surface_ids);
    const GroupInput view_input = gatherGroup(maps.view_texels, view_dim, view, vertex_count);
    // Each map's error reaches radiance multiplied by its partner maps.
    const double surface_power = meanSquare(surface_input.vectors), view_power = meanSquare(view_input.vectors);
    const std::string term = std::to_string(k + 1);
    VectorWeights surface_weights, view_weights;
    if (options.price > 0) {
      // A corner's surface-map error reaches its vertex's matrix through that vertex's view map,
      // and a view map's through the vertex's ring of surface maps (‖δu vᵀ‖² = ‖δu‖²‖v‖², per
      // channel; a third of the three-channel norms).
      std::vector<double> ring_power(vertex_count, 0.0);
      for (size_t i = 0; i < surface_ids; ++i)
        if (surface[i] >= 0)
          ring_power[(*options.indices)[i]] += squaredNorm(&maps.surface_texels[size_t(surface[i]) * surface_dim], surface_dim);
      auto view_norm = [&](uint32_t v) {
        return view[v] < 0 ? 0.0 : squaredNorm(&maps.view_texels[size_t(view[v]) * view_dim], view_dim);
      };
      surface_weights = referenceWeights(surface_input, surface, surface_ids, [&](size_t i) {
        const uint32_t v = (*options.indices)[i];
        return weight(v) * view_norm(v) / 3.0;
      });
      view_weights = referenceWeights(view_input, view, vertex_count,
                                      [&](size_t v) { return weight(uint32_t(v)) * ring_power[v] / 3.0; });
    }
    LFM_ASSIGN_OR_RETURN(Codebook surface_book,
                         quantizeGroup("surface " + term, surface_input, surface_dim, view_power, maps.surface_resolution,
                                       surface_weights, options, &rep));
    LFM_ASSIGN_OR_RETURN(Codebook view_book, quantizeGroup("view " + term, view_input, view_dim, surface_power,
                                                           maps.view_resolution, view_weights, options, &rep));
    applyCodebook(surface_book, surface_input, surface_dim, &out.surface_texels, surface, surface_ids);
    applyCodebook(view_book, view_input, view_dim, &out.view_texels, view, vertex_count);
    if (options.progress) options.progress(3 + 2 * size_t(k), groups);
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace lfm

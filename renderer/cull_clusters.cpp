#include "renderer/cull_clusters.h"

#include <algorithm>

namespace lfm::renderer {

namespace {

struct Centroid {
  float p[3];
  uint32_t id;
};

std::vector<Centroid> centroidsOf(std::span<const uint32_t> triangles, const std::vector<uint32_t>& indices,
                                  const std::vector<float>& positions) {
  std::vector<Centroid> out(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) {
    out[i].id = triangles[i];
    for (int a = 0; a < 3; ++a) {
      float sum = 0;
      for (size_t c = 0; c < 3; ++c) sum += positions[size_t(indices[size_t(triangles[i]) * 3 + c]) * 3 + a];
      out[i].p[a] = sum / 3.0f;
    }
  }
  return out;
}

int longestAxis(const Centroid* begin, const Centroid* end) {
  float lo[3] = {begin->p[0], begin->p[1], begin->p[2]}, hi[3] = {lo[0], lo[1], lo[2]};
  for (const Centroid* c = begin; c != end; ++c)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c->p[a]), hi[a] = std::max(hi[a], c->p[a]);
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  return axis;
}

// Splits [begin, end), which must become `clusters` clusters, and appends the clusters' starts
// (offsets from `first`) in order.
void splitRange(Centroid* first, Centroid* begin, Centroid* end, size_t clusters, std::vector<uint32_t>* starts) {
  if (clusters <= 1) {
    std::sort(begin, end, [](const Centroid& a, const Centroid& b) { return a.id < b.id; });
    starts->push_back(uint32_t(begin - first));
    return;
  }
  const int axis = longestAxis(begin, end);
  const size_t n = size_t(end - begin), left_clusters = clusters / 2;
  // Rounded up, so the left half holds ≤ left_clusters × max and the right ≤ the rest (n ≤
  // clusters × max): both halves then fit their clusters.
  Centroid* middle = begin + (n * left_clusters + clusters - 1) / clusters;
  std::nth_element(begin, middle, end, [axis](const Centroid& a, const Centroid& b) {
    return a.p[axis] < b.p[axis] || (a.p[axis] == b.p[axis] && a.id < b.id);
  });
  splitRange(first, begin, middle, left_clusters, starts);
  splitRange(first, middle, end, clusters - left_clusters, starts);
}

}  // namespace

std::vector<uint32_t> clusterTriangles(std::span<uint32_t> triangles, const std::vector<uint32_t>& indices,
                                       const std::vector<float>& positions, uint32_t max_cluster) {
  std::vector<uint32_t> starts;
  if (triangles.empty()) return starts;
  std::vector<Centroid> centroids = centroidsOf(triangles, indices, positions);
  const size_t cap = std::max<uint32_t>(max_cluster, 1);
  const size_t clusters = (centroids.size() + cap - 1) / cap;
  splitRange(centroids.data(), centroids.data(), centroids.data() + centroids.size(), clusters, &starts);
  for (size_t i = 0; i < centroids.size(); ++i) triangles[i] = centroids[i].id;
  return starts;
}

}  // namespace lfm::renderer

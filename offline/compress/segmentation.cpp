#include "offline/compress/segmentation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

namespace lfm {
namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;
// Output vertices number at most 3 per triangle and must fit a u32 index.
constexpr size_t kMaxTriangles = 0xFFFFFFFFu / 3;
using Point = std::array<double, 3>;

Status validateInput(const Geometry& geometry, const SegmentationOptions& options) {
  const auto fail = [](const std::string& what) { return invalidArgument("segmentMesh: " + what); };
  if (options.max_triangles < 1)
    return fail("max_triangles is " + std::to_string(options.max_triangles) + ", expected >= 1");
  if (options.max_vertices < 3)
    return fail("max_vertices is " + std::to_string(options.max_vertices) + ", expected >= 3");
  if (geometry.positions.size() % 3 != 0)
    return fail("positions.size() is " + std::to_string(geometry.positions.size()) + ", expected a multiple of 3");
  if (geometry.indices.empty() || geometry.indices.size() % 3 != 0)
    return fail("indices.size() is " + std::to_string(geometry.indices.size()) +
                ", expected a positive multiple of 3 (at least one triangle)");
  if (geometry.indices.size() / 3 > kMaxTriangles || geometry.positions.size() / 3 > kNone)
    return fail("mesh too large: " + std::to_string(geometry.indices.size() / 3) + " triangles, " +
                std::to_string(geometry.positions.size() / 3) + " vertices, expected at most " +
                std::to_string(kMaxTriangles) + " and " + std::to_string(kNone));
  for (size_t i = 0; i < geometry.positions.size(); ++i)
    if (!std::isfinite(geometry.positions[i]))
      return fail("positions[" + std::to_string(i) + "] is not finite, expected a finite coordinate");
  const uint32_t vertex_count = geometry.vertexCount();
  for (size_t i = 0; i < geometry.indices.size(); ++i)
    if (geometry.indices[i] >= vertex_count)
      return fail("indices[" + std::to_string(i) + "] is " + std::to_string(geometry.indices[i]) +
                  ", expected < vertex count " + std::to_string(vertex_count));
  return Status::ok();
}

// Triangles meeting at each undirected edge ("group"); all triangles on a non-manifold edge are
// mutual neighbours.
struct EdgeGroups {
  std::vector<uint32_t> start;      // group g holds triangles[start[g] .. start[g + 1])
  std::vector<uint32_t> triangles;  // ascending within a group (growth reorders them as it drops used ones)
  std::vector<uint32_t> of_corner;  // #T×3: group of edge (corner c, c + 1); kNone if degenerate or repeated
};

EdgeGroups groupTrianglesByEdge(const std::vector<uint32_t>& indices) {
  std::vector<std::pair<uint64_t, uint32_t>> edges;  // (lo << 32 | hi, corner), sorted: no hashing order
  edges.reserve(indices.size());
  for (uint32_t corner = 0; corner < indices.size(); ++corner) {
    const uint32_t a = indices[corner], b = indices[corner % 3 == 2 ? corner - 2 : corner + 1];
    if (a != b) edges.push_back({uint64_t(std::min(a, b)) << 32 | std::max(a, b), corner});
  }
  std::sort(edges.begin(), edges.end());
  EdgeGroups groups;
  groups.of_corner.assign(indices.size(), kNone);
  groups.triangles.reserve(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    const bool same_edge = i > 0 && edges[i].first == edges[i - 1].first;
    // A triangle with a repeated index, e.g. (a, b, a), lists edge ab twice; keep it once.
    if (same_edge && edges[i].second / 3 == edges[i - 1].second / 3) continue;
    if (!same_edge) groups.start.push_back(uint32_t(groups.triangles.size()));
    groups.triangles.push_back(edges[i].second / 3);
    groups.of_corner[edges[i].second] = uint32_t(groups.start.size() - 1);
  }
  groups.start.push_back(uint32_t(groups.triangles.size()));
  return groups;
}

// Connected component of each triangle, so growth can tell a pocket walled in by earlier segments
// (stop there: the segment stays connected) from a piece with nothing left (continue elsewhere).
std::vector<uint32_t> labelComponents(const EdgeGroups& groups, uint32_t triangle_count) {
  std::vector<uint32_t> parent(triangle_count);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](uint32_t t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];  // path halving
    return t;
  };
  for (size_t g = 0; g + 1 < groups.start.size(); ++g)
    for (uint32_t i = groups.start[g] + 1; i < groups.start[g + 1]; ++i) {
      const uint32_t a = find(groups.triangles[groups.start[g]]), b = find(groups.triangles[i]);
      parent[std::max(a, b)] = std::min(a, b);
    }
  for (uint32_t t = 0; t < triangle_count; ++t) parent[t] = find(t);
  return parent;
}

std::vector<Point> computeCentroids(const Geometry& geometry) {
  std::vector<Point> centroids(geometry.triangleCount(), Point{0, 0, 0});
  for (size_t corner = 0; corner < geometry.indices.size(); ++corner)
    for (int k = 0; k < 3; ++k)
      centroids[corner / 3][k] += geometry.positions[size_t(geometry.indices[corner]) * 3 + k] / 3.0;
  return centroids;
}

// Seed order: centroids sorted lexicographically along the axes by decreasing extent (ties by
// index). Seeding each segment at the low end of what is left sweeps a front along the mesh's
// longest axis, so the unassigned part stays one region behind a short front rather than islands
// between segments (islands become small segments).
std::vector<uint32_t> sortAlongLongestAxis(const std::vector<Point>& centroids) {
  Point lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (const Point& c : centroids)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
  std::array<int, 3> axes = {0, 1, 2};
  std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
  std::vector<uint32_t> order(centroids.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const Point &p = centroids[a], &q = centroids[b];
    return std::tie(p[axes[0]], p[axes[1]], p[axes[2]], a) < std::tie(q[axes[0]], q[axes[1]], q[axes[2]], b);
  });
  return order;
}

double distance2(const Point& a, const Point& b) {
  double d = 0;
  for (int k = 0; k < 3; ++k) d += (a[k] - b[k]) * (a[k] - b[k]);
  return d;
}

// Nearest unassigned centroid to a point: a k-d tree whose nodes count their live centroids, so
// emptied subtrees are skipped and a query stays near O(log T) however many pieces are used up.
class CentroidTree {
 public:
  explicit CentroidTree(const std::vector<Point>& centroids)
      : centroids_(centroids), ids_(centroids.size()), leaf_of_(centroids.size()) {
    std::iota(ids_.begin(), ids_.end(), 0u);
    build(0, uint32_t(ids_.size()), kNone);
  }

  void remove(uint32_t t) {
    for (uint32_t n = leaf_of_[t]; n != kNone; n = nodes_[n].parent) --nodes_[n].alive;
  }

  // Ties go to the lower triangle index, so the answer never depends on the tree's layout.
  uint32_t nearest(const Point& p, const std::vector<uint8_t>& taken) const {
    double best_d = std::numeric_limits<double>::infinity();
    uint32_t best = kNone;
    search(0, p, taken, best_d, best);
    return best;
  }

 private:
  static constexpr uint32_t kLeafSize = 8;
  struct Node {
    Point lo, hi;
    uint32_t begin, end, left, right, parent, alive;
  };

  uint32_t build(uint32_t begin, uint32_t end, uint32_t parent) {
    Node node{};
    node.lo.fill(std::numeric_limits<double>::infinity());
    node.hi.fill(-std::numeric_limits<double>::infinity());
    for (uint32_t i = begin; i < end; ++i)
      for (int k = 0; k < 3; ++k) {
        const double x = centroids_[ids_[i]][k];
        node.lo[k] = std::min(node.lo[k], x), node.hi[k] = std::max(node.hi[k], x);
      }
    node.begin = begin, node.end = end, node.left = node.right = kNone, node.parent = parent, node.alive = end - begin;
    const uint32_t index = uint32_t(nodes_.size());
    nodes_.push_back(node);
    if (end - begin <= kLeafSize) {
      for (uint32_t i = begin; i < end; ++i) leaf_of_[ids_[i]] = index;
      return index;
    }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (node.hi[k] - node.lo[k] > node.hi[axis] - node.lo[axis]) axis = k;
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(ids_.begin() + begin, ids_.begin() + mid, ids_.begin() + end, [&](uint32_t a, uint32_t b) {
      return std::tie(centroids_[a][axis], a) < std::tie(centroids_[b][axis], b);
    });
    const uint32_t left = build(begin, mid, index);  // not via a reference: build grows nodes_
    const uint32_t right = build(mid, end, index);
    nodes_[index].left = left, nodes_[index].right = right;
    return index;
  }

  double boxDistance2(const Node& node, const Point& p) const {
    double d = 0;
    for (int k = 0; k < 3; ++k) {
      const double outside = std::max({node.lo[k] - p[k], p[k] - node.hi[k], 0.0});
      d += outside * outside;
    }
    return d;
  }

  void search(uint32_t index, const Point& p, const std::vector<uint8_t>& taken, double& best_d, uint32_t& best) const {
    const Node& node = nodes_[index];
    if (node.alive == 0 || boxDistance2(node, p) > best_d) return;  // equal distance: may hold a lower index
    if (node.left == kNone) {
      for (uint32_t i = node.begin; i < node.end; ++i) {
        if (const uint32_t t = ids_[i]; !taken[t]) {
          const double d = distance2(centroids_[t], p);
          if (d < best_d || (d == best_d && t < best)) best_d = d, best = t;
        }
      }
      return;
    }
    const bool left_first = boxDistance2(nodes_[node.left], p) <= boxDistance2(nodes_[node.right], p);
    search(left_first ? node.left : node.right, p, taken, best_d, best);
    search(left_first ? node.right : node.left, p, taken, best_d, best);
  }

  const std::vector<Point>& centroids_;
  std::vector<uint32_t> ids_;      // leaves hold contiguous ranges
  std::vector<uint32_t> leaf_of_;  // triangle → its leaf
  std::vector<Node> nodes_;        // root first
};

// Breadth-first growth of one segment at a time. The queue holds edges, not triangles: an edge's
// triangles are tried when the edge comes up, so a full segment stops without scanning the rest.
// Per-element stamps (segment number + 1) mark what the current segment has queued or uses, so
// nothing is cleared between segments.
//
// Cost stays O(T) over all segments even on an edge shared by k triangles (a hostile fan):
// - both ends of a queued edge are in the segment, so each triangle on it needs at most one new
//   vertex and fits while there is room for one: a scan rejects nothing until the room is 0;
// - with no room left, a triangle fits only if its third vertex is already in; ordinary edges
//   (≤ 2 triangles) are still scanned for those, non-manifold ones no longer, else every segment
//   reaching a fan would rescan all k triangles to reject them;
// - used triangles are dropped from an edge's list as scans meet them, so later segments skip them.
struct Growth {
  const std::vector<uint32_t>& indices;
  EdgeGroups groups;
  std::vector<uint32_t> live_end;  // per group: used triangles are swapped past it
  const std::vector<uint32_t>& component;
  const std::vector<Point>& centroids;
  SegmentationOptions options;
  std::vector<uint8_t> taken;
  std::vector<uint32_t> group_seen, vertex_seen;
  std::vector<uint32_t> left_in_component;  // untaken triangles per component root
  std::optional<CentroidTree> tree;         // only needed when there are several components
  std::vector<uint32_t> order;              // taken triangles, segment after segment
  std::vector<uint32_t> edge_queue;         // edge groups of the current segment, breadth first
  uint32_t stamp = 0, triangles = 0, vertices = 0;
  Point sum{};

  Growth(const Geometry& geometry, EdgeGroups edge_groups, const std::vector<uint32_t>& components,
         const std::vector<Point>& triangle_centroids, const SegmentationOptions& segmentation_options)
      : indices(geometry.indices),
        groups(std::move(edge_groups)),
        live_end(groups.start.begin() + 1, groups.start.end()),
        component(components),
        centroids(triangle_centroids),
        options(segmentation_options),
        taken(components.size(), 0),
        group_seen(groups.start.size(), 0),
        vertex_seen(geometry.vertexCount(), 0),
        left_in_component(components.size(), 0) {
    for (uint32_t root : component) ++left_in_component[root];
    // Roots are the lowest triangle of their component, so any non-zero root means several.
    if (std::any_of(component.begin(), component.end(), [](uint32_t root) { return root != 0; }))
      tree.emplace(centroids);
    order.reserve(component.size());
  }

  uint32_t newVertices(uint32_t t) const {
    const uint32_t a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    return (vertex_seen[a] != stamp) + (vertex_seen[b] != stamp && b != a) +
           (vertex_seen[c] != stamp && c != a && c != b);
  }

  bool fits(uint32_t t) const {
    return triangles < options.max_triangles && vertices + newVertices(t) <= options.max_vertices;
  }

  void take(uint32_t t) {
    vertices += newVertices(t);
    for (int k = 0; k < 3; ++k) vertex_seen[indices[3 * t + k]] = stamp;
    for (int k = 0; k < 3; ++k) sum[k] += centroids[t][k];
    ++triangles;
    taken[t] = 1;
    order.push_back(t);
    --left_in_component[component[t]];
    if (tree) tree->remove(t);
    for (int k = 0; k < 3; ++k)
      if (const uint32_t g = groups.of_corner[3 * t + k]; g != kNone && group_seen[g] != stamp)
        group_seen[g] = stamp, edge_queue.push_back(g);
  }

  void tryEdgeNeighbours(uint32_t g) {
    const bool non_manifold = groups.start[g + 1] - groups.start[g] > 2;
    for (uint32_t i = groups.start[g]; i < live_end[g] && triangles < options.max_triangles;) {
      if (non_manifold && vertices == options.max_vertices) return;
      const uint32_t u = groups.triangles[i];
      if (taken[u]) {
        groups.triangles[i] = groups.triangles[--live_end[g]];
        continue;
      }
      if (fits(u)) take(u);
      ++i;
    }
  }

  // Grows a segment from seed; returns its triangle count (≥ 1: any triangle fits an empty segment).
  uint32_t growSegment(uint32_t seed) {
    ++stamp, triangles = 0, vertices = 0, sum = Point{0, 0, 0};
    edge_queue.clear();
    take(seed);
    uint32_t piece = seed;  // where growth last (re)started; its component decides continuation
    for (size_t head = 0;;) {
      while (head < edge_queue.size() && triangles < options.max_triangles) tryEdgeNeighbours(edge_queue[head++]);
      if (triangles == options.max_triangles || order.size() == taken.size() || left_in_component[component[piece]] > 0)
        return triangles;
      const Point centre = {sum[0] / triangles, sum[1] / triangles, sum[2] / triangles};
      piece = tree->nearest(centre, taken);  // other components are left, so there are several
      if (!fits(piece)) return triangles;
      take(piece);
    }
  }
};

SegmentedMesh assembleSegments(const Geometry& geometry, std::vector<uint32_t> order,
                               const std::vector<uint32_t>& sizes) {
  SegmentedMesh out;
  out.geometry.position_quantization_bits = geometry.position_quantization_bits;
  out.geometry.indices.reserve(geometry.indices.size());
  out.geometry.positions.reserve(geometry.positions.size());  // a guess: borders add a few percent
  out.source_vertex.reserve(geometry.vertexCount());
  std::vector<uint32_t> local(geometry.vertexCount()), seen(geometry.vertexCount(), kNone);
  uint32_t first = 0;
  for (uint32_t s = 0; s < sizes.size(); ++s) {
    Segment segment;
    segment.first_triangle = first, segment.triangle_count = sizes[s];
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t i = first; i < first + sizes[s]; ++i)
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = geometry.indices[3 * size_t(order[i]) + k];
        if (seen[v] != s) {  // first use in this segment: this segment's own copy
          seen[v] = s, local[v] = uint32_t(out.source_vertex.size());
          out.source_vertex.push_back(v);
          for (int j = 0; j < 3; ++j) {
            const float x = geometry.positions[3 * size_t(v) + j];
            out.geometry.positions.push_back(x);
            lo[j] = std::min(lo[j], x), hi[j] = std::max(hi[j], x);
          }
        }
        out.geometry.indices.push_back(local[v]);
      }
    segment.bounds_min = {lo[0], lo[1], lo[2]}, segment.bounds_max = {hi[0], hi[1], hi[2]};
    out.segments.push_back(segment);
    first += sizes[s];
  }
  out.source_triangle = std::move(order);
  return out;
}

}  // namespace

Result<SegmentedMesh> segmentMesh(const Geometry& geometry, const SegmentationOptions& options) {
  LFM_RETURN_IF_ERROR(validateInput(geometry, options));
  const uint32_t triangle_count = geometry.triangleCount();
  EdgeGroups groups = groupTrianglesByEdge(geometry.indices);
  const std::vector<uint32_t> component = labelComponents(groups, triangle_count);
  const std::vector<Point> centroids = computeCentroids(geometry);
  const std::vector<uint32_t> seeds = sortAlongLongestAxis(centroids);

  Growth growth(geometry, std::move(groups), component, centroids, options);
  std::vector<uint32_t> sizes;
  for (size_t next = 0; growth.order.size() < triangle_count; ++next)
    if (!growth.taken[seeds[next]]) sizes.push_back(growth.growSegment(seeds[next]));
  return assembleSegments(geometry, std::move(growth.order), sizes);
}

}  // namespace lfm

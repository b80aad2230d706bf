#pragma once
// Spatially compact clusters of a triangle list, so that frustum culling by cluster boxes drops
// whole clusters (renderer/scene_tables.h's culling chunks). The converter's order within a draw
// list follows its own traversal (on a solid of revolution, rings around the axis), so runs of
// consecutive triangles span the object; clusters made by splitting space do not.

#include <cstdint>
#include <span>
#include <vector>

namespace lfm::renderer {

// Reorders `triangles` (ids into `indices`, 3 vertex ids per triangle, and `positions`, 3 floats
// per vertex) into clusters of at most `max_cluster` (≥ 1) triangles: a recursive k-d split of
// the triangles' centroids along the longest axis of their bounds, each range cut so that both
// halves need as many clusters as their share (so a list of n triangles gives ceil(n /
// max_cluster) clusters of nearly equal size). Siblings stay adjacent, so clusters close in
// space are close in the list and visible clusters form long runs. Within a cluster the ids are
// ascending. Deterministic: centroid ties are broken by id, so the result depends on the set of
// ids, not on their input order.
// Returns where each cluster starts in `triangles`, ascending, the first 0; empty when
// `triangles` is. The caller guarantees every id and its vertices are in range.
std::vector<uint32_t> clusterTriangles(std::span<uint32_t> triangles, const std::vector<uint32_t>& indices,
                                       const std::vector<float>& positions, uint32_t max_cluster);

}  // namespace lfm::renderer

#include "offline/capture/mesh_cleanup.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace lfm {
namespace {

constexpr uint32_t kNone = ~0u;

using Vec3 = std::array<double, 3>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 vec3At(std::span<const float> values, uint32_t i) {
  return {values[size_t(i) * 3], values[size_t(i) * 3 + 1], values[size_t(i) * 3 + 2]};
}

// A normal the file left zero or broken carries no direction: it is recomputed, never compared.
bool isUsableNormal(const float* n) {
  const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  return std::isfinite(len2) && len2 > 1e-20f;
}

std::string sizeMismatch(const std::string& source, const char* what, size_t got, size_t expected) {
  return source + ": " + what + " holds " + std::to_string(got) + " values, expected " + std::to_string(expected);
}

Status validateSizes(const std::string& source, const TriangleMesh& m) {
  if (m.positions.size() % 3 != 0) return invalidData(sizeMismatch(source, "positions", m.positions.size(), 0));
  const size_t v = m.positions.size() / 3;
  if (!m.normals.empty() && m.normals.size() != v * 3)
    return invalidData(sizeMismatch(source, "normals", m.normals.size(), v * 3));
  if (!m.texcoords.empty() && m.texcoords.size() != v * 2)
    return invalidData(sizeMismatch(source, "texcoords", m.texcoords.size(), v * 2));
  if (m.indices.size() % 3 != 0)
    return invalidData(source + ": indices hold " + std::to_string(m.indices.size()) + ", not a multiple of 3");
  if (!m.material_of_triangle.empty() && m.material_of_triangle.size() != m.indices.size() / 3)
    return invalidData(
        sizeMismatch(source, "material_of_triangle", m.material_of_triangle.size(), m.indices.size() / 3));
  return Status::ok();
}

Status validateValues(const std::string& source, const TriangleMesh& m) {
  const uint32_t vertex_count = m.vertexCount();
  for (uint32_t v = 0; v < vertex_count; ++v) {
    const float* p = &m.positions[size_t(v) * 3];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return invalidData(source + ": vertex " + std::to_string(v) + " position is not finite (" + std::to_string(p[0]) +
                         ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")");
    if (!m.texcoords.empty() && !(std::isfinite(m.texcoords[size_t(v) * 2]) && std::isfinite(m.texcoords[v * 2 + 1])))
      return invalidData(source + ": vertex " + std::to_string(v) + " texcoord is not finite");
  }
  for (size_t i = 0; i < m.indices.size(); ++i)
    if (m.indices[i] >= vertex_count)
      return invalidData(source + ": triangle " + std::to_string(i / 3) + " corner " + std::to_string(i % 3) +
                         " index " + std::to_string(m.indices[i]) + " out of range (mesh has " +
                         std::to_string(vertex_count) + " vertices)");
  const size_t material_count = std::max<size_t>(m.materials.size(), 1);
  for (size_t t = 0; t < m.material_of_triangle.size(); ++t)
    if (m.material_of_triangle[t] >= material_count)
      return invalidData(source + ": triangle " + std::to_string(t) + " material " +
                         std::to_string(m.material_of_triangle[t]) + " out of range (mesh has " +
                         std::to_string(m.materials.size()) + " materials)");
  return Status::ok();
}

struct PositionKey {
  uint32_t bits[3];
  bool operator==(const PositionKey&) const = default;
};
struct PositionKeyHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return size_t(h ^ (h >> 29));
  }
};

// Adding +0 folds -0 into +0, so the two zeros weld as the comparison operator says they should.
PositionKey positionKey(const float* p) {
  return {{std::bit_cast<uint32_t>(p[0] + 0.0f), std::bit_cast<uint32_t>(p[1] + 0.0f),
           std::bit_cast<uint32_t>(p[2] + 0.0f)}};
}

bool normalsContinuous(const float* a, const float* b, double min_cos) {
  const bool usable_a = isUsableNormal(a), usable_b = isUsableNormal(b);
  if (!usable_a || !usable_b) return usable_a == usable_b;
  const Vec3 na{a[0], a[1], a[2]}, nb{b[0], b[1], b[2]};
  return dot(na, nb) >= min_cos * length(na) * length(nb);
}

bool canWeld(const TriangleMesh& m, uint32_t a, uint32_t b, double min_cos) {
  if (!m.texcoords.empty() &&
      (m.texcoords[size_t(a) * 2] != m.texcoords[size_t(b) * 2] || m.texcoords[a * 2 + 1] != m.texcoords[b * 2 + 1]))
    return false;
  return m.normals.empty() || normalsContinuous(&m.normals[size_t(a) * 3], &m.normals[size_t(b) * 3], min_cos);
}

// Maps every vertex to the first earlier vertex it may merge with, or itself. Vertices sharing a
// position form a chain; a newcomer joins the first compatible member, else extends the chain.
std::vector<uint32_t> pickWeldTargets(const TriangleMesh& m, float max_angle, uint32_t* welded) {
  const uint32_t vertex_count = m.vertexCount();
  const double min_cos = std::cos(double(max_angle));
  std::vector<uint32_t> target(vertex_count), next_same_position(vertex_count, kNone);
  std::unordered_map<PositionKey, uint32_t, PositionKeyHash> first_at_position;
  first_at_position.reserve(vertex_count);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    target[v] = v;
    auto [it, inserted] = first_at_position.try_emplace(positionKey(&m.positions[size_t(v) * 3]), v);
    if (inserted) continue;
    uint32_t r = it->second;
    for (;;) {
      if (canWeld(m, r, v, min_cos)) {
        target[v] = r;
        ++*welded;
        break;
      }
      if (next_same_position[r] == kNone) {
        next_same_position[r] = v;
        break;
      }
      r = next_same_position[r];
    }
  }
  return target;
}

// Of the corners only: a stray vertex no triangle uses (at 1e30, say) must not make every real
// triangle look thin.
double cornerBoundingDiagonal(std::span<const float> positions, std::span<const uint32_t> indices) {
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (uint32_t index : indices) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], double(positions[size_t(index) * 3 + k]));
      hi[k] = std::max(hi[k], double(positions[size_t(index) * 3 + k]));
    }
  }
  return indices.empty() ? 0.0 : length(sub(hi, lo));
}

bool isDegenerate(std::span<const float> positions, const uint32_t* t, double min_height) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3 a = vec3At(positions, t[0]), b = vec3At(positions, t[1]), c = vec3At(positions, t[2]);
  const double twice_area = length(cross(sub(b, a), sub(c, a)));
  const double longest = std::max({length(sub(b, a)), length(sub(c, b)), length(sub(a, c))});
  return longest == 0.0 || twice_area <= min_height * longest;
}

// Rewrites indices through the weld targets and keeps the triangles that still span an area.
uint32_t dropDegenerateTriangles(TriangleMesh* m, const std::vector<uint32_t>& target, double min_height) {
  size_t kept = 0;
  for (size_t t = 0; t < m->indices.size() / 3; ++t) {
    uint32_t tri[3] = {target[m->indices[t * 3]], target[m->indices[t * 3 + 1]], target[m->indices[t * 3 + 2]]};
    if (isDegenerate(m->positions, tri, min_height)) continue;
    std::copy(tri, tri + 3, &m->indices[kept * 3]);
    if (!m->material_of_triangle.empty()) m->material_of_triangle[kept] = m->material_of_triangle[t];
    ++kept;
  }
  const uint32_t dropped = uint32_t(m->indices.size() / 3 - kept);
  m->indices.resize(kept * 3);
  if (!m->material_of_triangle.empty()) m->material_of_triangle.resize(kept);
  return dropped;
}

template <typename T>
void compactAttribute(std::vector<T>* values, const std::vector<uint32_t>& new_id, uint32_t kept, size_t width) {
  if (values->empty()) return;
  for (size_t v = 0; v < new_id.size(); ++v)
    if (new_id[v] != kNone) std::copy_n(&(*values)[v * width], width, &(*values)[new_id[v] * width]);
  values->resize(size_t(kept) * width);
}

// Keeps referenced vertices in their original order; returns how many live vertices had no triangle.
uint32_t dropUnreferencedVertices(TriangleMesh* m, const std::vector<uint32_t>& target) {
  const uint32_t vertex_count = m->vertexCount();
  std::vector<uint32_t> new_id(vertex_count, kNone);
  for (uint32_t i : m->indices) new_id[i] = 0;
  uint32_t next = 0, unreferenced = 0;
  for (uint32_t v = 0; v < vertex_count; ++v) {
    if (new_id[v] == 0)
      new_id[v] = next++;
    else if (target[v] == v)
      ++unreferenced;  // welded-away vertices are counted as welds, not here
  }
  for (uint32_t& i : m->indices) i = new_id[i];
  compactAttribute(&m->positions, new_id, next, 3);
  compactAttribute(&m->normals, new_id, next, 3);
  compactAttribute(&m->texcoords, new_id, next, 2);
  return unreferenced;
}

// Sum over incident triangles of (face normal × twice its area × the corner's angle): big faces
// and wide corners count more, so the normal does not depend on how a flat region is split.
std::vector<Vec3> smoothNormals(const TriangleMesh& m) {
  std::vector<Vec3> sum(m.vertexCount(), Vec3{0, 0, 0}), fallback(m.vertexCount(), Vec3{0, 0, 0});
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    const uint32_t* tri = &m.indices[t * 3];
    const Vec3 p[3] = {vec3At(m.positions, tri[0]), vec3At(m.positions, tri[1]), vec3At(m.positions, tri[2])};
    const Vec3 face = cross(sub(p[1], p[0]), sub(p[2], p[0]));
    for (int c = 0; c < 3; ++c) {
      const Vec3 e1 = sub(p[(c + 1) % 3], p[c]), e2 = sub(p[(c + 2) % 3], p[c]);
      const double angle = std::atan2(length(cross(e1, e2)), dot(e1, e2));
      for (int k = 0; k < 3; ++k) sum[tri[c]][k] += face[k] * angle;
      if (fallback[tri[c]] == Vec3{0, 0, 0}) fallback[tri[c]] = face;
    }
  }
  // Faces that cancel (a two-sided sheet sharing vertices) leave no direction; any incident face's will do.
  for (size_t v = 0; v < sum.size(); ++v)
    if (length(sum[v]) == 0.0) sum[v] = length(fallback[v]) > 0.0 ? fallback[v] : Vec3{0, 0, 1};
  return sum;
}

// Returns how many normals were computed (the file had none there, or a broken one).
uint32_t completeNormals(TriangleMesh* m, MeshLoadReport* report) {
  const bool had_normals = !m->normals.empty();
  uint32_t computed = 0;
  if (!had_normals) m->normals.assign(m->positions.size(), 0.0f);
  std::vector<Vec3> smooth;
  for (uint32_t v = 0; v < m->vertexCount(); ++v) {
    float* n = &m->normals[size_t(v) * 3];
    if (!isUsableNormal(n)) {
      if (smooth.empty()) smooth = smoothNormals(*m);
      const double len = length(smooth[v]);
      for (int k = 0; k < 3; ++k) n[k] = float(smooth[v][k] / len);
      ++computed;
      if (had_normals && report) ++report->normals_repaired;
      continue;
    }
    // Already-unit normals are left bit-for-bit alone, so cleanup is idempotent.
    const double len = length(Vec3{n[0], n[1], n[2]});
    if (std::fabs(len - 1.0) > 1e-6)
      for (int k = 0; k < 3; ++k) n[k] = float(n[k] / len);
  }
  if (!had_normals && report) report->normals_computed = true;
  return computed;
}

// Welds, then drops degenerate triangles and the vertices no triangle uses; returns how many
// triangles were dropped.
uint32_t weldAndCompact(TriangleMesh* mesh, const MeshCleanupOptions& options, MeshLoadReport* report) {
  uint32_t welded = 0;
  const std::vector<uint32_t> target = pickWeldTargets(*mesh, options.weld_normal_angle, &welded);
  const double min_height = double(options.degenerate_height_fraction) * cornerBoundingDiagonal(mesh->positions, mesh->indices);
  const uint32_t degenerate = dropDegenerateTriangles(mesh, target, min_height);
  const uint32_t unreferenced = dropUnreferencedVertices(mesh, target);
  if (report) {
    report->vertices_welded += welded;
    report->degenerate_triangles_dropped += degenerate;
    report->unreferenced_vertices_dropped += unreferenced;
  }
  return degenerate;
}

}  // namespace

Status cleanupMesh(const std::string& source, TriangleMesh* mesh, MeshLoadReport* report,
                   const MeshCleanupOptions& options) {
  LFM_RETURN_IF_ERROR(validateSizes(source, *mesh));
  LFM_RETURN_IF_ERROR(validateValues(source, *mesh));
  const uint32_t input_triangles = mesh->triangleCount();
  const uint32_t degenerate = weldAndCompact(mesh, options, report);
  if (mesh->indices.empty())
    return invalidData(source + ": no triangles left after cleanup (" + std::to_string(input_triangles) +
                       " in the file, " + std::to_string(degenerate) + " degenerate)");
  const uint32_t computed = completeNormals(mesh, report);
  // A vertex without a normal was never welded to one with a normal at its position; the computed
  // normal may match it, so weld once more, or a second cleanup would (it must change nothing).
  // That drops no triangle: corners that merge share a position, so their triangles were degenerate.
  if (computed > 0 && computed < mesh->vertexCount()) weldAndCompact(mesh, options, report);
  return Status::ok();
}

namespace {

// Larger concave polygons are fanned: ear clipping here is cubic and such faces are rare in scans.
constexpr size_t kMaxEarClipCorners = 256;

struct Point2 {
  double x, y;
};

double orient2d(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Projects the corners onto the coordinate plane most nearly parallel to the polygon, flipped so
// that the polygon runs counter-clockwise there. Empty when the corners span no area.
std::vector<Point2> projectPolygon(std::span<const float> positions, std::span<const uint32_t> polygon) {
  Vec3 newell{0, 0, 0};
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec3 a = vec3At(positions, polygon[i]), b = vec3At(positions, polygon[(i + 1) % polygon.size()]);
    newell = {newell[0] + (a[1] - b[1]) * (a[2] + b[2]), newell[1] + (a[2] - b[2]) * (a[0] + b[0]),
              newell[2] + (a[0] - b[0]) * (a[1] + b[1])};
  }
  const int axis = std::fabs(newell[0]) > std::fabs(newell[1]) ? (std::fabs(newell[0]) > std::fabs(newell[2]) ? 0 : 2)
                                                               : (std::fabs(newell[1]) > std::fabs(newell[2]) ? 1 : 2);
  if (newell[axis] == 0.0) return {};
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double flip = newell[axis] > 0 ? 1.0 : -1.0;
  std::vector<Point2> points;
  points.reserve(polygon.size());
  for (uint32_t id : polygon) points.push_back({double(positions[size_t(id) * 3 + u]), flip * positions[id * 3 + v]});
  return points;
}

bool isConvex(const std::vector<Point2>& p) {
  for (size_t i = 0; i < p.size(); ++i)
    if (orient2d(p[i], p[(i + 1) % p.size()], p[(i + 2) % p.size()]) < 0) return false;
  return true;
}

bool isEar(const std::vector<Point2>& p, const std::vector<size_t>& ring, size_t k) {
  const size_t n = ring.size();
  const Point2 &a = p[ring[(k + n - 1) % n]], &b = p[ring[k]], &c = p[ring[(k + 1) % n]];
  if (orient2d(a, b, c) <= 0) return false;
  for (size_t j = 0; j < n; ++j) {
    if (j == k || j == (k + 1) % n || j == (k + n - 1) % n) continue;
    const Point2& q = p[ring[j]];
    if (orient2d(a, b, q) >= 0 && orient2d(b, c, q) >= 0 && orient2d(c, a, q) >= 0) return false;
  }
  return true;
}

void appendFan(std::span<const uint32_t> polygon, const std::vector<size_t>& ring, std::vector<uint32_t>* out) {
  for (size_t i = 1; i + 1 < ring.size(); ++i)
    out->insert(out->end(), {polygon[ring[0]], polygon[ring[i]], polygon[ring[i + 1]]});
}

}  // namespace

void triangulatePolygon(std::span<const float> positions, std::span<const uint32_t> polygon,
                        std::vector<uint32_t>* triangles) {
  if (polygon.size() < 3) return;
  std::vector<size_t> ring(polygon.size());
  for (size_t i = 0; i < ring.size(); ++i) ring[i] = i;
  const std::vector<Point2> points = polygon.size() > 3 ? projectPolygon(positions, polygon) : std::vector<Point2>{};
  if (points.empty() || polygon.size() > kMaxEarClipCorners || isConvex(points))
    return appendFan(polygon, ring, triangles);
  while (ring.size() > 3) {
    size_t k = 0;
    while (k < ring.size() && !isEar(points, ring, k)) ++k;
    if (k == ring.size()) break;  // not simple: fan what is left
    const size_t n = ring.size();
    triangles->insert(triangles->end(), {polygon[ring[(k + n - 1) % n]], polygon[ring[k]], polygon[ring[(k + 1) % n]]});
    ring.erase(ring.begin() + ptrdiff_t(k));
  }
  appendFan(polygon, ring, triangles);
}

}  // namespace lfm

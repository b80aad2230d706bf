#include "renderer/view_camera.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>

namespace lfm::renderer {

gpu::mat4 clipFromWorld(const ViewCamera& c, double n, double f) {
  // camera = Rᵀ (world − C); clip = P camera with, for u = fx x / z + cx:
  // x_ndc = 2u / W − 1 = (2 fx / W) x / z + (2 cx / W − 1), likewise y; z_ndc = f (z − n) / ((f − n) z).
  const double sx = 2 * c.fx / c.width, ox = 2 * c.cx / c.width - 1;
  const double sy = 2 * c.fy / c.height, oy = 2 * c.cy / c.height - 1;
  const double p[4][4] = {{sx, 0, ox, 0}, {0, sy, oy, 0}, {0, 0, f / (f - n), -f * n / (f - n)}, {0, 0, 1, 0}};
  // view = [Rᵀ | −Rᵀ C]
  double v[4][4] = {};
  for (int r = 0; r < 3; ++r) {
    double t = 0;
    for (int k = 0; k < 3; ++k) {
      v[r][k] = c.rotation[size_t(k * 3 + r)];
      t -= v[r][k] * c.position[size_t(k)];
    }
    v[r][3] = t;
  }
  v[3][3] = 1;
  gpu::mat4 out;
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += p[r][k] * v[k][col];
      out.m[col * 4 + r] = float(s);
    }
  return out;
}

void depthRange(const ViewCamera& c, const Vec3& lo, const Vec3& hi, double* near_z, double* far_z) {
  double z_min = INFINITY, z_max = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    const double w[3] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    double z = 0;
    for (int k = 0; k < 3; ++k) z += c.rotation[size_t(k * 3 + 2)] * (w[k] - c.position[size_t(k)]);
    z_min = std::min(z_min, z);
    z_max = std::max(z_max, z);
  }
  const double far_plane = std::max(z_max * 1.01, 1e-3);
  *far_z = far_plane;
  *near_z = std::max(z_min * 0.99, far_plane * 1e-4);
}

bool nearPlaneMayCutBox(const ViewCamera& c, const Vec3& lo, const Vec3& hi, double near_z) {
  // The box (and so the mesh) is wholly beyond the near plane when every corner is: nothing of it
  // is clipped there, and the eye is outside it. depthRange puts the plane 1 % in front of the
  // nearest corner when it can; 0.1 % of margin stays far above the vertex stage's rounding.
  for (int i = 0; i < 8; ++i) {
    const double w[3] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    double z = 0;
    for (int k = 0; k < 3; ++k) z += c.rotation[size_t(k * 3 + 2)] * (w[k] - c.position[size_t(k)]);
    if (!(z > near_z * (1 + 1e-3))) return true;
  }
  return false;
}

std::vector<uint32_t> frontToBack(const ViewCamera& c, const std::vector<Vec3>& lo, const std::vector<Vec3>& hi) {
  std::vector<double> distance(lo.size());
  for (size_t s = 0; s < lo.size(); ++s) {
    const double e[3] = {c.position[0], c.position[1], c.position[2]};
    const double l[3] = {lo[s].x, lo[s].y, lo[s].z}, h[3] = {hi[s].x, hi[s].y, hi[s].z};
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::max({l[k] - e[k], 0.0, e[k] - h[k]});
      d2 += d * d;
    }
    distance[s] = d2;
  }
  std::vector<uint32_t> order(lo.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return distance[a] < distance[b]; });
  return order;
}

bool boxOutsideView(const ViewCamera& c, const Vec3& lo, const Vec3& hi, double near_z, double far_z) {
  // Homogeneous half-spaces in camera coordinates (x, y, z), each ≥ 0 inside: u = (fx x + cx z) / z
  // within [−m, W + m], likewise v, and z within the widened depth range. Testing them with z
  // as the homogeneous weight also rejects corners behind the eye correctly.
  const double m = kCullMarginPixels, depth_margin = kCullDepthMargin * far_z;
  bool inside_some[6] = {};
  for (int i = 0; i < 8; ++i) {
    const double w[3] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    double p[3] = {0, 0, 0};  // camera = Rᵀ (world − C)
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) p[r] += c.rotation[size_t(k * 3 + r)] * (w[k] - c.position[size_t(k)]);
    const double x = p[0], y = p[1], z = p[2];
    const double planes[6] = {c.fx * x + (c.cx + m) * z,   (c.width + m - c.cx) * z - c.fx * x,
                              c.fy * y + (c.cy + m) * z,   (c.height + m - c.cy) * z - c.fy * y,
                              z - (near_z - depth_margin), (far_z + depth_margin) - z};
    for (int k = 0; k < 6; ++k) inside_some[k] = inside_some[k] || planes[k] >= 0;
  }
  return !std::all_of(std::begin(inside_some), std::end(inside_some), [](bool b) { return b; });
}

}  // namespace lfm::renderer

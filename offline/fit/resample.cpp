#include "offline/fit/resample.h"

#include <cmath>

namespace lfm {

ResampledVertex resampleVertex(const ConversionMesh& mesh, uint32_t vertex, std::span<const CaptureView> captures,
                               std::vector<uint32_t> views, const ResampleOptions& options) {
  const int s = options.surface_resolution;
  const int nodes = surfaceNodeCount(s);
  const uint32_t ring_begin = mesh.ring_offsets[vertex], ring_end = mesh.ring_offsets[vertex + 1];
  const int rows = int(ring_end - ring_begin) * nodes;
  const int columns = int(views.size());

  ResampledVertex out;
  out.views = std::move(views);
  for (auto& channel : out.field.samples) channel.resize(rows, columns);

  const float* positions = mesh.geometry.positions.data();
  for (int column = 0; column < columns; ++column) {
    const CaptureView& capture = captures[out.views[column]];
    for (uint32_t r = ring_begin; r < ring_end; ++r) {
      const RingCorner& corner = mesh.ring[r];
      const uint32_t* tri = &mesh.geometry.indices[size_t(corner.triangle) * 3];
      const float* p[3] = {positions + size_t(tri[0]) * 3, positions + size_t(tri[1]) * 3,
                           positions + size_t(tri[2]) * 3};
      const int row0 = int(r - ring_begin) * nodes;
      for (int j = 0; j < s; ++j) {
        for (int i = 0; i + j < s; ++i) {
          const double b1 = double(i) / (s - 1), b2 = double(j) / (s - 1), b0 = 1.0 - b1 - b2;
          const double bary[3] = {b0, b1, b2};
          std::array<double, 3> world;
          for (int k = 0; k < 3; ++k) world[k] = b0 * p[0][k] + b1 * p[1][k] + b2 * p[2][k];
          double u = 0, v = 0;
          // Visibility already checked that every node projects into the foreground.
          projectToPixel(capture.camera, world, &u, &v);
          const std::array<float, 3> rgb = sampleBilinear(capture.image, u, v);
          const float hat = float(bary[corner.corner]);
          const int row = row0 + surfaceNodeIndex(i, j, s);
          for (int k = 0; k < 3; ++k) out.field.samples[k](row, column) = hat * rgb[k];
        }
      }
    }
  }

  // View directions in the vertex frame → XY-map points → weights on the grid.
  const VertexFrame& frame = mesh.frames[vertex];
  const Eigen::Vector3f x(frame.tangent.x, frame.tangent.y, frame.tangent.z);
  const Eigen::Vector3f y(frame.bitangent.x, frame.bitangent.y, frame.bitangent.z);
  const Eigen::Vector3f origin(positions[size_t(vertex) * 3], positions[size_t(vertex) * 3 + 1],
                               positions[size_t(vertex) * 3 + 2]);
  std::vector<Eigen::Vector2f> points;
  points.reserve(columns);
  for (uint32_t view : out.views) {
    const auto& c = captures[view].camera.position;
    const Eigen::Vector3f d = (Eigen::Vector3f(float(c[0]), float(c[1]), float(c[2])) - origin).normalized();
    points.push_back(xyMap(d, x, y));
  }
  ViewInterpolationOptions interpolation_options;
  interpolation_options.grid_resolution = options.view_resolution;
  out.field.interpolation = interpolateViews(points, interpolation_options, &out.kind);
  return out;
}

}  // namespace lfm

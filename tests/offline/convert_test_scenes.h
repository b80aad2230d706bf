#pragma once
// Small scenes for the converter's unit tests: meshes built in code and cameras aimed at them,
// with images painted directly (no ray tracing) so every expected sample is known.

#include <array>
#include <vector>

#include "offline/capture/mesh.h"
#include "offline/fit/visibility.h"
#include "offline/synth/camera_layouts.h"

namespace lfm::convert_testing {

// An n × n grid of quads in the z = 0 plane over [-1, 1]², two triangles each, facing +z.
inline TriangleMesh planeGrid(int n) {
  TriangleMesh mesh;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      mesh.positions.insert(mesh.positions.end(), {-1.0f + 2.0f * i / n, -1.0f + 2.0f * j / n, 0.0f});
    }
  }
  auto id = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.indices.insert(mesh.indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.indices.insert(mesh.indices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return mesh;
}

// A camera at eye looking at the origin, width × height pixels, 40° field of view.
inline Camera cameraAt(const std::array<double, 3>& eye, uint32_t size = 64) {
  CameraRig rig;
  rig.width = rig.height = size;
  rig.object_radius = 1.5;
  return lookAtCamera(rig, eye);
}

// A view whose image is one opaque colour everywhere.
inline CaptureView constantView(const Camera& camera, std::array<float, 3> rgb) {
  CaptureView view;
  view.camera = camera;
  view.image.width = camera.intrinsics.width;
  view.image.height = camera.intrinsics.height;
  view.image.rgba.resize(size_t(view.image.width) * view.image.height * 4);
  for (size_t p = 0; p < view.image.rgba.size(); p += 4) {
    view.image.rgba[p] = rgb[0], view.image.rgba[p + 1] = rgb[1], view.image.rgba[p + 2] = rgb[2];
    view.image.rgba[p + 3] = 1.0f;
  }
  return view;
}

}  // namespace lfm::convert_testing

#include "offline/decode/reference_render.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "offline/compress/map_atlas.h"

namespace lfm {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Maps that are constant per kind: radiance = diffuse + Σ_k Σ_corners surface · view, the same at
// every point and from every eye. Values are fp16-exact.
LightFieldMaps constantMaps(const Geometry& g, int terms) {
  LightFieldMaps m;
  m.surface_resolution = 3;
  m.view_resolution = 4;
  m.term_count = terms;
  const size_t nodes = size_t(surfaceNodeCount(3));
  for (size_t i = 0; i < g.triangleCount() * nodes; ++i) m.diffuse.insert(m.diffuse.end(), {0.25f, 0.5f, 0.125f});
  for (int k = 0; k < terms; ++k)
    for (size_t i = 0; i < size_t(g.triangleCount()) * 3; ++i) m.surface_map.push_back(k);
  for (int k = 0; k < terms; ++k)
    for (size_t i = 0; i < nodes; ++i) m.surface_texels.insert(m.surface_texels.end(), {0.5f, 0.25f, 1.0f});
  for (int k = 0; k < terms; ++k)
    for (size_t i = 0; i < g.vertexCount(); ++i) m.view_map.push_back(k);
  for (int k = 0; k < terms; ++k)
    for (int i = 0; i < 16; ++i) m.view_texels.insert(m.view_texels.end(), {0.25f, 0.5f, 0.0625f});
  return m;
}

// Radiance of constantMaps: 0.25 + 3 · 0.5 · 0.25 per term, etc.
Rgb constantRadiance(int terms) {
  return {0.25f + 3.0f * terms * 0.125f, 0.5f + 3.0f * terms * 0.125f, 0.125f + 3.0f * terms * 0.0625f};
}

std::vector<VertexFrame> frameFromNormals(const std::vector<float>& normals) {
  std::vector<VertexFrame> frames;
  for (size_t i = 0; i < normals.size(); i += 3) {  // Duff et al. 2017, as docs/light-field-maps.md
    const float x = normals[i], y = normals[i + 1], z = normals[i + 2];
    const float s = std::copysign(1.0f, z), a = -1.0f / (s + z), b = x * y * a;
    frames.push_back({{1 + s * x * x * a, s * b, -s * x}, {b, s + y * y * a, -y}, {x, y, z}});
  }
  return frames;
}

ReferenceDecoder decoderFor(const Geometry& g, const std::vector<VertexFrame>& frames, int terms) {
  Result<LfmFile> file = packLightFieldMaps(g, frames, constantMaps(g, terms));
  EXPECT_TRUE(file.isOk()) << file.status().toString();
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  EXPECT_TRUE(decoder.isOk()) << decoder.status().toString();
  return std::move(decoder).value();
}

// The square [-1, 1]² in the z = 0 plane, facing +z.
Geometry quad() {
  Geometry g;
  g.positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  g.indices = {0, 1, 2, 0, 2, 3};
  return g;
}

// On the +z axis at `distance`, looking down -z; image y (OpenCV: down) is world -y.
Camera headOnCamera(uint32_t size, double focal, double distance) {
  Camera c;
  c.intrinsics.width = c.intrinsics.height = size;
  c.intrinsics.fx = c.intrinsics.fy = focal;
  c.intrinsics.cx = c.intrinsics.cy = size / 2.0;
  c.rotation = {1, 0, 0, 0, -1, 0, 0, 0, -1};
  c.position = {0, 0, distance};
  return c;
}

// Where the ray through a pixel centre meets the plane z = 0, from the camera's own inverse.
bool rayHitsQuad(const Camera& camera, uint32_t x, uint32_t y, double margin, bool* inside) {
  const std::array<double, 3> d = pixelRayDirection(camera, x + 0.5, y + 0.5);
  const double t = -camera.position[2] / d[2];
  const double px = camera.position[0] + t * d[0], py = camera.position[1] + t * d[1];
  const double distance_inside = 1.0 - std::max(std::fabs(px), std::fabs(py));
  *inside = distance_inside > 0;
  return std::fabs(distance_inside) > margin;  // false: too close to the border to call
}

TEST(ReferenceRender, HeadOnQuadShowsTheConstantAndCoversItsProjection) {
  const Geometry g = quad();
  const ReferenceDecoder decoder = decoderFor(g, std::vector<VertexFrame>(4, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), 2);
  const Camera camera = headOnCamera(64, 64, 3);
  Result<Image> image = renderReferenceView(decoder, camera, 2);
  ASSERT_TRUE(image.isOk()) << image.status().toString();
  ASSERT_EQ(image.value().width, 64u);
  ASSERT_EQ(image.value().height, 64u);
  const Rgb want = constantRadiance(2);
  uint32_t covered = 0;
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 64; ++x) {
      const float* p = image.value().pixel(x, y);
      if (p[3] == 1.0f) {
        ++covered;
        // Bilinear weights of a constant tile sum to 1 within float rounding.
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(p[c], want[c], 1e-6f) << x << "," << y;
      } else {
        ASSERT_EQ(p[3], 0.0f);
        for (int c = 0; c < 3; ++c) ASSERT_EQ(p[c], 0.0f);
      }
    }
  // The quad projects to a square of side 2 · 64 / 3 = 42.7 px, area 1820 px²; sampling at pixel
  // centres can be off by up to half the perimeter (85 px).
  const double area = std::pow(2 * 64 / 3.0, 2);
  EXPECT_NEAR(double(covered), area, 2 * 64 / 3.0 * 4 / 2);
  // The square spans pixel centres 11.5 … 52.5 on both axes, the diagonal included.
  EXPECT_EQ(covered, 42u * 42u);
}

TEST(ReferenceRender, DistortedCameraCoversWhatItsRaysHit) {
  const Geometry g = quad();
  const ReferenceDecoder decoder = decoderFor(g, std::vector<VertexFrame>(4, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), 1);
  Camera camera = headOnCamera(80, 60, 2.5);
  camera.intrinsics.k1 = -0.25;
  camera.intrinsics.k2 = 0.05;
  camera.intrinsics.p1 = 0.01;
  camera.intrinsics.p2 = -0.005;
  camera.intrinsics.cx = 41.3;
  Result<Image> image = renderReferenceView(decoder, camera, 1);
  ASSERT_TRUE(image.isOk()) << image.status().toString();
  Camera pinhole = camera;
  pinhole.intrinsics.k1 = pinhole.intrinsics.k2 = pinhole.intrinsics.p1 = pinhole.intrinsics.p2 = 0;
  const Rgb want = constantRadiance(1);
  int checked = 0, differs_from_pinhole = 0;
  for (uint32_t y = 0; y < 80; ++y)
    for (uint32_t x = 0; x < 80; ++x) {
      bool inside = false, pinhole_inside = false;
      // 1e-3 of the quad's half-size: far above float ray-casting error, far below a pixel.
      if (!rayHitsQuad(camera, x, y, 1e-3, &inside)) continue;
      ++checked;
      if (rayHitsQuad(pinhole, x, y, 1e-3, &pinhole_inside) && inside != pinhole_inside) ++differs_from_pinhole;
      const float* p = image.value().pixel(x, y);
      ASSERT_EQ(p[3], inside ? 1.0f : 0.0f) << x << "," << y;
      if (inside) {
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(p[c], want[c], 1e-6f);
      }
    }
  EXPECT_GT(checked, 6000);
  // The distortion moves the border by pixels, so the test would notice a renderer ignoring it.
  EXPECT_GT(differs_from_pinhole, 100);
}

// Maps that vary over the surface and with the view, so that the triangle, the barycentric
// convention and the eye the renderer passes all show in the image.
TEST(ReferenceRender, PixelsAreTheDecoderAtTheRayHit) {
  const Geometry g = quad();
  const std::vector<VertexFrame> frames(4, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  LightFieldMaps m = constantMaps(g, 1);
  for (uint32_t t = 0; t < 2; ++t)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i + j < 3; ++i)
        for (int c = 0; c < 3; ++c)
          m.diffuse[((t * 6) + size_t(surfaceNodeIndex(i, j, 3))) * 3 + size_t(c)] =
              0.5f + 0.25f * float(i) - 0.125f * float(j) * float(c + 1) + 0.0625f * float(t);
  for (int b = 0; b < 4; ++b)
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 3; ++c)
        m.view_texels[size_t(b * 4 + a) * 3 + size_t(c)] = 0.25f * float(a) - 0.125f * float(b);
  Result<LfmFile> file = packLightFieldMaps(g, frames, m);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  ASSERT_TRUE(decoder.isOk());
  Camera camera = headOnCamera(48, 40, 3);
  camera.position = {0.3, -0.2, 3};  // off-centre, so that the view maps see an oblique eye
  Result<Image> image = renderReferenceView(decoder.value(), camera, 1);
  ASSERT_TRUE(image.isOk()) << image.status().toString();
  const Vec3 eye{0.3f, -0.2f, 3};
  int checked = 0;
  for (uint32_t y = 0; y < 48; ++y)
    for (uint32_t x = 0; x < 48; ++x) {
      const std::array<double, 3> d = pixelRayDirection(camera, x + 0.5, y + 0.5);
      const double t = -camera.position[2] / d[2];
      const double px = camera.position[0] + t * d[0], py = camera.position[1] + t * d[1];
      if (std::max(std::fabs(px), std::fabs(py)) > 0.999 || std::fabs(px - py) < 1e-3) continue;
      // Triangle 0 is (−1,−1) (1,−1) (1,1), below the diagonal; triangle 1 is (−1,−1) (1,1) (−1,1).
      const bool lower = py < px;
      const float b1 = float(lower ? (px - py) / 2 : (px + 1) / 2), b2 = float(lower ? (py + 1) / 2 : (py - px) / 2);
      const Rgb want = decoder.value().evaluate(lower ? 0 : 1, b1, b2, eye, 1);
      const float* p = image.value().pixel(x, y);
      ASSERT_EQ(p[3], 1.0f);
      // Embree's barycentrics are floats (~1e-6 off the double ones); the maps change by at
      // most ~1 per unit of barycentric or XY, so 1e-4 leaves room and catches any mix-up.
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(p[c], want[c], 1e-4f) << x << "," << y << " channel " << c;
      ++checked;
    }
  EXPECT_GT(checked, 500);
}

// A UV sphere of about 6000 triangles: every hit shows the constant, coverage is the disk.
Geometry uvSphere(int rings, int segments, std::vector<float>* normals) {
  Geometry g;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double theta = kPi * r / rings, phi = 2 * kPi * s / segments;
      const float n[3] = {float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
                          float(std::cos(theta))};
      g.positions.insert(g.positions.end(), {n[0], n[1], n[2]});
      normals->insert(normals->end(), {n[0], n[1], n[2]});
    }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(r * segments + s), b = uint32_t(r * segments + (s + 1) % segments);
      const uint32_t c = a + uint32_t(segments), d = b + uint32_t(segments);
      if (r > 0) g.indices.insert(g.indices.end(), {a, c, b});
      if (r < rings - 1) g.indices.insert(g.indices.end(), {b, c, d});
    }
  return g;
}

TEST(ReferenceRender, SphereRendersTheConstantAndIsDeterministic) {
  std::vector<float> normals;
  const Geometry g = uvSphere(50, 62, &normals);
  ASSERT_GT(g.triangleCount(), 5900u);
  const ReferenceDecoder decoder = decoderFor(g, frameFromNormals(normals), 1);
  const Camera camera = headOnCamera(256, 256, 4);
  const auto start = std::chrono::steady_clock::now();
  Result<Image> first = renderReferenceView(decoder, camera, 1);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("256x256 reference render of %u triangles: %.3f s\n", g.triangleCount(), seconds);
  ASSERT_TRUE(first.isOk()) << first.status().toString();
  Result<Image> second = renderReferenceView(decoder, camera, 1);
  ASSERT_TRUE(second.isOk());
  EXPECT_EQ(first.value().rgba, second.value().rgba);  // bit for bit: rows do not depend on threads

  const Rgb want = constantRadiance(1);
  uint32_t covered = 0;
  for (uint32_t y = 0; y < 256; ++y)
    for (uint32_t x = 0; x < 256; ++x) {
      const float* p = first.value().pixel(x, y);
      if (p[3] != 1.0f) continue;
      ++covered;
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(p[c], want[c], 1e-6f);
    }
  // Silhouette of a unit sphere from distance 4: a disk of angular radius asin(1/4), radius
  // 256 · tan(asin(1/4)) = 66.1 px. The polygonal sphere is inside it by at most
  // 1 − cos(π / 62) = 0.13 % of the radius; allow half the circumference for pixel sampling.
  const double radius = 256 * std::tan(std::asin(0.25));
  EXPECT_NEAR(double(covered), kPi * radius * radius, kPi * radius);
}

TEST(ReferenceRender, RejectsUnusableCameras) {
  const Geometry g = quad();
  const ReferenceDecoder decoder = decoderFor(g, std::vector<VertexFrame>(4, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), 1);
  Camera camera = headOnCamera(16, 16, 3);
  camera.intrinsics.fx = 0;
  Result<Image> image = renderReferenceView(decoder, camera, 1);
  ASSERT_FALSE(image.isOk());
  EXPECT_EQ(image.status().code(), StatusCode::InvalidArgument);
  EXPECT_NE(image.status().message().find("renderReferenceView"), std::string::npos) << image.status().message();
}

}  // namespace
}  // namespace lfm

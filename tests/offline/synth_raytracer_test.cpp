#include "offline/synth/synth_raytracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "offline/synth/camera_layouts.h"
#include "offline/synth/synth_scenes.h"

namespace lfm {
namespace {

// Lambertian (specular 0) material of the given albedo.
SurfaceMaterial lambertian(float albedo) {
  SurfaceMaterial m;
  m.a.base_color = glm::vec3(albedo);
  m.a.specular = 0.0f;
  return m;
}

// A square [-h, h]² in the plane z = 0, normal +z, two triangles.
void addFloor(SynthScene* scene, float h) {
  TriangleMesh& m = scene->mesh;
  uint32_t base = m.vertexCount();
  for (float y : {-h, h}) {
    for (float x : {-h, h}) {
      m.positions.insert(m.positions.end(), {x, y, 0.0f});
      m.normals.insert(m.normals.end(), {0.0f, 0.0f, 1.0f});
    }
  }
  m.indices.insert(m.indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
}

SynthScene floorScene(float albedo) {
  SynthScene scene;
  scene.name = "floor";
  addFloor(&scene, 1.0f);
  scene.materials.push_back(lambertian(albedo));
  return scene;
}

Camera cameraLookingAt(const std::array<double, 3>& eye, const std::array<double, 3>& target, uint32_t size) {
  CameraRig rig;
  rig.target = target;
  rig.width = rig.height = size;
  rig.fov_y_degrees = 40.0;
  return lookAtCamera(rig, eye);
}

Image renderOrDie(const SynthScene& scene, const Camera& camera, const RenderOptions& options) {
  Result<std::unique_ptr<RayTracer>> tracer = RayTracer::create(scene);
  EXPECT_TRUE(tracer.isOk()) << tracer.status().toString();
  if (!tracer.isOk()) return {};
  Result<Image> image = tracer.value()->render(camera, options);
  EXPECT_TRUE(image.isOk()) << image.status().toString();
  return image.isOk() ? std::move(image).value() : Image{};
}

// World point where the ray through the centre of pixel (x, y) meets the plane z = 0.
glm::dvec3 floorPointOfPixel(const Camera& c, uint32_t x, uint32_t y) {
  std::array<double, 3> d = pixelRayDirection(c, x + 0.5, y + 0.5);
  double t = -c.position[2] / d[2];
  return {c.position[0] + t * d[0], c.position[1] + t * d[1], 0.0};
}

TEST(SynthRayTracer, SameSeedGivesSameBitsWithOneOrTwoThreads) {
  SynthScene scene = makeChessScene(SceneDetail{24, 12});
  CameraRig rig;
  rig.target = {scene.bounds_centre.x, scene.bounds_centre.y, scene.bounds_centre.z};
  rig.object_radius = scene.bounds_radius;
  rig.width = rig.height = 40;
  Camera camera = fibonacciHemisphereCameras(rig, 5)[2];
  RenderOptions options;
  options.samples_per_pixel = 4;
  options.seed = 99;
  options.threads = 1;
  Image one = renderOrDie(scene, camera, options);
  options.threads = 2;
  Image two = renderOrDie(scene, camera, options);
  ASSERT_EQ(one.rgba.size(), two.rgba.size());
  EXPECT_EQ(std::memcmp(one.rgba.data(), two.rgba.data(), one.rgba.size() * sizeof(float)), 0);
  options.seed = 100;  // and the seed matters (the noise changes)
  Image other = renderOrDie(scene, camera, options);
  EXPECT_NE(std::memcmp(one.rgba.data(), other.rgba.data(), one.rgba.size() * sizeof(float)), 0);
}

TEST(SynthRayTracer, SphereCoverageMatchesProjectedDiskArea) {
  SynthScene scene = makeSphereScene(SceneDetail{192, 96});
  const double kDistance = 4.0;
  Camera camera = cameraLookingAt({0, -kDistance, 0}, {0, 0, 0}, 128);
  RenderOptions options;
  options.samples_per_pixel = 16;
  Image image = renderOrDie(scene, camera, options);
  ASSERT_EQ(image.width, 128u);
  double coverage = 0;
  for (size_t i = 3; i < image.rgba.size(); i += 4) coverage += image.rgba[i];
  // A centred sphere projects to a disk of radius f · tan(asin(R / d)) pixels.
  double radius_px = camera.intrinsics.fy * std::tan(std::asin(1.0 / kDistance));
  double disk = M_PI * radius_px * radius_px;  // ≈ 6480 px²
  // Tolerance 0.5 %: the inscribed 192 × 96 polygon loses < 0.05 % of the area; the 4 × 4
  // stratified coverage of ~290 edge pixels errs by ≤ 1/16 each, independently, so the total
  // errs by ~290 · (1/16) / √290 ≈ 1 px² (0.02 %).
  EXPECT_NEAR(coverage, disk, 0.005 * disk);
  // Background is exactly transparent black.
  EXPECT_EQ(image.pixel(0, 0)[3], 0.0f);
  EXPECT_EQ(image.pixel(0, 0)[0], 0.0f);
  EXPECT_EQ(image.pixel(64, 64)[3], 1.0f);
}

TEST(SynthRayTracer, LambertianFloorMatchesPointLightFormula) {
  const float kAlbedo = 0.6f;
  SynthScene scene = floorScene(kAlbedo);
  const glm::dvec3 light(0.3, 0.2, 1.0);
  const double kIntensity = 2.0;
  scene.lights.point_lights.push_back({glm::vec3(light), glm::vec3(float(kIntensity))});
  Camera camera = cameraLookingAt({0.0, 0.0, 1.5}, {0.0, 0.0, 0.0}, 64);
  RenderOptions options;
  options.samples_per_pixel = 16;
  Image image = renderOrDie(scene, camera, options);
  ASSERT_EQ(image.width, 64u);
  for (uint32_t y = 8; y < 56; y += 6) {
    for (uint32_t x = 8; x < 56; x += 6) {
      glm::dvec3 p = floorPointOfPixel(camera, x, y);
      glm::dvec3 to_light = light - p;
      double d2 = glm::dot(to_light, to_light);
      double cos_theta = to_light.z / std::sqrt(d2);
      double expected = kAlbedo / M_PI * kIntensity * cos_theta / d2;
      // The only error is the jittered average over the pixel versus its centre: radiance
      // changes by < 3 % across one pixel here (footprint 0.017 m, light ≥ 0.9 m away), and
      // the 4 × 4 stratified mean cancels the linear part to ~0.2 %; 0.5 % leaves room.
      EXPECT_NEAR(image.pixel(x, y)[1], expected, 0.005 * expected) << "pixel " << x << ", " << y;
      EXPECT_EQ(image.pixel(x, y)[3], 1.0f);
    }
  }
}

TEST(SynthRayTracer, ShadowRayBlocksTheLight) {
  SynthScene scene = floorScene(0.5f);
  // A vertical wall at x = 0.9, |y| <= 0.2, 0 <= z <= 0.5, between the light and part of the floor.
  TriangleMesh& m = scene.mesh;
  uint32_t base = m.vertexCount();
  for (float z : {0.0f, 0.5f}) {
    for (float y : {-0.2f, 0.2f}) {
      m.positions.insert(m.positions.end(), {0.9f, y, z});
      m.normals.insert(m.normals.end(), {1.0f, 0.0f, 0.0f});
    }
  }
  m.indices.insert(m.indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
  scene.lights.point_lights.push_back({glm::vec3(1.5f, 0.0f, 0.6f), glm::vec3(1.0f)});
  Camera camera = cameraLookingAt({0.0, 0.0, 2.5}, {0.0, 0.0, 0.0}, 64);
  RenderOptions options;
  options.samples_per_pixel = 4;
  Image image = renderOrDie(scene, camera, options);
  ASSERT_EQ(image.width, 64u);
  auto pixelOf = [&](const std::array<double, 3>& p) {
    double u, v;
    EXPECT_TRUE(projectToPixel(camera, p, &u, &v));
    return image.pixel(uint32_t(u), uint32_t(v));
  };
  // (0.3, 0, 0) → light crosses x = 0.9 at z = 0.3, inside the wall: in shadow, exactly 0.
  EXPECT_EQ(pixelOf({0.3, 0.0, 0.0})[0], 0.0f);
  EXPECT_EQ(pixelOf({0.3, 0.0, 0.0})[3], 1.0f);
  // (0.3, 0.6, 0) → crosses x = 0.9 at y = 0.3, beside the wall: lit, albedo/π · I cos θ / d²
  // = 0.5/π · 0.408 / 2.16 (2 % for the pixel footprint: the pixel is not centred on the point).
  double lit = 0.5 / M_PI * (0.6 / std::sqrt(2.16)) / 2.16;
  EXPECT_NEAR(pixelOf({0.3, 0.6, 0.0})[0], lit, 0.02 * lit);
}

TEST(SynthRayTracer, RejectsInconsistentScenes) {
  SynthScene scene = floorScene(0.5f);
  scene.mesh.indices[4] = 17;
  Result<std::unique_ptr<RayTracer>> tracer = RayTracer::create(scene);
  ASSERT_FALSE(tracer.isOk());
  EXPECT_NE(tracer.status().message().find("indices[4]"), std::string::npos) << tracer.status().message();
  scene = floorScene(0.5f);
  scene.materials.clear();
  EXPECT_FALSE(RayTracer::create(scene).isOk());
  scene = floorScene(0.5f);
  scene.mesh.normals.pop_back();
  EXPECT_FALSE(RayTracer::create(scene).isOk());
}

TEST(SynthRayTracer, BuiltInScenesRenderWithEnvironmentWithoutNaN) {
  for (SynthScene scene : {makeChessScene(SceneDetail{24, 12}), makeSphereScene(SceneDetail{24, 12}),
                           makeTorusScene(SceneDetail{24, 12}), makeMirrorScene(SceneDetail{24, 12})}) {
    CameraRig rig;
    rig.target = {scene.bounds_centre.x, scene.bounds_centre.y, scene.bounds_centre.z};
    rig.object_radius = scene.bounds_radius;
    rig.width = rig.height = 24;
    Result<std::unique_ptr<RayTracer>> tracer = RayTracer::create(scene);
    ASSERT_TRUE(tracer.isOk()) << tracer.status().toString();
    RenderStats stats;
    RenderOptions options;
    options.samples_per_pixel = 4;
    Result<Image> image = tracer.value()->render(fibonacciHemisphereCameras(rig, 3)[1], options, &stats);
    ASSERT_TRUE(image.isOk());
    double sum = 0;
    for (float v : image.value().rgba) {
      ASSERT_TRUE(std::isfinite(v)) << scene.name;
      ASSERT_GE(v, 0.0f) << scene.name;
      sum += v;
    }
    EXPECT_GT(sum, 0.0) << scene.name;
    EXPECT_EQ(stats.camera_rays, 24u * 24u * 4u);
    EXPECT_GT(stats.shadow_rays, 0u);
  }
}

}  // namespace
}  // namespace lfm

// The capture options that make synthetic captures exercise rate–distortion: high-spp test
// references, albedo scaling, opaque background, sensor noise, JPEG, test size, and the rough,
// textured, photo and mirror scenes.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "offline/capture/cameras_nerf.h"
#include "offline/capture/image.h"
#include "offline/capture/image_error.h"
#include "offline/capture/mesh_loader.h"
#include "offline/synth/synth_dataset.h"
#include "offline/synth/synth_scenes.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("lfm_synth_capture_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Image loadOrDie(const fs::path& path) {
  Result<Image> image = loadImage(path.string());
  EXPECT_TRUE(image.isOk()) << image.status().toString();
  return image.isOk() ? image.value() : Image{};
}

// A small capture: 32 × 32, few views, few samples.
SynthDatasetOptions smallCapture(const std::string& scene) {
  SynthDatasetOptions o;
  o.scene = scene;
  o.train_views = 3;
  o.test_views = 2;
  o.width = o.height = 32;
  o.samples_per_pixel = 4;
  o.test_samples_per_pixel = 4;
  o.quiet = true;
  return o;
}

void writeOrDie(const fs::path& dir, const SynthDatasetOptions& options) {
  Result<SynthDatasetReport> report = writeSynthDataset(dir.string(), options);
  ASSERT_TRUE(report.isOk()) << report.status().toString();
}

Image renderOrDie(const SynthScene& scene, const RenderOptions& render, uint32_t size = 32) {
  SynthDatasetOptions o;
  o.width = o.height = size;
  Camera camera = layoutCameras(synthCameraRig(scene, o), CameraLayout::Hemisphere, 4)[1];
  Result<std::unique_ptr<RayTracer>> tracer = RayTracer::create(scene);
  EXPECT_TRUE(tracer.isOk()) << tracer.status().toString();
  Result<Image> image = tracer.value()->render(camera, render);
  EXPECT_TRUE(image.isOk()) << image.status().toString();
  return image.isOk() ? image.value() : Image{};
}

TEST(SynthCapture, AlbedoScaleScalesDiffuseRadianceLinearly) {
  SynthScene scene = makeRoughScene(SceneDetail{16, 12});
  scene.materials[0].a.specular = 0.0f;  // exactly Lambertian: radiance ∝ albedo
  RenderOptions render;
  render.samples_per_pixel = 4;
  Image one = renderOrDie(scene, render);
  ASSERT_TRUE(scaleAlbedo(&scene, 4.0f).isOk());
  Image four = renderOrDie(scene, render);
  ASSERT_EQ(one.rgba.size(), four.rgba.size());
  // The sampling decisions do not depend on the albedo of a pure Lambertian surface, so the same
  // seed draws the same paths and only the float rounding of the products differs (1e-5).
  double sum_one = 0, sum_four = 0;
  for (size_t i = 0; i < one.rgba.size(); i += 4) {
    EXPECT_EQ(one.rgba[i + 3], four.rgba[i + 3]);  // coverage unchanged
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(four.rgba[i + c], 4.0f * one.rgba[i + c], 1e-5f * (1.0f + four.rgba[i + c]));
      sum_one += one.rgba[i + c], sum_four += four.rgba[i + c];
    }
  }
  EXPECT_GT(sum_one, 0.0);
  EXPECT_NEAR(sum_four / sum_one, 4.0, 1e-4);
}

TEST(SynthCapture, AlbedoScaleRefusesUnphysicalAlbedo) {
  SynthScene rough = makeRoughScene(SceneDetail{8, 8});
  EXPECT_TRUE(scaleAlbedo(&rough, 16.0f).isOk());  // 0.048 × 16 = 0.77
  EXPECT_NEAR(rough.materials[0].a.base_color.r, 0.048f * 16.0f, 1e-6f);
  EXPECT_NEAR(rough.mesh.materials[0].base_color[0], 0.048f * 16.0f, 1e-6f);
  SynthScene chess = makeChessScene(SceneDetail{8, 8});
  Status refused = scaleAlbedo(&chess, 2.0f);  // ivory 0.86 × 2
  ASSERT_FALSE(refused.isOk());
  EXPECT_EQ(refused.code(), StatusCode::InvalidArgument);
  EXPECT_NE(refused.message().find("largest scale for this scene is 1.163"), std::string::npos)
      << refused.message();
  EXPECT_EQ(chess.materials[0].a.base_color.r, 0.86f);  // untouched when refused
  EXPECT_FALSE(scaleAlbedo(&chess, 0.0f).isOk());
  EXPECT_FALSE(scaleAlbedo(&chess, -1.0f).isOk());
}

TEST(SynthCapture, DatasetAlbedoScaleReachesMeshAndImages) {
  fs::path dir = freshFolder("albedo");
  SynthDatasetOptions options = smallCapture("rough");
  options.detail = SceneDetail{16, 12};
  options.albedo_scale = 16.0f;
  writeOrDie(dir, options);
  Result<TriangleMesh> mesh = loadMesh((dir / "mesh.glb").string());
  ASSERT_TRUE(mesh.isOk()) << mesh.status().toString();
  EXPECT_NEAR(mesh.value().materials[0].base_color[0], 0.048f * 16.0f, 1e-6f);
  options.albedo_scale = 30.0f;  // 0.048 × 30 = 1.44
  Result<SynthDatasetReport> refused = writeSynthDataset(dir.string(), options);
  ASSERT_FALSE(refused.isOk());
  EXPECT_NE(refused.status().message().find("above 1"), std::string::npos) << refused.status().message();
  fs::remove_all(dir);
}

TEST(SynthCapture, BackgroundGivesAlphaOneEverywhereInTrainingViewsOnly) {
  fs::path dir = freshFolder("background");
  SynthDatasetOptions options = smallCapture("sphere");
  options.detail = SceneDetail{16, 8};
  options.background = true;
  writeOrDie(dir, options);
  Image train = loadOrDie(dir / "train" / "r_0.png");
  ASSERT_EQ(train.width, 32u);
  double corner_light = 0;
  for (size_t i = 0; i < train.rgba.size(); i += 4) ASSERT_EQ(train.rgba[i + 3], 1.0f) << "pixel " << i / 4;
  for (int c = 0; c < 3; ++c) corner_light += train.pixel(0, 0)[c];
  EXPECT_GT(corner_light, 0.01);  // the sky, not black
  // Test views are the references: alpha = coverage still.
  Image test = loadOrDie(dir / "test" / "r_0.png");
  EXPECT_EQ(test.pixel(0, 0)[3], 0.0f);
  EXPECT_EQ(test.pixel(16, 16)[3], 1.0f);
  fs::remove_all(dir);
}

TEST(SynthCapture, NoiseIsSeededAndHasTheRequestedSigma) {
  fs::path clean = freshFolder("noise_clean"), a = freshFolder("noise_a"), b = freshFolder("noise_b");
  SynthDatasetOptions options = smallCapture("textured");
  options.detail = SceneDetail{16, 8};
  options.width = options.height = 64;
  options.background = true;  // every pixel gets noise
  writeOrDie(clean, options);
  const float kSigma = 3.0f;
  options.noise_sigma = kSigma;
  writeOrDie(a, options);
  options.threads = 1;  // the noise does not depend on the thread count either
  writeOrDie(b, options);
  double sum2 = 0;
  uint64_t count = 0;
  for (uint32_t v = 0; v < options.train_views; ++v) {
    const std::string name = "r_" + std::to_string(v) + ".png";
    EXPECT_EQ(fileBytes(a / "train" / name), fileBytes(b / "train" / name)) << name;
    Rgba8Image noisy = toSrgb8(loadOrDie(a / "train" / name)), plain = toSrgb8(loadOrDie(clean / "train" / name));
    for (size_t i = 0; i < noisy.pixels.size(); ++i) {
      if (i % 4 == 3) {
        EXPECT_EQ(noisy.pixels[i], 255);
        continue;
      }
      if (plain.pixels[i] < 12 || plain.pixels[i] > 243) continue;  // clamping would shrink the spread
      double d = double(noisy.pixels[i]) - double(plain.pixels[i]);
      sum2 += d * d, ++count;
    }
  }
  // Both images are rounded: the difference has variance σ² + (about 1/6 from two roundings).
  // 3 views × ~12k samples: the estimate of σ is good to ~1 %; 5 % allows the rounding model.
  ASSERT_GT(count, 10000u);
  EXPECT_NEAR(std::sqrt(sum2 / double(count)), std::sqrt(kSigma * kSigma + 1.0 / 6.0), 0.05 * kSigma);
  // Test views get no noise.
  EXPECT_EQ(fileBytes(a / "test" / "r_0.png"), fileBytes(clean / "test" / "r_0.png"));
  for (const fs::path& dir : {clean, a, b}) fs::remove_all(dir);
}

// Pooled PSNR of dir's test views against the reference dir's.
double testViewPsnr(const fs::path& dir, const fs::path& reference, uint32_t views) {
  ImageErrorSums sums;
  for (uint32_t v = 0; v < views; ++v) {
    const std::string name = "r_" + std::to_string(v) + ".png";
    Result<ImageErrorSums> s = foregroundError(loadOrDie(dir / "test" / name), loadOrDie(reference / "test" / name));
    EXPECT_TRUE(s.isOk()) << s.status().toString();
    if (s.isOk()) sums += s.value();
  }
  return psnrDb(sums);
}

TEST(SynthCapture, TestSppLowersTestViewNoiseAndLeavesTrainingViewsAlone) {
  fs::path low = freshFolder("spp_low"), high = freshFolder("spp_high"), best = freshFolder("spp_best");
  SynthDatasetOptions options = smallCapture("chess");
  options.detail = SceneDetail{24, 12};
  options.test_samples_per_pixel = 4;
  writeOrDie(low, options);
  options.test_samples_per_pixel = 64;
  writeOrDie(high, options);
  options.test_samples_per_pixel = 1024;
  writeOrDie(best, options);
  for (uint32_t v = 0; v < options.train_views; ++v) {
    const std::string name = "r_" + std::to_string(v) + ".png";
    EXPECT_EQ(fileBytes(low / "train" / name), fileBytes(best / "train" / name)) << name;
  }
  // Monte Carlo variance falls as 1/spp: 16× the samples is 12 dB less noise (less where the
  // 1024-spp reference's own noise and 8-bit rounding start to count). At least 8 dB.
  double psnr_low = testViewPsnr(low, best, options.test_views), psnr_high = testViewPsnr(high, best, options.test_views);
  EXPECT_GT(psnr_high, psnr_low + 8.0) << psnr_low << " dB at 4 spp, " << psnr_high << " dB at 64 spp";
  for (const fs::path& dir : {low, high, best}) fs::remove_all(dir);
}

TEST(SynthCapture, TestSizeAppliesToTestViewsOnly) {
  fs::path dir = freshFolder("test_size");
  SynthDatasetOptions options = smallCapture("torus");
  options.detail = SceneDetail{16, 8};
  options.width = 40, options.height = 30;
  options.test_width = 20, options.test_height = 15;
  writeOrDie(dir, options);
  Result<std::vector<CaptureFrame>> test = loadNerfTransforms((dir / "transforms_test.json").string());
  ASSERT_TRUE(test.isOk()) << test.status().toString();
  ASSERT_EQ(test.value().size(), 2u);
  EXPECT_EQ(test.value()[0].camera.intrinsics.width, 20u);
  EXPECT_EQ(test.value()[0].camera.intrinsics.height, 15u);
  EXPECT_EQ(loadOrDie(dir / "test" / "r_1.png").width, 20u);
  EXPECT_EQ(loadOrDie(dir / "train" / "r_0.png").height, 30u);
  options.test_width = 0;  // half a size is refused
  EXPECT_FALSE(writeSynthDataset(dir.string(), options).isOk());
  fs::remove_all(dir);
}

TEST(SynthCapture, JpegTrainingViewsNeedTheBackgroundAndLoadBack) {
  fs::path dir = freshFolder("jpeg");
  SynthDatasetOptions options = smallCapture("textured");
  options.detail = SceneDetail{16, 8};
  options.format = ImageFormat::Jpeg;
  Result<SynthDatasetReport> refused = writeSynthDataset(dir.string(), options);
  ASSERT_FALSE(refused.isOk());
  EXPECT_NE(refused.status().message().find("background"), std::string::npos);
  options.background = true;
  writeOrDie(dir, options);
  Result<std::vector<CaptureFrame>> train = loadNerfTransforms((dir / "transforms_train.json").string());
  ASSERT_TRUE(train.isOk()) << train.status().toString();
  EXPECT_EQ(fs::path(train.value()[0].image_path).filename(), "r_0.jpg");
  Image jpeg = loadOrDie(train.value()[0].image_path);
  EXPECT_EQ(jpeg.width, 32u);
  EXPECT_EQ(jpeg.pixel(0, 0)[3], 1.0f);
  EXPECT_TRUE(fs::exists(dir / "test" / "r_0.png"));  // references stay PNG
  fs::remove_all(dir);
}

TEST(SynthCapture, NewScenesHaveTheAdvertisedMeshes) {
  SynthScene rough = makeRoughScene();
  EXPECT_EQ(rough.mesh.triangleCount(), 9216u);
  SynthScene textured = makeTexturedScene();
  EXPECT_EQ(textured.mesh.triangleCount(), 3968u);
  SynthScene photo = makePhotoScene();
  EXPECT_GE(photo.mesh.triangleCount(), 12000u);
  EXPECT_LE(photo.mesh.triangleCount(), 18000u);
  for (const SynthScene* scene : {&rough, &textured, &photo}) {
    EXPECT_TRUE(validateSynthScene(*scene).isOk()) << scene->name;
    // Outward: the enclosed volume (divergence theorem over the oriented triangles) is positive.
    const TriangleMesh& m = scene->mesh;
    double volume6 = 0;
    for (uint32_t t = 0; t < m.triangleCount(); ++t) {
      const float* p[3];
      for (int c = 0; c < 3; ++c) p[c] = &m.positions[3 * m.indices[3 * t + c]];
      volume6 += p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) - p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                 p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
    }
    EXPECT_GT(volume6, 0.0) << scene->name;
    EXPECT_GT(scene->bounds_radius, 0.8f) << scene->name;
    EXPECT_LT(scene->bounds_radius, 1.6f) << scene->name;
  }
  // The rough material is dark enough that 16× is still physical.
  EXPECT_LT(rough.materials[0].a.base_color.r * 16.0f, 1.0f);
  EXPECT_GT(rough.materials[0].a.base_color.r, 0.03f);
  EXPECT_LT(rough.materials[0].a.base_color.r, 0.06f);
}

// Each directed edge once and its reverse once: closed, manifold, consistently wound.
bool isClosedManifold(const TriangleMesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (uint32_t t = 0; t < m.triangleCount(); ++t) {
    for (int c = 0; c < 3; ++c) ++directed[{m.indices[3 * t + c], m.indices[3 * t + (c + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) return false;
  }
  return !directed.empty();
}

TEST(SynthCapture, MirrorSceneIsAClosedDeterministicMirrorVase) {
  SynthScene mirror = makeMirrorScene(), again = makeMirrorScene();
  EXPECT_EQ(mirror.mesh.triangleCount(), 7296u);
  EXPECT_TRUE(validateSynthScene(mirror).isOk());
  EXPECT_TRUE(isClosedManifold(mirror.mesh));
  EXPECT_TRUE(isClosedManifold(makeSphereScene().mesh));  // the check passes on a known closed mesh
  TriangleMesh open = mirror.mesh;
  open.indices.resize(open.indices.size() - 3);
  EXPECT_FALSE(isClosedManifold(open));  // and can fail
  // Deterministic to the bit, and what makeNamedScene("mirror") builds.
  Result<SynthScene> named = makeNamedScene("mirror");
  ASSERT_TRUE(named.isOk()) << named.status().toString();
  for (const SynthScene* other : {&again, &named.value()}) {
    EXPECT_EQ(mirror.mesh.positions, other->mesh.positions);
    EXPECT_EQ(mirror.mesh.normals, other->mesh.normals);
    EXPECT_EQ(mirror.mesh.indices, other->mesh.indices);
    EXPECT_EQ(mirror.lights.environment.table, other->lights.environment.table);
  }
  // Outward, unit normals, about 2 units tall on z = 0, and not a sphere: the distance from the
  // centre varies by more than a factor of 1.5 over the vertices (1.93; a sphere's is 1).
  const TriangleMesh& m = mirror.mesh;
  double volume6 = 0;
  for (uint32_t t = 0; t < m.triangleCount(); ++t) {
    glm::dvec3 p[3];
    for (int c = 0; c < 3; ++c) p[c] = glm::dvec3(glm::make_vec3(&m.positions[3 * m.indices[3 * t + c]]));
    volume6 += glm::dot(p[0], glm::cross(p[1], p[2]));
  }
  EXPECT_GT(volume6, 0.0);
  float near = INFINITY, far = 0, lowest = INFINITY, highest = -INFINITY;
  for (uint32_t v = 0; v < m.vertexCount(); ++v) {
    glm::vec3 p = glm::make_vec3(&m.positions[3 * v]);
    EXPECT_NEAR(glm::length(glm::make_vec3(&m.normals[3 * v])), 1.0f, 1e-5f);
    float distance = glm::length(p - mirror.bounds_centre);
    near = std::min(near, distance), far = std::max(far, distance);
    lowest = std::min(lowest, p.z), highest = std::max(highest, p.z);
  }
  EXPECT_GT(far / near, 1.5f);
  EXPECT_NEAR(lowest, 0.0f, 0.01f);   // and its foot by 0.002
  EXPECT_NEAR(highest, 2.0f, 0.01f);  // the spline's lid overshoots its control points by 0.002
  EXPECT_GT(mirror.bounds_radius, 0.8f);
  EXPECT_LT(mirror.bounds_radius, 1.6f);
  // A mirror: metal at the smallest roughness the BSDF allows, lit by the skyline.
  ASSERT_EQ(mirror.materials.size(), 1u);
  EXPECT_EQ(mirror.materials[0].a.metallic, 1.0f);
  EXPECT_EQ(mirror.materials[0].a.roughness, kMinRoughness);
  EXPECT_TRUE(mirror.lights.environment.skyline.has_value());
  EXPECT_FALSE(mirror.lights.environment.sky.has_value());
}

glm::vec3 directionAt(float azimuth_deg, float elevation_deg) {
  float a = glm::radians(azimuth_deg), e = glm::radians(elevation_deg);
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

float luminanceOf(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// Steps of more than 0.05 in luminance between neighbouring samples along a path of directions.
int edgesAlong(const SkylineDescriptor& skyline, const std::vector<glm::vec3>& path) {
  int edges = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    edges += std::abs(luminanceOf(skylineRadiance(skyline, path[i])) -
                      luminanceOf(skylineRadiance(skyline, path[i - 1]))) > 0.05f;
  }
  return edges;
}

TEST(SynthCapture, SkylineEnvironmentHasSharpEdgesAtSeveralScales) {
  SkylineDescriptor skyline;
  std::vector<glm::vec3> windows, panels, frame, floor, smooth_sky;
  for (int i = 0; i < 7200; ++i) {  // around the horizon at 0.05° steps
    windows.push_back(directionAt(0.05f * float(i), 4.0f));
    panels.push_back(directionAt(0.05f * float(i), 40.0f));
    frame.push_back(directionAt(0.05f * float(i), 75.0f));
    floor.push_back(directionAt(0.05f * float(i), -40.0f));
  }
  for (int i = 0; i < 1000; ++i) smooth_sky.push_back(directionAt(15.0f, 63.0f + 0.006f * float(i)));  // 63° … 69°
  // Windows of pitch 1.5° on ~33 of 40 buildings of 9°: two edges per window, ~5 windows per
  // building: well over 100 edges; building sides add two each.
  EXPECT_GT(edgesAlong(skyline, windows), 200);
  // At 40° the red, green, blue and striped panels cross the sweep: two edges each, and ~20
  // across the stripes (20° at a pitch of 2°).
  int panel_edges = edgesAlong(skyline, panels);
  EXPECT_GE(panel_edges, 20);
  EXPECT_LT(panel_edges, 40);
  // At 75° the sweep crosses the skylight frame's 12 meridian bars: 24 edges.
  EXPECT_EQ(edgesAlong(skyline, frame), 24);
  // The checkered floor 40° down is a circle of radius 1.19 units on it, crossing about
  // 4 · 1.19 / 0.35 ≈ 14 cell lines in x and as many in y: ~27 edges.
  EXPECT_GT(edgesAlong(skyline, floor), 20);
  // Between the panels and the frame's bars the sky is the smooth gradient: no edges.
  EXPECT_EQ(edgesAlong(skyline, smooth_sky), 0);
  // The sun of the sky descriptor is still there.
  EXPECT_GT(luminanceOf(skylineRadiance(skyline, glm::normalize(skyline.sky.sun_direction))), 10.0f);
  // Deterministic, and the seed moves the buildings.
  SkylineDescriptor reseeded = skyline;
  reseeded.seed = 8;
  int differ = 0;
  for (const glm::vec3& d : windows) {
    EXPECT_EQ(skylineRadiance(skyline, d), skylineRadiance(SkylineDescriptor{}, d));
    differ += skylineRadiance(skyline, d) != skylineRadiance(reseeded, d);
  }
  EXPECT_GT(differ, 1000);
}

// Variance of the 4-neighbour Laplacian of the sRGB-encoded luminance over pixels whose
// neighbourhood is fully covered (the silhouette's edge is no reflection).
double laplacianVarianceOverObject(const Image& image) {
  auto encoded = [&](uint32_t x, uint32_t y) {
    const float* p = image.pixel(x, y);
    return double(linearToSrgb(std::clamp(luminanceOf(glm::vec3(p[0], p[1], p[2])), 0.0f, 1.0f)));
  };
  double sum = 0, sum2 = 0;
  uint64_t count = 0;
  for (uint32_t y = 1; y + 1 < image.height; ++y) {
    for (uint32_t x = 1; x + 1 < image.width; ++x) {
      bool covered = true;
      for (auto [dx, dy] : {std::pair{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        covered = covered && image.pixel(x + dx, y + dy)[3] == 1.0f;
      }
      if (!covered) continue;
      double l = encoded(x + 1, y) + encoded(x - 1, y) + encoded(x, y + 1) + encoded(x, y - 1) - 4 * encoded(x, y);
      sum += l, sum2 += l * l, ++count;
    }
  }
  EXPECT_GT(count, 500u);
  return count ? sum2 / double(count) - (sum / double(count)) * (sum / double(count)) : 0.0;
}

TEST(SynthCapture, MirrorReflectionsHaveFineStructureTheSmoothSkyLacks) {
  // A held-out view (as lfmsynth draws test views) at 96², 64 spp: sampling noise is small
  // next to the reflections' edges.
  RenderOptions render;
  render.samples_per_pixel = 64;
  render.view_index = 64;
  auto heldOut = [&](const SynthScene& scene) {
    SynthDatasetOptions o;
    o.width = o.height = 96;
    CameraRig rig = synthCameraRig(scene, o);
    std::vector<Camera> train = layoutCameras(rig, CameraLayout::Hemisphere, 64);
    NovelViewOptions novel;
    novel.count = 1;
    Camera camera = randomNovelCameras(rig, novel, train)[0];
    Result<std::unique_ptr<RayTracer>> tracer = RayTracer::create(scene);
    EXPECT_TRUE(tracer.isOk()) << tracer.status().toString();
    Result<Image> image = tracer.value()->render(camera, render);
    EXPECT_TRUE(image.isOk()) << image.status().toString();
    return image.isOk() ? image.value() : Image{};
  };
  SynthScene mirror = makeMirrorScene();
  SynthScene smooth_sky = mirror;  // the same vase and material under defaultLights' sky
  smooth_sky.lights = defaultLights(mirror.bounds_centre, mirror.bounds_radius);
  double detailed = laplacianVarianceOverObject(heldOut(mirror));
  double plain = laplacianVarianceOverObject(heldOut(smooth_sky));
  double sphere = laplacianVarianceOverObject(heldOut(makeSphereScene()));
  // Measured (deterministic: fixed seed and view): skyline 0.072, the same vase under the smooth
  // sky 0.031, the sphere 0.0066. The sphere is what the issue found too smooth: 5× its figure
  // (11× measured) says the reflections carry far more fine structure. The same vase under the
  // smooth sky already has edges of its own (the horizon line, the key light's highlight, the
  // flutes' self-occlusion), so the environment's own share is the ratio to it: 2.3× measured,
  // 1.5× required.
  EXPECT_GT(detailed, 1.5 * plain) << detailed << " against " << plain << " under the smooth sky";
  EXPECT_GT(detailed, 5.0 * sphere) << detailed << " against the sphere's " << sphere;
}

TEST(SynthCapture, MultiscalePatternVariesAtTheFinestScale) {
  SurfaceMaterial m;
  m.pattern = MaterialPattern::Multiscale;
  m.frequency = 4.0f;
  // Within one checker cell (0.25) and one stripe period (0.0625), the noise term alone still
  // varies over a few hundredths of a unit.
  float lo = 1, hi = 0;
  for (int i = 0; i < 64; ++i) {
    float t = patternWeight(m, glm::vec3(0.01f + 0.0005f * float(i), 0.1f, 0.0f));
    EXPECT_GE(t, 0.0f);
    EXPECT_LE(t, 1.0f);
    lo = std::min(lo, t), hi = std::max(hi, t);
  }
  EXPECT_GT(hi - lo, 0.02f);
}

TEST(SynthCapture, PhotoDefaultsDescribeThePhotoLikeCapture) {
  SynthDatasetOptions photo = sceneCaptureDefaults("photo");
  EXPECT_EQ(photo.train_views, 10u);
  EXPECT_EQ(photo.width, 2832u);
  EXPECT_EQ(photo.height, 2128u);
  EXPECT_EQ(photo.test_width, 708u);
  EXPECT_EQ(photo.test_height, 532u);
  EXPECT_TRUE(photo.background);
  EXPECT_GT(photo.noise_sigma, 0.0f);
  EXPECT_EQ(photo.format, ImageFormat::Jpeg);
  EXPECT_EQ(photo.test_views, 4u);
  SynthDatasetOptions chess = sceneCaptureDefaults("chess"), plain;
  EXPECT_EQ(chess.width, plain.width);
  EXPECT_EQ(chess.samples_per_pixel, plain.samples_per_pixel);
  EXPECT_EQ(chess.test_samples_per_pixel, kDefaultTestSamplesPerPixel);
  EXPECT_EQ(plain.test_samples_per_pixel, 0u);  // the library's default: the training spp
  EXPECT_FALSE(chess.background);
}

int runCommand(const std::string& command) {
  int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SynthCapture, CommandLineRefusesBadValuesWithExitTwo) {
  fs::path dir = freshFolder("cli");
  const std::string run = std::string(LFMSYNTH_PATH) + " --scene rough --out " + dir.string() + " ";
  // Each process start costs ~0.3 s: only the new options' refusals, each one run.
  EXPECT_EQ(runCommand(run + "--noise -1"), 2);
  EXPECT_EQ(runCommand(run + "--test-size 0x5"), 2);
  EXPECT_EQ(runCommand(run + "--format gif"), 2);
  EXPECT_EQ(runCommand(run + "--format jpg"), 2);  // without --background
  EXPECT_EQ(runCommand(run + "--albedo-scale 30 --views 1 --test-views 0 --size 8x8 --spp 1 --quiet"), 2);
  EXPECT_FALSE(fs::exists(dir / "train"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lfm

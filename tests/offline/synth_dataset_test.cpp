#include "offline/synth/synth_dataset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "offline/capture/cameras_nerf.h"
#include "offline/capture/image.h"
#include "offline/capture/mesh_loader.h"
#include "offline/synth/synth_scenes.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("lfm_synth_dataset_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

using Triangle = std::array<float, 9>;

// Triangles as position triples, each rotated to start at its smallest corner (keeping the
// winding), then sorted: equal lists mean the same oriented triangles whatever the vertex order.
std::vector<Triangle> canonicalTriangles(const TriangleMesh& m) {
  std::vector<Triangle> out;
  for (uint32_t t = 0; t < m.triangleCount(); ++t) {
    std::array<std::array<float, 3>, 3> c;
    for (int k = 0; k < 3; ++k) {
      for (int a = 0; a < 3; ++a) c[k][a] = m.positions[3 * m.indices[3 * t + k] + a];
    }
    int first = int(std::min_element(c.begin(), c.end()) - c.begin());
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      for (int a = 0; a < 3; ++a) tri[3 * k + a] = c[(first + k) % 3][a];
    }
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expectSameCamera(const Camera& a, const Camera& b) {
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(a.rotation[i], b.rotation[i], 1e-9);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.position[i], b.position[i], 1e-9);
  EXPECT_EQ(a.intrinsics.width, b.intrinsics.width);
  EXPECT_EQ(a.intrinsics.height, b.intrinsics.height);
  EXPECT_NEAR(a.intrinsics.fx, b.intrinsics.fx, 1e-9);
  EXPECT_NEAR(a.intrinsics.fy, b.intrinsics.fy, 1e-9);
  EXPECT_NEAR(a.intrinsics.cx, b.intrinsics.cx, 1e-9);
  EXPECT_NEAR(a.intrinsics.cy, b.intrinsics.cy, 1e-9);
}

TEST(SynthDataset, WritesNerfLayoutThatReadsBack) {
  fs::path dir = freshFolder("roundtrip");
  SynthScene scene = makeSphereScene(SceneDetail{24, 12});
  SynthDatasetOptions options;
  options.train_views = 8;
  options.test_views = 3;
  options.width = options.height = 32;
  options.samples_per_pixel = 4;
  std::vector<std::string> progress;
  const SynthProgress record = [&progress](const std::string& split, size_t done, size_t total) {
    progress.push_back(split + " " + std::to_string(done) + "/" + std::to_string(total));
  };
  Result<SynthDatasetReport> report = writeSynthDatasetForScene(dir.string(), scene, options, record);
  ASSERT_TRUE(report.isOk()) << report.status().toString();
  EXPECT_EQ(report.value().views, 11u);
  EXPECT_GT(report.value().rays.totalRays(), 11u * 32u * 32u * 4u - 1u);
  ASSERT_EQ(progress.size(), 13u);  // each split's start, then one call per view written
  EXPECT_EQ(progress.front(), "train 0/8");
  EXPECT_EQ(progress[8], "train 8/8");
  EXPECT_EQ(progress[9], "test 0/3");
  EXPECT_EQ(progress.back(), "test 3/3");

  // Cameras: exactly the layout's, to double precision through the JSON.
  Result<std::vector<CaptureFrame>> train = loadNerfTransforms((dir / "transforms_train.json").string());
  ASSERT_TRUE(train.isOk()) << train.status().toString();
  std::vector<Camera> expected = layoutCameras(synthCameraRig(scene, options), options.layout, 8);
  ASSERT_EQ(train.value().size(), 8u);
  for (size_t i = 0; i < 8; ++i) expectSameCamera(train.value()[i].camera, expected[i]);
  Result<std::vector<CaptureFrame>> test = loadNerfTransforms((dir / "transforms_test.json").string());
  ASSERT_TRUE(test.isOk()) << test.status().toString();
  ASSERT_EQ(test.value().size(), 3u);
  for (const CaptureFrame& t : test.value()) {
    for (const Camera& c : expected) EXPECT_NE(t.camera.position, c.position);
  }

  // Images: right size; the sphere covers the centre, the corners are transparent.
  for (const CaptureFrame& frame : train.value()) {
    EXPECT_EQ(fs::path(frame.image_path).parent_path().filename(), "train");
    Result<Image> image = loadImage(frame.image_path);
    ASSERT_TRUE(image.isOk()) << image.status().toString();
    ASSERT_EQ(image.value().width, 32u);
    ASSERT_EQ(image.value().height, 32u);
    EXPECT_EQ(image.value().pixel(16, 16)[3], 1.0f);
    EXPECT_EQ(image.value().pixel(0, 0)[3], 0.0f);
    EXPECT_GT(image.value().pixel(16, 16)[0], 0.0f);
  }
  EXPECT_TRUE(fs::exists(dir / "test" / "r_2.png"));

  // Mesh: the same oriented triangles (float positions survive glTF exactly).
  Result<TriangleMesh> mesh = loadMesh((dir / "mesh.glb").string());
  ASSERT_TRUE(mesh.isOk()) << mesh.status().toString();
  EXPECT_EQ(mesh.value().triangleCount(), scene.mesh.triangleCount());
  EXPECT_TRUE(canonicalTriangles(mesh.value()) == canonicalTriangles(scene.mesh));
  ASSERT_FALSE(mesh.value().materials.empty());
  EXPECT_FLOAT_EQ(mesh.value().materials[0].metallic, 1.0f);
  fs::remove_all(dir);
}

TEST(SynthDataset, QuietWritesNoProgress) {
  fs::path dir = freshFolder("quiet");
  SynthDatasetOptions options;
  options.scene = "torus";
  options.train_views = 2;
  options.test_views = 1;
  options.width = options.height = 16;
  options.samples_per_pixel = 1;
  options.quiet = true;
  size_t calls = 0;
  const SynthProgress count = [&calls](const std::string&, size_t, size_t) { ++calls; };
  Result<SynthDatasetReport> report = writeSynthDataset(dir.string(), options, count);
  ASSERT_TRUE(report.isOk()) << report.status().toString();
  EXPECT_EQ(calls, 0u);  // quiet
  options.scene = (dir / "missing.glb").string();
  EXPECT_FALSE(writeSynthDataset(dir.string(), options, count).isOk());
  fs::remove_all(dir);
}

int runCommand(const std::string& command) {
  int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SynthDataset, CommandLineExitCodes) {
  fs::path dir = freshFolder("cli");
  std::string tool = LFMSYNTH_PATH;
  // Each process start costs ~0.3 s (shared libraries), so only a few are run.
  EXPECT_EQ(runCommand(tool + " --help"), 0);
  EXPECT_EQ(runCommand(tool + " --scene chess"), 2);  // no --out
  EXPECT_EQ(runCommand(tool + " --out " + dir.string() + " --frobnicate 1"), 2);
  EXPECT_EQ(runCommand(tool + " --scene chess --out " + dir.string() +
                       " --views 2 --test-views 1 --size 16x12 --spp 1 --quiet"),
            0);
  EXPECT_TRUE(fs::exists(dir / "transforms_test.json"));
  EXPECT_TRUE(fs::exists(dir / "train" / "r_1.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lfm

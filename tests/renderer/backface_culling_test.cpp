// Back-face culling (FrameSettings::back_face_culling): a closed, outward-wound mesh renders the
// same with and without it, in every mode (but for silhouette depth ties); an open mesh, or an eye inside the box,
// is never culled; and the front face is the one counter-clockwise seen from outside (Always
// culling keeps what faces the eye and removes what faces away). Validation layers on throughout.

#include <gtest/gtest.h>

#include <array>

#include "lfmformat/mesh_closure.h"
#include "renderer/culling_compare.h"
#include "renderer/render_test_scenes.h"
#include "renderer/renderer.h"
#include "renderer/vulkan_test_env.h"

namespace lfm::render_testing {
namespace {

using renderer::BackFaceCulling;
using renderer::FrameImages;
using renderer::FrameSettings;

constexpr uint32_t kSize = 96;
// Of the covered pixels, those culling may change (silhouette depth ties; see the first test).
constexpr double kSilhouetteTieFraction = 0.002;

void backFaceCulling(FrameSettings& settings, bool on) {
  settings.back_face_culling = on ? BackFaceCulling::WhereSafe : BackFaceCulling::Off;
}

size_t coveredPixels(const FrameImages& frame) {
  size_t covered = 0;
  for (size_t p = 3; p < frame.output.size(); p += 4) covered += frame.output[p] > 0;
  return covered;
}

LfmFile closedSphere() {
  LfmFile file = makeLumpySphere();
  file.geometry.closed_oriented = analyseClosure(file.geometry).closed_oriented;
  return file;
}

Result<FrameImages> renderFrom(renderer::Renderer& r, const std::array<double, 3>& eye, BackFaceCulling culling) {
  FrameSettings settings;
  settings.back_face_culling = culling;
  return r.render(toViewCamera(cameraLookingAtOrigin(eye, kSize)), settings);
}

// Back faces of a closed mesh lie behind its front faces from any eye outside it, so culling
// them removes only fragments the depth test discards, but for one case: at a silhouette pixel
// (where a front and a back triangle share an edge) the back face's interpolated depth can round
// to no more than the front face's, and unculled it wins there (LESS_OR_EQUAL, then EQUAL in the
// term passes); culled, the pixel shows the front face, as the ray-traced reference does.
// Measured: chess's 8 test views (lfmsynth, 128²) 3 of 31,096 covered pixels, ≤ 5 sRGB steps;
// this sphere, none. The bound, 0.2 % of the covered pixels, is 20 times chess's rate; a wrong
// front face would change nearly every pixel (and FrontFacesAreCounterClockwiseSeenFromOutside
// shows that the cull mode takes effect). The sphere is lumpy (non-convex), so some
// front faces are hidden too and the depth test still has work.
TEST_F(VulkanTest, ClosedMeshRendersTheSameWithBackFacesCulled) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  const LfmFile file = closedSphere();
  ASSERT_TRUE(file.geometry.closed_oriented) << analyseClosure(file.geometry).reason;
  ASSERT_TRUE(renderer_->loadScene(file).isOk());
  for (const auto& eye : {std::array<double, 3>{2.5, 1.0, 3.0}, std::array<double, 3>{-3.0, -1.0, -1.5},
                          std::array<double, 3>{0.5, -0.3, -3.5}}) {
    SCOPED_TRACE("eye " + std::to_string(eye[0]) + ", " + std::to_string(eye[1]) + ", " + std::to_string(eye[2]));
    expectCullingChangesNoPixel(
        *renderer_, toViewCamera(cameraLookingAtOrigin(eye, kSize)), backFaceCulling,
        [](const FrameImages& culled, const FrameImages& unculled) {
          EXPECT_TRUE(culled.back_faces_culled);
          EXPECT_FALSE(unculled.back_faces_culled);
          EXPECT_GT(coveredPixels(culled), kSize * kSize / 10) << "the sphere fills the view";
        },
        kSilhouetteTieFraction);
  }
}

// Without the file's flag nothing is culled, whatever the mesh: the wavy grid is open (its back
// is visible from below), and the sphere unflagged is treated as any unflagged file.
TEST_F(VulkanTest, MeshWithoutTheFlagIsNeverCulled) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  LfmFile unflagged_sphere = makeLumpySphere();
  unflagged_sphere.geometry.closed_oriented = false;
  for (const LfmFile& file : {makeWavyGrid(), unflagged_sphere}) {
    ASSERT_FALSE(file.geometry.closed_oriented);
    ASSERT_TRUE(renderer_->loadScene(file).isOk());
    for (const auto& eye : {std::array<double, 3>{0.3, -0.5, 3.0}, std::array<double, 3>{0.3, -0.5, -3.0}}) {
      auto frame = renderFrom(*renderer_, eye, BackFaceCulling::WhereSafe);
      ASSERT_TRUE(frame.isOk()) << frame.status().toString();
      EXPECT_FALSE(frame.value().back_faces_culled);
      EXPECT_GT(coveredPixels(frame.value()), 0u);
    }
  }
}

// From inside a closed mesh its back faces are what the eye sees: the renderer must not cull
// there, and culling anyway (Always) would indeed lose the image.
TEST_F(VulkanTest, EyeInsideTheBoxTurnsCullingOff) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(closedSphere()).isOk());
  const std::array<double, 3> inside{0.2, -0.1, 0.3};
  auto safe = renderFrom(*renderer_, inside, BackFaceCulling::WhereSafe);
  auto off = renderFrom(*renderer_, inside, BackFaceCulling::Off);
  auto always = renderFrom(*renderer_, inside, BackFaceCulling::Always);
  ASSERT_TRUE(safe.isOk() && off.isOk() && always.isOk());
  EXPECT_FALSE(safe.value().back_faces_culled);
  EXPECT_TRUE(always.value().back_faces_culled);
  EXPECT_EQ(safe.value().output, off.value().output);
  EXPECT_GT(coveredPixels(off.value()), kSize * kSize / 2) << "inside, the sphere's inner side fills the view";
  EXPECT_EQ(coveredPixels(always.value()), 0u) << "every face seen from inside is a back face";
}

// The grid's triangles are all counter-clockwise seen from +z. Culled regardless of the flag,
// the view from above keeps every pixel (they face the eye: front faces) and the view from
// below loses every one: the pipeline's front face matches the file's winding through the
// projection's y flip, and the dynamic cull mode takes effect.
TEST_F(VulkanTest, FrontFacesAreCounterClockwiseSeenFromOutside) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  auto above = renderFrom(*renderer_, {0.3, -0.5, 3.0}, BackFaceCulling::Always);
  auto above_off = renderFrom(*renderer_, {0.3, -0.5, 3.0}, BackFaceCulling::Off);
  auto below = renderFrom(*renderer_, {0.3, -0.5, -3.0}, BackFaceCulling::Always);
  auto below_off = renderFrom(*renderer_, {0.3, -0.5, -3.0}, BackFaceCulling::Off);
  ASSERT_TRUE(above.isOk() && above_off.isOk() && below.isOk() && below_off.isOk());
  EXPECT_GT(coveredPixels(above_off.value()), kSize * kSize / 4);
  EXPECT_EQ(above.value().output, above_off.value().output);
  EXPECT_GT(coveredPixels(below_off.value()), kSize * kSize / 4);
  EXPECT_EQ(coveredPixels(below.value()), 0u);
}

}  // namespace
}  // namespace lfm::render_testing

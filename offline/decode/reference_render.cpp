#include "offline/decode/reference_render.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "offline/raytrace/triangle_scene.h"

namespace lfm {

namespace {

void renderRow(const ReferenceDecoder& decoder, const Camera& camera, uint32_t term_count, RTCScene scene, uint32_t row,
               Image* image) {
  const Vec3 eye{float(camera.position[0]), float(camera.position[1]), float(camera.position[2])};
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (uint32_t x = 0; x < image->width; ++x) {
    const std::array<double, 3> direction = pixelRayDirection(camera, x + 0.5, row + 0.5);
    RTCRayHit rh{};
    rh.ray.org_x = eye.x, rh.ray.org_y = eye.y, rh.ray.org_z = eye.z;
    rh.ray.dir_x = float(direction[0]), rh.ray.dir_y = float(direction[1]), rh.ray.dir_z = float(direction[2]);
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &rh);
    float* out = image->pixel(x, row);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
      out[0] = out[1] = out[2] = out[3] = 0.0f;
      continue;
    }
    // Embree's hit point is (1 − u − v) p0 + u p1 + v p2, the contract's (b1, b2).
    const Rgb rgb = decoder.evaluate(rh.hit.primID, rh.hit.u, rh.hit.v, eye, term_count);
    out[0] = rgb[0], out[1] = rgb[1], out[2] = rgb[2], out[3] = 1.0f;
  }
}

}  // namespace

Result<Image> renderReferenceView(const ReferenceDecoder& decoder, const Camera& camera, uint32_t term_count) {
  // The camera is the caller's argument, not file contents, so its faults are InvalidArgument.
  const Status intrinsics = checkIntrinsics(camera.intrinsics, "renderReferenceView: camera");
  if (!intrinsics.isOk()) return invalidArgument(intrinsics.message());
  TriangleSceneOptions options;
  options.robust = true;  // pixel centres that fall exactly on a shared edge must not slip through
  options.build_quality = RTC_BUILD_QUALITY_HIGH;
  LFM_ASSIGN_OR_RETURN(
      std::unique_ptr<TriangleScene> embree,
      TriangleScene::create(decoder.geometry().positions, decoder.geometry().indices, "renderReferenceView", options));
  Image image;
  image.width = camera.intrinsics.width;
  image.height = camera.intrinsics.height;
  image.rgba.assign(size_t(image.width) * image.height * 4, 0.0f);
  // Rows are handed out dynamically, but each pixel depends only on its own ray, so the image
  // does not depend on the schedule.
  std::atomic<uint32_t> next_row{0};
  auto work = [&] {
    for (uint32_t row = next_row++; row < image.height; row = next_row++)
      renderRow(decoder, camera, term_count, embree->scene(), row, &image);
  };
  const uint32_t thread_count = std::clamp(std::thread::hardware_concurrency(), 1u, std::max(image.height, 1u));
  std::vector<std::thread> threads;
  for (uint32_t i = 1; i < thread_count; ++i) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  LFM_RETURN_IF_ERROR(embree->status("tracing"));
  return image;
}

}  // namespace lfm

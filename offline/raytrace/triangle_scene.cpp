#include "offline/raytrace/triangle_scene.h"

#include <algorithm>

namespace lfm {

Result<std::unique_ptr<TriangleScene>> TriangleScene::create(std::span<const float> positions,
                                                             std::span<const uint32_t> indices, const std::string& who,
                                                             const TriangleSceneOptions& options) {
  std::unique_ptr<TriangleScene> out(new TriangleScene(who));
  out->device_ = rtcNewDevice("verbose=0");
  if (!out->device_) return Status(StatusCode::Internal, who + ": rtcNewDevice failed");
  rtcSetDeviceErrorFunction(out->device_, recordError, out.get());
  out->scene_ = rtcNewScene(out->device_);
  if (options.robust) rtcSetSceneFlags(out->scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(out->scene_, options.build_quality);
  // Embree allocates no buffer of zero elements; a scene without triangles is simply empty.
  if (!indices.empty()) {
    RTCGeometry mesh = rtcNewGeometry(out->device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), positions.size() / 3));
    auto* corners = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(uint32_t), indices.size() / 3));
    if (!vertices || !corners) {
      rtcReleaseGeometry(mesh);
      return Status(StatusCode::Internal, who + ": Embree could not allocate the mesh buffers");
    }
    std::copy(positions.begin(), positions.end(), vertices);
    std::copy(indices.begin(), indices.end(), corners);
    rtcCommitGeometry(mesh);
    rtcAttachGeometry(out->scene_, mesh);  // geomID 0
    rtcReleaseGeometry(mesh);
  }
  rtcCommitScene(out->scene_);
  LFM_RETURN_IF_ERROR(out->status("building the scene"));
  return out;
}

TriangleScene::~TriangleScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

Status TriangleScene::status(const std::string& step) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (first_error_.empty()) return Status::ok();
  return {StatusCode::Internal, who_ + ": " + step + ": " + first_error_};
}

void TriangleScene::recordError(void* user, RTCError code, const char* message) {
  auto* scene = static_cast<TriangleScene*>(user);
  std::lock_guard<std::mutex> lock(scene->mutex_);
  if (scene->first_error_.empty()) {
    scene->first_error_ = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
  }
}

}  // namespace lfm

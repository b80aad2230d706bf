#pragma once
// A triangle mesh in an Embree scene: the one ray-casting structure of the converter's visibility
// stage, the CPU reference renderer and the ground-truth path tracer. The mesh is geometry 0 and
// primitive ids are triangle indices, so a hit names its triangle directly.

#include <embree3/rtcore.h>

#include <memory>
#include <mutex>
#include <span>
#include <string>

#include "lfmformat/status.h"

namespace lfm {

struct TriangleSceneOptions {
  // Embree's robust traversal: a ray through a shared edge or vertex hits one of the triangles
  // meeting there (pixel centres exactly on an edge must not slip through), at some speed cost.
  bool robust = false;
  RTCBuildQuality build_quality = RTC_BUILD_QUALITY_MEDIUM;  // Embree's default
};

class TriangleScene {
 public:
  // positions: x, y, z per vertex; indices: three per triangle, each < positions.size() / 3.
  // who names the caller in error messages ("visibility: Embree error 3: ...").
  static Result<std::unique_ptr<TriangleScene>> create(std::span<const float> positions,
                                                       std::span<const uint32_t> indices, const std::string& who,
                                                       const TriangleSceneOptions& options = {});
  ~TriangleScene();
  TriangleScene(const TriangleScene&) = delete;
  TriangleScene& operator=(const TriangleScene&) = delete;

  // Safe to trace from many threads at once.
  RTCScene scene() const { return scene_; }
  // Ok unless Embree reported an error (from any thread) since creation; step says what was
  // running ("tracing"), for the message.
  Status status(const std::string& step) const;

 private:
  explicit TriangleScene(std::string who) : who_(std::move(who)) {}
  static void recordError(void* user, RTCError code, const char* message);

  std::string who_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  mutable std::mutex mutex_;
  std::string first_error_;
};

}  // namespace lfm

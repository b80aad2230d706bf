#pragma once
// Embree 3 ray tracer of the ground-truth capture generator: renders one view of a SynthScene
// from an lfm::Camera (camera.h conventions; distortion ignored) into a linear RGBA Image.
//
// DIRECT LIGHTING ONLY: each camera hit sees point lights and rectangular area lights through
// shadow rays, and the environment through multiple importance sampling (power heuristic) of
// one environment sample and one BSDF sample; the BSDF sample also picks up area lights it
// hits (MIS against light sampling). No interreflection, no emission seen by camera rays.
//
// Output pixel: alpha = coverage (fraction of the pixel's samples that hit the object);
// RGB = mean radiance of the samples that hit (straight, not premultiplied, as PNG stores
// it); pixels no sample hits are (0, 0, 0, 0). With RenderOptions::background, camera rays
// that miss see the environment instead (direct view, no lights): RGB = mean over all samples,
// alpha = 1 everywhere, as in a photograph. Deterministic for a given (seed, view_index)
// whatever the thread count: each pixel draws from its own RNG seeded by hash(seed, view, pixel).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"
#include "offline/capture/image.h"
#include "offline/capture/mesh.h"
#include "offline/synth/synth_environment.h"
#include "offline/synth/synth_materials.h"

namespace lfm {

// A scene as data. Positions are world space; textures are evaluated at world positions.
struct SynthScene {
  std::string name;
  TriangleMesh mesh;            // mesh.normals required (#V × 3, unit); its materials are what mesh.glb gets
  std::vector<float> tangents;  // #V × 3 (x axis of the shading frame), or empty: world +z projected on the plane
  std::vector<SurfaceMaterial> materials;  // indexed by mesh.material_of_triangle (or all 0); ≥ 1
  LightSet lights;
  glm::vec3 bounds_centre{0.0f};  // bounding sphere, for camera placement
  float bounds_radius = 1.0f;
};

struct RenderOptions {
  uint32_t samples_per_pixel = 16;  // a perfect square gives a jittered n × n grid; others N-rooks
  uint64_t seed = 1;
  uint32_t view_index = 0;  // part of the per-pixel RNG seed, so views get independent noise
  uint32_t threads = 0;     // 0 = std::thread::hardware_concurrency()
  bool background = false;  // misses show the environment, alpha 1 (see above)
};

struct RenderStats {
  uint64_t camera_rays = 0;
  uint64_t shadow_rays = 0;
  uint64_t bsdf_rays = 0;
  uint64_t totalRays() const { return camera_rays + shadow_rays + bsdf_rays; }
};

// Embree device + committed scene built once from a SynthScene, then rendered from many views.
// Holds a copy of what shading needs; thread-safe to render from several threads.
class RayTracer {
 public:
  // Validates the scene (array sizes, indices in range, material indices) and builds the BVH.
  static Result<std::unique_ptr<RayTracer>> create(const SynthScene& scene);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  // Renders camera.intrinsics.width × height pixels. stats (optional) gets the rays cast.
  Result<Image> render(const Camera& camera, const RenderOptions& options, RenderStats* stats = nullptr) const;

  struct Impl;

 private:
  explicit RayTracer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Checks a SynthScene's arrays for consistency; the message names the field.
Status validateSynthScene(const SynthScene& scene);

}  // namespace lfm

#include "offline/synth/synth_raytracer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "offline/capture/splitmix64.h"
#include "offline/raytrace/triangle_scene.h"

namespace lfm {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// PCG32 (O'Neill): small state, good statistics, cheap to seed per pixel.
struct Pcg32 {
  uint64_t state = 0;
  uint64_t increment = 1;
  uint32_t next() {
    uint64_t old = state;
    state = old * 6364136223846793005ull + increment;
    uint32_t shifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    uint32_t rotation = uint32_t(old >> 59u);
    return (shifted >> rotation) | (shifted << ((32u - rotation) & 31u));
  }
  float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); }  // [0, 1)
};

Pcg32 pixelRng(uint64_t seed, uint32_t view, uint64_t pixel) {
  uint64_t h = splitMix64Hash(splitMix64Hash(splitMix64Hash(seed) ^ view) ^ pixel);
  Pcg32 rng;
  rng.increment = (splitMix64Hash(h) << 1u) | 1u;
  rng.state = h + rng.increment;
  rng.next();
  return rng;
}

float powerHeuristic(float pdf_a, float pdf_b) {
  float a2 = pdf_a * pdf_a, b2 = pdf_b * pdf_b;
  if (!std::isfinite(a2)) return 1.0f;  // a (near-)delta strategy wins outright
  return a2 + b2 > 0 ? a2 / (a2 + b2) : 0.0f;
}

glm::vec3 vertexOf(const std::vector<float>& array, uint32_t index) {
  return {array[size_t(index) * 3], array[size_t(index) * 3 + 1], array[size_t(index) * 3 + 2]};
}

// Stable tangent: world +z projected onto the tangent plane (x where the normal is ±z).
glm::vec3 defaultTangent(const glm::vec3& n) {
  glm::vec3 axis = std::abs(n.z) < 0.999f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  return glm::normalize(axis - n * glm::dot(axis, n));
}

struct ShadingFrame {
  glm::vec3 t, b, n;
  glm::vec3 toLocal(const glm::vec3& w) const { return {glm::dot(w, t), glm::dot(w, b), glm::dot(w, n)}; }
  glm::vec3 toWorld(const glm::vec3& w) const { return w.x * t + w.y * b + w.z * n; }
};

ShadingFrame frameFrom(const glm::vec3& n, const glm::vec3& tangent_hint) {
  glm::vec3 t = tangent_hint - n * glm::dot(tangent_hint, n);
  float len = glm::length(t);
  t = len > 1e-6f ? t / len : defaultTangent(n);
  return {t, glm::cross(n, t), n};
}

struct SurfacePoint {
  glm::vec3 position, geometric_normal;  // geometric normal on the viewer's side
  ShadingFrame frame;
  BsdfParams bsdf;
  float offset = 0;  // ray-origin offset along the geometric normal against self-intersection
};

struct ThreadCounters {
  uint64_t camera = 0, shadow = 0, bsdf = 0;
};

}  // namespace

struct RayTracer::Impl {
  std::unique_ptr<TriangleScene> embree;
  RTCScene scene = nullptr;  // embree's, cached for the hot paths
  SynthScene data;
  std::vector<glm::vec3> tangents;  // per vertex, always filled

  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float t_far) const;
  float closestHit(const glm::vec3& origin, const glm::vec3& direction, RTCHit* hit) const;
  SurfacePoint surfacePoint(const RTCHit& hit, const glm::vec3& ray_direction, float t) const;
  glm::vec3 directLight(const SurfacePoint& sp, const glm::vec3& wo_world, Pcg32& rng, ThreadCounters& counters) const;
  glm::vec3 bsdfSampledLight(const SurfacePoint& sp, const glm::vec3& wo, Pcg32& rng, ThreadCounters& counters) const;
  void renderPixel(const Camera& camera, const RenderOptions& options, uint32_t x, uint32_t y,
                   std::vector<glm::vec2>& jitter, float* out, ThreadCounters& counters) const;
};

namespace {

void fillTangents(RayTracer::Impl* impl) {
  const SynthScene& s = impl->data;
  uint32_t n = s.mesh.vertexCount();
  impl->tangents.resize(n);
  for (uint32_t v = 0; v < n; ++v) {
    glm::vec3 normal = vertexOf(s.mesh.normals, v);
    impl->tangents[v] = s.tangents.empty() ? defaultTangent(normal) : vertexOf(s.tangents, v);
  }
}

Status buildEmbreeScene(RayTracer::Impl* impl) {
  const TriangleMesh& mesh = impl->data.mesh;
  TriangleSceneOptions options;
  options.build_quality = RTC_BUILD_QUALITY_HIGH;
  LFM_ASSIGN_OR_RETURN(impl->embree, TriangleScene::create(mesh.positions, mesh.indices, "synth ray tracer", options));
  impl->scene = impl->embree->scene();
  return Status::ok();
}

}  // namespace

Status validateSynthScene(const SynthScene& scene) {
  const TriangleMesh& m = scene.mesh;
  std::string where = "synth scene '" + scene.name + "': ";
  if (m.positions.empty() || m.positions.size() % 3 != 0) {
    return invalidArgument(where + "positions has " + std::to_string(m.positions.size()) +
                           " floats, expected a positive multiple of 3");
  }
  if (m.normals.size() != m.positions.size()) {
    return invalidArgument(where + "normals has " + std::to_string(m.normals.size()) + " floats, expected " +
                           std::to_string(m.positions.size()));
  }
  if (!scene.tangents.empty() && scene.tangents.size() != m.positions.size()) {
    return invalidArgument(where + "tangents has " + std::to_string(scene.tangents.size()) + " floats, expected 0 or " +
                           std::to_string(m.positions.size()));
  }
  if (m.indices.empty() || m.indices.size() % 3 != 0) {
    return invalidArgument(where + "indices has " + std::to_string(m.indices.size()) +
                           " entries, expected a positive multiple of 3");
  }
  for (size_t i = 0; i < m.indices.size(); ++i) {
    if (m.indices[i] >= m.vertexCount()) {
      return invalidArgument(where + "indices[" + std::to_string(i) + "] = " + std::to_string(m.indices[i]) +
                             ", expected < vertex count " + std::to_string(m.vertexCount()));
    }
  }
  if (scene.materials.empty()) return invalidArgument(where + "no materials, expected at least one");
  if (!m.material_of_triangle.empty() && m.material_of_triangle.size() != m.triangleCount()) {
    return invalidArgument(where + "material_of_triangle has " + std::to_string(m.material_of_triangle.size()) +
                           " entries, expected 0 or " + std::to_string(m.triangleCount()));
  }
  for (size_t t = 0; t < m.material_of_triangle.size(); ++t) {
    if (m.material_of_triangle[t] >= scene.materials.size()) {
      return invalidArgument(where + "material_of_triangle[" + std::to_string(t) +
                             "] = " + std::to_string(m.material_of_triangle[t]) + ", expected < " +
                             std::to_string(scene.materials.size()));
    }
  }
  return Status::ok();
}

RayTracer::RayTracer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RayTracer::~RayTracer() = default;

Result<std::unique_ptr<RayTracer>> RayTracer::create(const SynthScene& scene) {
  LFM_RETURN_IF_ERROR(validateSynthScene(scene));
  auto impl = std::make_unique<Impl>();
  impl->data = scene;
  fillTangents(impl.get());
  LFM_RETURN_IF_ERROR(buildEmbreeScene(impl.get()));
  return std::unique_ptr<RayTracer>(new RayTracer(std::move(impl)));
}

bool RayTracer::Impl::occluded(const glm::vec3& origin, const glm::vec3& direction, float t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  ray.org_x = origin.x, ray.org_y = origin.y, ray.org_z = origin.z;
  ray.dir_x = direction.x, ray.dir_y = direction.y, ray.dir_z = direction.z;
  ray.tnear = 0.0f;
  ray.tfar = t_far;
  ray.mask = 0xffffffffu;
  rtcOccluded1(scene, &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

float RayTracer::Impl::closestHit(const glm::vec3& origin, const glm::vec3& direction, RTCHit* hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
  rh.ray.dir_x = direction.x, rh.ray.dir_y = direction.y, rh.ray.dir_z = direction.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = kInfinity;
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &rh);
  *hit = rh.hit;
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kInfinity : rh.ray.tfar;
}

SurfacePoint RayTracer::Impl::surfacePoint(const RTCHit& hit, const glm::vec3& ray_direction, float t) const {
  const TriangleMesh& mesh = data.mesh;
  const uint32_t* tri = &mesh.indices[size_t(hit.primID) * 3];
  float w0 = 1.0f - hit.u - hit.v, w1 = hit.u, w2 = hit.v;  // Embree: p = w0 p0 + u p1 + v p2
  glm::vec3 p0 = vertexOf(mesh.positions, tri[0]), p1 = vertexOf(mesh.positions, tri[1]),
            p2 = vertexOf(mesh.positions, tri[2]);
  SurfacePoint sp;
  sp.position = w0 * p0 + w1 * p1 + w2 * p2;
  sp.geometric_normal = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  glm::vec3 n = glm::normalize(w0 * vertexOf(mesh.normals, tri[0]) + w1 * vertexOf(mesh.normals, tri[1]) +
                               w2 * vertexOf(mesh.normals, tri[2]));
  glm::vec3 wo = -ray_direction;
  if (glm::dot(sp.geometric_normal, wo) < 0) {  // seeing the back: shade that side
    sp.geometric_normal = -sp.geometric_normal;
    n = -n;
  }
  if (glm::dot(n, wo) <= 1e-4f) n = sp.geometric_normal;  // interpolated normal faces away: use the facet
  glm::vec3 tangent = w0 * tangents[tri[0]] + w1 * tangents[tri[1]] + w2 * tangents[tri[2]];
  sp.frame = frameFrom(n, tangent);
  uint32_t material = mesh.material_of_triangle.empty() ? 0 : mesh.material_of_triangle[hit.primID];
  sp.bsdf = evalSurfaceMaterial(data.materials[material], sp.position);
  float magnitude = std::max({std::abs(sp.position.x), std::abs(sp.position.y), std::abs(sp.position.z), t});
  sp.offset = 2e-5f * (1.0f + magnitude);
  return sp;
}

// Light sampling: every point light, one sample per area light, one environment sample.
glm::vec3 RayTracer::Impl::directLight(const SurfacePoint& sp, const glm::vec3& wo_world, Pcg32& rng,
                                       ThreadCounters& counters) const {
  glm::vec3 wo = sp.frame.toLocal(wo_world);
  glm::vec3 origin = sp.position + sp.geometric_normal * sp.offset;
  glm::vec3 sum(0.0f);
  auto visibleLobe = [&](const glm::vec3& wi_world, glm::vec3* f, glm::vec3* wi) {
    if (glm::dot(wi_world, sp.geometric_normal) <= 0) return false;
    *wi = sp.frame.toLocal(wi_world);
    if (wi->z <= 0) return false;
    *f = evalBsdf(sp.bsdf, wo, *wi);
    return f->x > 0 || f->y > 0 || f->z > 0;
  };
  glm::vec3 f, wi;
  for (const PointLight& light : data.lights.point_lights) {
    glm::vec3 d = light.position - origin;
    float dist = glm::length(d);
    if (!(dist > 0) || !visibleLobe(d / dist, &f, &wi)) continue;
    ++counters.shadow;
    if (occluded(origin, d / dist, dist * (1.0f - 1e-4f))) continue;
    sum += f * wi.z * light.intensity / (dist * dist);
  }
  for (const RectLight& light : data.lights.rect_lights) {
    float u1 = rng.uniform(), u2 = rng.uniform();
    RectLightSample ls = sampleRectLight(light, origin, u1, u2);
    if (!(ls.pdf > 0) || !visibleLobe(ls.direction, &f, &wi)) continue;
    ++counters.shadow;
    if (occluded(origin, ls.direction, ls.distance * (1.0f - 1e-4f))) continue;
    float weight = powerHeuristic(ls.pdf, bsdfPdf(sp.bsdf, wo, wi));
    sum += f * wi.z * light.radiance * (weight / ls.pdf);
  }
  const Environment& env = data.lights.environment;
  if (!env.empty()) {
    float u1 = rng.uniform(), u2 = rng.uniform();
    EnvironmentSample es = sampleEnvironment(env, u1, u2);
    if (es.pdf > 0 && visibleLobe(es.direction, &f, &wi)) {
      ++counters.shadow;
      if (!occluded(origin, es.direction, kInfinity)) {
        float weight = powerHeuristic(es.pdf, bsdfPdf(sp.bsdf, wo, wi));
        sum += f * wi.z * es.radiance * (weight / es.pdf);
      }
    }
  }
  return sum;
}

// BSDF sampling: one direction; counts the environment if it escapes and any area light it
// reaches before the scene, each weighted against the matching light-sampling strategy.
glm::vec3 RayTracer::Impl::bsdfSampledLight(const SurfacePoint& sp, const glm::vec3& wo_world, Pcg32& rng,
                                            ThreadCounters& counters) const {
  float u_lobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
  const Environment& env = data.lights.environment;
  if (env.empty() && data.lights.rect_lights.empty()) return glm::vec3(0.0f);
  glm::vec3 wo = sp.frame.toLocal(wo_world);
  BsdfSample bs = sampleBsdf(sp.bsdf, wo, u_lobe, u1, u2);
  if (!(bs.pdf > 0)) return glm::vec3(0.0f);
  glm::vec3 wi_world = glm::normalize(sp.frame.toWorld(bs.wi));
  if (glm::dot(wi_world, sp.geometric_normal) <= 0) return glm::vec3(0.0f);
  glm::vec3 origin = sp.position + sp.geometric_normal * sp.offset;
  ++counters.bsdf;
  RTCHit hit;
  float t_scene = closestHit(origin, wi_world, &hit);
  glm::vec3 throughput = bs.value * bs.wi.z / bs.pdf;
  glm::vec3 sum(0.0f);
  for (const RectLight& light : data.lights.rect_lights) {
    float light_pdf = 0;
    float t_light = intersectRectLight(light, origin, wi_world, &light_pdf);
    if (t_light > 0 && t_light < t_scene) sum += throughput * light.radiance * powerHeuristic(bs.pdf, light_pdf);
  }
  if (t_scene == kInfinity && !env.empty()) {
    float weight = powerHeuristic(bs.pdf, environmentPdf(env, wi_world));
    sum += throughput * environmentRadiance(env, wi_world) * weight;
  }
  return sum;
}

namespace {

// Sub-pixel positions in [0, 1)²: jittered n × n grid for perfect squares, else N-rooks.
void stratifiedJitter(uint32_t count, Pcg32& rng, std::vector<glm::vec2>* out) {
  out->resize(count);
  uint32_t n = uint32_t(std::lround(std::sqrt(double(count))));
  if (n * n == count) {
    for (uint32_t k = 0; k < count; ++k) {
      float jx = rng.uniform(), jy = rng.uniform();
      (*out)[k] = {(float(k % n) + jx) / float(n), (float(k / n) + jy) / float(n)};
    }
    return;
  }
  for (uint32_t k = 0; k < count; ++k) {
    float jx = rng.uniform(), jy = rng.uniform();
    (*out)[k] = {(float(k) + jx) / float(count), (float(k) + jy) / float(count)};
  }
  for (uint32_t k = count; k > 1; --k) std::swap((*out)[k - 1].y, (*out)[rng.next() % k].y);  // decorrelate y
}

}  // namespace

void RayTracer::Impl::renderPixel(const Camera& camera, const RenderOptions& options, uint32_t x, uint32_t y,
                                  std::vector<glm::vec2>& jitter, float* out, ThreadCounters& counters) const {
  const CameraIntrinsics& k = camera.intrinsics;
  Pcg32 rng = pixelRng(options.seed, options.view_index, uint64_t(y) * k.width + x);
  stratifiedJitter(options.samples_per_pixel, rng, &jitter);
  const auto& r = camera.rotation;
  glm::vec3 eye(float(camera.position[0]), float(camera.position[1]), float(camera.position[2]));
  glm::vec3 radiance(0.0f), background(0.0f);
  uint32_t hits = 0;
  for (const glm::vec2& j : jitter) {
    // Same mapping as pixelRayDirection (camera.h): camera ray ((u − cx)/fx, (v − cy)/fy, 1).
    double cx = (double(x) + j.x - k.cx) / k.fx, cy = (double(y) + j.y - k.cy) / k.fy;
    glm::vec3 dir = glm::normalize(glm::vec3(float(r[0] * cx + r[1] * cy + r[2]), float(r[3] * cx + r[4] * cy + r[5]),
                                             float(r[6] * cx + r[7] * cy + r[8])));
    ++counters.camera;
    RTCHit hit;
    float t = closestHit(eye, dir, &hit);
    if (t == kInfinity) {
      const Environment& env = data.lights.environment;
      if (options.background && !env.empty()) background += environmentRadiance(env, dir);
      continue;
    }
    ++hits;
    SurfacePoint sp = surfacePoint(hit, dir, t);
    glm::vec3 l = directLight(sp, -dir, rng, counters) + bsdfSampledLight(sp, -dir, rng, counters);
    if (std::isfinite(l.x) && std::isfinite(l.y) && std::isfinite(l.z)) radiance += l;
  }
  if (options.background) {  // every sample counts: misses see the environment (black without one)
    radiance = (radiance + background) / float(options.samples_per_pixel);
    out[0] = radiance.r, out[1] = radiance.g, out[2] = radiance.b, out[3] = 1.0f;
    return;
  }
  if (hits == 0) return;  // out already (0, 0, 0, 0)
  radiance /= float(hits);
  out[0] = radiance.r, out[1] = radiance.g, out[2] = radiance.b;
  out[3] = float(hits) / float(options.samples_per_pixel);
}

Result<Image> RayTracer::render(const Camera& camera, const RenderOptions& options, RenderStats* stats) const {
  const CameraIntrinsics& k = camera.intrinsics;
  if (k.width == 0 || k.height == 0 || !(k.fx > 0) || !(k.fy > 0)) {
    return invalidArgument("synth render: camera is " + std::to_string(k.width) + "x" + std::to_string(k.height) +
                           " with fx " + std::to_string(k.fx) + ", fy " + std::to_string(k.fy) +
                           ", expected a positive size and focal lengths");
  }
  if (options.samples_per_pixel == 0) return invalidArgument("synth render: samples_per_pixel is 0, expected >= 1");
  Image image;
  image.width = k.width;
  image.height = k.height;
  image.rgba.assign(size_t(k.width) * k.height * 4, 0.0f);
  uint32_t threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, k.height);
  std::atomic<uint32_t> next_row{0};
  std::vector<ThreadCounters> counters(threads);
  auto worker = [&](uint32_t index) {
    std::vector<glm::vec2> jitter;
    for (uint32_t y = next_row++; y < k.height; y = next_row++) {
      for (uint32_t x = 0; x < k.width; ++x)
        impl_->renderPixel(camera, options, x, y, jitter, image.pixel(x, y), counters[index]);
    }
  };
  std::vector<std::thread> pool;
  for (uint32_t i = 1; i < threads; ++i) pool.emplace_back(worker, i);
  worker(0);
  for (std::thread& t : pool) t.join();
  LFM_RETURN_IF_ERROR(impl_->embree->status("tracing rays"));
  if (stats) {
    *stats = {};
    for (const ThreadCounters& c : counters) {
      stats->camera_rays += c.camera;
      stats->shadow_rays += c.shadow;
      stats->bsdf_rays += c.bsdf;
    }
  }
  return image;
}

}  // namespace lfm

#include "offline/synth/synth_environment.h"

#include <algorithm>
#include <cmath>

#include "offline/capture/image.h"
#include "offline/synth/synth_materials.h"

namespace lfm {

namespace {

// Keeps every cell sampleable, so the tabulated pdf never vanishes where radiance may not.
constexpr float kPdfFloorFraction = 1e-3f;

glm::vec3 directionOfUv(float u, float v) {
  float theta = v * kPi, phi = (u - 0.5f) * 2.0f * kPi;
  float s = std::sin(theta);
  return {s * std::cos(phi), s * std::sin(phi), std::cos(theta)};
}

void uvOfDirection(const glm::vec3& d, float* u, float* v) {
  *u = 0.5f + std::atan2(d.y, d.x) / (2.0f * kPi);
  *v = std::acos(std::clamp(d.z, -1.0f, 1.0f)) / kPi;
}

uint32_t cellIndex(float x, uint32_t n) { return std::min(uint32_t(std::max(x, 0.0f) * float(n)), n - 1); }

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// Sample weight per cell: luminance · sin θ (the solid angle of the cell), plus a floor.
std::vector<float> cellWeights(const Environment& env) {
  std::vector<float> weights(size_t(env.width) * env.height);
  double total = 0;
  for (uint32_t r = 0; r < env.height; ++r) {
    float sin_theta = std::sin((float(r) + 0.5f) / float(env.height) * kPi);
    for (uint32_t c = 0; c < env.width; ++c) {
      float w = std::max(luminance(env.table[size_t(r) * env.width + c]), 0.0f) * sin_theta;
      weights[size_t(r) * env.width + c] = w;
      total += w;
    }
  }
  float floor_value = float(total / double(weights.size())) * kPdfFloorFraction + 1e-12f;
  for (float& w : weights) w += floor_value;
  return weights;
}

void buildSamplingTables(Environment* env) {
  std::vector<float> weights = cellWeights(*env);
  env->column_cdf.assign(size_t(env->height) * (env->width + 1), 0.0f);
  env->row_cdf.assign(env->height + 1, 0.0f);
  std::vector<double> row_sums(env->height, 0.0);
  for (uint32_t r = 0; r < env->height; ++r) {
    double running = 0;
    float* cdf = &env->column_cdf[size_t(r) * (env->width + 1)];
    for (uint32_t c = 0; c < env->width; ++c) {
      running += weights[size_t(r) * env->width + c];
      cdf[c + 1] = float(running);
    }
    row_sums[r] = running;
    for (uint32_t c = 1; c <= env->width; ++c) cdf[c] = float(cdf[c] / running);
    cdf[env->width] = 1.0f;
  }
  double total = 0;
  for (uint32_t r = 0; r < env->height; ++r) {
    total += row_sums[r];
    env->row_cdf[r + 1] = float(total);
  }
  for (float& x : env->row_cdf) x = float(x / total);
  env->row_cdf[env->height] = 1.0f;
}

// Index i with cdf[i] <= u < cdf[i + 1], and the position of u inside that interval.
uint32_t searchCdf(const float* cdf, uint32_t n, float u, float* fraction) {
  const float* it = std::upper_bound(cdf, cdf + n + 1, u);
  uint32_t i = uint32_t(std::clamp<std::ptrdiff_t>(it - cdf - 1, 0, std::ptrdiff_t(n) - 1));
  float width = cdf[i + 1] - cdf[i];
  *fraction = width > 0 ? std::clamp((u - cdf[i]) / width, 0.0f, 0.99999994f) : 0.5f;
  return i;
}

glm::vec3 anyPerpendicular(const glm::vec3& n) {
  glm::vec3 helper = std::abs(n.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  return glm::normalize(glm::cross(helper, n));
}

}  // namespace

glm::vec3 skyRadiance(const SkyDescriptor& sky, const glm::vec3& direction) {
  float z = direction.z;
  glm::vec3 base;
  if (z >= 0) {
    base = glm::mix(sky.horizon, sky.zenith, std::sqrt(z));
  } else {
    base = glm::mix(sky.horizon, sky.ground, std::min(1.0f, std::sqrt(-z) * 2.0f));
  }
  float cos_sun = glm::dot(direction, glm::normalize(sky.sun_direction));
  return base + sky.sun_radiance * std::exp(sky.sun_sharpness * (cos_sun - 1.0f));
}

Environment makeSkyEnvironment(const SkyDescriptor& sky, uint32_t table_width, uint32_t table_height) {
  Environment env;
  env.width = table_width;
  env.height = table_height;
  env.sky = sky;
  env.table.resize(size_t(table_width) * table_height);
  for (uint32_t r = 0; r < table_height; ++r) {
    for (uint32_t c = 0; c < table_width; ++c) {
      glm::vec3 d = directionOfUv((float(c) + 0.5f) / float(table_width), (float(r) + 0.5f) / float(table_height));
      env.table[size_t(r) * table_width + c] = skyRadiance(sky, d);
    }
  }
  buildSamplingTables(&env);
  return env;
}

Result<Environment> loadEquirectEnvironment(const std::string& path, float scale) {
  LFM_ASSIGN_OR_RETURN(Image image, loadImage(path));
  if (image.width < 2 || image.height < 1) {
    return invalidData(path + ": environment map is " + std::to_string(image.width) + "x" +
                       std::to_string(image.height) + ", expected an equirectangular image at least 2x1");
  }
  Environment env;
  env.width = image.width;
  env.height = image.height;
  env.scale = scale;
  env.table.resize(size_t(image.width) * image.height);
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      env.table[size_t(y) * image.width + x] = glm::max(glm::vec3(p[0], p[1], p[2]), glm::vec3(0.0f));
    }
  }
  buildSamplingTables(&env);
  return env;
}

glm::vec3 environmentRadiance(const Environment& env, const glm::vec3& direction) {
  if (env.empty()) return glm::vec3(0.0f);
  if (env.sky) return env.scale * skyRadiance(*env.sky, direction);
  float u, v;
  uvOfDirection(direction, &u, &v);
  return env.scale * env.table[size_t(cellIndex(v, env.height)) * env.width + cellIndex(u, env.width)];
}

float environmentPdf(const Environment& env, const glm::vec3& direction) {
  if (env.empty()) return 0.0f;
  float u, v;
  uvOfDirection(direction, &u, &v);
  uint32_t r = cellIndex(v, env.height), c = cellIndex(u, env.width);
  const float* cdf = &env.column_cdf[size_t(r) * (env.width + 1)];
  float pdf_uv = (env.row_cdf[r + 1] - env.row_cdf[r]) * (cdf[c + 1] - cdf[c]) * float(env.width) * float(env.height);
  float sin_theta = std::sqrt(std::max(0.0f, 1.0f - direction.z * direction.z));
  if (sin_theta < 1e-6f) return 0.0f;
  return pdf_uv / (2.0f * kPi * kPi * sin_theta);
}

EnvironmentSample sampleEnvironment(const Environment& env, float u1, float u2) {
  EnvironmentSample sample;
  if (env.empty()) return sample;
  float fv, fu;
  uint32_t r = searchCdf(env.row_cdf.data(), env.height, u2, &fv);
  uint32_t c = searchCdf(&env.column_cdf[size_t(r) * (env.width + 1)], env.width, u1, &fu);
  sample.direction = directionOfUv((float(c) + fu) / float(env.width), (float(r) + fv) / float(env.height));
  sample.pdf = environmentPdf(env, sample.direction);
  sample.radiance = environmentRadiance(env, sample.direction);
  return sample;
}

RectLightSample sampleRectLight(const RectLight& light, const glm::vec3& from, float u1, float u2) {
  RectLightSample sample;
  glm::vec3 normal_area = glm::cross(light.edge_u, light.edge_v);
  float area = glm::length(normal_area);
  if (!(area > 0)) return sample;
  glm::vec3 p = light.corner + u1 * light.edge_u + u2 * light.edge_v;
  glm::vec3 d = p - from;
  float dist2 = glm::dot(d, d);
  if (!(dist2 > 0)) return sample;
  sample.distance = std::sqrt(dist2);
  sample.direction = d / sample.distance;
  float cos_light = -glm::dot(sample.direction, normal_area / area);
  if (cos_light <= 0) return sample;
  sample.pdf = dist2 / (area * cos_light);
  return sample;
}

float intersectRectLight(const RectLight& light, const glm::vec3& origin, const glm::vec3& direction, float* pdf) {
  glm::vec3 normal_area = glm::cross(light.edge_u, light.edge_v);
  float area = glm::length(normal_area);
  if (!(area > 0)) return -1.0f;
  glm::vec3 n = normal_area / area;
  float denom = glm::dot(direction, n);
  if (denom >= 0) return -1.0f;  // parallel, or arriving at the back side
  float t = glm::dot(light.corner - origin, n) / denom;
  if (!(t > 0)) return -1.0f;
  glm::vec3 q = origin + t * direction - light.corner;
  // Coordinates in the (possibly skewed) edge basis through the dual vectors.
  glm::vec3 dual_u = glm::cross(light.edge_v, n), dual_v = glm::cross(n, light.edge_u);
  float s = glm::dot(q, dual_u) / glm::dot(light.edge_u, dual_u);
  float r = glm::dot(q, dual_v) / glm::dot(light.edge_v, dual_v);
  if (s < 0 || s > 1 || r < 0 || r > 1) return -1.0f;
  *pdf = t * t / (area * -denom);
  return t;
}

RectLight rectLightFacing(const glm::vec3& centre, const glm::vec3& towards, float size, const glm::vec3& irradiance) {
  glm::vec3 to_target = towards - centre;
  float distance = glm::length(to_target);
  glm::vec3 n = to_target / distance;
  glm::vec3 a = anyPerpendicular(n);
  glm::vec3 b = glm::cross(n, a);
  RectLight light;
  // Front side is cross(edge_u, edge_v) = n: cross(a, b) = cross(a, cross(n, a)) = n.
  light.edge_u = a * size;
  light.edge_v = b * size;
  light.corner = centre - 0.5f * light.edge_u - 0.5f * light.edge_v;
  light.radiance = irradiance * (distance * distance / (size * size));
  return light;
}

}  // namespace lfm

#include "offline/synth/synth_environment.h"

#include <algorithm>
#include <cmath>

#include "offline/capture/image.h"
#include "offline/capture/splitmix64.h"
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

// Fills env's table (and sampling tables) with radiance at each cell's centre direction.
template <typename Radiance>
void tabulate(Environment* env, uint32_t table_width, uint32_t table_height, const Radiance& radiance) {
  env->width = table_width;
  env->height = table_height;
  env->table.resize(size_t(table_width) * table_height);
  for (uint32_t r = 0; r < table_height; ++r) {
    for (uint32_t c = 0; c < table_width; ++c) {
      glm::vec3 d = directionOfUv((float(c) + 0.5f) / float(table_width), (float(r) + 0.5f) / float(table_height));
      env->table[size_t(r) * table_width + c] = radiance(d);
    }
  }
  buildSamplingTables(env);
}

// --- The skyline environment (SkylineDescriptor) ---

float unitOfHash(uint64_t h) { return float(h >> 40) * 0x1.0p-24f; }  // [0, 1)

uint64_t hashOf(uint64_t seed, uint64_t a, uint64_t b = 0, uint64_t c = 0) {
  return splitMix64Hash(splitMix64Hash(splitMix64Hash(splitMix64Hash(seed) ^ a) ^ b) ^ c);
}

// A panel in the sky, in degrees of azimuth and elevation (centre and half sizes).
struct SkyPanel {
  float azimuth, elevation, half_width, half_height;
  glm::vec3 radiance;
  bool striped;  // diagonal stripes of pitch 2°: the radiance and near-black
};

// Placed clear of the default sun (azimuth 322°, elevation 55°) and above the tallest building.
const SkyPanel kSkyPanels[] = {
    {40.0f, 38.0f, 12.0f, 8.0f, {1.8f, 0.35f, 0.2f}, false},  // red, wide
    {125.0f, 48.0f, 7.0f, 12.0f, {0.3f, 1.5f, 0.4f}, false},  // green, tall
    {205.0f, 36.0f, 14.0f, 6.0f, {0.3f, 0.5f, 2.0f}, false},  // blue, wide and low
    {265.0f, 46.0f, 10.0f, 10.0f, {1.6f, 1.6f, 1.6f}, true},  // stripes
    {85.0f, 56.0f, 6.0f, 5.0f, {1.8f, 0.9f, 0.2f}, false},    // orange
    {170.0f, 30.0f, 9.0f, 2.5f, {0.3f, 1.4f, 1.5f}, false},   // cyan bar
    {300.0f, 32.0f, 8.0f, 4.0f, {1.6f, 1.5f, 0.3f}, false},   // yellow
    {355.0f, 58.0f, 5.0f, 8.0f, {1.5f, 0.3f, 1.4f}, false},   // magenta
};

// Above this elevation the sky is seen through a skylight's dark frame: bars 1° wide along the
// meridians every 30° of azimuth and along the parallels at 70° and 80°.
constexpr float kFrameElevation = 62.0f;

bool frameRadiance(float azimuth, float elevation, glm::vec3* radiance) {
  if (elevation < kFrameElevation) return false;
  float off_meridian = std::abs(std::remainder(azimuth, 30.0f)) * std::cos(glm::radians(elevation));
  bool bar = off_meridian < 0.5f || std::abs(elevation - 70.0f) < 0.5f || std::abs(elevation - 80.0f) < 0.5f;
  if (bar) *radiance = glm::vec3(0.03f, 0.03f, 0.035f);
  return bar;
}

bool panelRadiance(float azimuth, float elevation, glm::vec3* radiance) {
  for (const SkyPanel& panel : kSkyPanels) {
    float da = std::remainder(azimuth - panel.azimuth, 360.0f), de = elevation - panel.elevation;
    if (std::abs(da) > panel.half_width || std::abs(de) > panel.half_height) continue;
    bool dark = panel.striped && std::fmod(azimuth + elevation, 2.0f) >= 1.0f;
    *radiance = dark ? glm::vec3(0.02f) : panel.radiance;
    return true;
  }
  return false;
}

bool buildingRadiance(const SkylineDescriptor& skyline, float azimuth, float elevation, glm::vec3* radiance) {
  const uint32_t slots = std::max(skyline.buildings, 1u);
  const float slot_deg = 360.0f / float(slots);
  const uint32_t slot = std::min(uint32_t(azimuth / slot_deg), slots - 1);
  const float within = azimuth / slot_deg - float(slot);
  const uint64_t h = hashOf(skyline.seed, slot);
  if (h % 6 == 0 || within < 0.075f || within > 0.925f) return false;  // an empty slot, or the gap
  const float height = skyline.max_height_deg * (0.25f + 0.75f * unitOfHash(h));
  if (elevation >= height) return false;
  const float pitch = std::max(skyline.window_deg, 0.01f);
  const float cu = azimuth / pitch, cv = elevation / pitch;
  const float fu = cu - std::floor(cu), fv = cv - std::floor(cv);
  if (fu > 0.2f && fu < 0.8f && fv > 0.2f && fv < 0.8f) {
    bool lit = hashOf(skyline.seed, slot, uint64_t(cu) + 1, uint64_t(cv) + 1) % 3 == 0;
    *radiance = lit ? glm::vec3(1.5f, 1.2f, 0.7f) : glm::vec3(0.02f, 0.03f, 0.05f);
    return true;
  }
  static const glm::vec3 kTints[3] = {{1.0f, 1.0f, 1.0f}, {1.1f, 0.9f, 0.75f}, {0.8f, 0.9f, 1.1f}};
  const uint64_t look = hashOf(skyline.seed ^ 0x66616361646573ull, slot);  // "facades"
  *radiance = (0.05f + 0.12f * unitOfHash(look)) * kTints[(look >> 8) % 3];
  return true;
}

glm::vec3 floorRadiance(const SkylineDescriptor& skyline, const glm::vec3& d) {
  const float depression = -d.z;  // sin of the angle below the horizon, > 0
  // Within ~3° of the horizon cells are narrower than a 0.7° table cell: fade to the plain ground
  // (which also keeps the cell indices below finite and small).
  const float t = std::clamp((depression - 0.05f) / 0.25f, 0.0f, 1.0f);
  if (t == 0.0f) return skyline.sky.ground;
  const float cell = std::max(skyline.floor_cell, 1e-3f) * depression;
  const int64_t x = int64_t(std::floor(d.x / cell)), y = int64_t(std::floor(d.y / cell));  // floor point / cell
  const glm::vec3 checker = (x + y) % 2 == 0 ? glm::vec3(0.50f, 0.48f, 0.45f) : glm::vec3(0.04f, 0.04f, 0.05f);
  return glm::mix(skyline.sky.ground, checker, t * t * (3.0f - 2.0f * t));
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
  env.sky = sky;
  tabulate(&env, table_width, table_height, [&](const glm::vec3& d) { return skyRadiance(sky, d); });
  return env;
}

Environment makeSkylineEnvironment(const SkylineDescriptor& skyline, uint32_t table_width, uint32_t table_height) {
  Environment env;
  env.skyline = skyline;
  tabulate(&env, table_width, table_height, [&](const glm::vec3& d) { return skylineRadiance(skyline, d); });
  return env;
}

glm::vec3 skylineRadiance(const SkylineDescriptor& skyline, const glm::vec3& d) {
  const float z = std::clamp(d.z, -1.0f, 1.0f);
  if (z < 0) return floorRadiance(skyline, d);
  const float elevation = glm::degrees(std::asin(z));
  float azimuth = glm::degrees(std::atan2(d.y, d.x));
  if (azimuth < 0) azimuth += 360.0f;
  glm::vec3 radiance;
  if (panelRadiance(azimuth, elevation, &radiance)) return radiance;
  if (frameRadiance(azimuth, elevation, &radiance)) return radiance;
  if (buildingRadiance(skyline, azimuth, elevation, &radiance)) return radiance;
  return skyRadiance(skyline.sky, d);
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
  if (env.skyline) return env.scale * skylineRadiance(*env.skyline, direction);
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

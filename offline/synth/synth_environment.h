#pragma once
// Lights of the ground-truth capture generator: a distant environment (procedural sky or an
// equirectangular image), point lights and one-sided rectangular area lights. World space,
// +z up; radiance in linear RGB (W / (sr·m²) in spirit — the unit is whatever the images want).
//
// The environment is importance-sampled from a tabulated equirectangular radiance map
// (piecewise constant in (u, v), so pdfs are exact for that table); the procedural sky is
// evaluated analytically for shading and tabulated only for sampling, which stays unbiased
// because the table's pdf is positive everywhere.

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "lfmformat/status.h"

namespace lfm {

// Smooth zenith-to-horizon gradient, a darker ground, and a soft sun lobe exp(k (cos θ − 1)).
struct SkyDescriptor {
  glm::vec3 zenith{0.25f, 0.40f, 0.75f};
  glm::vec3 horizon{0.85f, 0.85f, 0.90f};
  glm::vec3 ground{0.20f, 0.18f, 0.16f};
  glm::vec3 sun_direction{0.45f, -0.35f, 0.82f};  // towards the sun; normalised on use
  glm::vec3 sun_radiance{40.0f, 36.0f, 30.0f};    // peak of the lobe
  float sun_sharpness = 600.0f;                   // k; lobe solid angle ≈ 2π / k
};

// A detailed procedural environment for mirror-like scenes, whose reflections need structure
// a smooth sky lacks: sharp edges at several scales and in several colours. Elevation e and
// azimuth φ in degrees (φ = atan2(y, x) in [0, 360), e = asin(z)); from the horizon up:
// - a skyline: `buildings` equal azimuth slots, each 85 % filled by a building (the rest is a
//   gap) of a hashed height in [0.25, 1] · max_height_deg (one slot in 6 is empty), a hashed
//   dark facade colour, and a grid of windows of pitch window_deg (the inner 60 % of each
//   cell), one in 3 lit warm;
// - eight coloured rectangular panels in the sky (one of black-and-white diagonal stripes of
//   pitch 2°), 5°–28° wide, between 28° and 66° of elevation, clear of the sun;
// - above 62°, a skylight's dark frame: 1° bars along the meridians every 30° and along the
//   parallels at 70° and 80°;
// - the SkyDescriptor's gradient and sun everywhere else above the horizon;
// - below it a checkered floor plane one unit under the viewer (cells floor_cell units, so
//   they shrink towards the horizon: every scale at once), fading to sky.ground near the
//   horizon where the cells get smaller than a table or pixel could resolve.
// Deterministic: a function of the descriptor alone (the hash is SplitMix64).
struct SkylineDescriptor {
  SkyDescriptor sky;
  uint64_t seed = 7;             // building heights, colours, lit windows
  uint32_t buildings = 40;       // azimuth slots (9° each)
  float max_height_deg = 24.0f;  // tallest building's top
  float window_deg = 1.5f;       // window pitch on the facades
  float floor_cell = 0.35f;      // checker cell of the floor, units (the floor is 1 unit down)
};

// Equirectangular convention: u = 0.5 + atan2(y, x) / 2π (column), v = acos(z) / π (row, 0 = zenith).
struct Environment {
  uint32_t width = 0, height = 0;    // table size; 0 = no environment (black)
  std::vector<glm::vec3> table;      // width × height radiance, rows top (zenith) to bottom
  std::vector<float> row_cdf;        // height + 1, marginal over rows
  std::vector<float> column_cdf;     // height × (width + 1), conditional per row
  std::optional<SkyDescriptor> sky;  // set: radiance evaluated analytically
  std::optional<SkylineDescriptor> skyline;  // set (instead of sky): the same
  float scale = 1.0f;                // multiplies all radiance

  bool empty() const { return width == 0; }
};

struct EnvironmentSample {
  glm::vec3 direction{0.0f};  // world, unit, away from the scene
  glm::vec3 radiance{0.0f};
  float pdf = 0.0f;  // solid angle
};

Environment makeSkyEnvironment(const SkyDescriptor& sky, uint32_t table_width = 256, uint32_t table_height = 128);
// The sampling table is finer than the sky's (0.7° cells) so the windows and stripes are
// importance-sampled where they are, not smeared over their neighbours' cells.
Environment makeSkylineEnvironment(const SkylineDescriptor& skyline, uint32_t table_width = 512,
                                   uint32_t table_height = 256);
// Loads an equirectangular image (EXR, HDR, PNG...) with lfm::loadImage; errors name the path.
Result<Environment> loadEquirectEnvironment(const std::string& path, float scale = 1.0f);

glm::vec3 skyRadiance(const SkyDescriptor& sky, const glm::vec3& direction);
glm::vec3 skylineRadiance(const SkylineDescriptor& skyline, const glm::vec3& direction);  // direction unit
glm::vec3 environmentRadiance(const Environment& environment, const glm::vec3& direction);
EnvironmentSample sampleEnvironment(const Environment& environment, float u1, float u2);
float environmentPdf(const Environment& environment, const glm::vec3& direction);

// Isotropic point light: irradiance at distance d facing it is intensity / d².
struct PointLight {
  glm::vec3 position{0.0f};
  glm::vec3 intensity{1.0f};  // radiant intensity, W/sr
};

// Parallelogram corner + s·edge_u + t·edge_v, s, t in [0, 1], emitting `radiance` on the side
// of cross(edge_u, edge_v) only. Not visible to camera rays (the background stays transparent).
struct RectLight {
  glm::vec3 corner{0.0f};
  glm::vec3 edge_u{1.0f, 0.0f, 0.0f};
  glm::vec3 edge_v{0.0f, 1.0f, 0.0f};
  glm::vec3 radiance{1.0f};
};

struct RectLightSample {
  glm::vec3 direction{0.0f};  // from the shading point, unit
  float distance = 0.0f;
  float pdf = 0.0f;  // solid angle; 0 when the point sees the back side
};

RectLightSample sampleRectLight(const RectLight& light, const glm::vec3& from, float u1, float u2);
// Distance along the ray to the light's front face, or negative when it misses; *pdf gets the
// solid-angle pdf sampleRectLight would have had for that direction.
float intersectRectLight(const RectLight& light, const glm::vec3& origin, const glm::vec3& direction, float* pdf);

// Everything that illuminates a scene.
struct LightSet {
  std::vector<PointLight> point_lights;
  std::vector<RectLight> rect_lights;
  Environment environment;
};

// A rectangle of the given size centred at `centre`, facing `towards`, with radiance chosen so
// the irradiance it gives at `towards` (approximately, small-light limit) is `irradiance`.
RectLight rectLightFacing(const glm::vec3& centre, const glm::vec3& towards, float size, const glm::vec3& irradiance);

}  // namespace lfm

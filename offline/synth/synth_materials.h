#pragma once
// BSDFs of the ground-truth capture generator (lfmsynth), evaluated in a local shading frame:
// +z is the shading normal, +x the tangent, +y the bitangent. Every direction is a unit vector
// pointing away from the surface (wo towards the viewer, wi towards the light). Values are BSDF
// values f (1/sr), without the cosine; directions below the horizon (z <= 0) give 0.
//
// The material is glTF 2.0 metallic-roughness: F0 = mix(0.04, base_color, metallic), diffuse
// colour = base_color · (1 − metallic), alpha = roughness². Lobes:
// - Lambertian diffuse, weighted by (1 − specular · F_dielectric(v·h)) as in the glTF reference
//   BRDF (specular = 0, metallic = 0 gives an exactly Lambertian surface);
// - GGX specular with Smith height-correlated masking-shadowing and Schlick Fresnel; anisotropic
//   when `anisotropy` > 0 (smoother along the tangent: brushed along it);
// - optional sheen (KHR_materials_sheen: Charlie distribution, Neubelt-Pettineo visibility),
//   added on top (no albedo scaling of the base, so keep sheen_color small).
// Sampling picks one lobe by an estimate of its weight and samples it (visible GGX normals,
// cosine hemisphere for diffuse and sheen); pdfs are of the whole mixture, in solid angle.

#include <glm/glm.hpp>

namespace lfm {

// Parameters at one surface point (after texturing).
struct BsdfParams {
  glm::vec3 base_color{0.8f};    // linear RGB, [0, 1]
  float metallic = 0.0f;         // [0, 1]
  float roughness = 0.5f;        // perceptual, [0, 1]; clamped to kMinRoughness
  float anisotropy = 0.0f;       // [0, 1): alpha along the tangent = alpha · (1 − anisotropy)
  float specular = 1.0f;         // KHR_materials_specular factor: scales the dielectric Fresnel (0 = pure Lambert)
  glm::vec3 sheen_color{0.0f};   // linear RGB; 0 = no sheen lobe
  float sheen_roughness = 0.5f;  // (0, 1]
};

// Below this the GGX peak overflows float precision in the sampling pdf; 0.02 reads as a mirror.
constexpr float kMinRoughness = 0.02f;
constexpr float kPi = 3.14159265358979323846f;

struct BsdfSample {
  glm::vec3 wi{0.0f};     // local frame, unit
  glm::vec3 value{0.0f};  // f(wo, wi)
  float pdf = 0.0f;       // solid angle, of the full mixture; 0 = no sample
};

// --- Building blocks (exposed for tests) ---

// Schlick Fresnel: f0 + (1 − f0)(1 − cos)^5.
glm::vec3 schlickFresnel(const glm::vec3& f0, float cos_theta);
// Anisotropic GGX normal distribution D(h) (local frame, h.z > 0), alpha along x and y.
float ggxDistribution(const glm::vec3& h, float alpha_x, float alpha_y);
// Smith Lambda for GGX; G1 = 1 / (1 + Lambda).
float ggxLambda(const glm::vec3& w, float alpha_x, float alpha_y);
// Height-correlated masking-shadowing G2 = 1 / (1 + Lambda(wo) + Lambda(wi)).
float smithG2HeightCorrelated(const glm::vec3& wo, const glm::vec3& wi, float alpha_x, float alpha_y);
// Microfacet specular f = F · D · G2 / (4 |wo.z| |wi.z|).
glm::vec3 evalGgxSpecular(const glm::vec3& f0, float alpha_x, float alpha_y, const glm::vec3& wo, const glm::vec3& wi);
// Visible-normal sampling (Heitz 2018); u in [0, 1)². Returns h with h.z > 0.
glm::vec3 sampleGgxVisibleNormal(const glm::vec3& wo, float alpha_x, float alpha_y, float u1, float u2);
// pdf (solid angle) of wi = reflect(wo, h) with h from sampleGgxVisibleNormal.
float ggxReflectionPdf(const glm::vec3& wo, const glm::vec3& wi, float alpha_x, float alpha_y);
// Charlie sheen f = sheen_color · D_charlie(h) · V_neubelt(wo, wi).
glm::vec3 evalSheen(const glm::vec3& sheen_color, float sheen_roughness, const glm::vec3& wo, const glm::vec3& wi);
// Cosine-weighted hemisphere direction and its pdf cos/π.
glm::vec3 sampleCosineHemisphere(float u1, float u2);
inline float cosineHemispherePdf(const glm::vec3& wi) { return wi.z > 0 ? wi.z / kPi : 0.0f; }

// alpha_x (tangent) and alpha_y (bitangent) of params, clamped.
void ggxAlphas(const BsdfParams& params, float* alpha_x, float* alpha_y);

// --- The full material ---

glm::vec3 evalBsdf(const BsdfParams& params, const glm::vec3& wo, const glm::vec3& wi);
float bsdfPdf(const BsdfParams& params, const glm::vec3& wo, const glm::vec3& wi);
// u_lobe picks the lobe, (u1, u2) the direction; all in [0, 1). pdf 0 when wo is below the
// horizon or the sample falls below it.
BsdfSample sampleBsdf(const BsdfParams& params, const glm::vec3& wo, float u_lobe, float u1, float u2);

// --- Spatially varying materials ---

// How a SurfaceMaterial blends its two parameter sets over object space.
enum class MaterialPattern {
  Uniform,   // always `a`
  Stripes,   // smooth stripes along `axis`, period 1 / frequency
  Checker,   // 3D checker of cell size 1 / frequency
  Noise,     // smooth value noise (two octaves) of feature size 1 / frequency
  Gradient,  // linear in dot(position − origin, axis) over [0, 1 / frequency]: `a` at 0, `b` at the end
  // High-frequency texture at three scales: 0.5 · checker (cell 1 / frequency) + 0.25 · stripes
  // along `axis` (period 1 / (4 frequency)) + 0.25 · value noise (feature 1 / (16 frequency)).
  Multiscale,
};

struct SurfaceMaterial {
  BsdfParams a, b;  // blended per channel: mix(a, b, t), t in [0, 1]
  MaterialPattern pattern = MaterialPattern::Uniform;
  float frequency = 1.0f;  // 1 / object-space units
  glm::vec3 axis{0.0f, 0.0f, 1.0f};
  glm::vec3 origin{0.0f};
};

// Blend weight t in [0, 1] at an object-space position.
float patternWeight(const SurfaceMaterial& material, const glm::vec3& position);
BsdfParams evalSurfaceMaterial(const SurfaceMaterial& material, const glm::vec3& position);
BsdfParams mixBsdfParams(const BsdfParams& a, const BsdfParams& b, float t);

}  // namespace lfm

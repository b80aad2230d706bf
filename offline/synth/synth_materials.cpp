#include "offline/synth/synth_materials.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lfm {

namespace {

constexpr float kDielectricF0 = 0.04f;

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

glm::vec3 reflectAbout(const glm::vec3& w, const glm::vec3& h) { return 2.0f * glm::dot(w, h) * h - w; }

float dielectricFresnel(const BsdfParams& params, float cos_theta) {
  return params.specular * schlickFresnel(glm::vec3(kDielectricF0), cos_theta).x;
}

// mix(specular · F_dielectric, F_metal(base_color), metallic): the glTF reference BRDF's Fresnel.
glm::vec3 mixedFresnel(const BsdfParams& params, float cos_theta) {
  return glm::mix(glm::vec3(dielectricFresnel(params, cos_theta)), schlickFresnel(params.base_color, cos_theta),
                  params.metallic);
}

// Lambertian part of the glTF reference BRDF: what the dielectric Fresnel does not reflect.
glm::vec3 evalDiffuse(const BsdfParams& params, const glm::vec3& wo, const glm::vec3& wi) {
  glm::vec3 h = glm::normalize(wo + wi);
  float transmitted = 1.0f - dielectricFresnel(params, std::max(glm::dot(wo, h), 0.0f));
  return params.base_color * (1.0f - params.metallic) * (transmitted / kPi);
}

// GGX specular with the mixed Fresnel (evalGgxSpecular with F0 = 1 is the bare D·G term).
glm::vec3 evalSpecular(const BsdfParams& params, float ax, float ay, const glm::vec3& wo, const glm::vec3& wi) {
  glm::vec3 h = glm::normalize(wo + wi);
  return mixedFresnel(params, std::max(glm::dot(wo, h), 0.0f)) * evalGgxSpecular(glm::vec3(1.0f), ax, ay, wo, wi);
}

struct LobeWeights {
  float diffuse = 0, specular = 0, sheen = 0;  // sum to 1
};

// Rough estimate of each lobe's reflected energy, used only to choose which lobe to sample.
// Specular gets a floor so glossy dielectrics (F0 = 0.04) still sample their highlight often.
LobeWeights lobeWeights(const BsdfParams& params, const glm::vec3& wo) {
  LobeWeights w;
  w.diffuse = (1.0f - params.metallic) * luminance(params.base_color);
  float reflected = luminance(mixedFresnel(params, wo.z));
  w.specular = reflected > 0 ? std::max(reflected, 0.25f * w.diffuse) : 0.0f;
  w.sheen = 0.5f * luminance(params.sheen_color);
  float sum = w.diffuse + w.specular + w.sheen;
  if (!(sum > 0)) return {1.0f, 0.0f, 0.0f};
  w.diffuse /= sum;
  w.specular /= sum;
  w.sheen /= sum;
  return w;
}

float sheenAlpha(float sheen_roughness) { return std::max(sheen_roughness * sheen_roughness, 1e-3f); }

uint32_t hashLattice(int x, int y, int z) {
  uint32_t h = uint32_t(x) * 0x8da6b343u ^ uint32_t(y) * 0xd8163841u ^ uint32_t(z) * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

float latticeValue(int x, int y, int z) { return float(hashLattice(x, y, z) >> 8) * (1.0f / 16777216.0f); }

// Trilinear value noise with smoothstep fade, in [0, 1].
float valueNoise(const glm::vec3& p) {
  glm::vec3 cell = glm::floor(p);
  glm::vec3 f = p - cell;
  glm::vec3 s = f * f * (3.0f - 2.0f * f);
  int x = int(cell.x), y = int(cell.y), z = int(cell.z);
  float result = 0;
  for (int corner = 0; corner < 8; ++corner) {
    int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
    float weight = (dx ? s.x : 1 - s.x) * (dy ? s.y : 1 - s.y) * (dz ? s.z : 1 - s.z);
    result += weight * latticeValue(x + dx, y + dy, z + dz);
  }
  return result;
}

}  // namespace

glm::vec3 schlickFresnel(const glm::vec3& f0, float cos_theta) {
  float m = std::clamp(1.0f - cos_theta, 0.0f, 1.0f);
  float m2 = m * m;
  return f0 + (glm::vec3(1.0f) - f0) * (m2 * m2 * m);
}

float ggxDistribution(const glm::vec3& h, float alpha_x, float alpha_y) {
  if (h.z <= 0) return 0.0f;
  float x = h.x / alpha_x, y = h.y / alpha_y;
  float d = x * x + y * y + h.z * h.z;
  return 1.0f / (kPi * alpha_x * alpha_y * d * d);
}

float ggxLambda(const glm::vec3& w, float alpha_x, float alpha_y) {
  float z2 = w.z * w.z;
  if (z2 <= 0) return 1e30f;  // exactly grazing: fully masked
  float a2_tan2 = (alpha_x * alpha_x * w.x * w.x + alpha_y * alpha_y * w.y * w.y) / z2;
  return 0.5f * (std::sqrt(1.0f + a2_tan2) - 1.0f);
}

float smithG2HeightCorrelated(const glm::vec3& wo, const glm::vec3& wi, float alpha_x, float alpha_y) {
  return 1.0f / (1.0f + ggxLambda(wo, alpha_x, alpha_y) + ggxLambda(wi, alpha_x, alpha_y));
}

glm::vec3 evalGgxSpecular(const glm::vec3& f0, float alpha_x, float alpha_y, const glm::vec3& wo, const glm::vec3& wi) {
  if (wo.z <= 0 || wi.z <= 0) return glm::vec3(0.0f);
  glm::vec3 h = glm::normalize(wo + wi);
  float d = ggxDistribution(h, alpha_x, alpha_y);
  float g = smithG2HeightCorrelated(wo, wi, alpha_x, alpha_y);
  return schlickFresnel(f0, std::max(glm::dot(wo, h), 0.0f)) * (d * g / (4.0f * wo.z * wi.z));
}

glm::vec3 sampleGgxVisibleNormal(const glm::vec3& wo, float alpha_x, float alpha_y, float u1, float u2) {
  // Stretch to the unit-roughness configuration, sample the projected hemisphere, unstretch.
  glm::vec3 vh = glm::normalize(glm::vec3(alpha_x * wo.x, alpha_y * wo.y, wo.z));
  float len2 = vh.x * vh.x + vh.y * vh.y;
  glm::vec3 t1 = len2 > 0 ? glm::vec3(-vh.y, vh.x, 0.0f) / std::sqrt(len2) : glm::vec3(1.0f, 0.0f, 0.0f);
  glm::vec3 t2 = glm::cross(vh, t1);
  float r = std::sqrt(u1), phi = 2.0f * kPi * u2;
  float p1 = r * std::cos(phi), p2 = r * std::sin(phi);
  float s = 0.5f * (1.0f + vh.z);
  p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
  glm::vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
  return glm::normalize(glm::vec3(alpha_x * nh.x, alpha_y * nh.y, std::max(1e-7f, nh.z)));
}

float ggxReflectionPdf(const glm::vec3& wo, const glm::vec3& wi, float alpha_x, float alpha_y) {
  if (wo.z <= 0 || wi.z <= 0) return 0.0f;
  glm::vec3 h = glm::normalize(wo + wi);
  // D_visible(h) / (4 wo·h) with D_visible = G1(wo) · max(0, wo·h) · D(h) / wo.z.
  float g1 = 1.0f / (1.0f + ggxLambda(wo, alpha_x, alpha_y));
  return g1 * ggxDistribution(h, alpha_x, alpha_y) / (4.0f * wo.z);
}

glm::vec3 evalSheen(const glm::vec3& sheen_color, float sheen_roughness, const glm::vec3& wo, const glm::vec3& wi) {
  if (wo.z <= 0 || wi.z <= 0) return glm::vec3(0.0f);
  glm::vec3 h = glm::normalize(wo + wi);
  float inv_alpha = 1.0f / sheenAlpha(sheen_roughness);
  float sin2 = std::max(0.0f, 1.0f - h.z * h.z);
  float d = (2.0f + inv_alpha) * std::pow(sin2, 0.5f * inv_alpha) / (2.0f * kPi);
  float v = 1.0f / (4.0f * (wi.z + wo.z - wi.z * wo.z));
  return sheen_color * (d * v);
}

glm::vec3 sampleCosineHemisphere(float u1, float u2) {
  float r = std::sqrt(u1), phi = 2.0f * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u1))};
}

void ggxAlphas(const BsdfParams& params, float* alpha_x, float* alpha_y) {
  float r = std::clamp(params.roughness, kMinRoughness, 1.0f);
  float alpha = r * r;
  float min_alpha = kMinRoughness * kMinRoughness;
  *alpha_y = alpha;
  *alpha_x = std::max(alpha * (1.0f - std::clamp(params.anisotropy, 0.0f, 1.0f)), min_alpha);
}

glm::vec3 evalBsdf(const BsdfParams& params, const glm::vec3& wo, const glm::vec3& wi) {
  if (wo.z <= 0 || wi.z <= 0) return glm::vec3(0.0f);
  float ax, ay;
  ggxAlphas(params, &ax, &ay);
  glm::vec3 f = evalDiffuse(params, wo, wi) + evalSpecular(params, ax, ay, wo, wi);
  if (params.sheen_color != glm::vec3(0.0f)) f += evalSheen(params.sheen_color, params.sheen_roughness, wo, wi);
  return f;
}

float bsdfPdf(const BsdfParams& params, const glm::vec3& wo, const glm::vec3& wi) {
  if (wo.z <= 0 || wi.z <= 0) return 0.0f;
  float ax, ay;
  ggxAlphas(params, &ax, &ay);
  LobeWeights w = lobeWeights(params, wo);
  float cosine_pdf = cosineHemispherePdf(wi);
  return (w.diffuse + w.sheen) * cosine_pdf + w.specular * ggxReflectionPdf(wo, wi, ax, ay);
}

BsdfSample sampleBsdf(const BsdfParams& params, const glm::vec3& wo, float u_lobe, float u1, float u2) {
  BsdfSample sample;
  if (wo.z <= 0) return sample;
  LobeWeights w = lobeWeights(params, wo);
  if (u_lobe < w.specular) {
    float ax, ay;
    ggxAlphas(params, &ax, &ay);
    sample.wi = reflectAbout(wo, sampleGgxVisibleNormal(wo, ax, ay, u1, u2));
  } else {
    sample.wi = sampleCosineHemisphere(u1, u2);  // diffuse and sheen share cosine sampling
  }
  if (sample.wi.z <= 0) return sample;
  sample.pdf = bsdfPdf(params, wo, sample.wi);
  sample.value = evalBsdf(params, wo, sample.wi);
  if (!(sample.pdf > 0) || !std::isfinite(sample.pdf)) sample.pdf = 0;
  return sample;
}

BsdfParams mixBsdfParams(const BsdfParams& a, const BsdfParams& b, float t) {
  BsdfParams m;
  m.base_color = glm::mix(a.base_color, b.base_color, t);
  m.metallic = glm::mix(a.metallic, b.metallic, t);
  m.roughness = glm::mix(a.roughness, b.roughness, t);
  m.anisotropy = glm::mix(a.anisotropy, b.anisotropy, t);
  m.specular = glm::mix(a.specular, b.specular, t);
  m.sheen_color = glm::mix(a.sheen_color, b.sheen_color, t);
  m.sheen_roughness = glm::mix(a.sheen_roughness, b.sheen_roughness, t);
  return m;
}

float patternWeight(const SurfaceMaterial& material, const glm::vec3& position) {
  glm::vec3 p = (position - material.origin) * material.frequency;
  switch (material.pattern) {
    case MaterialPattern::Uniform: return 0.0f;
    case MaterialPattern::Stripes: return 0.5f + 0.5f * std::sin(2.0f * kPi * glm::dot(p, material.axis));
    case MaterialPattern::Checker: {
      glm::vec3 c = glm::floor(p);
      return float((int64_t(c.x) + int64_t(c.y) + int64_t(c.z)) & 1);
    }
    case MaterialPattern::Noise: return std::clamp((2.0f * valueNoise(p) + valueNoise(3.1f * p)) / 3.0f, 0.0f, 1.0f);
    case MaterialPattern::Gradient: return std::clamp(glm::dot(p, material.axis), 0.0f, 1.0f);
    case MaterialPattern::Multiscale: {
      glm::vec3 c = glm::floor(p);
      float checker = float((int64_t(c.x) + int64_t(c.y) + int64_t(c.z)) & 1);
      float stripes = 0.5f + 0.5f * std::sin(2.0f * kPi * 4.0f * glm::dot(p, material.axis));
      return std::clamp(0.5f * checker + 0.25f * stripes + 0.25f * valueNoise(16.0f * p), 0.0f, 1.0f);
    }
  }
  return 0.0f;
}

BsdfParams evalSurfaceMaterial(const SurfaceMaterial& material, const glm::vec3& position) {
  if (material.pattern == MaterialPattern::Uniform) return material.a;
  return mixBsdfParams(material.a, material.b, patternWeight(material, position));
}

}  // namespace lfm

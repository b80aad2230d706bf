#include "offline/synth/synth_materials.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace lfm {
namespace {

glm::vec3 directionAt(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Midpoint quadrature of g over the upper hemisphere in (θ, φ), dω = sin θ dθ dφ. 512² cells:
// θ steps of 0.18°, fine enough for lobes of alpha ≥ 0.16 (roughness ≥ 0.4, ~9° wide) to 0.1 %.
double hemisphereIntegral(const std::function<double(const glm::vec3&)>& g, int n = 512) {
  double sum = 0;
  double d_theta = 0.5 * kPi / n, d_phi = 2.0 * kPi / n;
  for (int i = 0; i < n; ++i) {
    float theta = float((i + 0.5) * d_theta);
    double weight = std::sin(theta) * d_theta * d_phi;
    for (int j = 0; j < n; ++j) sum += weight * g(directionAt(theta, float((j + 0.5) * d_phi)));
  }
  return sum;
}

// Monte Carlo estimate of the directional albedo ∫ f cos dω through sampleBsdf, 64 × 64 strata.
glm::dvec3 sampledAlbedo(const BsdfParams& params, const glm::vec3& wo, uint32_t seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const int n = 64;
  glm::dvec3 sum(0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      float u1 = std::min((i + u(rng)) / n, 0.99999994f), u2 = std::min((j + u(rng)) / n, 0.99999994f);
      BsdfSample s = sampleBsdf(params, wo, u(rng), u1, u2);
      if (s.pdf > 0) sum += glm::dvec3(s.value * s.wi.z / s.pdf);
    }
  }
  return sum / double(n * n);
}

double ggxWhiteFurnaceAlbedo(float alpha, const glm::vec3& wo) {
  // With F0 = 1 and visible-normal sampling, f cos / pdf = G2 / G1(wo), so the estimate is smooth.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const int n = 128;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      glm::vec3 h = sampleGgxVisibleNormal(wo, alpha, alpha, (i + u(rng)) / n, (j + u(rng)) / n);
      glm::vec3 wi = 2.0f * glm::dot(wo, h) * h - wo;
      float pdf = ggxReflectionPdf(wo, wi, alpha, alpha);
      if (wi.z > 0 && pdf > 0) sum += evalGgxSpecular(glm::vec3(1.0f), alpha, alpha, wo, wi).x * wi.z / pdf;
    }
  }
  return sum / double(n * n);
}

TEST(SynthMaterials, LambertianIntegratesToAlbedo) {
  // specular = 0 and metallic = 0 make the material exactly Lambertian: f = albedo / π.
  BsdfParams lambert;
  lambert.base_color = {0.2f, 0.5f, 0.9f};
  lambert.specular = 0.0f;
  glm::vec3 wo = directionAt(0.7f, 0.3f);
  double quadrature = hemisphereIntegral([&](const glm::vec3& wi) { return evalBsdf(lambert, wo, wi).g * wi.z; });
  EXPECT_NEAR(quadrature, 0.5, 1e-4);  // midpoint rule error on a smooth integrand
  // Cosine sampling matches f · cos exactly, so every sample weighs albedo: no variance.
  glm::dvec3 sampled = sampledAlbedo(lambert, wo);
  EXPECT_NEAR(sampled.r, 0.2, 1e-5);
  EXPECT_NEAR(sampled.g, 0.5, 1e-5);
  EXPECT_NEAR(sampled.b, 0.9, 1e-5);
  EXPECT_NEAR(hemisphereIntegral([](const glm::vec3& wi) { return cosineHemispherePdf(wi); }), 1.0, 1e-4);
}

TEST(SynthMaterials, GgxWhiteFurnaceIsAtMostOneAndNearOneWhenSmooth) {
  for (float roughness : {0.1f, 0.3f, 0.6f, 1.0f}) {
    for (float theta_deg : {0.0f, 30.0f, 60.0f, 80.0f}) {
      glm::vec3 wo = directionAt(theta_deg * kPi / 180.0f, 0.4f);
      double albedo = ggxWhiteFurnaceAlbedo(roughness * roughness, wo);
      SCOPED_TRACE(testing::Message() << "roughness " << roughness << " theta " << theta_deg);
      // Single scattering loses energy (multiple bounces are not modelled) but never gains:
      // G2 <= G1 sample by sample, so the estimate is <= 1 up to float rounding.
      EXPECT_LE(albedo, 1.0 + 1e-5);
      // At alpha 1, D = 1/π is constant, so at normal incidence half of D·cos (θh > 45°)
      // reflects below the horizon and shadowing takes more: the quadrature value is 0.307.
      EXPECT_GT(albedo, 0.25);
      // Alpha 0.01: the microfacet lobe barely masks itself below 60°; loss < 1 % (Heitz 2014).
      if (roughness == 0.1f && theta_deg <= 60.0f) {
        EXPECT_GT(albedo, 0.99);
      }
    }
  }
}

TEST(SynthMaterials, SampledPdfMatchesEvaluation) {
  // For every lobe mixture: the Monte Carlo estimate of ∫ f cos dω through sampleBsdf (which
  // divides by the returned pdf) equals the quadrature of the same integral. 4096 stratified
  // samples of these lobes give ~0.5 % standard error; 2 % tolerance is 4 sigma.
  std::vector<BsdfParams> cases(4);
  cases[0].roughness = 0.5f;
  cases[1].roughness = 0.4f, cases[1].metallic = 1.0f, cases[1].base_color = {0.9f, 0.6f, 0.3f};
  cases[2].roughness = 0.6f, cases[2].metallic = 1.0f, cases[2].anisotropy = 0.7f;
  cases[3].roughness = 0.8f, cases[3].sheen_color = glm::vec3(0.5f), cases[3].sheen_roughness = 0.5f;
  glm::vec3 wo = directionAt(0.7f, 1.1f);
  for (size_t c = 0; c < cases.size(); ++c) {
    SCOPED_TRACE(testing::Message() << "case " << c);
    double quadrature = hemisphereIntegral([&](const glm::vec3& wi) { return evalBsdf(cases[c], wo, wi).g * wi.z; });
    double sampled = sampledAlbedo(cases[c], wo).g;
    EXPECT_NEAR(sampled, quadrature, 0.02 * quadrature);
    // The pdf is a density: it integrates to at most 1 (reflections below the horizon are lost).
    double pdf_mass = hemisphereIntegral([&](const glm::vec3& wi) { return bsdfPdf(cases[c], wo, wi); });
    EXPECT_LE(pdf_mass, 1.0 + 1e-3);
    EXPECT_GT(pdf_mass, 0.9);
    // A sample reports the same pdf and value as evaluating its direction.
    BsdfSample s = sampleBsdf(cases[c], wo, 0.3f, 0.6f, 0.2f);
    ASSERT_GT(s.pdf, 0.0f);
    EXPECT_FLOAT_EQ(s.pdf, bsdfPdf(cases[c], wo, s.wi));
    EXPECT_FLOAT_EQ(s.value.g, evalBsdf(cases[c], wo, s.wi).g);
  }
}

TEST(SynthMaterials, AnisotropicGgxReducesToIsotropic) {
  const float alpha = 0.3f;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.05f, 1.4f), phi(0.0f, 2.0f * kPi);
  for (int i = 0; i < 200; ++i) {
    glm::vec3 wo = directionAt(u(rng), phi(rng)), wi = directionAt(u(rng), phi(rng));
    glm::vec3 h = glm::normalize(wo + wi);
    // Closed-form isotropic GGX: D = α² / (π (cos²θ (α² − 1) + 1)²), Λ = (√(1 + α² tan²θ) − 1) / 2.
    float c2 = h.z * h.z, a2 = alpha * alpha;
    float d_iso = a2 / (kPi * (c2 * (a2 - 1.0f) + 1.0f) * (c2 * (a2 - 1.0f) + 1.0f));
    EXPECT_NEAR(ggxDistribution(h, alpha, alpha), d_iso, 1e-4f * d_iso);
    auto lambda_iso = [&](const glm::vec3& w) {
      return 0.5f * (std::sqrt(1.0f + a2 * (1.0f - w.z * w.z) / (w.z * w.z)) - 1.0f);
    };
    EXPECT_NEAR(ggxLambda(wo, alpha, alpha), lambda_iso(wo), 1e-4f * (1.0f + lambda_iso(wo)));
    // Swapping the alphas is the same as rotating both directions by 90° about the normal.
    auto rot = [](const glm::vec3& w) { return glm::vec3(-w.y, w.x, w.z); };
    glm::vec3 f = evalGgxSpecular(glm::vec3(1.0f), 0.1f, 0.5f, wo, wi);
    glm::vec3 f_rot = evalGgxSpecular(glm::vec3(1.0f), 0.5f, 0.1f, rot(wo), rot(wi));
    EXPECT_NEAR(f.x, f_rot.x, 1e-4f * (1.0f + f.x));
  }
  BsdfParams iso;
  iso.roughness = 0.5f;
  float ax, ay;
  ggxAlphas(iso, &ax, &ay);
  EXPECT_EQ(ax, ay);
}

TEST(SynthMaterials, ReciprocalInLightAndView) {
  // Every lobe is symmetric in (wo, wi) except the diffuse Fresnel weight, which uses v·h = l·h.
  BsdfParams p;
  p.roughness = 0.35f, p.metallic = 0.3f, p.anisotropy = 0.5f, p.sheen_color = glm::vec3(0.3f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.05f, 1.5f), phi(0.0f, 2.0f * kPi);
  for (int i = 0; i < 200; ++i) {
    glm::vec3 a = directionAt(u(rng), phi(rng)), b = directionAt(u(rng), phi(rng));
    glm::vec3 fab = evalBsdf(p, a, b), fba = evalBsdf(p, b, a);
    EXPECT_NEAR(fab.r, fba.r, 1e-4f * (1.0f + fab.r));
  }
}

TEST(SynthMaterials, GrazingAnglesStayFinite) {
  std::vector<BsdfParams> cases(3);
  cases[0].roughness = 0.0f;  // clamped to kMinRoughness
  cases[1].roughness = 1.0f, cases[1].sheen_color = glm::vec3(1.0f), cases[1].sheen_roughness = 0.0f;
  cases[2].roughness = 0.3f, cases[2].metallic = 1.0f, cases[2].anisotropy = 1.0f;
  std::vector<glm::vec3> directions = {{1, 0, 0},
                                       glm::normalize(glm::vec3(1, 0, 1e-7f)),
                                       glm::normalize(glm::vec3(0.3f, 1, 1e-4f)),
                                       {0, 0, 1},
                                       {0, 0.6f, -0.8f}};
  for (const BsdfParams& p : cases) {
    for (const glm::vec3& wo : directions) {
      for (const glm::vec3& wi : directions) {
        glm::vec3 f = evalBsdf(p, wo, wi);
        float pdf = bsdfPdf(p, wo, wi);
        EXPECT_TRUE(std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z) && f.x >= 0);
        EXPECT_TRUE(std::isfinite(pdf) && pdf >= 0);
      }
      for (float ul : {0.0f, 0.5f, 0.99f}) {
        BsdfSample s = sampleBsdf(p, wo, ul, 0.999f, 0.25f);
        EXPECT_TRUE(std::isfinite(s.pdf) && s.pdf >= 0);
        EXPECT_TRUE(std::isfinite(s.value.x) && std::isfinite(s.wi.x));
      }
    }
  }
}

TEST(SynthMaterials, PatternsBlendTheTwoParameterSets) {
  SurfaceMaterial m;
  m.a.roughness = 0.02f;
  m.b.roughness = 1.0f;
  m.pattern = MaterialPattern::Gradient;
  m.origin = {0, 0, 1};
  m.axis = {0, 0, -1};
  m.frequency = 0.5f;
  EXPECT_FLOAT_EQ(evalSurfaceMaterial(m, {0, 0, 1}).roughness, 0.02f);
  EXPECT_FLOAT_EQ(evalSurfaceMaterial(m, {0, 0, -1}).roughness, 1.0f);
  EXPECT_NEAR(evalSurfaceMaterial(m, {0.5f, 0, 0}).roughness, 0.51f, 1e-6f);
  m.pattern = MaterialPattern::Checker;
  m.frequency = 1.0f;
  EXPECT_NE(patternWeight(m, {0.5f, 0.5f, 0.5f}), patternWeight(m, {1.5f, 0.5f, 0.5f}));
  m.pattern = MaterialPattern::Noise;
  float lo = 1, hi = 0;
  for (int i = 0; i < 1000; ++i) {
    float t = patternWeight(m, {0.37f * i, 0.11f * i, -0.23f * i});
    lo = std::min(lo, t), hi = std::max(hi, t);
  }
  EXPECT_GE(lo, 0.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_GT(hi - lo, 0.3f);  // it does vary
}

}  // namespace
}  // namespace lfm

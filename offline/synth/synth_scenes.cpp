#include "offline/synth/synth_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "offline/capture/mesh_loader.h"

namespace lfm {

namespace {

struct ProfilePoint {
  float r, z;
};

// Arc of (r, z) points around (cr, cz), angles in degrees from +r towards +z, excluding the start.
void appendArc(std::vector<ProfilePoint>* profile, float cr, float cz, float radius, float from_deg, float to_deg) {
  int steps = std::max(2, int(std::ceil(std::abs(to_deg - from_deg) / 12.0f)));
  for (int i = 1; i <= steps; ++i) {
    float a = glm::radians(from_deg + (to_deg - from_deg) * float(i) / float(steps));
    profile->push_back({cr + radius * std::cos(a), cz + radius * std::sin(a)});
  }
}

// Straight segment to (r, z), subdivided so smooth normals stay close to the true surface.
void appendLine(std::vector<ProfilePoint>* profile, float r, float z, int steps) {
  ProfilePoint from = profile->back();
  for (int i = 1; i <= steps; ++i) {
    float t = float(i) / float(steps);
    profile->push_back({from.r + (r - from.r) * t, from.z + (z - from.z) * t});
  }
}

// Pawn-like silhouette from the bottom centre to the top of the head, both on the axis.
std::vector<ProfilePoint> chessProfile() {
  std::vector<ProfilePoint> p{{0.0f, 0.0f}};
  appendLine(&p, 0.72f, 0.0f, 3);               // underside
  appendArc(&p, 0.72f, 0.12f, 0.12f, -90, 90);  // base torus
  appendLine(&p, 0.62f, 0.26f, 1);
  appendArc(&p, 0.62f, 0.32f, 0.06f, -90, 90);    // bead
  appendArc(&p, 0.62f, 0.62f, 0.24f, -90, -180);  // cove into the stem
  appendLine(&p, 0.30f, 1.10f, 6);                // tapering stem
  appendLine(&p, 0.48f, 1.14f, 1);                // collar
  appendArc(&p, 0.48f, 1.20f, 0.06f, -90, 90);
  appendLine(&p, 0.25f, 1.334f, 2);               // neck
  appendArc(&p, 0.0f, 1.62f, 0.38f, -48.9f, 90);  // head, ends on the axis
  p.back().r = 0.0f;
  return p;
}

uint32_t addVertex(TriangleMesh* mesh, const glm::vec3& p) {
  mesh->positions.insert(mesh->positions.end(), {p.x, p.y, p.z});
  return mesh->vertexCount() - 1;
}

void addTriangle(TriangleMesh* mesh, uint32_t a, uint32_t b, uint32_t c) {
  mesh->indices.insert(mesh->indices.end(), {a, b, c});
}

// Revolves a profile whose ends lie on the axis: one pole vertex per end, `segments` vertices
// per ring, the seam welded (ring index wraps), triangles counter-clockwise from outside.
TriangleMesh revolveProfile(const std::vector<ProfilePoint>& profile, uint32_t segments) {
  TriangleMesh mesh;
  uint32_t bottom = addVertex(&mesh, {0.0f, 0.0f, profile.front().z});
  uint32_t first_ring = mesh.vertexCount();
  uint32_t ring_count = uint32_t(profile.size()) - 2;
  for (uint32_t k = 1; k + 1 < profile.size(); ++k) {
    for (uint32_t j = 0; j < segments; ++j) {
      float a = 2.0f * kPi * float(j) / float(segments);
      addVertex(&mesh, {profile[k].r * std::cos(a), profile[k].r * std::sin(a), profile[k].z});
    }
  }
  uint32_t top = addVertex(&mesh, {0.0f, 0.0f, profile.back().z});
  auto ring = [&](uint32_t k, uint32_t j) { return first_ring + k * segments + j % segments; };
  for (uint32_t j = 0; j < segments; ++j) addTriangle(&mesh, bottom, ring(0, j + 1), ring(0, j));
  for (uint32_t k = 0; k + 1 < ring_count; ++k) {
    for (uint32_t j = 0; j < segments; ++j) {
      addTriangle(&mesh, ring(k, j), ring(k, j + 1), ring(k + 1, j + 1));
      addTriangle(&mesh, ring(k, j), ring(k + 1, j + 1), ring(k + 1, j));
    }
  }
  for (uint32_t j = 0; j < segments; ++j) addTriangle(&mesh, ring(ring_count - 1, j), ring(ring_count - 1, j + 1), top);
  return mesh;
}

// Quad grid over (i, j) in [0, nu) × [0, nv), both wrapping, counter-clockwise when
// d/di × d/dj points outward.
void addWrappedGrid(TriangleMesh* mesh, uint32_t nu, uint32_t nv) {
  auto at = [&](uint32_t i, uint32_t j) { return (i % nu) * nv + j % nv; };
  for (uint32_t i = 0; i < nu; ++i) {
    for (uint32_t j = 0; j < nv; ++j) {
      addTriangle(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1));
      addTriangle(mesh, at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
}

MeshMaterial meshMaterialOf(const std::string& name, const BsdfParams& p) {
  MeshMaterial m;
  m.name = name;
  m.base_color[0] = p.base_color.r, m.base_color[1] = p.base_color.g, m.base_color[2] = p.base_color.b;
  m.metallic = p.metallic;
  m.roughness = p.roughness;
  return m;
}

void addMaterial(SynthScene* scene, const std::string& name, const SurfaceMaterial& material) {
  scene->materials.push_back(material);
  scene->mesh.materials.push_back(meshMaterialOf(name, material.a));
}

SynthScene finishScene(SynthScene scene) {
  fitBounds(&scene);
  scene.lights = defaultLights(scene.bounds_centre, scene.bounds_radius);
  return scene;
}

// Flips every triangle when the mesh encloses negative volume, so windings face outward
// whatever orientation a generator's parametrisation happened to give.
void orientOutward(TriangleMesh* mesh) {
  double volume6 = 0;
  auto position = [&](uint32_t v) {
    return glm::dvec3(mesh->positions[3 * v], mesh->positions[3 * v + 1], mesh->positions[3 * v + 2]);
  };
  for (uint32_t t = 0; t < mesh->triangleCount(); ++t) {
    const uint32_t* tri = &mesh->indices[size_t(t) * 3];
    volume6 += glm::dot(position(tri[0]), glm::cross(position(tri[1]), position(tri[2])));
  }
  if (volume6 >= 0) return;
  for (uint32_t t = 0; t < mesh->triangleCount(); ++t) std::swap(mesh->indices[3 * t + 1], mesh->indices[3 * t + 2]);
}

// Unit sphere pushed out by a smooth sum of low-frequency bumps (radius 0.8 … 1.2), latitude
// bands × segments; closed, welded, normals from the triangles.
TriangleMesh bumpyBlob(uint32_t segments, uint32_t rings) {
  std::vector<ProfilePoint> profile;
  for (uint32_t k = 0; k <= rings; ++k) {
    float polar = kPi * float(k) / float(rings);
    profile.push_back({std::sin(polar), -std::cos(polar)});
  }
  profile.front().r = profile.back().r = 0.0f;
  TriangleMesh mesh = revolveProfile(profile, segments);
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    const float* q = &mesh.positions[3 * v];
    glm::vec3 d = glm::normalize(glm::vec3(q[0], q[1], q[2]));
    float bumps = 0.10f * std::sin(3.0f * d.x + 1.0f) * std::sin(4.0f * d.y + 2.0f) * std::sin(5.0f * d.z + 0.5f) +
                  0.06f * std::sin(7.0f * d.x - 2.0f * d.z) * std::cos(6.0f * d.y + 1.5f) +
                  0.04f * std::sin(11.0f * d.z + 3.0f * d.x);
    glm::vec3 p = d * (1.0f + bumps);
    mesh.positions[3 * v] = p.x, mesh.positions[3 * v + 1] = p.y, mesh.positions[3 * v + 2] = p.z;
  }
  computeSmoothNormals(&mesh);
  return mesh;
}

// The multi-scale texture of the textured and photo scenes: warm stone and dark slate.
SurfaceMaterial multiscaleTexture(float frequency) {
  SurfaceMaterial m;
  m.a.base_color = {0.78f, 0.70f, 0.55f};
  m.a.roughness = 0.55f;
  m.b.base_color = {0.08f, 0.10f, 0.16f};
  m.b.roughness = 0.7f;
  m.pattern = MaterialPattern::Multiscale;
  m.frequency = frequency;
  m.axis = glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f));
  return m;
}

// Uniform Catmull-Rom through the control points, sampled by arc length into about `count`
// points; the first and last points lie on the axis and are mirrored across it as the end
// tangents' phantom points, so the ends meet the axis horizontally (smooth poles).
std::vector<ProfilePoint> smoothProfile(const std::vector<ProfilePoint>& control, uint32_t count) {
  std::vector<ProfilePoint> c;
  c.push_back({-control[1].r, control[1].z});
  c.insert(c.end(), control.begin(), control.end());
  c.push_back({-control[control.size() - 2].r, control[control.size() - 2].z});
  double total = 0;
  std::vector<double> lengths;
  for (size_t k = 1; k + 2 < c.size(); ++k) {
    lengths.push_back(std::hypot(c[k + 1].r - c[k].r, c[k + 1].z - c[k].z));
    total += lengths.back();
  }
  std::vector<ProfilePoint> profile{control.front()};
  for (size_t k = 1; k + 2 < c.size(); ++k) {
    const ProfilePoint &p0 = c[k - 1], &p1 = c[k], &p2 = c[k + 1], &p3 = c[k + 2];
    int steps = std::max(1, int(std::lround(lengths[k - 1] / total * double(count))));
    for (int i = 1; i <= steps; ++i) {
      float t = float(i) / float(steps), t2 = t * t, t3 = t2 * t;
      auto blend = [&](float a, float b, float cc, float d) {
        return 0.5f * (2 * b + (cc - a) * t + (2 * a - 5 * b + 4 * cc - d) * t2 + (3 * b - a - 3 * cc + d) * t3);
      };
      profile.push_back({blend(p0.r, p1.r, p2.r, p3.r), blend(p0.z, p1.z, p2.z, p3.z)});
    }
  }
  profile.back() = control.back();
  return profile;
}

// Closed vase of revolution, height 2: a rounded foot, a belly (r 0.8), a concave neck (r 0.27),
// a flared lip and a shallow domed lid; convex, concave and saddle regions, so the curvature
// (and with it a mirror's magnification of its surroundings) varies over the surface.
std::vector<ProfilePoint> vaseControlPoints() {
  return {{0.0f, 0.0f},   {0.30f, 0.0f},  {0.46f, 0.03f}, {0.52f, 0.12f}, {0.62f, 0.35f},
          {0.80f, 0.70f}, {0.74f, 1.02f}, {0.48f, 1.32f}, {0.27f, 1.56f}, {0.29f, 1.72f},
          {0.42f, 1.87f}, {0.40f, 1.97f}, {0.22f, 2.0f},  {0.0f, 2.0f}};
}

// Scales each ring's radius by 1 + a(z) cos(lobes · θ − twist · z) with a = amplitude ·
// sin²(π z / height): twisted flutes that vanish at the poles, so the vase has no symmetry a
// mirror's reflections could hide behind.
void fluteAroundAxis(TriangleMesh* mesh, int lobes, float amplitude, float twist, float height) {
  for (uint32_t v = 0; v < mesh->vertexCount(); ++v) {
    float* p = &mesh->positions[3 * v];
    float s = std::sin(kPi * p[2] / height);
    float scale = 1.0f + amplitude * s * s * std::cos(float(lobes) * std::atan2(p[1], p[0]) - twist * p[2]);
    p[0] *= scale, p[1] *= scale;
  }
}
}  // namespace

void computeSmoothNormals(TriangleMesh* mesh) {
  std::vector<glm::vec3> sums(mesh->vertexCount(), glm::vec3(0.0f));
  auto position = [&](uint32_t v) {
    return glm::vec3(mesh->positions[3 * v], mesh->positions[3 * v + 1], mesh->positions[3 * v + 2]);
  };
  for (uint32_t t = 0; t < mesh->triangleCount(); ++t) {
    const uint32_t* tri = &mesh->indices[size_t(t) * 3];
    glm::vec3 area_normal = glm::cross(position(tri[1]) - position(tri[0]), position(tri[2]) - position(tri[0]));
    for (int c = 0; c < 3; ++c) sums[tri[c]] += area_normal;  // |cross| = 2 · area: area weighting
  }
  mesh->normals.resize(mesh->positions.size());
  for (uint32_t v = 0; v < mesh->vertexCount(); ++v) {
    float len = glm::length(sums[v]);
    glm::vec3 n = len > 0 ? sums[v] / len : glm::vec3(0, 0, 1);
    mesh->normals[3 * v] = n.x, mesh->normals[3 * v + 1] = n.y, mesh->normals[3 * v + 2] = n.z;
  }
}

void fitBounds(SynthScene* scene) {
  const std::vector<float>& p = scene->mesh.positions;
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (size_t i = 0; i + 2 < p.size(); i += 3) {
    lo = glm::min(lo, glm::vec3(p[i], p[i + 1], p[i + 2]));
    hi = glm::max(hi, glm::vec3(p[i], p[i + 1], p[i + 2]));
  }
  scene->bounds_centre = p.empty() ? glm::vec3(0.0f) : 0.5f * (lo + hi);
  float radius2 = 0;
  for (size_t i = 0; i + 2 < p.size(); i += 3) {
    glm::vec3 d = glm::vec3(p[i], p[i + 1], p[i + 2]) - scene->bounds_centre;
    radius2 = std::max(radius2, glm::dot(d, d));
  }
  scene->bounds_radius = std::max(std::sqrt(radius2), 1e-6f);
}

LightSet defaultLights(const glm::vec3& centre, float radius) {
  LightSet lights;
  lights.environment = makeSkyEnvironment(SkyDescriptor{});
  lights.environment.scale = 0.5f;
  glm::vec3 key_position = centre + 4.0f * radius * glm::normalize(glm::vec3(-0.6f, -0.5f, 0.75f));
  lights.rect_lights.push_back(rectLightFacing(key_position, centre, 1.5f * radius, glm::vec3(1.3f, 1.25f, 1.15f)));
  glm::vec3 fill_offset = 4.0f * radius * glm::normalize(glm::vec3(0.8f, 0.6f, 0.3f));
  float d2 = glm::dot(fill_offset, fill_offset);
  lights.point_lights.push_back({centre + fill_offset, glm::vec3(0.30f, 0.33f, 0.40f) * d2});
  return lights;
}

SynthScene makeChessScene(const SceneDetail& detail) {
  SynthScene scene;
  scene.name = "chess";
  scene.mesh = revolveProfile(chessProfile(), detail.segments);
  computeSmoothNormals(&scene.mesh);
  SurfaceMaterial ivory;
  ivory.a.base_color = {0.86f, 0.80f, 0.66f};
  ivory.a.roughness = 0.12f;
  ivory.b.base_color = {0.62f, 0.40f, 0.22f};
  ivory.b.roughness = 0.45f;
  ivory.pattern = MaterialPattern::Noise;
  ivory.frequency = 3.5f;
  addMaterial(&scene, "chess_ivory", ivory);
  SurfaceMaterial felt;
  felt.a.base_color = {0.04f, 0.22f, 0.07f};
  felt.a.roughness = 1.0f;
  felt.a.sheen_color = {0.25f, 0.55f, 0.30f};
  felt.a.sheen_roughness = 0.4f;
  addMaterial(&scene, "chess_felt", felt);
  // The felt pad is the underside fan and disk: triangles whose corners all lie on z = 0.
  scene.mesh.material_of_triangle.resize(scene.mesh.triangleCount());
  for (uint32_t t = 0; t < scene.mesh.triangleCount(); ++t) {
    bool flat = true;
    for (int c = 0; c < 3; ++c) flat = flat && scene.mesh.positions[3 * scene.mesh.indices[3 * t + c] + 2] == 0.0f;
    scene.mesh.material_of_triangle[t] = flat ? 1 : 0;
  }
  return finishScene(std::move(scene));
}

SynthScene makeSphereScene(const SceneDetail& detail) {
  std::vector<ProfilePoint> profile;
  for (uint32_t k = 0; k <= detail.rings; ++k) {
    float polar = kPi * float(k) / float(detail.rings);  // from the south pole up
    profile.push_back({std::sin(polar), -std::cos(polar)});
  }
  profile.front().r = profile.back().r = 0.0f;
  SynthScene scene;
  scene.name = "sphere";
  scene.mesh = revolveProfile(profile, detail.segments);
  scene.mesh.normals = scene.mesh.positions;  // unit sphere at the origin: n = p
  SurfaceMaterial metal;
  metal.a.base_color = {0.95f, 0.93f, 0.88f};
  metal.a.metallic = 1.0f;
  metal.a.roughness = 0.02f;
  metal.b = metal.a;
  metal.b.roughness = 1.0f;
  metal.pattern = MaterialPattern::Gradient;  // t = (1 − z) / 2: 0 at the north pole, 1 at the south
  metal.origin = {0.0f, 0.0f, 1.0f};
  metal.axis = {0.0f, 0.0f, -1.0f};
  metal.frequency = 0.5f;
  addMaterial(&scene, "sphere_metal_mirror_to_matte", metal);
  return finishScene(std::move(scene));
}

SynthScene makeTorusScene(const SceneDetail& detail) {
  const float kMajor = 1.0f, kMinor = 0.35f;
  uint32_t nu = detail.segments, nv = std::max(8u, detail.rings * 3 / 4);
  SynthScene scene;
  scene.name = "torus";
  for (uint32_t i = 0; i < nu; ++i) {
    float phi = 2.0f * kPi * float(i) / float(nu);
    glm::vec3 radial(std::cos(phi), std::sin(phi), 0.0f), along(-std::sin(phi), std::cos(phi), 0.0f);
    for (uint32_t j = 0; j < nv; ++j) {
      float theta = 2.0f * kPi * float(j) / float(nv);
      glm::vec3 n = std::cos(theta) * radial + glm::vec3(0, 0, std::sin(theta));
      addVertex(&scene.mesh, kMajor * radial + kMinor * n);
      scene.mesh.normals.insert(scene.mesh.normals.end(), {n.x, n.y, n.z});
      scene.tangents.insert(scene.tangents.end(), {along.x, along.y, along.z});
    }
  }
  addWrappedGrid(&scene.mesh, nu, nv);  // d/dφ × d/dθ = along × (tube up) points outward
  SurfaceMaterial brushed;
  brushed.a.base_color = {0.91f, 0.92f, 0.93f};
  brushed.a.metallic = 1.0f;
  brushed.a.roughness = 0.45f;
  brushed.a.anisotropy = 0.9f;
  addMaterial(&scene, "torus_brushed_aluminium", brushed);
  return finishScene(std::move(scene));
}

SynthScene makeRoughScene(const SceneDetail& detail) {
  // Trefoil c(t) = (sin t + 2 sin 2t, cos t − 2 cos 2t, −sin 3t) / 3: its xy speed is ≥ 3 / 3 and
  // its z speed ≤ 3 / 3 with equality nowhere together, so the tangent is never vertical and
  // cross(tangent, z) gives a frame that closes up around the loop without a twist.
  const float kScale = 1.0f / 3.0f, kTube = 0.4f / 3.0f;
  uint32_t nu = 3 * detail.segments, nv = std::max(8u, detail.rings * 3 / 4);
  SynthScene scene;
  scene.name = "rough";
  for (uint32_t i = 0; i < nu; ++i) {
    float t = 2.0f * kPi * float(i) / float(nu);
    glm::vec3 c =
        kScale * glm::vec3(std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -std::sin(3 * t));
    glm::vec3 tangent = glm::normalize(glm::vec3(std::cos(t) + 4 * std::cos(2 * t), -std::sin(t) + 4 * std::sin(2 * t),
                                                 -3 * std::cos(3 * t)));
    glm::vec3 side = glm::normalize(glm::cross(tangent, glm::vec3(0, 0, 1)));
    glm::vec3 up = glm::cross(side, tangent);
    for (uint32_t j = 0; j < nv; ++j) {
      float theta = 2.0f * kPi * float(j) / float(nv);
      glm::vec3 n = std::cos(theta) * side + std::sin(theta) * up;
      addVertex(&scene.mesh, c + kTube * n);
      scene.mesh.normals.insert(scene.mesh.normals.end(), {n.x, n.y, n.z});
      scene.tangents.insert(scene.tangents.end(), {tangent.x, tangent.y, tangent.z});
    }
  }
  addWrappedGrid(&scene.mesh, nu, nv);
  orientOutward(&scene.mesh);
  SurfaceMaterial rubber;
  rubber.a.base_color = {0.048f, 0.045f, 0.042f};
  rubber.a.roughness = 0.85f;
  rubber.a.specular = 0.5f;  // F0 0.02: a faint, broad sheen of reflection
  addMaterial(&scene, "rough_dark_rubber", rubber);
  return finishScene(std::move(scene));
}

SynthScene makeTexturedScene(const SceneDetail& detail) {
  SynthScene scene;
  scene.name = "textured";
  scene.mesh = bumpyBlob(detail.segments, detail.rings);
  addMaterial(&scene, "textured_multiscale_stone", multiscaleTexture(4.0f));
  return finishScene(std::move(scene));
}

SynthScene makePhotoScene(const SceneDetail& detail) {
  SynthScene scene;
  scene.name = "photo";
  scene.mesh = bumpyBlob(2 * detail.segments, detail.rings * 15 / 8);
  addMaterial(&scene, "photo_multiscale_stone", multiscaleTexture(4.0f));
  return finishScene(std::move(scene));
}

SynthScene makeMirrorScene(const SceneDetail& detail) {
  SynthScene scene;
  scene.name = "mirror";
  scene.mesh = revolveProfile(smoothProfile(vaseControlPoints(), detail.rings * 5 / 4), detail.segments * 3 / 2);
  fluteAroundAxis(&scene.mesh, 6, 0.07f, 1.2f, 2.0f);
  computeSmoothNormals(&scene.mesh);
  SurfaceMaterial chrome;
  chrome.a.base_color = {0.93f, 0.93f, 0.95f};
  chrome.a.metallic = 1.0f;
  chrome.a.roughness = kMinRoughness;
  addMaterial(&scene, "mirror_polished_chrome", chrome);
  scene = finishScene(std::move(scene));
  scene.lights.environment = makeSkylineEnvironment(SkylineDescriptor{});
  scene.lights.environment.scale = 0.5f;  // as defaultLights' sky
  return scene;
}

Status scaleAlbedo(SynthScene* scene, float scale) {
  if (!(scale > 0) || !std::isfinite(scale)) {
    return invalidArgument("albedo scale " + std::to_string(scale) + ", expected a positive number");
  }
  float brightest = 0;
  for (const SurfaceMaterial& m : scene->materials) {
    for (const BsdfParams* p : {&m.a, &m.b}) {
      brightest = std::max({brightest, p->base_color.r, p->base_color.g, p->base_color.b});
      if (m.pattern == MaterialPattern::Uniform) break;  // `b` is unused
    }
  }
  if (brightest * scale > 1.0f) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "albedo scale %g: %s's brightest albedo %.3g would become %.3g, above 1 (not physical); the "
                  "largest scale for this scene is %.4g",
                  double(scale), scene->name.c_str(), double(brightest), double(brightest * scale),
                  double(1.0f / brightest));
    return invalidArgument(text);
  }
  if (scale == 1.0f) return Status::ok();
  for (SurfaceMaterial& m : scene->materials) m.a.base_color *= scale, m.b.base_color *= scale;
  for (MeshMaterial& m : scene->mesh.materials) {
    for (float& c : m.base_color) c = std::min(c * scale, 1.0f);
  }
  return Status::ok();
}

Result<SynthScene> makeSceneFromMeshFile(const std::string& path) {
  SynthScene scene;
  scene.name = path;
  LFM_ASSIGN_OR_RETURN(scene.mesh, loadMesh(path));
  if (scene.mesh.triangleCount() == 0) return invalidData(path + ": mesh has no triangles");
  if (scene.mesh.normals.size() != scene.mesh.positions.size()) computeSmoothNormals(&scene.mesh);
  if (scene.mesh.materials.empty()) scene.mesh.materials.push_back(MeshMaterial{});
  for (const MeshMaterial& m : scene.mesh.materials) {
    SurfaceMaterial material;
    material.a.base_color = {m.base_color[0], m.base_color[1], m.base_color[2]};
    material.a.metallic = m.metallic;
    material.a.roughness = m.roughness;
    scene.materials.push_back(material);
  }
  LFM_RETURN_IF_ERROR(validateSynthScene(scene));
  return finishScene(std::move(scene));
}

Result<SynthScene> makeNamedScene(const std::string& name_or_path, const SceneDetail& detail) {
  if (name_or_path == "chess") return makeChessScene(detail);
  if (name_or_path == "sphere") return makeSphereScene(detail);
  if (name_or_path == "torus") return makeTorusScene(detail);
  if (name_or_path == "rough") return makeRoughScene(detail);
  if (name_or_path == "textured") return makeTexturedScene(detail);
  if (name_or_path == "photo") return makePhotoScene(detail);
  if (name_or_path == "mirror") return makeMirrorScene(detail);
  return makeSceneFromMeshFile(name_or_path);
}

}  // namespace lfm

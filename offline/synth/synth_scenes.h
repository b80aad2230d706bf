#pragma once
// Built-in procedural scenes of the ground-truth capture generator, as data (mesh, materials,
// lights, environment), plus a scene made from any mesh file. World space, +z up, unit-ish
// sizes (objects about 2 units across). Meshes are closed, welded (no seam duplicates),
// counter-clockwise outward, with smooth unit normals, a few thousand triangles at default
// detail, and carry glTF metallic-roughness materials (the `a` end of each SurfaceMaterial) so
// mesh.glb describes them.

#include <string>

#include "lfmformat/status.h"
#include "offline/synth/synth_raytracer.h"

namespace lfm {

struct SceneDetail {
  uint32_t segments = 64;  // around the axis / the torus ring
  uint32_t rings = 32;     // latitude bands of the sphere, tube segments of the torus (× 0.75)
};

// Lathe-turned pawn/bishop-like chess piece on its base (z = 0), height 2, noisy glossy
// ivory-to-honey dielectric (albedo and roughness vary), green felt with sheen underneath.
SynthScene makeChessScene(const SceneDetail& detail = {});
// Unit UV sphere at the origin whose metal roughness runs from 0.02 (mirror) at the north pole
// to 1.0 (matte) at the south pole, linearly in z.
SynthScene makeSphereScene(const SceneDetail& detail = {});
// Brushed-metal torus lying in the xy plane (major radius 1, tube 0.35), anisotropic GGX with
// tangents along the ring (brushed around it: smooth along, rough across).
SynthScene makeTorusScene(const SceneDetail& detail = {});
// Dark rough rubber (albedo 0.045, roughness 0.85, specular 0.5: F0 0.02, a broad lobe) on a
// trefoil-knot tube (about 2 units across); 3 · segments × (rings · 3/4) quads (9,216
// triangles at default detail). Dark enough that --albedo-scale 16 stays physical (0.77).
SynthScene makeRoughScene(const SceneDetail& detail = {});
// Bumpy blob (a sphere pushed out by smooth bumps, radius 0.8 … 1.2), segments × rings bands
// (3,968 triangles at default detail), with MaterialPattern::Multiscale texture (frequency 4:
// checker cells 0.25, stripes 0.0625, noise 0.016 units) blending warm stone (0.78, 0.70, 0.55,
// roughness 0.55) and dark slate (0.08, 0.10, 0.16, roughness 0.7), dielectric.
SynthScene makeTexturedScene(const SceneDetail& detail = {});
// The same textured blob at 2 · segments × (15/8 · rings) (15,104 triangles at default detail):
// the mesh of the photo-like capture (sceneCaptureDefaults("photo") in synth_dataset.h).
SynthScene makePhotoScene(const SceneDetail& detail = {});
// Mirror-polished chrome (metal, base colour 0.93, roughness kMinRoughness) on a closed vase of
// revolution (height 2, belly radius 0.8, concave neck, flared lip, domed lid) with six twisted
// flutes, (3/2 · segments) × (5/4 · rings) bands (7,296 triangles at default detail), under the
// skyline environment (makeSkylineEnvironment, half strength) instead of the smooth sky, so its
// reflections show sharp edges at many scales; the key and fill lights are defaultLights'.
SynthScene makeMirrorScene(const SceneDetail& detail = {});
// Any mesh loadMesh reads (glTF, OBJ, PLY), with its metallic-roughness materials; errors
// name the file.
Result<SynthScene> makeSceneFromMeshFile(const std::string& path);
// "chess", "sphere", "torus", "rough", "textured", "photo", "mirror", or a mesh path; unknown names that
// are not files fail.
Result<SynthScene> makeNamedScene(const std::string& name_or_path, const SceneDetail& detail = {});

// Multiplies every material's base colour (the albedo, both ends of a pattern; F0 of metals)
// by scale, in the shading materials and in mesh.materials. Refuses (InvalidArgument, naming
// the largest scale the scene allows) a scale that would push any albedo above 1; scale 1
// leaves the scene untouched.
Status scaleAlbedo(SynthScene* scene, float scale);

// Sky (scaled to half strength) + one soft area key light + one point fill light, placed
// around the bounding sphere; the default lighting of every built-in scene.
LightSet defaultLights(const glm::vec3& centre, float radius);

// Recomputes scene.bounds_centre / bounds_radius from the mesh (box centre, farthest vertex).
void fitBounds(SynthScene* scene);
// Area-weighted smooth vertex normals from the triangles (replaces mesh->normals).
void computeSmoothNormals(TriangleMesh* mesh);

}  // namespace lfm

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
// Any mesh loadMesh reads (glTF, OBJ, PLY), with its metallic-roughness materials; errors
// name the file.
Result<SynthScene> makeSceneFromMeshFile(const std::string& path);
// "chess", "sphere", "torus", or a mesh path; unknown names that are not files fail.
Result<SynthScene> makeNamedScene(const std::string& name_or_path, const SceneDetail& detail = {});

// Sky (scaled to half strength) + one soft area key light + one point fill light, placed
// around the bounding sphere; the default lighting of every built-in scene.
LightSet defaultLights(const glm::vec3& centre, float radius);

// Recomputes scene.bounds_centre / bounds_radius from the mesh (box centre, farthest vertex).
void fitBounds(SynthScene* scene);
// Area-weighted smooth vertex normals from the triangles (replaces mesh->normals).
void computeSmoothNormals(TriangleMesh* mesh);

}  // namespace lfm

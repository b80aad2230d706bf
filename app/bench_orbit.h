#pragma once
// The benchmark's fixed camera path: kOrbitStops cameras evenly spaced around an up axis (the
// capture's, app/orbit_axes.h; world +Z, as lfmsynth and NeRF-synthetic scenes have it, by
// default) through the centre of the segments' bounding boxes, kOrbitElevationDegrees above the
// plane across it (the XY plane for +Z), looking at the centre,
// with a kOrbitFovYDegrees vertical field of view, at the distance where the object covers about
// a third of the frame (the dissertation's "objects occupying approximately 1/3 of the window",
// Fig. 5.3): a coverage, not a size, so that a thin object is not timed on a few pixels.

#include <cstdint>

#include "app/orbit_axes.h"
#include "lfmformat/model.h"
#include "renderer/view_camera.h"

namespace lfm::app {

constexpr uint32_t kOrbitStops = 24;
constexpr double kOrbitElevationDegrees = 30;
constexpr double kOrbitFovYDegrees = 40;
constexpr double kOrbitTargetCoverage = 1.0 / 3.0;
constexpr double kOrbitMargin = 0.02;  // of the image's smaller side, kept clear around the object

struct BenchOrbit {
  double centre[3] = {0, 0, 0};
  double radius = 0;           // of the boxes' bounding sphere
  double distance = 0;         // eye to centre
  double coverage = 0;         // estimated mean fraction of the frame the object covers
  double sphere_fraction = 0;  // the bounding sphere's projected diameter / image height
  UpAxis up;                   // the axis the stops circle; stop 0 looks from orbitAxes(up).ahead's side
  // --orbit half-out: the principal point at the image's left edge, so the centre lands there
  // and about half the object is outside the frame at every stop (what frustum culling is for).
  bool half_outside = false;
};

// Chooses the distance for frames of width × height: the mean silhouette coverage over the
// stops, estimated by rasterising the mesh on the CPU at a quarter of the size, is brought to
// kOrbitTargetCoverage (coverage goes as 1 / distance², refined a few times), but the camera
// never comes closer than where some vertex would leave the image at one of the stops, so the
// object is never cut off; a flat or thin object then covers less (see `coverage`).
BenchOrbit frameOrbit(const LfmFile& file, uint32_t width, uint32_t height, const UpAxis& up = UpAxis{});

// --orbit far: the framed orbit moved kFarOrbitDistanceScale times as far out, so the object is
// small and distant (about 1 / scale² of the framed coverage), what term LOD is for.
constexpr double kFarOrbitDistanceScale = 4;
// `framed` at kFarOrbitDistanceScale × its distance; coverage scaled by 1 / scale² (an estimate:
// coverage goes as 1 / distance²) and sphere_fraction recomputed for frames `height` tall.
BenchOrbit farOrbit(const BenchOrbit& framed, uint32_t height);

// Whether every vertex is in front of the camera and projects inside its image, at least
// kOrbitMargin of the smaller side away from the edges.
bool projectsInside(const Geometry& geometry, const renderer::ViewCamera& camera);

// Stop `stop` (mod kOrbitStops) of the orbit for frames of width × height.
renderer::ViewCamera orbitCamera(const BenchOrbit& orbit, uint32_t width, uint32_t height, uint32_t stop);

// The fraction of the camera's pixels (sampled on a grid of sample_width × sample_height pixel
// centres spread over the image) inside at least one projected triangle, either facing.
// Triangles with a corner at or behind the camera plane are skipped.
double silhouetteCoverage(const Geometry& geometry, const renderer::ViewCamera& camera, uint32_t sample_width,
                          uint32_t sample_height);

}  // namespace lfm::app

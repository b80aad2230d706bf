#pragma once
// Per-vertex fit (docs/lfmconvert.md stages 3–5 and term selection): each vertex's light field is
// resampled from the views that see its whole ring, factorised per colour channel (PCA or NMF)
// and cut to the fewest terms that meet the error target.

#include <cstdint>
#include <functional>
#include <vector>

#include "offline/capture/capture_views.h"
#include "offline/fit/conversion_mesh.h"
#include "offline/fit/light_field.h"
#include "offline/fit/view_interpolation.h"
#include "offline/fit/visibility.h"

namespace lfm {

struct VertexFitOptions {
  TermMethod method = TermMethod::Pca;
  int max_terms = 3;  // K: the most terms any vertex gets
  // A vertex gets the fewest terms (0 … K) whose RMS error over its matrix (linear radiance, all
  // three channels) is at most max_error, adding a term only while it removes at least
  // min_term_gain of the remaining error energy (chooseTermCount).
  double max_error = 0.002;
  double min_term_gain = 0.05;
  int surface_resolution = 8;  // S, already resolved (never automatic here)
  int view_resolution = 32;    // N
  MapPrecision precision = MapPrecision::Float16;
  unsigned threads = 0;          // 0 = all cores
  uint64_t seed = 1;             // of the factorisations' start vectors, mixed with vertex and channel
  bool baseline_svd = false;     // also time a randomised truncated SVD of every dense matrix
  bool compare_methods = false;  // also factorise with the other method, for its energies only
  // Keep NMF's factors for every smaller term count too (VertexFit::alternatives), for a term
  // allocation that is made after every vertex is fitted (truncateFit).
  bool keep_alternatives = false;
  // A distributed conversion's share (offline/distribute/): only vertices v with
  // v % shares == share are fitted, the rest are left default-constructed for another process to
  // fit. Interleaved rather than blocks, because neighbouring vertices cost alike.
  uint32_t share = 0, shares = 1;
};

// One vertex's factors, colour channels interleaved (RGB). rows = ring triangles × S(S+1)/2.
// An unseen vertex (no usable view) has terms 0, base all zeros and no energies.
struct VertexFit {
  int rows = 0;
  int terms = 0;                     // chosen, 0 … K
  std::vector<float> base;           // rows × 3
  std::vector<float> u;              // terms × rows × 3
  std::vector<float> v;              // terms × N² × 3
  std::vector<double> energy;        // error energy with 0 … K terms, all channels
  std::vector<double> other_energy;  // the same for the other method (compare_methods)
  double entries = 0;                // 3 × rows × N²
  bool seen = false;
  ViewSetKind view_set = ViewSetKind::Empty;
  size_t view_count = 0;  // usable views
  // Mean over the base layer's entries of the squared slope of the sRGB curve at its radiance
  // (srgbSlopeSquared): turns this vertex's linear error energy into 8-bit sRGB units, as a
  // viewer sees it (1 for an unseen vertex, which has no error).
  double srgb_weight = 1;
  // NMF with keep_alternatives: the factors with 1 … terms − 1 terms (each its own
  // factorisation), so that truncateFit can go back to fewer terms. Empty for PCA, which is
  // progressive (fewer terms are a prefix).
  struct Factors {
    std::vector<float> base, u, v;
  };
  std::vector<Factors> alternatives;
};

// CPU seconds summed over threads.
struct VertexFitCpu {
  double resample_seconds = 0, factor_seconds = 0, baseline_svd_seconds = 0;
};

// The fewest terms k whose error energy (energy[k], k = 0 … K) is at most max_error² · entries,
// adding term k + 1 only while it removes more than min_term_gain of energy[k].
int chooseTermCount(const std::vector<double>& energy, double entries, double max_error, double min_term_gain);

// d(sRGB encode)/d(linear)² at x, x clamped to [0, 1]: 12.92² in the linear segment. The weight
// that converts a squared linear error near x into a squared error in sRGB units (first order).
double srgbSlopeSquared(double x);

// Cuts a fit to `terms` ≤ fit->terms terms: a prefix for PCA; for NMF the stored alternative
// (which needs keep_alternatives). The energies are kept (they describe every term count).
void truncateFit(VertexFit* fit, int terms, int view_resolution);

// Fits every vertex of mesh in options' share, in parallel; results are the same at any thread
// count and share. progress(done, total) counts the share's vertices, every 64 and at the end,
// from one thread at a time; it may be empty.
std::vector<VertexFit> fitVertices(const ConversionMesh& mesh, const std::vector<CaptureView>& views,
                                   const TriangleVisibility& visibility, const VertexFitOptions& options,
                                   const std::function<void(size_t, size_t)>& progress, VertexFitCpu* cpu);

}  // namespace lfm

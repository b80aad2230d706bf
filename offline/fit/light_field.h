#pragma once
// The data that flows between lfmconvert's stages (docs/light-field-maps.md has the sampling
// rules these types encode):
//   resampling  → VertexLightField   (F = I · W, Eq. 8.3, one vertex, three colour channels)
//   factorising → ChannelFactors     (mean or minimum layer + K terms, one per colour channel)
//   packing     → LightFieldMaps     (every map of the object, by triangle corner and vertex)
//   atlases     → LfmFile            (lfmformat/model.h)

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "lfmformat/model.h"

namespace lfm {

// ---- Surface-map nodes -------------------------------------------------------------------
// A triangle's surface maps sample it on a barycentric node grid with S nodes along each edge
// (S = surface resolution ≥ 2). Node (i, j), i + j ≤ S − 1, sits at barycentric coordinates
// (b1, b2) = (i, j) / (S − 1) towards corners 1 and 2 (b0 = 1 − b1 − b2), so the corners and the
// edges carry nodes and two triangles that share an edge sample it at the same points.
// Nodes are numbered row by row: j = 0 first (i = 0 … S − 1), then j = 1 (i = 0 … S − 2), …
inline int surfaceNodeCount(int s) { return s * (s + 1) / 2; }
inline int surfaceNodeIndex(int i, int j, int s) { return j * s - j * (j - 1) / 2 + i; }

// ---- View interpolation (§8.1.2) ---------------------------------------------------------
// Column n of W for grid direction n: up to three visible views and their weights (≥ 0, sum 1).
// Unused slots have weight 0 (and view 0). The N × N view grid is row-major: column n = b · N + a
// is the grid node at XY-map point (X, Y) = (−1 + 2a / (N − 1), −1 + 2b / (N − 1)).
struct ViewWeights {
  std::array<int32_t, 3> view{0, 0, 0};
  std::array<float, 3> weight{0, 0, 0};
};

struct ViewInterpolation {
  int view_count = 0;                // V: columns of I
  int grid_resolution = 0;           // N: the grid has N × N directions
  std::vector<ViewWeights> columns;  // N × N
};

// ---- A vertex light field ----------------------------------------------------------------
// One vertex's resampled light field in the factored form F = I · W: I holds the hat-weighted
// surface samples (M rows: the nodes of every ring triangle, in ring order) for each visible view
// (V columns), W interpolates views onto the grid (M × N²  once multiplied out). One I per
// colour channel; W is shared.
struct VertexLightField {
  std::array<Eigen::MatrixXf, 3> samples;  // I per channel, M × V
  ViewInterpolation interpolation;         // W

  int rows() const { return int(samples[0].rows()); }
  int gridSize() const { return interpolation.grid_resolution * interpolation.grid_resolution; }
};

// F = I · W as a dense M × N² matrix (tests, error checks and baselines; the factorisations
// never form it).
Eigen::MatrixXf denseMatrix(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation);

// ---- Factors -----------------------------------------------------------------------------
// Precision the maps are stored at; factorisations round u and v to it before forming the next
// residual (Algorithm 4.1 line 16), so the error they report is the error of what is stored.
enum class MapPrecision { Float32, Float16 };

// One colour channel of one vertex: F ≈ base · 1ᵀ + Σ_k u_k v_kᵀ. base is the PCA mean or the
// NMF minimum (the diffuse layer, view-independent); u_k (M) are surface maps, v_k (N²) view maps.
struct ChannelFactors {
  Eigen::VectorXf base;              // M
  std::vector<Eigen::VectorXf> u;    // K_c × M
  std::vector<Eigen::VectorXf> v;    // K_c × N²
  std::vector<double> error_energy;  // ‖F − approximation with k terms‖²_F for k = 0 … K_c
};

// ---- All maps of an object ----------------------------------------------------------------
// What the atlas packer turns into an .lfm. Values are linear RGB, already rounded to the map
// precision. Map ids index the texel pools; -1 means "no map" (that corner or vertex contributes
// nothing to the term).
struct LightFieldMaps {
  TermMethod method = TermMethod::Pca;
  int surface_resolution = 0;  // S
  int view_resolution = 0;     // N
  int term_count = 0;          // K: the most terms any vertex has
  MapPrecision precision = MapPrecision::Float16;

  // Diffuse maps (corner bases pre-summed per triangle), surfaceNodeCount(S) × RGB each; with
  // diffuse_map empty, map t is triangle t's (#T maps), else diffuse_map[t] names it (a VQ
  // codebook shares maps between triangles; -1: black).
  std::vector<float> diffuse;
  std::vector<int32_t> diffuse_map;   // empty or #T → diffuse map id or -1
  std::vector<int32_t> surface_map;   // K × #T × 3 corners → surface map id or -1
  std::vector<float> surface_texels;  // per surface map: surfaceNodeCount(S) × RGB
  std::vector<int32_t> view_map;      // K × #V → view map id or -1
  std::vector<float> view_texels;     // per view map: N × N × RGB (row-major, see ViewInterpolation)

  int surfaceMapId(int term, int triangle, int corner, int triangle_count) const {
    return surface_map[(size_t(term) * triangle_count + triangle) * 3 + corner];
  }
  int viewMapId(int term, int vertex, int vertex_count) const { return view_map[size_t(term) * vertex_count + vertex]; }
};

}  // namespace lfm

#pragma once
// Per-vertex term counts by rate and distortion (issue: rate–distortion): the terms the whole
// object's error budget buys at the fewest bytes, instead of one error threshold per vertex.

#include <cstdint>
#include <vector>

#include "offline/fit/vertex_fit.h"

namespace lfm {

struct TermAllocation {
  std::vector<int> terms;     // per vertex, 0 … its fit's terms (the noise guard's cap)
  double energy = 0;          // Σ over vertices of srgb_weight × energy[terms]: what remains
  double references = 0;      // Σ over vertices of terms × (1 + ring triangles): the tables' cost
  double price = 0;           // weighted energy per reference of the last term taken (0: none taken)
  bool met = true;            // energy ≤ the budget (false: every available term taken)
};

// fits: every vertex's fit, energies for 0 … K terms and terms = the most it may get.
// ring_triangles: per vertex, the triangles around it. A term costs its vertex one view
// reference and one surface reference per ring triangle; it removes srgb_weight × (energy[k] −
// energy[k+1]). Terms are taken in order of energy removed per reference (a vertex's terms in
// order, its sequence made non-increasing; none after one that removes nothing), until the remaining weighted energy is at most
// energy_budget. Deterministic (ties: lower vertex, then lower term).
TermAllocation allocateTerms(const std::vector<VertexFit>& fits, const std::vector<uint32_t>& ring_triangles,
                             double energy_budget);

// The same increments, every one that removes at least price_per_reference of weighted energy
// per reference (the equal-slope allocation at that price; met stays true).
TermAllocation allocateTermsAtPrice(const std::vector<VertexFit>& fits, const std::vector<uint32_t>& ring_triangles,
                                    double price_per_reference);

}  // namespace lfm

#include "offline/fit/term_allocation.h"

#include <algorithm>
#include <cmath>

namespace lfm {

namespace {

struct Increment {
  double ratio;  // weighted energy removed per reference, made non-increasing along the vertex
  double gain;
  uint32_t vertex;
  int term;  // the term count it brings the vertex to
};

}  // namespace

TermAllocation allocateTerms(const std::vector<VertexFit>& fits, const std::vector<uint32_t>& ring_triangles,
                             double energy_budget) {
  TermAllocation out;
  out.terms.assign(fits.size(), 0);
  std::vector<Increment> increments;
  for (uint32_t v = 0; v < fits.size(); ++v) {
    const VertexFit& fit = fits[v];
    if (!fit.seen || fit.energy.empty()) continue;
    out.energy += fit.srgb_weight * fit.energy[0];
    const double references = 1.0 + double(ring_triangles[v]);
    double ceiling = INFINITY;
    for (int k = 0; k < fit.terms && k + 1 < int(fit.energy.size()); ++k) {
      const double gain = fit.srgb_weight * (fit.energy[size_t(k)] - fit.energy[size_t(k) + 1]);
      if (!(gain > 0)) break;  // a term that removes nothing is never worth its references
      ceiling = std::min(ceiling, gain / references);
      increments.push_back({ceiling, gain, v, k + 1});
    }
  }
  std::stable_sort(increments.begin(), increments.end(),
                   [](const Increment& a, const Increment& b) { return a.ratio > b.ratio; });
  for (const Increment& inc : increments) {
    if (out.energy <= energy_budget) break;
    // A vertex's increments arrive in term order: their ratios do not increase along it and
    // the sort is stable.
    out.terms[inc.vertex] = inc.term;
    out.energy -= inc.gain;
    out.references += 1.0 + double(ring_triangles[inc.vertex]);
    out.price = inc.ratio;
  }
  // Summed again without the running subtraction's rounding.
  out.energy = 0;
  for (uint32_t v = 0; v < fits.size(); ++v)
    if (fits[v].seen && !fits[v].energy.empty()) out.energy += fits[v].srgb_weight * fits[v].energy[size_t(out.terms[v])];
  out.met = out.energy <= energy_budget * (1 + 1e-12);
  return out;
}

}  // namespace lfm

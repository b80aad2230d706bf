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

// Every vertex's increments, best ratio first; out gets the zero-term energy.
std::vector<Increment> sortedIncrements(const std::vector<VertexFit>& fits, const std::vector<uint32_t>& ring_triangles,
                                        TermAllocation* out) {
  out->terms.assign(fits.size(), 0);
  std::vector<Increment> increments;
  for (uint32_t v = 0; v < fits.size(); ++v) {
    const VertexFit& fit = fits[v];
    if (!fit.seen || fit.energy.empty()) continue;
    out->energy += fit.srgb_weight * fit.energy[0];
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
  return increments;
}

// Increments taken in order while `more` says so. A vertex's increments arrive in term order:
// their ratios do not increase along it and the sort is stable.
template <typename More>
TermAllocation takeIncrements(const std::vector<VertexFit>& fits, const std::vector<uint32_t>& ring_triangles,
                              More more) {
  TermAllocation out;
  for (const Increment& inc : sortedIncrements(fits, ring_triangles, &out)) {
    if (!more(out, inc)) break;
    out.terms[inc.vertex] = inc.term;
    out.energy -= inc.gain;
    out.references += 1.0 + double(ring_triangles[inc.vertex]);
    out.price = inc.ratio;
  }
  // Summed again without the running subtraction's rounding.
  out.energy = 0;
  for (uint32_t v = 0; v < fits.size(); ++v)
    if (fits[v].seen && !fits[v].energy.empty()) out.energy += fits[v].srgb_weight * fits[v].energy[size_t(out.terms[v])];
  return out;
}

}  // namespace

TermAllocation allocateTerms(const std::vector<VertexFit>& fits, const std::vector<uint32_t>& ring_triangles,
                             double energy_budget) {
  TermAllocation out = takeIncrements(
      fits, ring_triangles, [energy_budget](const TermAllocation& a, const Increment&) { return a.energy > energy_budget; });
  out.met = out.energy <= energy_budget * (1 + 1e-12);
  return out;
}

TermAllocation allocateTermsAtPrice(const std::vector<VertexFit>& fits, const std::vector<uint32_t>& ring_triangles,
                                    double price_per_reference) {
  return takeIncrements(fits, ring_triangles, [price_per_reference](const TermAllocation&, const Increment& inc) {
    return inc.ratio >= price_per_reference;
  });
}

}  // namespace lfm

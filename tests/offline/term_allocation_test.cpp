// Term counts by rate and distortion (offline/fit/term_allocation.h) and the sRGB weight that
// puts every vertex's error in the units a viewer sees.

#include <gtest/gtest.h>

#include <cmath>

#include "offline/capture/image.h"
#include "offline/fit/term_allocation.h"

namespace lfm {
namespace {

VertexFit fitWithEnergies(std::vector<double> energy, double weight = 1.0) {
  VertexFit fit;
  fit.seen = true;
  fit.terms = int(energy.size()) - 1;
  fit.energy = std::move(energy);
  fit.srgb_weight = weight;
  return fit;
}

// IEC 61966-2-1's encoding curve, in double.
double srgbEncode(double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055; }

TEST(SrgbSlope, MatchesTheCurvesDerivative) {
  for (const double x : {0.001, 0.01, 0.05, 0.2, 0.5, 0.9}) {
    const double h = 1e-7 * x;
    const double numeric = (srgbEncode(x + h) - srgbEncode(x - h)) / (2 * h);
    // A central difference in double: truncation error ~h², rounding ~1e-16 / h.
    EXPECT_NEAR(std::sqrt(srgbSlopeSquared(x)), numeric, 1e-6 * numeric) << x;
    // The project's float curve agrees to float precision.
    EXPECT_NEAR(double(linearToSrgb(float(x))), srgbEncode(x), 1e-6);
  }
  EXPECT_DOUBLE_EQ(srgbSlopeSquared(0.0), 12.92 * 12.92);
  EXPECT_DOUBLE_EQ(srgbSlopeSquared(-5.0), 12.92 * 12.92);  // negative PCA bases: clamped, bounded
  EXPECT_DOUBLE_EQ(srgbSlopeSquared(7.0), srgbSlopeSquared(1.0));
}

TEST(TermAllocation, TakesTheCheapestErrorFirst) {
  // Vertex 0 removes 90 of error with one term over 2 references (45 each); vertex 1 removes 60
  // over 6 references (10 each). A budget that needs one of them takes vertex 0's.
  const std::vector<VertexFit> fits = {fitWithEnergies({100, 10}), fitWithEnergies({100, 40})};
  const TermAllocation a = allocateTerms(fits, {1, 5}, 150);
  EXPECT_EQ(a.terms, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(a.energy, 110);
  EXPECT_TRUE(a.met);
  EXPECT_DOUBLE_EQ(a.price, 45);
  EXPECT_DOUBLE_EQ(a.references, 2);
}

TEST(TermAllocation, WeightsMakeDarkVerticesCount) {
  // The same linear energies; the dark vertex's error weighs 16 times more in sRGB units.
  const std::vector<VertexFit> fits = {fitWithEnergies({100, 10}, 1.0), fitWithEnergies({100, 10}, 16.0)};
  const TermAllocation a = allocateTerms(fits, {2, 2}, 1000);
  EXPECT_EQ(a.terms, (std::vector<int>{0, 1}));
}

TEST(TermAllocation, KeepsEachVertexsTermsInOrder) {
  // The second term removes more than the first: the sequence is made non-increasing, so the
  // first is never skipped and both are taken together once the pair is worth it.
  const std::vector<VertexFit> fits = {fitWithEnergies({100, 95, 5})};
  const TermAllocation a = allocateTerms(fits, {0}, 50);
  EXPECT_EQ(a.terms, (std::vector<int>{2}));
  EXPECT_DOUBLE_EQ(a.energy, 5);
}

TEST(TermAllocation, UnreachableBudgetTakesEverythingAndSaysSo) {
  const std::vector<VertexFit> fits = {fitWithEnergies({100, 50, 40}), fitWithEnergies({10, 9})};
  const TermAllocation a = allocateTerms(fits, {3, 3}, 1);
  EXPECT_EQ(a.terms, (std::vector<int>{2, 1}));
  EXPECT_FALSE(a.met);
  EXPECT_DOUBLE_EQ(a.energy, 49);
}

TEST(TermAllocation, HardCases) {
  // All-zero energies (a black vertex), an unseen vertex, a vertex capped at 0 terms by the
  // noise guard, a rank-deficient one whose later terms remove nothing, huge dynamic range.
  VertexFit unseen;
  VertexFit capped = fitWithEnergies({50, 1});
  capped.terms = 0;
  const std::vector<VertexFit> fits = {fitWithEnergies({0, 0, 0}), unseen, capped, fitWithEnergies({1e12, 0, 0}),
                                       fitWithEnergies({1e-12, 1e-13})};
  const TermAllocation a = allocateTerms(fits, {4, 4, 4, 4, 4}, 60);
  EXPECT_EQ(a.terms[0], 0);  // nothing to remove: never bought, whatever the price
  EXPECT_EQ(a.terms[1], 0);
  EXPECT_EQ(a.terms[2], 0);
  EXPECT_EQ(a.terms[3], 1);  // the second term of a rank-1 vertex removes nothing
  EXPECT_EQ(a.terms[4], 0);
  EXPECT_TRUE(a.met);
  EXPECT_DOUBLE_EQ(a.energy, 50 + 1e-12);
  // A zero budget takes only terms that remove something.
  const TermAllocation all = allocateTerms(fits, {4, 4, 4, 4, 4}, 0);
  EXPECT_EQ(all.terms[0], 0);
  EXPECT_EQ(all.terms[3], 1);
  EXPECT_EQ(all.terms[4], 1);
}

TEST(TermAllocation, AtAPriceTakesEveryTermWorthIt) {
  // Per reference: vertex 0's terms remove 45 then 20; vertex 1's 10 then 40/6; vertex 2 removes
  // nothing with its only term.
  const std::vector<VertexFit> fits = {fitWithEnergies({100, 10, -30}), fitWithEnergies({100, 40, 0}),
                                       fitWithEnergies({50, 50})};
  const std::vector<uint32_t> ring = {1, 5, 3};
  EXPECT_EQ(allocateTermsAtPrice(fits, ring, 46).terms, (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(allocateTermsAtPrice(fits, ring, 45).terms, (std::vector<int>{1, 0, 0}));
  EXPECT_EQ(allocateTermsAtPrice(fits, ring, 15).terms, (std::vector<int>{2, 0, 0}));
  const TermAllocation all = allocateTermsAtPrice(fits, ring, 0);
  EXPECT_EQ(all.terms, (std::vector<int>{2, 2, 0}));  // a term that removes nothing is never bought
  EXPECT_DOUBLE_EQ(all.energy, -30 + 0 + 50);
  EXPECT_DOUBLE_EQ(all.price, 40.0 / 6);
  // The same price in a budget's terms gives the same allocation: one curve, two ways to walk it.
  const TermAllocation at_price = allocateTermsAtPrice(fits, ring, 20);
  EXPECT_EQ(allocateTerms(fits, ring, at_price.energy).terms, at_price.terms);
  // Hard cases: no vertex seen, an infinite price, a NaN energy (never bought).
  std::vector<VertexFit> unseen = fits;
  for (VertexFit& f : unseen) f.seen = false;
  EXPECT_EQ(allocateTermsAtPrice(unseen, ring, 0).terms, (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(allocateTermsAtPrice(fits, ring, INFINITY).terms, (std::vector<int>{0, 0, 0}));
  const std::vector<VertexFit> nan = {fitWithEnergies({100, NAN})};
  EXPECT_EQ(allocateTermsAtPrice(nan, {2}, 0).terms, (std::vector<int>{0}));
}

TEST(TruncateFit, PcaKeepsAPrefix) {
  VertexFit fit;
  fit.rows = 2;
  fit.terms = 2;
  fit.u = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};  // 2 terms × 2 rows × 3
  fit.v.assign(2 * 4 * 3, 1.0f);                     // N = 2
  truncateFit(&fit, 1, 2);
  EXPECT_EQ(fit.terms, 1);
  EXPECT_EQ(fit.u, (std::vector<float>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(fit.v.size(), 12u);
  truncateFit(&fit, 5, 2);  // never more than it has
  EXPECT_EQ(fit.terms, 1);
}

TEST(TruncateFit, NmfTakesItsOwnFactorisation) {
  VertexFit fit;
  fit.rows = 1;
  fit.terms = 2;
  fit.base = {1, 1, 1};
  fit.u.assign(6, 9.0f);
  fit.v.assign(24, 9.0f);
  fit.alternatives = {{{1, 1, 1}, {}, {}}, {{1, 1, 1}, std::vector<float>(3, 2.0f), std::vector<float>(12, 3.0f)}};
  truncateFit(&fit, 1, 2);
  EXPECT_EQ(fit.terms, 1);
  EXPECT_EQ(fit.u, std::vector<float>(3, 2.0f));
  EXPECT_EQ(fit.v, std::vector<float>(12, 3.0f));
  EXPECT_TRUE(fit.alternatives.empty());
}

}  // namespace
}  // namespace lfm

// --quality auto's search (offline/convert/quality_auto.h) on synthetic rate–distortion
// curves: what it returns depends only on the evaluator, so the curves can be made hard.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "offline/convert/quality_auto.h"

namespace lfm {
namespace {

// A curve with bytes = base + scale / price and PSNR growing with log bytes.
struct Curve {
  double base = 1e5, scale = 1e6, db_per_octave = 2;
  int calls = 0;

  AutoEvaluator evaluator() {
    return [this](double price) -> Result<AutoStep> {
      ++calls;
      AutoStep s;
      s.price = price;
      // The file stops growing once everything is kept (as a real capture's does): a price
      // that keeps falling must not overflow the byte count.
      s.file_bytes = uint64_t(base + scale / std::max(price, 1e-9));
      s.psnr_db = 20 + db_per_octave * std::log2(double(s.file_bytes) / base);
      // One more dB costs bytes / (db_per_octave / ln 2) near here, relative to the file:
      // (dR/dB) / R = ln 2 / db_per_octave × (R − base) / R.
      s.cost_per_db = std::log(2.0) / db_per_octave * (double(s.file_bytes) - base) / double(s.file_bytes);
      return s;
    };
  }
};

TEST(QualityAutoSearch, FindsTheTargetCost) {
  Curve curve;
  const Result<AutoSearch> search = searchCostPerDb(curve.evaluator(), 1.0, 0);
  ASSERT_TRUE(search.isOk());
  const AutoStep& chosen = search.value().steps[search.value().chosen];
  EXPECT_GE(chosen.cost_per_db, kAutoCostPerDb / 1.25);
  EXPECT_LE(chosen.cost_per_db, kAutoCostPerDb * 1.25);
  EXPECT_LE(curve.calls, 7);
}

TEST(QualityAutoSearch, ACurveThatIsNeverDearEndsAtTheRichestPoint) {
  // db_per_octave huge: every dB is cheap at any price, so the search keeps lowering the price
  // and keeps the most quality it saw.
  Curve curve;
  curve.db_per_octave = 1e6;
  const AutoSearch search = searchCostPerDb(curve.evaluator(), 1.0, 0).value();
  EXPECT_EQ(curve.calls, 7);
  for (const AutoStep& s : search.steps) EXPECT_LE(s.psnr_db, search.steps[search.chosen].psnr_db);
}

TEST(QualityAutoSearch, HoldsTheByteLimit) {
  Curve curve;
  const uint64_t limit = uint64_t(curve.base * 1.5);
  const AutoSearch search = searchCostPerDb(curve.evaluator(), 1e-6, limit).value();
  EXPECT_LE(search.steps[search.chosen].file_bytes, limit);
  EXPECT_TRUE(search.steps[search.chosen].within_bytes);
}

// cost_per_db = target × (price / target_price)^slope: a power law, the shape the measured
// curves have piecewise (the issue-13 capture: ×8 in price gave ÷8 in cost, slope −1; where
// the allocation moves, about −0.5). Bytes fall and PSNR falls as the price rises.
struct PowerLaw {
  double slope = -1, target_price = 1e-3;
  // An optional deterministic ripple: cost × exp(ripple · sin(ripple_rate · ln price)), which
  // makes the curve non-monotone where ripple · ripple_rate > |slope|.
  double ripple = 0, ripple_rate = 0;
  std::vector<double> prices;  // evaluated, in order

  double costAt(double price) const {
    const double x = std::log(price / target_price);
    return kAutoCostPerDb * std::exp(slope * x + ripple * std::sin(ripple_rate * std::log(price)));
  }
  // The price whose cost is `factor` × the target (ripple off).
  double priceForCost(double factor) const { return target_price * std::pow(factor, 1 / slope); }

  AutoEvaluator evaluator() {
    return [this](double price) -> Result<AutoStep> {
      prices.push_back(price);
      AutoStep s;
      s.price = price;
      const double x = std::log(price / target_price);
      s.file_bytes = uint64_t(1e6 * std::exp(-0.5 * std::clamp(x, -60.0, 60.0)));  // ≤ 1.1e19 < 2^64
      s.psnr_db = 40 - 2 * x;
      s.cost_per_db = costAt(price);
      return s;
    };
  }
};

// The search's own stopping rule: within kCloseEnough = 1.25 of the target cost.
bool atTarget(const AutoStep& s) { return s.cost_per_db <= kAutoCostPerDb * 1.25 && s.cost_per_db >= kAutoCostPerDb / 1.25; }

TEST(QualityAutoSearch, PowerLawsFromFarOffReachTheTargetWithinTheBudget) {
  // Slopes from shallow to steep, started where the cost is 10⁶ × and 10⁻⁶ × the target, and
  // where the price is 10⁶ × and 10⁻⁶ × the target price.
  for (const double slope : {-0.3, -1.0, -3.0}) {
    PowerLaw curve;
    curve.slope = slope;
    const double starts[] = {curve.priceForCost(1e6), curve.priceForCost(1e-6), curve.target_price * 1e6,
                             curve.target_price * 1e-6};
    for (const double start : starts) {
      SCOPED_TRACE("slope " + std::to_string(slope) + ", start price " + std::to_string(start));
      curve.prices.clear();
      const Result<AutoSearch> search = searchCostPerDb(curve.evaluator(), start, 0);
      ASSERT_TRUE(search.isOk());
      const AutoStep& chosen = search.value().steps[search.value().chosen];
      EXPECT_TRUE(atTarget(chosen)) << "cost " << chosen.cost_per_db;
      EXPECT_TRUE(chosen.meets_quality);
      EXPECT_LE(curve.prices.size(), size_t(kAutoEvaluations));
      // It stops at the first point within the tolerance: that is the last one built.
      EXPECT_EQ(search.value().chosen, search.value().steps.size() - 1);
    }
  }
}

TEST(QualityAutoSearch, TheMeasuredSlopeOfMinusOneTakesTwoEvaluations) {
  // The issue-13 capture: the first price 8·10⁴ × too dear and the curve ∝ 1/price. One step
  // along the prior slope lands on the target; ×8 steps needed 7 and stopped short.
  PowerLaw curve;
  const AutoSearch search = searchCostPerDb(curve.evaluator(), curve.priceForCost(8e4), 0).value();
  EXPECT_EQ(curve.prices.size(), 2u);
  EXPECT_TRUE(atTarget(search.steps[search.chosen]));
}

TEST(QualityAutoSearch, FromTheSmallEndItStopsAtTheFirstCrossing) {
  // A noisy capture's curve (docs/lfmconvert.md "Quality"): cheap at the small end, dear in the
  // middle, cheap again once every group is unquantised (a file ~100× bigger), dear below
  // that. In ln price x: slope `small_end` above the high crossing x = 0, a dear hump over
  // (−5, 0), a cheap dip over (−10, −5), slope −1 below −10. Started from the small end, as
  // convert.cpp starts it, the search must end at the high crossing.
  for (const double small_end : {-1.0, -0.5}) {
    SCOPED_TRACE("small-end slope " + std::to_string(small_end));
    std::vector<double> prices;
    const AutoEvaluator humped = [&](double price) -> Result<AutoStep> {
      prices.push_back(price);
      const double x = std::log(price);
      double miss = 0;  // ln(cost / target)
      if (x >= 0) miss = small_end * x;
      else if (x >= -5) miss = 2 * (2.5 - std::fabs(x + 2.5));
      else if (x >= -10) miss = -2 * (2.5 - std::fabs(x + 7.5));
      else miss = -(x + 10);
      AutoStep s;
      s.price = price;
      s.cost_per_db = kAutoCostPerDb * std::exp(miss);
      s.file_bytes = uint64_t(1e6 * std::exp(-0.5 * std::clamp(x, -60.0, 60.0)));
      s.psnr_db = 40 - 2 * x;
      return s;
    };
    const AutoSearch search = searchCostPerDb(humped, std::exp(13.8 / -small_end), 0).value();  // cost ÷ 10⁶
    const AutoStep& chosen = search.steps[search.chosen];
    EXPECT_TRUE(atTarget(chosen)) << "cost " << chosen.cost_per_db;
    // Within the tolerance of the high crossing: 1.25 in cost is at most e^(ln 1.25 / 0.5) in price.
    EXPECT_GT(chosen.price, std::exp(-std::log(1.25) / 0.5 - 1e-9)) << "price " << chosen.price;
    EXPECT_LE(prices.size(), size_t(kAutoEvaluations));
  }
}

TEST(QualityAutoSearch, IsDeterministic) {
  PowerLaw a, b;
  a.slope = b.slope = -0.7;
  a.ripple = b.ripple = 0.5;
  a.ripple_rate = b.ripple_rate = 3;
  searchCostPerDb(a.evaluator(), 1.0, 0).value();
  searchCostPerDb(b.evaluator(), 1.0, 0).value();
  EXPECT_EQ(a.prices, b.prices);
}

TEST(QualityAutoSearch, ANonMonotoneCurveEndsAndPicksByThePreferenceRules) {
  // A ripple of e^±1.2 at 4 per unit log price on slope −0.5: the cost rises with the price in
  // places, so secants and brackets mislead. Whatever it visits, the search must stop within
  // the budget and keep the point the rules prefer among those it built.
  for (const double start : {1e-9, 1e-3, 1e3}) {
    SCOPED_TRACE("start price " + std::to_string(start));
    PowerLaw curve;
    curve.slope = -0.5;
    curve.ripple = 1.2;
    curve.ripple_rate = 4;
    const AutoSearch search = searchCostPerDb(curve.evaluator(), start, 0).value();
    EXPECT_LE(curve.prices.size(), size_t(kAutoEvaluations));
    const AutoStep& chosen = search.steps[search.chosen];
    bool any_near = false;
    for (const AutoStep& s : search.steps) any_near |= s.meets_quality;
    EXPECT_EQ(chosen.meets_quality, any_near);
    for (const AutoStep& s : search.steps) {
      EXPECT_EQ(s.meets_quality, s.cost_per_db <= kAutoCostPerDb * 1.25);  // max_bytes 0: all within
      if (any_near && s.meets_quality) {
        EXPECT_LE(s.psnr_db, chosen.psnr_db);  // the most quality among the near-target points
      }
      if (!any_near) {
        EXPECT_GE(s.cost_per_db, chosen.cost_per_db);  // else the nearest to the target
      }
    }
  }
}

TEST(QualityAutoSearch, AByteLimitBelowTheTargetFileWins) {
  // The target's file is 1e6 bytes; a limit of a third of it is met only at a price ≥ 9 ×
  // the target's, where every dB is cheap: the search must end within the limit, at the
  // most quality it found there, and not far from the limit (the bracket between a file over
  // it and one under it is bisected).
  for (const double start : {1e-9, 1e-3, 1e3}) {
    SCOPED_TRACE("start price " + std::to_string(start));
    PowerLaw curve;
    const uint64_t limit = 1000000 / 3;
    const AutoSearch search = searchCostPerDb(curve.evaluator(), start, limit).value();
    const AutoStep& chosen = search.steps[search.chosen];
    EXPECT_TRUE(chosen.within_bytes);
    EXPECT_LE(chosen.file_bytes, limit);
    for (const AutoStep& s : search.steps) {
      EXPECT_EQ(s.within_bytes, s.file_bytes <= limit);
      if (s.within_bytes) {
        EXPECT_LE(s.psnr_db, chosen.psnr_db);
      }
    }
    // Bisection in log price over ≥ 5 evaluations after bracketing leaves ≤ ~2× in price,
    // i.e. √2 in bytes at this curve's −½ slope: 0.5 of the limit is a loose, failing-able floor.
    EXPECT_GE(double(chosen.file_bytes), 0.5 * double(limit));
  }
}

TEST(QualityAutoSearch, AByteLimitNoFileMeetsRaisesThePriceAndReportsIt) {
  // Bytes never fall below the curve's floor: the search goes on raising the price past its
  // budget (12 more at most) and returns its points, none within the limit, for the caller's error.
  Curve curve;
  const AutoSearch search = searchCostPerDb(curve.evaluator(), 1.0, uint64_t(curve.base / 2)).value();
  EXPECT_FALSE(search.steps[search.chosen].within_bytes);
  EXPECT_EQ(curve.calls, kAutoEvaluations + 12);
  for (size_t i = kAutoEvaluations; i < search.steps.size(); ++i)
    EXPECT_GT(search.steps[i].price, search.steps[i - 1].price);
}

TEST(QualityAutoSearch, ErrorsPropagate) {
  const AutoEvaluator failing = [](double) -> Result<AutoStep> { return invalidData("no memory for VQ"); };
  EXPECT_FALSE(searchCostPerDb(failing, 1.0, 0).isOk());
}

}  // namespace
}  // namespace lfm

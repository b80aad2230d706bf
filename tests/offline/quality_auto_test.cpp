// --quality auto's search (offline/convert/quality_auto.h) on synthetic rate–distortion
// curves: what it returns depends only on the evaluator, so the curves can be made hard.

#include <gtest/gtest.h>

#include <cmath>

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
      s.file_bytes = uint64_t(base + scale / price);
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

TEST(QualityAutoSearch, ErrorsPropagate) {
  const AutoEvaluator failing = [](double) -> Result<AutoStep> { return invalidData("no memory for VQ"); };
  EXPECT_FALSE(searchCostPerDb(failing, 1.0, 0).isOk());
}

}  // namespace
}  // namespace lfm

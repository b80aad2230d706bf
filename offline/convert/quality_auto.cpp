#include "offline/convert/quality_auto.h"

#include <algorithm>
#include <cmath>

namespace lfm {

namespace {

constexpr double kPriceStep = 8;       // the cost search's bracketing step
constexpr int kEvaluations = kAutoEvaluations;
constexpr double kCloseEnough = 1.25;  // cost_per_db within this factor of the target ends it
constexpr int kMaxByteSteps = 12;      // past kEvaluations, price rises while nothing fits max_bytes

bool nearTarget(const AutoStep& s) { return s.within_bytes && s.cost_per_db <= kAutoCostPerDb * kCloseEnough; }

// Within the byte limit first; then a point whose next dB is not dearer than the target, the
// most quality among those; else the nearest to the target.
bool preferred(const AutoStep& a, const AutoStep& b) {
  if (a.within_bytes != b.within_bytes) return a.within_bytes;
  if (nearTarget(a) != nearTarget(b)) return nearTarget(a);
  return nearTarget(a) ? a.psnr_db > b.psnr_db : a.cost_per_db < b.cost_per_db;
}

}  // namespace

Result<AutoSearch> searchCostPerDb(const AutoEvaluator& evaluate, double start_price, uint64_t max_bytes) {
  AutoSearch out;
  double price = start_price;
  double dear = 0, cheap = 0;  // prices known to give a dB dearer / cheaper than the target
  for (int i = 0;; ++i) {
    const bool any_within = !out.steps.empty() && out.steps[out.chosen].within_bytes;
    if (i >= kEvaluations + (any_within ? 0 : kMaxByteSteps)) break;
    LFM_ASSIGN_OR_RETURN(AutoStep step, evaluate(price));
    step.within_bytes = max_bytes == 0 || step.file_bytes <= max_bytes;
    step.meets_quality = nearTarget(step);
    out.steps.push_back(step);
    if (out.steps.size() == 1 || preferred(step, out.steps[out.chosen])) out.chosen = out.steps.size() - 1;
    const double ratio = step.cost_per_db / kAutoCostPerDb;
    if (step.within_bytes && ratio <= kCloseEnough && ratio >= 1 / kCloseEnough) break;
    // A higher price buys less: a dB that is cheap here asks for a lower one.
    if (step.within_bytes && ratio <= 1)
      cheap = cheap > 0 ? std::min(cheap, price) : price;
    else
      dear = std::max(dear, price);
    if (dear > 0 && cheap > 0 && cheap / dear < 1.5 && any_within) break;
    if (i + 1 >= kEvaluations)
      price = std::max(price, dear) * kPriceStep;
    else if (dear > 0 && cheap > 0)
      price = std::sqrt(dear * cheap);
    else
      price = cheap > 0 ? cheap / kPriceStep : dear * kPriceStep;
  }
  return out;
}

}  // namespace lfm

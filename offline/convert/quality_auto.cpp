#include "offline/convert/quality_auto.h"

#include <algorithm>
#include <cmath>

namespace lfm {

namespace {

constexpr int kEvaluations = kAutoEvaluations;
constexpr double kCloseEnough = 1.25;  // cost_per_db within this factor of the target ends it
constexpr int kMaxByteSteps = 12;      // past kEvaluations, price rises while nothing fits max_bytes
constexpr double kByteStep = 8;        // … by this factor a step (a file over max_bytes has no cost to aim with)

// d log(cost_per_db) / d log(price) before two points give a secant: cost_per_db =
// D / (10·log10(e)·λ·R), and where the allocation barely moves (D and R steady) that is λ⁻¹.
// Where it moves, R falls and D rises with λ and the curve is shallower, so −1 under-steps
// rather than overshoots.
constexpr double kPriorSlope = -1;
// Secant slopes are clamped to this range: a flat or rising secant (noise, a curve that stops
// changing, a noisy capture's hump where cost rises with the price) would ask for an unbounded
// or backward step, and one steeper than −4 for a step that barely moves.
constexpr double kSteepestSlope = -4, kFlattestSlope = -0.25;
// One step moves the price by at least kMinStep (progress where the secant is steep) and at
// most kMaxStep: 10⁶ corrects a start 10⁶ off the target in one step at slope −1.
constexpr double kMinStep = 1.25, kMaxStep = 1e6;
// A bracket this narrow in price ends the search: its two ends build nearly the same file.
constexpr double kBracketEnd = 1.05;

bool nearTarget(const AutoStep& s) { return s.within_bytes && s.cost_per_db <= kAutoCostPerDb * kCloseEnough; }

// Within the byte limit first; then a point whose next dB is not dearer than the target, the
// most quality among those; else the nearest to the target.
bool preferred(const AutoStep& a, const AutoStep& b) {
  if (a.within_bytes != b.within_bytes) return a.within_bytes;
  if (nearTarget(a) != nearTarget(b)) return nearTarget(a);
  return nearTarget(a) ? a.psnr_db > b.psnr_db : a.cost_per_db < b.cost_per_db;
}

// log(cost_per_db / target): > 0 asks for a higher price, < 0 for a lower one. A file over
// max_bytes asks for a higher price whatever its cost, and gives no distance to aim with.
struct Aim {
  double log_price = 0;
  double miss = 0;     // log(cost_per_db / target); meaningful only when `measured`
  bool measured = false;
  bool too_dear = false;  // the price must rise
};

Aim aimOf(const AutoStep& s) {
  Aim a;
  a.log_price = std::log(s.price);
  a.measured = s.within_bytes && s.cost_per_db > 0;
  a.miss = a.measured ? std::log(s.cost_per_db / kAutoCostPerDb) : 0;
  a.too_dear = !s.within_bytes || a.miss > 0;
  return a;
}

// Before a bracket: from the latest point along the secant through the latest two measured
// points (kPriorSlope with fewer), the step clamped to [kMinStep, kMaxStep] in price.
double stepTowardTarget(const std::vector<Aim>& aims) {
  const Aim& last = aims.back();
  // Over max_bytes (up), or a point whose dB costs nothing (D = 0: down, nothing to lose).
  if (!last.measured) return last.log_price + (last.too_dear ? 1 : -1) * std::log(kByteStep);
  double slope = kPriorSlope;
  for (size_t i = aims.size() - 1; i-- > 0;) {
    const Aim& before = aims[i];
    if (!before.measured || before.log_price == last.log_price) continue;
    slope = (last.miss - before.miss) / (last.log_price - before.log_price);
    break;
  }
  slope = std::clamp(std::isfinite(slope) ? slope : kFlattestSlope, kSteepestSlope, kFlattestSlope);
  const double step = std::clamp(std::fabs(last.miss / slope), std::log(kMinStep), std::log(kMaxStep));
  return last.log_price + (last.too_dear ? step : -step);
}

// The bracket: the highest price known too dear and the lowest known cheap enough, each with
// the miss used to interpolate (halved on the end kept twice in a row, as the Illinois variant
// of false position does, so that a curved stretch cannot hold one end forever).
struct Bracket {
  bool has_dear = false, has_cheap = false;
  Aim dear, cheap;
  int kept_dear = 0, kept_cheap = 0;  // consecutive updates that replaced the other end

  bool closed() const { return has_dear && has_cheap; }

  void add(const Aim& a) {
    if (a.too_dear) {
      if (has_dear && a.log_price <= dear.log_price) return;
      dear = a;
      has_dear = true;
      kept_dear = 0;
      if (has_cheap && ++kept_cheap >= 2) cheap.miss /= 2;
    } else {
      if (has_cheap && a.log_price >= cheap.log_price) return;
      cheap = a;
      has_cheap = true;
      kept_cheap = 0;
      if (has_dear && ++kept_dear >= 2) dear.miss /= 2;
    }
  }

  // Where the line through both ends (log price, miss) meets the target; the middle in log
  // price where an end has no measured miss (over max_bytes) or the ends contradict each other.
  double next() const {
    const bool line = dear.measured && cheap.measured && dear.miss > 0 && cheap.miss < 0;
    const double t = line ? dear.miss / (dear.miss - cheap.miss) : 0.5;
    return dear.log_price + t * (cheap.log_price - dear.log_price);
  }
};

}  // namespace

Result<AutoSearch> searchCostPerDb(const AutoEvaluator& evaluate, double start_price, uint64_t max_bytes) {
  AutoSearch out;
  std::vector<Aim> aims;
  Bracket bracket;
  double log_price = std::log(start_price > 0 && std::isfinite(start_price) ? start_price : 1.0);
  for (int i = 0;; ++i) {
    const bool any_within = !out.steps.empty() && out.steps[out.chosen].within_bytes;
    if (i >= kEvaluations + (any_within ? 0 : kMaxByteSteps)) break;
    LFM_ASSIGN_OR_RETURN(AutoStep step, evaluate(std::exp(log_price)));
    step.within_bytes = max_bytes == 0 || step.file_bytes <= max_bytes;
    step.meets_quality = nearTarget(step);
    out.steps.push_back(step);
    if (out.steps.size() == 1 || preferred(step, out.steps[out.chosen])) out.chosen = out.steps.size() - 1;
    const double ratio = step.cost_per_db / kAutoCostPerDb;
    if (step.within_bytes && ratio <= kCloseEnough && ratio >= 1 / kCloseEnough) break;
    const Aim aim = aimOf(step);
    aims.push_back(aim);
    bracket.add(aim);
    // Ends that have met or crossed (a noisy curve) or nearly so: nothing left between them.
    const bool settled = out.steps[out.chosen].within_bytes;
    if (settled && bracket.closed() && bracket.cheap.log_price - bracket.dear.log_price < std::log(kBracketEnd))
      break;
    if (i + 1 >= kEvaluations)  // out of evaluations and nothing within max_bytes: up, from the dearest
      log_price = std::max(log_price, bracket.has_dear ? bracket.dear.log_price : log_price) + std::log(kByteStep);
    else if (bracket.closed() && bracket.cheap.log_price > bracket.dear.log_price)
      log_price = bracket.next();
    else
      log_price = stepTowardTarget(aims);
  }
  return out;
}

}  // namespace lfm

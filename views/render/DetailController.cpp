#include "views/render/DetailController.h"

#include <algorithm>
#include <cmath>

namespace coalesce::views::render {
namespace {

// Per frame the load changes by at most these factors: frame times are noisy (±20 % on
// the machines measured) and a part of each frame does not scale with the load.
constexpr double kMaxDrop = 0.25;
constexpr double kMaxRise = 1.5;
// Partial steps towards the estimate damp the remaining oscillation.
constexpr double kDamping = 0.75;

} // namespace

DetailController::DetailController(double budgetMilliseconds) {
    setBudget(budgetMilliseconds);
}

void DetailController::setBudget(double milliseconds) {
    budget_ = std::isfinite(milliseconds) && milliseconds > 0.0 ? milliseconds : 0.0;
}

void DetailController::frameTook(double milliseconds) {
    if (!enabled() || !std::isfinite(milliseconds) || milliseconds <= 0.0)
        return;
    // Frame time taken as proportional to the load: the step is the ratio to the aim.
    const double aim = kAimedShareOfBudget * budget_;
    const double step = std::clamp(std::pow(aim / milliseconds, kDamping), kMaxDrop, kMaxRise);
    load_ = std::clamp(load_ * step, kMinLoad, 1.0);
}

DetailController::Detail DetailController::forLoad(double load) {
    load = std::clamp(std::isfinite(load) ? load : 1.0, kMinLoad, 1.0);
    const double scale = std::clamp(std::pow(load, -0.25), 1.0, kMaxPixelScale);
    return {scale, std::min(1.0, load * scale * scale)};
}

} // namespace coalesce::views::render

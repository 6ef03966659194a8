#include "views/ClusterTendency.h"

#include <algorithm>
#include <cmath>

namespace coalesce::views {

std::optional<double> growthRate(const model::ClusterRun& run, std::size_t frame,
                                 std::uint32_t cluster) {
    const std::optional<std::int64_t> growth = run.growth(frame, cluster);
    if (!growth)
        return std::nullopt;
    const std::int64_t size = run.properties(frame).cluster(cluster).size;
    // The track existed at the previous frame, so it had at least one molecule there.
    return double(*growth) / double(size - *growth);
}

glm::vec3 tendencyColour(std::optional<double> rate, const TendencyColours& colours) {
    if (!rate || !std::isfinite(*rate))
        return colours.steady;
    const double t = std::clamp(*rate / kSaturatingGrowthRate, -1.0, 1.0);
    return glm::mix(colours.steady, t > 0.0 ? colours.growing : colours.decaying,
                    float(std::abs(t)));
}

} // namespace coalesce::views

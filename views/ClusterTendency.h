#pragma once
// The tendency of a cluster (ARCHITECTURE.md §7): whether its track grows or decays, as the
// relative change of its size since the previous frame, and the colour that shows it: the
// steady colour at no change, blending continuously into the growing colour as the rate rises
// and into the decaying colour as it falls. Pure functions; colours are sRGB in [0, 1].
//
// The blend is complete at ±kSaturatingGrowthRate, a fifth of the cluster per frame: on the
// dev trajectory (frames 8 τ apart) clusters of 50 or more molecules change by a median 4.5 %
// and one in ten by more than 21 %, so the large clusters, whose fate matters, keep graded
// colours, while small ones, which gain or lose a few molecules at a time, show their direction
// at once. A cluster born at this frame (a new track: nucleated, or a split or merge
// product) has no previous size to compare with and takes the steady colour: no tendency is
// known, and a fourth colour would crowd the legend.

#include "model/ViewSettings.h"
#include "model/data/ClusterRun.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>

namespace coalesce::views {

inline constexpr double kSaturatingGrowthRate = 0.2;

struct TendencyColours {
    glm::vec3 steady{0.0f};
    glm::vec3 growing{0.0f};
    glm::vec3 decaying{0.0f};

    static TendencyColours of(const model::ViewSettings& settings) {
        return {settings.steadyColour, settings.growingColour, settings.decayingColour};
    }
    bool operator==(const TendencyColours&) const = default;
};

// (size now − size at the previous frame) / size at the previous frame, for cluster `cluster`
// (1-based) of run frame `frame`; nullopt when its track is born at this frame.
std::optional<double> growthRate(const model::ClusterRun& run, std::size_t frame,
                                 std::uint32_t cluster);

// The colour of a growth rate (nullopt: a birth, steady).
glm::vec3 tendencyColour(std::optional<double> rate, const TendencyColours& colours);

} // namespace coalesce::views

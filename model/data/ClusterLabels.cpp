#include "model/data/ClusterLabels.h"

#include "model/data/Error.h"

#include <string>

namespace coalesce::model {

ClusterLabels::ClusterLabels(const std::vector<std::uint32_t>& component, std::size_t minSize)
    : labels_(component.size(), 0) {
    const std::size_t n = component.size();
    // Size and cluster number of each component side by side: the two passes below reach
    // them at random, and one cache line then serves both (10^6 particles: 8 MB, not cached).
    struct Component {
        std::uint32_t size = 0;
        std::uint32_t cluster = 0;
    };
    std::vector<Component> components(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t c = component[i];
        if (c == kIneligible)
            continue;
        if (c >= n)
            throw Error("particle " + std::to_string(i) + " names component " + std::to_string(c) +
                            ", but there are only " + std::to_string(n) + " particles",
                        ErrorContext::inFile({}, "component", std::to_string(c)));
        ++components[c].size;
    }
    // Number clusters by their first particle so that equal inputs give equal labels.
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t c = component[i];
        if (c == kIneligible || components[c].size < minSize)
            continue;
        if (components[c].cluster == 0) {
            sizes_.push_back(components[c].size);
            components[c].cluster = static_cast<std::uint32_t>(sizes_.size());
        }
        labels_[i] = components[c].cluster;
    }
}

ClusterLabels ClusterLabels::fromLabels(std::vector<std::uint32_t> labels,
                                        std::uint32_t clusterCount) {
    ClusterLabels out;
    out.sizes_.assign(clusterCount, 0);
    for (const std::uint32_t label : labels) {
        if (label > clusterCount)
            throw Error("cluster label " + std::to_string(label) + " exceeds the cluster count " +
                            std::to_string(clusterCount),
                        ErrorContext::inFile({}, "cluster", std::to_string(label)));
        if (label != 0)
            ++out.sizes_[label - 1];
    }
    for (std::uint32_t k = 0; k < clusterCount; ++k)
        if (out.sizes_[k] == 0)
            throw Error("cluster " + std::to_string(k + 1) + " has no particles",
                        ErrorContext::inFile({}, "cluster", std::to_string(k + 1)));
    out.labels_ = std::move(labels);
    return out;
}

} // namespace coalesce::model

#pragma once
// The clusters of one frame: per particle (in frame order) a cluster number, 0 = in no
// cluster, clusters numbered 1..K by their first particle. Immutable value; thread-safe to share.

#include <cstdint>
#include <limits>
#include <vector>

namespace coalesce::model {

class ClusterLabels {
public:
    // Marks a particle that takes no part in the criterion (e.g. vapour): it gets label 0.
    static constexpr std::uint32_t kIneligible = std::numeric_limits<std::uint32_t>::max();

    ClusterLabels() = default;
    // `component[i]` is any representative particle index of i's connected component, or
    // kIneligible. Components with fewer than `minSize` particles are labelled 0. Throws
    // Error for a representative that is not a particle index.
    ClusterLabels(const std::vector<std::uint32_t>& component, std::size_t minSize);
    // Labels as stored (e.g. decoded from a ClusterLabelSeries): every label in 0..clusterCount
    // and every cluster non-empty, else throws Error.
    static ClusterLabels fromLabels(std::vector<std::uint32_t> labels, std::uint32_t clusterCount);

    std::size_t particleCount() const { return labels_.size(); }
    std::size_t clusterCount() const { return sizes_.size(); }
    std::uint32_t label(std::size_t particle) const { return labels_[particle]; }
    const std::vector<std::uint32_t>& labels() const { return labels_; }
    // sizes()[k - 1] is the number of particles in cluster k.
    const std::vector<std::uint32_t>& sizes() const { return sizes_; }

private:
    std::vector<std::uint32_t> labels_;
    std::vector<std::uint32_t> sizes_;
};

} // namespace coalesce::model

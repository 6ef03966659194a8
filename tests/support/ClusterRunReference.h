#pragma once
// Brute-force readings of a ClusterRun for checking the fast ones: frames decoded in full
// (ClusterLabelSeries::frame) and walked particle by particle, no shortcuts.

#include "model/data/ClusterRun.h"

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace coalesce::tests {

// Each particle of frame `frame` as (ID, cluster; 0: none), IDs ascending.
inline std::vector<std::pair<std::int64_t, std::uint32_t>>
clusterOfIds(const model::ClusterRun& run, std::size_t frame) {
    const model::ClusterLabelSeries::Frame decoded = run.labels().frame(frame);
    std::vector<std::pair<std::int64_t, std::uint32_t>> out;
    for (std::size_t i = 0; i < decoded.ids->size(); ++i)
        out.emplace_back((*decoded.ids)[i], decoded.labels.label(i));
    return out;
}

// Per track ID, every particle ever in it, over every frame of the run.
inline std::vector<std::set<std::int64_t>> everInEachTrack(const model::ClusterRun& run) {
    std::vector<std::set<std::int64_t>> out(run.tracks().trackCount());
    for (std::size_t frame = 0; frame < run.frameCount(); ++frame)
        for (const auto& [id, cluster] : clusterOfIds(run, frame))
            if (cluster != 0)
                out[run.tracks().trackOf(frame, cluster)].insert(id);
    return out;
}

} // namespace coalesce::tests

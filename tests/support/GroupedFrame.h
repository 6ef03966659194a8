#pragma once
// Hand-made cluster labels for tracking tests: a frame as particle IDs with a group per
// particle (0 = in no cluster, equal groups form one cluster), and random sequences of such
// frames whose particle set now and then changes.

#include "model/data/ClusterLabels.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

namespace coalesce::tests {

// Labels from per-particle groups, numbered as ClusterLabels numbers them (minSize 1).
inline model::ClusterLabels labelsOfGroups(const std::vector<int>& groups) {
    std::map<int, std::uint32_t> representative;
    std::vector<std::uint32_t> component(groups.size(), model::ClusterLabels::kIneligible);
    for (std::size_t i = 0; i < groups.size(); ++i)
        if (groups[i] != 0)
            component[i] = representative.try_emplace(groups[i], std::uint32_t(i)).first->second;
    return model::ClusterLabels(component, 1);
}

struct GroupedFrame {
    std::vector<std::int64_t> ids;
    std::vector<int> groups;

    model::ClusterLabels labels() const { return labelsOfGroups(groups); }
};

// Random frames over a pool of 60 particles (IDs idStep, 2·idStep, ...) in up to six groups
// that mostly keep the previous frame's IDs and order (a tracker then joins them by position)
// and now and then reshuffle them or lose and gain particles (a join by ID); a fifth of the
// particles change group in each frame.
inline std::vector<GroupedFrame>
framesWithOccasionalSetChanges(std::mt19937& rng, std::size_t frameCount, std::int64_t idStep) {
    constexpr int kPool = 60;
    constexpr int kGroups = 6;
    std::uniform_int_distribution<int> anyGroup(0, kGroups), change(0, 9);
    std::bernoulli_distribution keep(0.8), regroup(0.2);
    std::vector<int> group(kPool + 1);
    for (int& g : group)
        g = anyGroup(rng);
    std::vector<std::int64_t> ids;
    for (int n = 1; n <= kPool; ++n)
        ids.push_back(n * idStep);
    std::vector<GroupedFrame> frames;
    for (std::size_t f = 0; f < frameCount; ++f) {
        const int what = change(rng);
        if (what == 0) {
            std::shuffle(ids.begin(), ids.end(), rng);
        } else if (what == 1) {
            ids.clear();
            for (int n = 1; n <= kPool; ++n)
                if (keep(rng))
                    ids.push_back(n * idStep);
        }
        GroupedFrame frame{ids, {}};
        for (const std::int64_t id : ids) {
            int& g = group[static_cast<std::size_t>(id / idStep)];
            if (regroup(rng))
                g = anyGroup(rng);
            frame.groups.push_back(g);
        }
        frames.push_back(std::move(frame));
    }
    return frames;
}

} // namespace coalesce::tests

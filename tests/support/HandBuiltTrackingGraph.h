#pragma once
// A small tracking graph written out by hand for tests of the evolution diagram's crossings
// and layout, and of the artefact detectors: each track as its first frame and sizes, each flow
// group as its key and molecule count (any order; sorted into key order here, member IDs made
// up from the first one given), and the events where a test needs them (none otherwise).

#include "tests/support/RandomTrackingGraph.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <vector>

namespace coalesce::tests {

struct HandTrack {
    std::size_t firstFrame = 0;
    std::vector<std::uint32_t> sizes;
};

struct HandGroup {
    std::uint32_t from = 0;
    std::size_t fromFrame = 0;
    std::uint32_t to = 0;
    std::size_t toFrame = 0;
    std::size_t count = 1;
    std::int64_t firstMember = 1; // members firstMember, firstMember + 1, ...
};

inline TrackingGraph handBuiltTrackingGraph(const std::vector<HandTrack>& tracks,
                                            std::vector<HandGroup> groups,
                                            model::TrackEventList events = {}) {
    std::size_t frames = 0;
    for (const HandTrack& track : tracks)
        frames = std::max(frames, track.firstFrame + track.sizes.size());
    std::vector<std::vector<std::uint32_t>> trackOfCluster(frames);
    std::vector<std::size_t> firstFrames;
    model::JaggedArray<std::uint32_t> sizes;
    std::vector<std::vector<model::FlowCounts>> counts;
    for (std::uint32_t id = 0; id < tracks.size(); ++id) {
        for (std::size_t f = 0; f < tracks[id].sizes.size(); ++f)
            trackOfCluster[tracks[id].firstFrame + f].push_back(id);
        firstFrames.push_back(tracks[id].firstFrame);
        sizes.pushBack(std::span<const std::uint32_t>(tracks[id].sizes));
        counts.emplace_back(tracks[id].sizes.size());
    }
    std::ranges::sort(groups, {}, [](const HandGroup& g) {
        return std::tuple(g.from, g.fromFrame, g.to, g.toFrame);
    });
    model::FlowGroupList list;
    std::vector<std::int64_t> members;
    for (const HandGroup& g : groups) {
        members.resize(g.count);
        std::iota(members.begin(), members.end(), g.firstMember);
        list.add(g.from, g.fromFrame, g.to, g.toFrame, members);
    }
    model::JaggedArray<model::FlowCounts> flowCounts;
    for (const auto& track : counts)
        flowCounts.pushBack(std::span<const model::FlowCounts>(track));
    return {model::ClusterTracks(std::move(trackOfCluster), firstFrames, std::move(sizes),
                                 std::move(events)),
            model::FlowGroups(std::move(list), std::move(firstFrames), std::move(flowCounts))};
}

// Every index of `groups`, ascending: all groups shown.
inline std::vector<std::uint32_t> allGroups(const model::FlowGroups& groups) {
    std::vector<std::uint32_t> indices(groups.groupCount());
    std::iota(indices.begin(), indices.end(), 0u);
    return indices;
}

} // namespace coalesce::tests

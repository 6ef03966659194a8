#pragma once
// A random but plausible tracking graph (tracks with sizes over time, flow groups between them)
// for tests and benchmarks of the evolution diagram and its layout, at any scale: the issue's
// 3·10^5 tracks and 1.2·10^6 flow groups over 151 frames take about a second to make. Same
// size and seed, same graph.
// Like a real run: track IDs grow with the birth frame (as ClusterTracker numbers them), most
// tracks are short-lived dimers and trimers and a few grow large; most groups are direct
// transfers of one or two molecules, some travel through the vapour for a few frames. Each
// track has a hidden position along a line and exchanges mostly with tracks near it there, so a
// good layout can find an order with far fewer crossings than the ID order.

#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"

#include <algorithm>
#include <cstdint>
#include <random>
#include <tuple>
#include <vector>

namespace coalesce::tests {

struct TrackingGraphSize {
    std::size_t tracks = 1000;
    std::size_t flowGroups = 4000;
    std::size_t frames = 151;
    double meanLifeFrames = 4.0;
    std::int64_t particles = 19683; // member IDs are drawn from 1..particles
};

struct TrackingGraph {
    model::ClusterTracks tracks;
    model::FlowGroups groups;
};

inline TrackingGraph randomTrackingGraph(const TrackingGraphSize& size, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    const auto uniform = [&](std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(random);
    };
    const auto geometric = [&](double mean) {
        return std::geometric_distribution<std::size_t>(1.0 / (1.0 + mean))(random);
    };
    const std::size_t frames = std::max<std::size_t>(size.frames, 2);

    // Tracks: birth frame (sorted, so IDs follow births), life, sizes, hidden position.
    std::vector<std::size_t> firstFrames(size.tracks);
    for (auto& first : firstFrames)
        first = uniform(frames);
    std::ranges::sort(firstFrames);
    model::JaggedArray<std::uint32_t> sizes;
    std::vector<double> position(size.tracks);
    std::vector<std::vector<std::uint32_t>> alive(frames);
    model::TrackEventList events;
    for (std::uint32_t id = 0; id < size.tracks; ++id) {
        const std::size_t life =
            std::min(1 + geometric(size.meanLifeFrames - 1.0), frames - firstFrames[id]);
        // Three in a hundred tracks are droplets that reach hundreds or thousands of particles.
        const bool droplet = uniform(100) < 3;
        double s = droplet ? 20.0 + double(uniform(200)) : 2.0 + double(uniform(4));
        sizes.startRow();
        for (std::size_t f = 0; f < life; ++f) {
            sizes.appendToLastRow(std::uint32_t(std::max(2.0, s)));
            s *= droplet ? 1.0 + 0.08 * std::uniform_real_distribution<double>(-0.5, 1.0)(random)
                         : 1.0;
            alive[firstFrames[id] + f].push_back(id);
        }
        position[id] = std::uniform_real_distribution<double>(0.0, 1.0)(random);
        if (firstFrames[id] > 0)
            events.add(firstFrames[id], model::TrackEventKind::Birth, {}, {id});
    }
    std::vector<std::vector<std::uint32_t>> trackOfCluster = alive;
    // Deaths after births would break the frame order of events; the diagram does not read them.
    for (auto& tracksAt : alive)
        std::ranges::sort(tracksAt, {}, [&](std::uint32_t id) { return position[id]; });

    // Flow groups: from a random track and frame to a track near it (in hidden position) that
    // lives at the arrival frame.
    struct Key {
        std::uint32_t from;
        std::size_t fromFrame;
        std::uint32_t to;
        std::size_t toFrame;
        std::size_t count;
    };
    const auto sameKey = [](const Key& a, const Key& b) {
        return std::tie(a.from, a.fromFrame, a.to, a.toFrame) ==
               std::tie(b.from, b.fromFrame, b.to, b.toFrame);
    };
    const auto byKey = [](const Key& k) {
        return std::tuple(k.from, k.fromFrame, k.to, k.toFrame);
    };
    std::vector<Key> keys;
    keys.reserve(size.flowGroups);
    // Repeated keys are dropped, so draw until there are enough distinct ones (a few rounds).
    for (int round = 0; round < 8 && keys.size() < size.flowGroups; ++round) {
        for (std::size_t wanted = size.flowGroups - keys.size(), attempts = 0;
             wanted > 0 && attempts < 20 * size.flowGroups; ++attempts) {
            const auto from = std::uint32_t(uniform(size.tracks));
            const std::size_t fromFrame = firstFrames[from] + uniform(sizes[from].size());
            const std::size_t travel = uniform(4) < 3 ? 1 : 2 + geometric(2.0);
            const std::size_t toFrame = fromFrame + travel;
            if (toFrame >= frames || alive[toFrame].empty())
                continue;
            const auto& candidates = alive[toFrame];
            const auto near = std::ranges::lower_bound(
                candidates, position[from], {}, [&](std::uint32_t id) { return position[id]; });
            const std::ptrdiff_t offset = std::ptrdiff_t(geometric(2.0)) * (uniform(2) ? 1 : -1);
            const std::ptrdiff_t index = std::clamp<std::ptrdiff_t>(
                (near - candidates.begin()) + offset, 0, std::ptrdiff_t(candidates.size()) - 1);
            const std::uint32_t to = candidates[std::size_t(index)];
            if (to == from && travel == 1)
                continue;
            const std::size_t count = uniform(100) == 0 ? 5 + uniform(45) : 1 + geometric(0.6);
            keys.push_back({from, fromFrame, to, toFrame, count});
            --wanted;
        }
        std::ranges::sort(keys, {}, byKey);
        keys.erase(std::unique(keys.begin(), keys.end(), sameKey), keys.end());
    }

    model::FlowGroupList list;
    std::vector<std::int64_t> members;
    // Per track and frame of its life: what left to tracks and what arrived from them, plus a
    // little exchange with the vapour.
    std::vector<std::vector<model::FlowCounts>> counts(size.tracks);
    for (std::uint32_t id = 0; id < size.tracks; ++id) {
        counts[id].resize(sizes[id].size());
        for (auto& c : counts[id]) {
            c.evaporated = std::uint32_t(geometric(0.3));
            c.condensed = std::uint32_t(geometric(0.3));
        }
    }
    for (const Key& k : keys) {
        members.clear();
        while (members.size() < k.count)
            members.push_back(1 + std::int64_t(uniform(std::size_t(size.particles))));
        std::ranges::sort(members);
        members.erase(std::unique(members.begin(), members.end()), members.end());
        list.add(k.from, k.fromFrame, k.to, k.toFrame, members);
        counts[k.from][k.fromFrame - firstFrames[k.from]].toTracks += std::uint32_t(members.size());
        counts[k.to][k.toFrame - firstFrames[k.to]].fromTracks += std::uint32_t(members.size());
    }
    model::JaggedArray<model::FlowCounts> flowCounts;
    for (const auto& track : counts)
        flowCounts.pushBack(std::span<const model::FlowCounts>(track));

    return {model::ClusterTracks(std::move(trackOfCluster), firstFrames, std::move(sizes),
                                 std::move(events)),
            model::FlowGroups(std::move(list), std::move(firstFrames), std::move(flowCounts))};
}

} // namespace coalesce::tests

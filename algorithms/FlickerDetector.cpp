#include "algorithms/FlickerDetector.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <tuple>

namespace coalesce::algorithms {

namespace {

using Molecules = std::vector<std::int64_t>;

// Molecules of `ofTracks` at `frame` but the largest one's.
double minorMolecules(const model::ClusterTracks& tracks, std::span<const std::uint32_t> ofTracks,
                      std::size_t frame) {
    std::uint32_t total = 0, largest = 0;
    for (const std::uint32_t t : ofTracks) {
        const std::uint32_t size = tracks.track(t).sizeAt(frame);
        total += size;
        largest = std::max(largest, size);
    }
    return double(total - largest);
}

std::size_t sharedCount(std::span<const std::uint32_t> a, std::span<const std::uint32_t> b) {
    std::size_t shared = 0;
    for (auto i = a.begin(), j = b.begin(); i != a.end() && j != b.end();) {
        if (*i < *j)
            ++i;
        else if (*j < *i)
            ++j;
        else {
            ++shared;
            ++i;
            ++j;
        }
    }
    return shared;
}

std::vector<std::uint32_t> unionOf(std::initializer_list<std::span<const std::uint32_t>> parts) {
    std::vector<std::uint32_t> all;
    for (const auto part : parts)
        all.insert(all.end(), part.begin(), part.end());
    std::ranges::sort(all);
    all.erase(std::unique(all.begin(), all.end()), all.end());
    return all;
}

// The molecules that moved directly from track `from` at frame - 1 into track `to` at `frame`
// (none when no flow group says so); groups are in key order, so a binary search finds it.
std::span<const std::int64_t> transferred(const model::FlowGroups& groups, std::uint32_t from,
                                          std::uint32_t to, std::size_t frame) {
    const auto key = [&](std::size_t i) {
        const model::FlowGroup g = groups.group(i);
        return std::tuple(g.fromTrack, g.fromFrame, g.toTrack, g.toFrame);
    };
    const auto wanted = std::tuple(from, frame - 1, to, frame);
    std::size_t low = 0, high = groups.groupCount();
    while (low < high) {
        const std::size_t mid = low + (high - low) / 2;
        if (key(mid) < wanted)
            low = mid + 1;
        else
            high = mid;
    }
    if (low < groups.groupCount() && key(low) == wanted)
        return groups.group(low).members;
    return {};
}

// The molecules that moved between `merged` and each of `others` at `frame`, ascending: into
// `merged` (`intoMerged`) or out of it.
Molecules moved(const model::FlowGroups& groups, std::uint32_t merged,
                std::span<const std::uint32_t> others, std::size_t frame, bool intoMerged) {
    Molecules all;
    for (const std::uint32_t other : others) {
        if (other == merged)
            continue;
        const std::span<const std::int64_t> part = intoMerged
                                                       ? transferred(groups, other, merged, frame)
                                                       : transferred(groups, merged, other, frame);
        all.insert(all.end(), part.begin(), part.end());
    }
    std::ranges::sort(all);
    return all;
}

std::size_t commonCount(const Molecules& a, const Molecules& b) {
    Molecules common;
    std::ranges::set_intersection(a, b, std::back_inserter(common));
    return common.size();
}

} // namespace

std::vector<model::Artefact> detectFlickers(const model::ClusterTracks& tracks,
                                            const model::FlowGroups& groups,
                                            std::size_t withinFrames) {
    // Per track, the merges it joins and the splits it undergoes, in frame order (events are).
    std::vector<model::TrackEvent> events;
    std::vector<std::vector<std::size_t>> mergesOf(tracks.trackCount());
    std::vector<std::vector<std::size_t>> splitsOf(tracks.trackCount());
    for (const model::TrackEvent& event : tracks.events()) {
        if (event.kind == model::TrackEventKind::Merge)
            for (const std::uint32_t t : event.from)
                mergesOf[t].push_back(events.size());
        else if (event.kind == model::TrackEventKind::Split)
            splitsOf[event.from.front()].push_back(events.size());
        else
            continue;
        events.push_back(event);
    }
    const auto within = [&](std::size_t first, std::size_t later) {
        return later > first && later - first <= withinFrames;
    };

    std::vector<model::Artefact> flickers;
    for (const model::TrackEvent& event : events) {
        if (event.kind == model::TrackEventKind::Split) {
            // The earliest merge within reach that joins two of the pieces again.
            std::optional<std::size_t> rejoin;
            for (const std::uint32_t piece : event.to)
                for (const std::size_t m : mergesOf[piece]) {
                    const model::TrackEvent& merge = events[m];
                    if (merge.frame > event.frame + withinFrames)
                        break;
                    if (within(event.frame, merge.frame) &&
                        sharedCount(merge.from, event.to) >= 2 &&
                        (!rejoin || merge.frame < events[*rejoin].frame))
                        rejoin = m;
                }
            if (rejoin)
                flickers.push_back({model::ArtefactKind::Flicker, event.frame,
                                    unionOf({event.from, event.to}),
                                    minorMolecules(tracks, event.to, event.frame)});
            continue;
        }
        const std::uint32_t merged = event.to.front();
        const Molecules cameIn = moved(groups, merged, event.from, event.frame, true);
        if (cameIn.empty())
            continue;
        for (const std::size_t s : splitsOf[merged]) {
            const model::TrackEvent& split = events[s];
            if (split.frame > event.frame + withinFrames)
                break;
            if (!within(event.frame, split.frame))
                continue;
            const std::size_t back =
                commonCount(cameIn, moved(groups, merged, split.to, split.frame, false));
            if (2 * back >= cameIn.size()) {
                flickers.push_back({model::ArtefactKind::Flicker, event.frame,
                                    unionOf({event.from, event.to, split.to}), double(back)});
                break;
            }
        }
    }
    return flickers;
}

} // namespace coalesce::algorithms

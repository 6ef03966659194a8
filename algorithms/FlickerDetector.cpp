#include "algorithms/FlickerDetector.h"

#include <algorithm>
#include <cstdint>
#include <optional>

namespace coalesce::algorithms {

namespace {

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

} // namespace

std::vector<model::Artefact> detectFlickers(const model::ClusterTracks& tracks,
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
        } else {
            const std::uint32_t merged = event.to.front();
            const auto split = std::ranges::find_if(splitsOf[merged], [&](std::size_t s) {
                return within(event.frame, events[s].frame);
            });
            if (split != splitsOf[merged].end())
                flickers.push_back({model::ArtefactKind::Flicker, event.frame,
                                    unionOf({event.from, event.to, events[*split].to}),
                                    minorMolecules(tracks, event.from, event.frame - 1)});
        }
    }
    return flickers;
}

} // namespace coalesce::algorithms

#pragma once
// Owning copies of the views that ClusterTracks and FlowGroups hand out (events, tracks, flow
// groups, flow counts): comparable and printable in expectations, and buildable by the
// reference implementations inside the tests.

#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"

#include <cstdint>
#include <ostream>
#include <span>
#include <vector>

namespace coalesce::tests {

template <typename T> std::vector<T> valuesOf(std::span<const T> values) {
    return {values.begin(), values.end()};
}

struct EventValue {
    std::size_t frame = 0;
    model::TrackEventKind kind = model::TrackEventKind::Birth;
    std::vector<std::uint32_t> from;
    std::vector<std::uint32_t> to;
    bool operator==(const EventValue&) const = default;
};

inline EventValue valueOf(const model::TrackEvent& event) {
    return {event.frame, event.kind, valuesOf(event.from), valuesOf(event.to)};
}

inline std::vector<EventValue> eventValues(const model::ClusterTracks& tracks) {
    std::vector<EventValue> out;
    for (const model::TrackEvent& event : tracks.events())
        out.push_back(valueOf(event));
    return out;
}

inline std::ostream& operator<<(std::ostream& out, const EventValue& e) {
    out << "{frame " << e.frame << ", kind " << int(e.kind) << ", from";
    for (const auto t : e.from)
        out << ' ' << t;
    out << ", to";
    for (const auto t : e.to)
        out << ' ' << t;
    return out << '}';
}

struct TrackValue {
    std::size_t firstFrame = 0;
    std::vector<std::uint32_t> sizes;
};

// ClusterTracks from owning tracks and events, as a reference tracker builds them.
inline model::ClusterTracks tracksOf(std::vector<std::vector<std::uint32_t>> trackOfCluster,
                                     const std::vector<TrackValue>& tracks,
                                     const std::vector<EventValue>& events) {
    std::vector<std::size_t> firstFrames;
    model::JaggedArray<std::uint32_t> sizes;
    for (const TrackValue& track : tracks) {
        firstFrames.push_back(track.firstFrame);
        sizes.pushBack(track.sizes);
    }
    model::TrackEventList list;
    for (const EventValue& e : events)
        list.add(e.frame, e.kind, e.from, e.to);
    return model::ClusterTracks(std::move(trackOfCluster), std::move(firstFrames), std::move(sizes),
                                std::move(list));
}

struct FlowGroupValue {
    std::uint32_t fromTrack = 0;
    std::size_t fromFrame = 0;
    std::uint32_t toTrack = 0;
    std::size_t toFrame = 0;
    std::vector<std::int64_t> members;
    bool operator==(const FlowGroupValue&) const = default;
};

inline std::vector<FlowGroupValue> groupValues(const model::FlowGroups& flows) {
    std::vector<FlowGroupValue> out;
    for (const model::FlowGroup& g : flows.groups())
        out.push_back({g.fromTrack, g.fromFrame, g.toTrack, g.toFrame, valuesOf(g.members)});
    return out;
}

inline std::ostream& operator<<(std::ostream& out, const FlowGroupValue& g) {
    out << "{" << g.fromTrack << "@" << g.fromFrame << " -> " << g.toTrack << "@" << g.toFrame
        << ":";
    for (const auto id : g.members)
        out << ' ' << id;
    return out << '}';
}

// One count of a track over its span, e.g. column(flows.trackFlows(t), &FlowCounts::evaporated).
inline std::vector<std::uint32_t> column(const model::TrackFlows& flows,
                                         std::uint32_t model::FlowCounts::*field) {
    std::vector<std::uint32_t> out;
    for (const model::FlowCounts& counts : flows.frames)
        out.push_back(counts.*field);
    return out;
}

} // namespace coalesce::tests

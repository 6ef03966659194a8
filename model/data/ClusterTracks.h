#pragma once
// Cluster identities over time: per frame and cluster the track it belongs to, per track its
// frame span and size per frame, and the birth/death/continuation/merge/split events. Built
// once by algorithms::ClusterTracker; immutable value afterwards, thread-safe to share.
// A run has about as many events as cluster-frames and a track per short-lived dimer, so
// tracks and events are kept flat (JaggedArray) and handed out as views.

#include "model/data/JaggedArray.h"

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <ranges>
#include <span>
#include <vector>

namespace coalesce::model {

// One track: a cluster followed through consecutive frames. Tracks have no gaps. A view into
// its ClusterTracks, valid while that lives.
struct ClusterTrack {
    std::size_t firstFrame = 0;
    std::span<const std::uint32_t> sizes; // sizes[f - firstFrame]: particles in it at frame f

    std::size_t lastFrame() const { return firstFrame + sizes.size() - 1; }
    bool existsAt(std::size_t frame) const {
        return frame >= firstFrame && frame - firstFrame < sizes.size();
    }
    std::uint32_t sizeAt(std::size_t frame) const { return sizes[frame - firstFrame]; }
};

enum class TrackEventKind : std::uint8_t {
    Birth,        // from {}, to {new track}: no cluster of the previous frame continues it
    Death,        // from {track}, to {}: no cluster of this frame continues it
    Continuation, // from {track}, to {same track}
    Merge,        // from {tracks of all predecessors}, to {track of the merged cluster}
    Split,        // from {track of the split cluster}, to {tracks of all its successors}
};

// `frame` is the later frame of the pair the event happened between (the frame a track is
// born in; the first frame a dead track is absent from). `from` and `to` are sorted. A view
// into its ClusterTracks (or TrackEventList), valid while that lives.
struct TrackEvent {
    std::size_t frame = 0;
    TrackEventKind kind = TrackEventKind::Birth;
    std::span<const std::uint32_t> from;
    std::span<const std::uint32_t> to;
};

// The events of a run in the order they happened, built one by one.
class TrackEventList {
public:
    void add(std::size_t frame, TrackEventKind kind, std::span<const std::uint32_t> from,
             std::span<const std::uint32_t> to) {
        headers_.push_back({frame, kind});
        from_.pushBack(from);
        to_.pushBack(to);
    }
    void add(std::size_t frame, TrackEventKind kind, std::initializer_list<std::uint32_t> from,
             std::initializer_list<std::uint32_t> to) {
        add(frame, kind, std::span(from.begin(), from.size()), std::span(to.begin(), to.size()));
    }
    std::size_t size() const { return headers_.size(); }
    TrackEvent operator[](std::size_t i) const {
        return {headers_[i].frame, headers_[i].kind, from_[i], to_[i]};
    }
    std::size_t memoryBytes() const;
    bool operator==(const TrackEventList&) const = default;

private:
    struct Header {
        std::size_t frame;
        TrackEventKind kind;
        bool operator==(const Header&) const = default;
    };
    HugePageVector<Header> headers_;
    JaggedArray<std::uint32_t> from_;
    JaggedArray<std::uint32_t> to_;
};

class ClusterTracks {
public:
    ClusterTracks() = default;
    // `trackOfCluster[f][k - 1]` is the track of cluster k of frame f; track IDs index
    // `firstFrames` (the frame each track starts in) and `sizes` (its size per frame).
    ClusterTracks(std::vector<std::vector<std::uint32_t>> trackOfCluster,
                  std::vector<std::size_t> firstFrames, JaggedArray<std::uint32_t> sizes,
                  TrackEventList events);

    std::size_t frameCount() const { return trackOfCluster_.size(); }
    std::size_t trackCount() const { return firstFrames_.size(); }
    // The track of cluster `cluster` (1-based, as in ClusterLabels) of frame `frame`.
    std::uint32_t trackOf(std::size_t frame, std::uint32_t cluster) const {
        return trackOfCluster_[frame][cluster - 1];
    }
    std::span<const std::uint32_t> tracksOfFrame(std::size_t frame) const {
        return trackOfCluster_[frame];
    }
    ClusterTrack track(std::uint32_t id) const { return {firstFrames_[id], sizes_[id]}; }
    // Every track by ID, as views.
    auto tracks() const {
        return std::views::iota(std::uint32_t{0}, std::uint32_t(trackCount())) |
               std::views::transform([this](std::uint32_t id) { return track(id); });
    }
    // In frame order; within a frame in the order deaths, continuations, merges, splits,
    // births; as views.
    auto events() const {
        return std::views::iota(std::size_t{0}, events_.size()) |
               std::views::transform([this](std::size_t i) { return events_[i]; });
    }
    // Bytes held, for memory reports.
    std::size_t memoryBytes() const;
    bool operator==(const ClusterTracks&) const = default;

private:
    std::vector<std::vector<std::uint32_t>> trackOfCluster_;
    std::vector<std::size_t> firstFrames_;
    JaggedArray<std::uint32_t> sizes_;
    TrackEventList events_;
};

} // namespace coalesce::model

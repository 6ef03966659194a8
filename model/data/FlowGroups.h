#pragma once
// Flow groups of one run (ARCHITECTURE.md §6): the molecules that left track e at frame t_e and
// joined track v at frame t_v, plus per track and frame the molecules exchanged with other tracks
// and with the vapour. Built by algorithms::FlowGroupExtractor; immutable value, thread-safe to
// share. A run may have ~10^6 groups of one or two molecules, so groups and counts are kept flat
// (JaggedArray) and handed out as views.

#include "model/data/JaggedArray.h"

#include <cstddef>
#include <cstdint>
#include <ranges>
#include <span>
#include <utility>
#include <vector>

namespace coalesce::model {

// Molecules that were in track `fromTrack` at `fromFrame`, in no track in between, and in
// track `toTrack` at `toFrame`. toFrame == fromFrame + 1 is a direct transfer (then
// fromTrack != toTrack); a longer travel time means an excursion through the vapour, which may
// end in the same track. A view into its FlowGroups, valid while that lives.
struct FlowGroup {
    std::uint32_t fromTrack = 0;
    std::size_t fromFrame = 0;
    std::uint32_t toTrack = 0;
    std::size_t toFrame = 0;
    std::span<const std::int64_t> members; // particle IDs, ascending

    std::size_t count() const { return members.size(); }
    std::size_t travelTime() const { return toFrame - fromFrame; }
};

// One track's exchange at one frame. The "outflow" counts at frame f are molecules in the
// track at f and not at f + 1; the "inflow" counts at f are molecules in the track at f and
// not at f - 1. A molecule that vanishes from the trajectory counts as evaporated, one that
// appears as condensed.
struct FlowCounts {
    std::uint32_t toTracks = 0;   // moved to another track at f + 1
    std::uint32_t evaporated = 0; // in no track at f + 1
    std::uint32_t fromTracks = 0; // came from another track at f - 1
    std::uint32_t condensed = 0;  // in no track at f - 1 (incl. returning molecules)

    std::uint32_t outflow() const { return toTracks + evaporated; }
    std::uint32_t inflow() const { return fromTracks + condensed; }
    bool operator==(const FlowCounts&) const = default;
};

// The counts of one track over its span, a view: frames[f - firstFrame].
struct TrackFlows {
    std::size_t firstFrame = 0;
    std::span<const FlowCounts> frames;

    const FlowCounts& at(std::size_t frame) const { return frames[frame - firstFrame]; }
    std::uint32_t outflowAt(std::size_t frame) const { return at(frame).outflow(); }
    std::uint32_t inflowAt(std::size_t frame) const { return at(frame).inflow(); }
};

// The groups of a run, added in key order (fromTrack, fromFrame, toTrack, toFrame).
class FlowGroupList {
public:
    void add(std::uint32_t fromTrack, std::size_t fromFrame, std::uint32_t toTrack,
             std::size_t toFrame, std::span<const std::int64_t> members) {
        startGroup(fromTrack, fromFrame, toTrack, toFrame);
        for (const std::int64_t id : members)
            addMember(id);
    }
    // A group built member by member: startGroup(), then addMember() for each, ascending.
    void startGroup(std::uint32_t fromTrack, std::size_t fromFrame, std::uint32_t toTrack,
                    std::size_t toFrame) {
        keys_.push_back({fromTrack, toTrack, fromFrame, toFrame});
        members_.startRow();
    }
    void addMember(std::int64_t id) { members_.appendToLastRow(id); }
    void reserve(std::size_t groups, std::size_t members) {
        keys_.reserve(groups);
        members_.reserve(groups, members);
    }

    std::size_t size() const { return keys_.size(); }
    FlowGroup operator[](std::size_t i) const {
        const Key& k = keys_[i];
        return {k.fromTrack, k.fromFrame, k.toTrack, k.toFrame, members_[i]};
    }
    std::size_t memoryBytes() const {
        return keys_.capacity() * sizeof(Key) + members_.memoryBytes();
    }
    bool operator==(const FlowGroupList&) const = default;

private:
    struct Key {
        std::uint32_t fromTrack, toTrack;
        std::size_t fromFrame, toFrame;
        bool operator==(const Key&) const = default;
    };
    HugePageVector<Key> keys_;
    JaggedArray<std::int64_t> members_;
};

class FlowGroups {
public:
    FlowGroups() = default;
    // `groups` in key order; per track ID its first frame and its counts over its span.
    FlowGroups(FlowGroupList groups, std::vector<std::size_t> firstFrames,
               JaggedArray<FlowCounts> counts);

    std::size_t groupCount() const { return groups_.size(); }
    FlowGroup group(std::size_t i) const { return groups_[i]; }
    // Every group in key order, as views.
    auto groups() const {
        return std::views::iota(std::size_t{0}, groups_.size()) |
               std::views::transform([this](std::size_t i) { return groups_[i]; });
    }
    TrackFlows trackFlows(std::uint32_t track) const {
        return {firstFrames_[track], counts_[track]};
    }
    std::size_t trackCount() const { return firstFrames_.size(); }

    // The same run keeping only the groups `keep` accepts; the per-track counts stay complete
    // because they describe every molecule, not just the displayed groups.
    template <typename Predicate> FlowGroups filtered(Predicate keep) const {
        FlowGroupList kept;
        for (std::size_t i = 0; i < groups_.size(); ++i) {
            const FlowGroup group = groups_[i];
            if (keep(group))
                kept.add(group.fromTrack, group.fromFrame, group.toTrack, group.toFrame,
                         group.members);
        }
        return FlowGroups(std::move(kept), firstFrames_, counts_);
    }
    std::size_t memoryBytes() const {
        return groups_.memoryBytes() + firstFrames_.capacity() * sizeof(std::size_t) +
               counts_.memoryBytes();
    }
    bool operator==(const FlowGroups&) const = default;

private:
    FlowGroupList groups_;
    std::vector<std::size_t> firstFrames_;
    JaggedArray<FlowCounts> counts_;
};

} // namespace coalesce::model

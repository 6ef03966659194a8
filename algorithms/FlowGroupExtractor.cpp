#include "algorithms/FlowGroupExtractor.h"

#include "algorithms/OverlapMatrix.h"
#include "model/data/Error.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <tuple>

namespace coalesce::algorithms {

namespace {

model::JaggedArray<model::FlowCounts> emptyCounts(const model::ClusterTracks& tracks) {
    model::JaggedArray<model::FlowCounts> counts;
    for (const model::ClusterTrack& track : tracks.tracks())
        counts.pushBack(track.sizes.size(), {});
    return counts;
}

} // namespace

FlowGroupExtractor::FlowGroupExtractor(const model::ClusterTracks& tracks) : tracks_(tracks) {}

void FlowGroupExtractor::validate(std::span<const std::int64_t> ids,
                                  const model::ClusterLabels& labels, bool sameParticles) const {
    if (frame_ >= tracks_.frameCount())
        throw model::Error("flow groups: the tracks cover " + std::to_string(tracks_.frameCount()) +
                               " frames, got one more",
                           model::ErrorContext::inFile({}, "frame", std::to_string(frame_)));
    if (ids.size() != labels.particleCount())
        throw model::Error("flow groups: cluster labels cover " +
                               std::to_string(labels.particleCount()) +
                               " particles but the frame has " + std::to_string(ids.size()),
                           model::ErrorContext::inFile({}, "id", std::to_string(ids.size())));
    if (labels.clusterCount() != tracks_.tracksOfFrame(frame_).size())
        throw model::Error(
            "flow groups: frame " + std::to_string(frame_) + " has " +
                std::to_string(labels.clusterCount()) + " clusters but its tracks " +
                std::to_string(tracks_.tracksOfFrame(frame_).size()),
            model::ErrorContext::inFile({}, "cluster", std::to_string(labels.clusterCount())));
    // The previous frame's IDs were checked when it came.
    if (!sameParticles)
        OverlapMatrix::requireUniqueIds(ids);
}

// A new particle set: the slot of each particle, new molecules getting a fresh state.
void FlowGroupExtractor::findMolecules(std::span<const std::int64_t> ids) {
    previousIds_.assign(ids.begin(), ids.end());
    slotOfParticle_.resize(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const auto [slot, added] = slots_.try_emplace(ids[i], std::uint32_t(molecules_.size()));
        if (added)
            molecules_.emplace_back();
        slotOfParticle_[i] = slot->second;
    }
}

model::FlowCounts& FlowGroupExtractor::countsAt(std::uint32_t track, std::size_t frame) {
    return counts_.mutableRow(track)[frame - tracks_.track(track).firstFrame];
}

// The molecule was in state.track at frame - 1 and is in no track at `frame`.
void FlowGroupExtractor::leaveTrack(MoleculeState& state, std::size_t frame) {
    ++countsAt(state.track, frame - 1).evaporated;
    state.lastTrack = state.track;
    state.lastFrame = frame - 1;
    state.track = kNoTrack;
}

// The molecule is in `track` at frame_ and was not there at frame_ - 1.
void FlowGroupExtractor::joinTrack(MoleculeState& state, std::int64_t id, std::uint32_t track) {
    model::FlowCounts& to = countsAt(track, frame_);
    if (state.track != kNoTrack) {
        ++countsAt(state.track, frame_ - 1).toTracks;
        ++to.fromTracks;
        memberships_.push_back({frame_ - 1, frame_, id, state.track, track});
    } else {
        ++to.condensed;
        if (state.lastTrack != kNoTrack)
            memberships_.push_back({state.lastFrame, frame_, id, state.lastTrack, track});
    }
    state.track = track;
    state.lastTrack = kNoTrack;
}

void FlowGroupExtractor::addFrame(std::span<const std::int64_t> ids,
                                  const model::ClusterLabels& labels) {
    const bool sameParticles = frame_ > 0 && std::ranges::equal(ids, previousIds_);
    validate(ids, labels, sameParticles);
    if (frame_ == 0)
        counts_ = emptyCounts(tracks_);
    if (!sameParticles)
        findMolecules(ids);
    const std::span<const std::uint32_t> trackOf = tracks_.tracksOfFrame(frame_);
    for (std::size_t i = 0; i < ids.size(); ++i) {
        // A molecule absent from earlier frames left its track in the loop below, so it comes
        // back from the vapour.
        MoleculeState& state = molecules_[slotOfParticle_[i]];
        state.seenFrame = frame_ + 1;
        const std::uint32_t cluster = labels.label(i);
        const std::uint32_t track = cluster == 0 ? kNoTrack : trackOf[cluster - 1];
        if (track == state.track)
            continue;
        if (frame_ == 0) {
            state.track = track; // nothing to compare the first frame with
        } else if (track == kNoTrack) {
            leaveTrack(state, frame_);
        } else {
            joinTrack(state, ids[i], track);
        }
    }
    // Molecules that vanished from the trajectory leave their track too; with unique IDs,
    // none did when the frame holds every molecule seen so far.
    if (molecules_.size() != ids.size())
        for (MoleculeState& state : molecules_)
            if (state.seenFrame != frame_ + 1 && state.track != kNoTrack)
                leaveTrack(state, frame_);
    ++frame_;
}

// Groups the memberships by key (fromTrack, fromFrame, toTrack, toFrame), members ascending:
// a counting sort by fromTrack, then a sort of each track's few memberships.
model::FlowGroupList FlowGroupExtractor::groupMemberships() {
    std::vector<std::size_t> start(tracks_.trackCount() + 1, 0);
    for (const Membership& m : memberships_)
        ++start[m.fromTrack + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    model::HugePageVector<Membership> sorted(memberships_.size());
    {
        std::vector<std::size_t> next(start.begin(), start.end() - 1);
        for (const Membership& m : memberships_)
            sorted[next[m.fromTrack]++] = m;
    }
    memberships_ = {};
    const auto key = [](const Membership& m) {
        return std::tie(m.fromTrack, m.fromFrame, m.toTrack, m.toFrame);
    };
    for (std::size_t t = 0; t + 1 < start.size(); ++t)
        std::sort(sorted.begin() + std::ptrdiff_t(start[t]),
                  sorted.begin() + std::ptrdiff_t(start[t + 1]),
                  [&](const Membership& a, const Membership& b) {
                      return std::tuple_cat(key(a), std::tie(a.id)) <
                             std::tuple_cat(key(b), std::tie(b.id));
                  });
    std::size_t groupCount = sorted.empty() ? 0 : 1;
    for (std::size_t i = 1; i < sorted.size(); ++i)
        groupCount += key(sorted[i]) != key(sorted[i - 1]);
    model::FlowGroupList groups;
    groups.reserve(groupCount, sorted.size());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        const Membership& m = sorted[i];
        if (i == 0 || key(m) != key(sorted[i - 1]))
            groups.startGroup(m.fromTrack, m.fromFrame, m.toTrack, m.toFrame);
        groups.addMember(m.id);
    }
    return groups;
}

model::FlowGroups FlowGroupExtractor::finish() {
    if (frame_ != tracks_.frameCount())
        throw model::Error("flow groups: " + std::to_string(frame_) + " of " +
                               std::to_string(tracks_.frameCount()) + " frames were added",
                           model::ErrorContext::inFile({}, "frame", std::to_string(frame_)));
    std::vector<std::size_t> firstFrames;
    firstFrames.reserve(tracks_.trackCount());
    for (const model::ClusterTrack& track : tracks_.tracks())
        firstFrames.push_back(track.firstFrame);
    model::FlowGroups result(groupMemberships(), std::move(firstFrames), std::move(counts_));
    frame_ = 0;
    molecules_.clear();
    slots_.clear();
    previousIds_.clear();
    slotOfParticle_.clear();
    counts_ = {};
    return result;
}

} // namespace coalesce::algorithms

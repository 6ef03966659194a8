#include "algorithms/FlowGroupExtractor.h"

#include "algorithms/OverlapMatrix.h"
#include "model/data/Error.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <tuple>

namespace coalesce::algorithms {

namespace {

std::vector<model::TrackFlows> emptyFlows(const model::ClusterTracks& tracks) {
    std::vector<model::TrackFlows> flows(tracks.trackCount());
    for (std::uint32_t t = 0; t < tracks.trackCount(); ++t) {
        const std::size_t span = tracks.track(t).sizes.size();
        flows[t].firstFrame = tracks.track(t).firstFrame;
        flows[t].toTracks.assign(span, 0);
        flows[t].evaporated.assign(span, 0);
        flows[t].fromTracks.assign(span, 0);
        flows[t].condensed.assign(span, 0);
    }
    return flows;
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

// The molecule was in state.track at frame - 1 and is in no track at `frame`.
void FlowGroupExtractor::leaveTrack(MoleculeState& state, std::size_t frame) {
    model::TrackFlows& from = flows_[state.track];
    ++from.evaporated[frame - 1 - from.firstFrame];
    state.lastTrack = state.track;
    state.lastFrame = frame - 1;
    state.track = kNoTrack;
}

// The molecule is in `track` at frame_ and was not there at frame_ - 1.
void FlowGroupExtractor::joinTrack(MoleculeState& state, std::int64_t id, std::uint32_t track) {
    model::TrackFlows& to = flows_[track];
    if (state.track != kNoTrack) {
        model::TrackFlows& from = flows_[state.track];
        ++from.toTracks[frame_ - 1 - from.firstFrame];
        ++to.fromTracks[frame_ - to.firstFrame];
        memberships_.push_back({frame_ - 1, frame_, id, state.track, track});
    } else {
        ++to.condensed[frame_ - to.firstFrame];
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
        flows_ = emptyFlows(tracks_);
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
std::vector<model::FlowGroup> FlowGroupExtractor::groupMemberships() {
    std::vector<std::size_t> start(flows_.size() + 1, 0);
    for (const Membership& m : memberships_)
        ++start[m.fromTrack + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<Membership> sorted(memberships_.size());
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
    std::vector<model::FlowGroup> groups;
    groups.reserve(groupCount);
    for (auto run = sorted.begin(); run != sorted.end();) {
        const auto end = std::find_if(run, sorted.end(),
                                      [&](const Membership& m) { return key(m) != key(*run); });
        model::FlowGroup group{run->fromTrack, run->fromFrame, run->toTrack, run->toFrame, {}};
        group.members.reserve(std::size_t(end - run));
        for (auto m = run; m != end; ++m)
            group.members.push_back(m->id);
        groups.push_back(std::move(group));
        run = end;
    }
    return groups;
}

model::FlowGroups FlowGroupExtractor::finish() {
    if (frame_ != tracks_.frameCount())
        throw model::Error("flow groups: " + std::to_string(frame_) + " of " +
                               std::to_string(tracks_.frameCount()) + " frames were added",
                           model::ErrorContext::inFile({}, "frame", std::to_string(frame_)));
    std::vector<model::FlowGroup> groups = groupMemberships();
    model::FlowGroups result(std::move(groups), std::move(flows_));
    frame_ = 0;
    molecules_.clear();
    slots_.clear();
    previousIds_.clear();
    slotOfParticle_.clear();
    flows_.clear();
    return result;
}

} // namespace coalesce::algorithms

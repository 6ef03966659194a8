#include "algorithms/ClusterTracker.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <ranges>
#include <utility>

namespace coalesce::algorithms {

namespace {

constexpr std::uint32_t kNoTrack = std::numeric_limits<std::uint32_t>::max();

template <typename Clusters>
std::vector<std::uint32_t> sortedTracks(const Clusters& clusters,
                                        const std::vector<std::uint32_t>& trackOfCluster) {
    std::vector<std::uint32_t> tracks;
    for (const std::uint32_t cluster : clusters)
        tracks.push_back(trackOfCluster[cluster - 1]);
    std::sort(tracks.begin(), tracks.end());
    return tracks;
}

} // namespace

bool ClusterTracker::Match::beatenBy(const Match& other) const {
    if (other.overlap != overlap)
        return other.overlap > overlap;
    if (other.size != size)
        return other.size > size;
    return other.tieKey < tieKey;
}

OverlapMatrix ClusterTracker::overlapWithPrevious(std::span<const std::int64_t> ids,
                                                  const model::ClusterLabels& labels,
                                                  bool sameParticles) {
    if (sameParticles)
        return OverlapMatrix(previousLabels_, labels);
    if (!previousSortedValid_)
        OverlapMatrix::sortById(previousIds_, previousLabels_, previousSorted_);
    OverlapMatrix::sortById(ids, labels.labels(), currentSorted_);
    return OverlapMatrix(previousSorted_, currentSorted_);
}

// New tracks for the clusters of `frame` that continue none, in cluster order.
void ClusterTracker::bear(std::size_t frame, std::vector<std::uint32_t>& tracks) {
    for (std::uint32_t& track : tracks) {
        if (track != kNoTrack)
            continue;
        track = std::uint32_t(firstFrames_.size());
        firstFrames_.push_back(frame);
    }
}

// Continues tracks into this frame's clusters and records the frame's events.
void ClusterTracker::link(const OverlapMatrix& overlap, const model::ClusterLabels& labels,
                          std::vector<std::uint32_t>& tracks) {
    using model::TrackEventKind;
    const std::size_t frame = trackOfCluster_.size();
    const std::vector<std::uint32_t>& sizes = labels.sizes();
    const std::vector<std::uint32_t>& previousTracks = trackOfCluster_.back();
    const std::vector<std::uint32_t>& previousSizes = clusterSizes_.back();
    const std::span<const OverlapMatrix::Entry> entries = overlap.entries();
    bestSuccessor_.assign(previousTracks.size(), {});
    bestPredecessor_.assign(sizes.size(), {});
    predecessorStart_.assign(sizes.size() + 1, 0);
    for (const OverlapMatrix::Entry& entry : entries) {
        const std::uint32_t previousTrack = previousTracks[entry.earlier - 1];
        const Match predecessor{entry.earlier, entry.count, previousSizes[entry.earlier - 1],
                                previousTrack};
        const Match successor{entry.later, entry.count, sizes[entry.later - 1], entry.later};
        Match& bestP = bestPredecessor_[entry.later - 1];
        if (bestP.cluster == 0 || bestP.beatenBy(predecessor))
            bestP = predecessor;
        Match& bestS = bestSuccessor_[entry.earlier - 1];
        if (bestS.cluster == 0 || bestS.beatenBy(successor))
            bestS = successor;
        ++predecessorStart_[entry.later - 1];
    }
    // Predecessors grouped by later cluster, a counting sort of the entries; filled from the
    // back so that each group stays ascending like the entries.
    std::partial_sum(predecessorStart_.begin(), predecessorStart_.end(), predecessorStart_.begin());
    predecessors_.resize(entries.size());
    for (auto entry = entries.rbegin(); entry != entries.rend(); ++entry)
        predecessors_[--predecessorStart_[entry->later - 1]] = entry->earlier;

    continued_.assign(previousTracks.size(), 0);
    for (std::uint32_t c = 1; c <= sizes.size(); ++c) {
        const std::uint32_t p = bestPredecessor_[c - 1].cluster;
        if (p == 0 || bestSuccessor_[p - 1].cluster != c)
            continue;
        tracks[c - 1] = previousTracks[p - 1];
        continued_[p - 1] = 1;
    }
    const std::uint32_t firstBorn = std::uint32_t(firstFrames_.size());
    // Merges and splits name the tracks of this frame, so new tracks get their IDs first.
    bear(frame, tracks);

    for (std::size_t p = 0; p < previousTracks.size(); ++p)
        if (!continued_[p])
            events_.add(frame, TrackEventKind::Death, {previousTracks[p]}, {});
    for (const std::uint32_t track : tracks)
        if (track < firstBorn)
            events_.add(frame, TrackEventKind::Continuation, {track}, {track});
    for (std::size_t c = 0; c < sizes.size(); ++c) {
        const std::span<const std::uint32_t> from(predecessors_.data() + predecessorStart_[c],
                                                  predecessorStart_[c + 1] - predecessorStart_[c]);
        if (from.size() > 1)
            events_.add(frame, TrackEventKind::Merge, sortedTracks(from, previousTracks),
                        std::span(&tracks[c], 1));
    }
    for (auto run = entries.begin(); run != entries.end();) {
        const auto next = std::find_if(run, entries.end(), [&](const OverlapMatrix::Entry& e) {
            return e.earlier != run->earlier;
        });
        if (next - run > 1) {
            const std::uint32_t split = previousTracks[run->earlier - 1];
            events_.add(frame, TrackEventKind::Split, std::span(&split, 1),
                        sortedTracks(std::ranges::subrange(run, next) |
                                         std::views::transform(&OverlapMatrix::Entry::later),
                                     tracks));
        }
        run = next;
    }
}

void ClusterTracker::addFrame(std::span<const std::int64_t> ids,
                              const model::ClusterLabels& labels) {
    const std::size_t frame = trackOfCluster_.size();
    const bool sameParticles = frame > 0 && std::ranges::equal(ids, previousIds_);
    if (!sameParticles)
        OverlapMatrix::checkFrame(ids, labels);
    std::vector<std::uint32_t> tracks(labels.clusterCount(), kNoTrack);
    const std::uint32_t firstBorn = std::uint32_t(firstFrames_.size());
    if (frame == 0)
        bear(frame, tracks);
    else
        link(overlapWithPrevious(ids, labels, sameParticles), labels, tracks);
    for (const std::uint32_t track : tracks)
        if (track >= firstBorn)
            events_.add(frame, model::TrackEventKind::Birth, {}, {track});
    trackOfCluster_.push_back(std::move(tracks));
    clusterSizes_.push_back(labels.sizes());
    if (!sameParticles)
        previousIds_.assign(ids.begin(), ids.end());
    previousLabels_ = labels.labels();
    previousSortedValid_ = frame > 0 && !sameParticles;
    if (previousSortedValid_)
        std::swap(previousSorted_, currentSorted_);
}

model::ClusterTracks ClusterTracker::finish() {
    // Each track's sizes in one row: rows laid out by track length, then filled frame by frame.
    std::vector<std::size_t> length(firstFrames_.size(), 0);
    std::size_t total = 0;
    for (const auto& frame : trackOfCluster_) {
        for (const std::uint32_t track : frame)
            ++length[track];
        total += frame.size();
    }
    model::JaggedArray<std::uint32_t> sizes;
    sizes.reserve(length.size(), total);
    for (const std::size_t n : length)
        sizes.pushBack(n, 0u);
    for (std::size_t f = 0; f < trackOfCluster_.size(); ++f)
        for (std::size_t c = 0; c < trackOfCluster_[f].size(); ++c) {
            const std::uint32_t track = trackOfCluster_[f][c];
            sizes.mutableRow(track)[f - firstFrames_[track]] = clusterSizes_[f][c];
        }
    model::ClusterTracks result(std::move(trackOfCluster_), std::move(firstFrames_),
                                std::move(sizes), std::move(events_));
    *this = ClusterTracker();
    return result;
}

} // namespace coalesce::algorithms

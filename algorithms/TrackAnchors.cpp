#include "algorithms/TrackAnchors.h"

#include "algorithms/OverlapMatrix.h"
#include "model/data/Error.h"
#include "model/data/Slices.h"

#include <algorithm>
#include <map>
#include <string>

namespace coalesce::algorithms {
namespace {

// One frame's clustered particles, ascending by ID: the vapour joins nothing.
void clusteredOf(const model::ClusterLabelSeries& labels, std::size_t frame,
                 OverlapMatrix::SortedLabels& out) {
    out.ids.clear();
    out.labels.clear();
    labels.forEachClustered(frame, [&](std::int64_t id, std::uint32_t label) {
        out.ids.push_back(id);
        out.labels.push_back(label);
    });
}

void requireConsistent(const LabelledTracks& run, const char* which) {
    if (run.labels.frameCount() != run.tracks.frameCount() ||
        run.timesteps.size() != run.tracks.frameCount())
        throw model::Error(std::string("track anchors: the ") + which +
                           " run's labels, tracks and timesteps differ in frames");
    for (std::size_t f = 0; f < run.tracks.frameCount(); ++f)
        if (run.labels.clusterCount(f) != run.tracks.tracksOfFrame(f).size())
            throw model::Error(std::string("track anchors: the ") + which + " run's frame " +
                               std::to_string(f) + " has labels and tracks of other clusters");
}

// Sums of shared molecules and of molecules times centre, per track of the run.
struct Sums {
    std::vector<double> molecules, weighted;
};

} // namespace

std::vector<TrackAnchor> trackAnchors(const LabelledTracks& reference,
                                      const model::DiagramLayout& referenceLayout,
                                      const LabelledTracks& run,
                                      const model::ProgressToken& cancellation) {
    requireConsistent(reference, "reference");
    requireConsistent(run, "aligned");
    std::map<std::int64_t, std::size_t> referenceFrameOf;
    for (std::size_t f = 0; f < reference.timesteps.size(); ++f)
        referenceFrameOf.emplace(reference.timesteps[f], f);
    const std::size_t trackCount = run.tracks.trackCount();
    const std::size_t frames = run.tracks.frameCount();

    constexpr std::size_t kFramesPerSlice = 16;
    const unsigned slices = unsigned(std::clamp<std::size_t>(
        (frames + kFramesPerSlice - 1) / kFramesPerSlice, 1, model::usableCores()));
    std::vector<Sums> sliced(slices);
    model::inSlices(frames, slices, [&](std::size_t begin, std::size_t end, unsigned slice) {
        Sums& sums = sliced[slice];
        sums.molecules.assign(trackCount, 0.0);
        sums.weighted.assign(trackCount, 0.0);
        OverlapMatrix::SortedLabels mine, theirs;
        // Worker threads must not throw: a cancelled slice stops, the caller throws.
        for (std::size_t f = begin; f < end && !cancellation.cancelled(); ++f) {
            const auto at = referenceFrameOf.find(run.timesteps[f]);
            if (at == referenceFrameOf.end())
                continue;
            clusteredOf(reference.labels, at->second, theirs);
            clusteredOf(run.labels, f, mine);
            const std::span<const std::uint32_t> referenceTracks =
                reference.tracks.tracksOfFrame(at->second);
            const std::span<const std::uint32_t> tracks = run.tracks.tracksOfFrame(f);
            const OverlapMatrix overlap(theirs, mine);
            for (const OverlapMatrix::Entry& e : overlap.entries()) {
                const std::uint32_t partner = referenceTracks[e.earlier - 1];
                if (!referenceLayout.shows(partner))
                    continue;
                const std::uint32_t track = tracks[e.later - 1];
                sums.molecules[track] += e.count;
                sums.weighted[track] += e.count * referenceLayout.centre[partner];
            }
        }
    });
    cancellation.throwIfCancelled();

    std::vector<TrackAnchor> anchors(trackCount);
    for (std::size_t t = 0; t < trackCount; ++t) {
        double molecules = 0.0, weighted = 0.0;
        for (const Sums& sums : sliced) {
            molecules += sums.molecules[t];
            weighted += sums.weighted[t];
        }
        if (molecules > 0.0)
            anchors[t] = {weighted / molecules, molecules};
    }
    return anchors;
}

} // namespace coalesce::algorithms

#include "algorithms/EvolutionLayout.h"

#include "algorithms/DiagramCrossings.h"
#include "algorithms/DiagramRows.h"
#include "algorithms/SpectralTrackOrder.h"
#include "algorithms/TrackExchanges.h"
#include "algorithms/TrackOrderSweep.h"

#include <array>

namespace coalesce::algorithms {

namespace {

// The first orders tried: the Fiedler vector centred only, and held to zero mean in eight
// stretches of time (SpectralTrackOrder says when which wins).
constexpr std::array<std::size_t, 2> kTimeBins = {1, 8};
// How far tracks may reach up into free rows, tried in turn while the crossings allow.
constexpr std::array<std::size_t, 10> kReachRows = {2, 4, 8, 16, 32, 64, 128, 256, 512, 1024};

struct Scored {
    model::DiagramLayout layout;
    double crossings = 0.0;
};

} // namespace

model::DiagramLayout computeEvolutionLayout(const model::ClusterTracks& tracks,
                                            const model::FlowGroups& groups,
                                            std::span<const std::uint32_t> shownGroups,
                                            const std::vector<bool>& shownTracks,
                                            model::ProgressToken& progress) {
    return computeEvolutionLayout(tracks, groups, shownGroups, shownTracks, {}, progress);
}

model::DiagramLayout computeEvolutionLayout(const model::ClusterTracks& tracks,
                                            const model::FlowGroups& groups,
                                            std::span<const std::uint32_t> shownGroups,
                                            const std::vector<bool>& shownTracks,
                                            const EvolutionLayoutOptions& options,
                                            model::ProgressToken& progress) {
    // Steps: the baseline, each first order, each pass and its score, each compaction tried.
    const std::uint64_t steps = 1 + kTimeBins.size() + 2 * options.passes + kReachRows.size();
    std::uint64_t done = 0;
    progress.setTotal(steps);
    progress.setDone(done);
    const auto step = [&] {
        progress.throwIfCancelled();
        progress.setDone(++done);
    };

    std::vector<bool> drawn(tracks.trackCount(), false);
    for (std::uint32_t id = 0; id < tracks.trackCount(); ++id)
        drawn[id] = id < shownTracks.size() && shownTracks[id] && !tracks.track(id).sizes.empty();
    const DiagramCrossingCounter counter(tracks, groups, shownGroups);
    const auto score = [&](model::DiagramLayout layout) {
        const double crossings = counter.count(layout, &progress);
        return Scored{std::move(layout), crossings};
    };
    const Scored baseline = score(model::idOrderLayout(tracks, drawn));
    step();

    const TrackExchanges exchanges(tracks.trackCount(), groups, shownGroups, drawn);
    const TrackOrderSweep sweep(tracks, drawn, exchanges);
    const RowPacking strict{.gapFrames = options.rowGapFrames};
    // Tracks exchanging with no one cross nothing of their own; packed as tightly as
    // possible below the others, they keep out of everyone's way.
    std::vector<std::uint32_t> exchanging, alone;
    for (const std::uint32_t t : sweep.tracks())
        (exchanges.partners(t).empty() ? alone : exchanging).push_back(t);
    const std::vector<std::uint32_t> packedAlone =
        firstFitOrder(tracks, alone, options.rowGapFrames);

    std::vector<std::uint32_t> bestOrder;
    Scored best;
    const auto keepIfBetter = [&](const std::vector<std::uint32_t>& order) {
        Scored candidate = score(packIntoRows(tracks, order, strict));
        if (bestOrder.empty() || candidate.crossings < best.crossings) {
            best = std::move(candidate);
            bestOrder = order;
        }
        step();
    };
    for (const std::size_t bins : kTimeBins) {
        std::vector<std::uint32_t> order =
            spectralTrackOrder(tracks, exchanges, exchanging, bins, progress);
        order.insert(order.end(), packedAlone.begin(), packedAlone.end());
        keepIfBetter(order);
    }
    std::vector<std::uint32_t> order = bestOrder;
    for (std::size_t pass = 0; pass < options.passes; ++pass) {
        order = sweep.run(pass % 2 == 0 ? TrackOrderSweep::Direction::Backward
                                        : TrackOrderSweep::Direction::Forward,
                          order, progress);
        step();
        keepIfBetter(order);
    }

    const double allowed = best.crossings * (1.0 + options.compactionAllowance);
    for (const std::size_t reach : kReachRows) {
        Scored compacter = score(packIntoRows(
            tracks, bestOrder, {.gapFrames = options.rowGapFrames, .reachRows = reach}));
        step();
        if (compacter.crossings > allowed)
            break;
        if (compacter.layout.height < best.layout.height)
            best = std::move(compacter);
    }
    progress.setDone(steps);
    return best.crossings <= baseline.crossings ? std::move(best.layout)
                                                : std::move(baseline.layout);
}

} // namespace coalesce::algorithms

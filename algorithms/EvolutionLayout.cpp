#include "algorithms/EvolutionLayout.h"

#include "algorithms/AnchoredRows.h"
#include "algorithms/DiagramCrossings.h"
#include "algorithms/DiagramRows.h"
#include "algorithms/SpectralTrackOrder.h"
#include "algorithms/TrackExchanges.h"
#include "algorithms/TrackOrderSweep.h"

#include <algorithm>
#include <array>
#include <functional>
#include <optional>
#include <tuple>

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

// What the two layouts differ in: the first orders tried and the sweeps' anchors.
struct Strategy {
    std::size_t firstOrders = 0;
    // The i-th first order of the tracks that exchange, given the tracks that exchange with
    // no one already packed (`alone`: appended after the order unless the strategy places them).
    std::function<std::vector<std::uint32_t>(std::size_t i, const TrackExchanges& exchanges,
                                             const std::vector<std::uint32_t>& exchanging,
                                             const std::vector<std::uint32_t>& alone)>
        firstOrder;
    const TrackOrderSweep::Anchors* anchors = nullptr;
    // Whether tracks may move up into free rows past others (kReachRows).
    bool compact = true;
    // Where the packed rows of a candidate finally go; null: where they are packed.
    std::function<model::DiagramLayout(model::DiagramLayout)> placeRows;
};

// The common frame of both layouts: the baseline, the first orders, the sweeps, the scores, the
// compaction and the guarantee (see the header).
model::DiagramLayout optimisedLayout(const model::ClusterTracks& tracks,
                                     const model::FlowGroups& groups,
                                     std::span<const std::uint32_t> shownGroups,
                                     const std::vector<bool>& shownTracks,
                                     const EvolutionLayoutOptions& options,
                                     const Strategy& strategy, model::ProgressToken& progress) {
    // Steps: the baseline, each first order, each pass and its score, each compaction tried.
    const std::uint64_t steps = 1 + strategy.firstOrders + 2 * options.passes + kReachRows.size();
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
    const TrackOrderSweep sweep(tracks, drawn, exchanges, strategy.anchors);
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
        model::DiagramLayout packed = packIntoRows(tracks, order, strict);
        Scored candidate =
            score(strategy.placeRows ? strategy.placeRows(std::move(packed)) : std::move(packed));
        if (bestOrder.empty() || candidate.crossings < best.crossings) {
            best = std::move(candidate);
            bestOrder = order;
        }
        step();
    };
    for (std::size_t i = 0; i < strategy.firstOrders; ++i)
        keepIfBetter(strategy.firstOrder(i, exchanges, exchanging, packedAlone));
    std::vector<std::uint32_t> order = bestOrder;
    for (std::size_t pass = 0; pass < options.passes; ++pass) {
        order = sweep.run(pass % 2 == 0 ? TrackOrderSweep::Direction::Backward
                                        : TrackOrderSweep::Direction::Forward,
                          order, progress);
        step();
        keepIfBetter(order);
    }

    const double allowed = best.crossings * (1.0 + options.compactionAllowance);
    for (const std::size_t reach :
         strategy.compact ? std::span(kReachRows) : std::span<const std::size_t>()) {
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
    Strategy spectral;
    spectral.firstOrders = kTimeBins.size();
    spectral.firstOrder = [&](std::size_t i, const TrackExchanges& exchanges,
                              const std::vector<std::uint32_t>& exchanging,
                              const std::vector<std::uint32_t>& alone) {
        std::vector<std::uint32_t> order =
            spectralTrackOrder(tracks, exchanges, exchanging, kTimeBins[i], progress);
        order.insert(order.end(), alone.begin(), alone.end());
        return order;
    };
    return optimisedLayout(tracks, groups, shownGroups, shownTracks, options, spectral, progress);
}

model::DiagramLayout computeAlignedEvolutionLayout(const model::ClusterTracks& tracks,
                                                   const model::FlowGroups& groups,
                                                   std::span<const std::uint32_t> shownGroups,
                                                   const std::vector<bool>& shownTracks,
                                                   std::span<const TrackAnchor> anchors,
                                                   const EvolutionLayoutOptions& options,
                                                   model::ProgressToken& progress) {
    const auto anchorOf = [&](std::uint32_t t) -> std::optional<double> {
        if (t < anchors.size() && anchors[t].exists())
            return anchors[t].centre;
        return std::nullopt;
    };
    // Ranks of the anchors of the tracks shown: equal anchors, equal ranks.
    std::vector<std::uint32_t> anchored;
    for (std::uint32_t t = 0; t < tracks.trackCount(); ++t)
        if (t < shownTracks.size() && shownTracks[t] && !tracks.track(t).sizes.empty() &&
            anchorOf(t))
            anchored.push_back(t);
    // Tracks anchored alike (a cluster one criterion splits) in the order they start.
    std::ranges::sort(anchored, {}, [&](std::uint32_t t) {
        return std::tuple(*anchorOf(t), tracks.track(t).firstFrame, t);
    });
    TrackOrderSweep::Anchors ranks{
        std::vector<std::uint32_t>(tracks.trackCount(), TrackOrderSweep::kNoAnchor),
        options.anchorPull};
    for (std::size_t i = 0, rank = 0; i < anchored.size(); ++i) {
        if (i > 0 && *anchorOf(anchored[i]) != *anchorOf(anchored[i - 1]))
            ++rank;
        ranks.rank[anchored[i]] = std::uint32_t(rank);
    }

    Strategy aligned;
    aligned.firstOrders = 1;
    aligned.anchors = &ranks;
    // A track moved up past others would leave the reference's order.
    aligned.compact = false;
    aligned.placeRows = [&](model::DiagramLayout packed) {
        return placeRowsAtAnchors(tracks, packed, anchors);
    };
    // The anchored tracks (also those exchanging with no one) by anchor, the other exchanging
    // tracks after them for the sweeps to place by their partners, the rest packed below.
    aligned.firstOrder = [&](std::size_t, const TrackExchanges&,
                             const std::vector<std::uint32_t>& exchanging,
                             const std::vector<std::uint32_t>& alone) {
        std::vector<std::uint32_t> order = anchored;
        for (const std::uint32_t t : exchanging)
            if (!anchorOf(t))
                order.push_back(t);
        for (const std::uint32_t t : alone)
            if (!anchorOf(t))
                order.push_back(t);
        return order;
    };
    return optimisedLayout(tracks, groups, shownGroups, shownTracks, options, aligned, progress);
}

} // namespace coalesce::algorithms

#include "algorithms/DiagramCrossings.h"

#include "algorithms/FenwickTree.h"
#include "model/data/Error.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <string>

namespace coalesce::algorithms {

namespace {

// Rows of `values`, one per interval, laid out from the number each interval holds and then
// filled in the order `forEach` hands the entries out again.
template <typename T, typename ForEach>
model::JaggedArray<T> perInterval(std::size_t intervals, const ForEach& forEach) {
    std::vector<std::size_t> lengths(intervals, 0);
    forEach([&](std::size_t interval, const T&) { ++lengths[interval]; });
    model::JaggedArray<T> rows;
    for (const std::size_t length : lengths)
        rows.pushBack(length, T{});
    std::vector<std::size_t> filled(intervals, 0);
    forEach([&](std::size_t interval, const T& value) {
        rows.mutableRow(interval)[filled[interval]++] = value;
    });
    return rows;
}

} // namespace

DiagramCrossingCounter::DiagramCrossingCounter(const model::ClusterTracks& tracks,
                                               const model::FlowGroups& groups,
                                               std::span<const std::uint32_t> shownGroups) {
    std::size_t frames = tracks.frameCount();
    for (const model::ClusterTrack& track : tracks.tracks())
        frames = std::max(frames, track.firstFrame + track.sizes.size());
    bands_.reserve(shownGroups.size());
    for (const std::uint32_t index : shownGroups) {
        if (index >= groups.groupCount())
            throw model::Error(
                "flow group " + std::to_string(index) + " of " +
                    std::to_string(groups.groupCount()) + " does not exist",
                model::ErrorContext::inFile({}, "shown groups", std::to_string(index)),
                model::ErrorKind::OutOfRange);
        const model::FlowGroup group = groups.group(index);
        // A group that arrives no later than it leaves spans no interval (none is made so).
        if (group.toFrame <= group.fromFrame)
            continue;
        bands_.push_back({group.fromTrack, group.toTrack, std::uint32_t(group.fromFrame),
                          std::uint32_t(group.toFrame), std::uint32_t(group.count())});
        frames = std::max(frames, group.toFrame + 1);
    }
    const std::size_t intervals = frames > 0 ? frames - 1 : 0;

    tracksOver_ = perInterval<TrackSpan>(intervals, [&](const auto& emit) {
        for (std::uint32_t id = 0; id < tracks.trackCount(); ++id) {
            const model::ClusterTrack track = tracks.track(id);
            for (std::size_t i = 0; i + 1 < track.sizes.size(); ++i)
                emit(track.firstFrame + i, TrackSpan{id, track.sizes[i]});
        }
    });
    bandsOver_ = perInterval<std::uint32_t>(intervals, [&](const auto& emit) {
        for (std::uint32_t b = 0; b < bands_.size(); ++b)
            for (std::size_t f = bands_[b].fromFrame; f < bands_[b].toFrame; ++f)
                emit(f, b);
    });
}

double DiagramCrossingCounter::count(const model::DiagramLayout& layout,
                                     const model::ProgressToken* cancellation) const {
    const auto centreOf = [&](std::uint32_t track) {
        return layout.shows(track) ? layout.centre[track] : model::DiagramLayout::kNotShown;
    };
    std::vector<Segment> segments, scratch;
    double total = 0.0;
    for (std::size_t f = 0; f < tracksOver_.size(); ++f) {
        if (cancellation)
            cancellation->throwIfCancelled();
        segments.clear();
        for (const TrackSpan& span : tracksOver_[f]) {
            const double y = centreOf(span.track);
            if (!std::isnan(y))
                segments.push_back({y, y, span.size, 0});
        }
        for (const std::uint32_t b : bandsOver_[f]) {
            const Band& band = bands_[b];
            const double from = centreOf(band.fromTrack), to = centreOf(band.toTrack);
            if (std::isnan(from) || std::isnan(to))
                continue;
            const double travel = double(band.toFrame - band.fromFrame);
            segments.push_back({std::lerp(from, to, double(f - band.fromFrame) / travel),
                                std::lerp(from, to, double(f + 1 - band.fromFrame) / travel),
                                band.count, 0});
        }
        total += double(countInterval(segments, scratch));
    }
    return total;
}

std::uint64_t DiagramCrossingCounter::countInterval(std::vector<Segment>& segments,
                                                    std::vector<Segment>& scratch) {
    // A pair crosses when one starts strictly lower and ends strictly higher. Sorted by end,
    // the ends become ranks (equal ends, equal ranks); sorted stably by start on top of that,
    // segments go up the starts, each meeting the weight of those that started strictly below
    // it and end strictly above it; segments with equal starts are all looked at before any is
    // added.
    sortByHeight(segments, scratch, &Segment::end);
    std::uint32_t ranks = 0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        if (i > 0 && segments[i].end != segments[i - 1].end)
            ++ranks;
        segments[i].endRank = ranks;
    }
    sortByHeight(segments, scratch, &Segment::start);
    FenwickTree<std::uint64_t> byEnd(std::size_t(ranks) + 1);
    std::uint64_t added = 0, crossings = 0;
    for (std::size_t first = 0; first < segments.size();) {
        std::size_t last = first;
        for (; last < segments.size() && segments[last].start == segments[first].start; ++last)
            crossings += segments[last].weight *
                         (added - byEnd.prefixSum(std::size_t(segments[last].endRank) + 1));
        for (std::size_t i = first; i < last; ++i) {
            byEnd.add(segments[i].endRank, segments[i].weight);
            added += segments[i].weight;
        }
        first = last;
    }
    return crossings;
}

void DiagramCrossingCounter::sortByHeight(std::vector<Segment>& segments,
                                          std::vector<Segment>& scratch, double Segment::*height) {
    // A stable least-significant-digit radix sort on the heights' bits, mapped so that their
    // order as unsigned integers is their order as doubles (no NaN here; -0 lands next to +0,
    // and the comparisons after the sort treat them as equal): several times faster than a
    // comparison sort on the ~10^4 segments of an interval.
    constexpr int kDigitBits = 11;
    constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
    const auto ordered = [height](const Segment& s) {
        const auto bits = std::bit_cast<std::uint64_t>(s.*height);
        return bits >> 63 ? ~bits : bits | (std::uint64_t{1} << 63);
    };
    scratch.resize(segments.size());
    std::array<std::size_t, kBuckets> counts;
    for (int shift = 0; shift < 64; shift += kDigitBits) {
        counts.fill(0);
        for (const Segment& s : segments)
            ++counts[(ordered(s) >> shift) & (kBuckets - 1)];
        if (std::ranges::find(counts, segments.size()) != counts.end())
            continue;           // every segment has this digit: the order stays
        std::size_t before = 0; // counts become the first place of each digit
        for (std::size_t& c : counts) {
            const std::size_t digits = c;
            c = before;
            before += digits;
        }
        for (const Segment& s : segments)
            scratch[counts[(ordered(s) >> shift) & (kBuckets - 1)]++] = s;
        segments.swap(scratch);
    }
}

double weightedCrossings(const model::ClusterTracks& tracks, const model::FlowGroups& groups,
                         std::span<const std::uint32_t> shownGroups,
                         const model::DiagramLayout& layout) {
    return DiagramCrossingCounter(tracks, groups, shownGroups).count(layout);
}

} // namespace coalesce::algorithms

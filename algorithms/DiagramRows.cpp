#include "algorithms/DiagramRows.h"

#include <algorithm>
#include <functional>
#include <queue>

namespace coalesce::algorithms {

namespace {

// The frames a track holds its row: from its first frame to gapFrames - 1 past its last.
struct Held {
    std::size_t first = 0, end = 0; // [first, end)
};

Held heldBy(const model::ClusterTrack& track, std::size_t gapFrames) {
    return {track.firstFrame, track.sizes.empty()
                                  ? track.firstFrame
                                  : track.firstFrame + track.sizes.size() + gapFrames - 1};
}

// Which rows are held at each frame, one bit per row.
class RowOccupancy {
public:
    explicit RowOccupancy(std::size_t frames) : words_(frames) {}

    bool freeOver(std::size_t row, Held held) const {
        for (std::size_t f = held.first; f < held.end; ++f)
            if (row / 64 < words_[f].size() && (words_[f][row / 64] >> (row % 64) & 1u))
                return false;
        return true;
    }
    void hold(std::size_t row, Held held) {
        for (std::size_t f = held.first; f < held.end; ++f) {
            if (words_[f].size() <= row / 64)
                words_[f].resize(row / 64 + 1, 0);
            words_[f][row / 64] |= std::uint64_t{1} << (row % 64);
        }
    }

private:
    std::vector<std::vector<std::uint64_t>> words_;
};

} // namespace

model::DiagramLayout packIntoRows(const model::ClusterTracks& tracks,
                                  std::span<const std::uint32_t> order, const RowPacking& packing) {
    const std::size_t gapFrames = std::max<std::size_t>(packing.gapFrames, 1);
    std::size_t frames = 0;
    for (const std::uint32_t id : order)
        frames = std::max(frames, heldBy(tracks.track(id), gapFrames).end);

    // below[f]: the first row below every track placed so far that holds frame f.
    std::vector<std::uint32_t> below(frames, 0);
    RowOccupancy occupancy(packing.reachRows > 0 ? frames : 0);
    std::vector<std::uint32_t> rowOf(order.size());
    std::vector<double> rowHeight;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const model::ClusterTrack track = tracks.track(order[i]);
        const Held held = heldBy(track, gapFrames);
        const auto belowHeld = std::span(below).subspan(held.first, held.end - held.first);
        const std::uint32_t lowest = belowHeld.empty() ? 0 : std::ranges::max(belowHeld);
        std::uint32_t row = lowest;
        if (packing.reachRows > 0) {
            const auto reach = std::uint32_t(std::min<std::size_t>(lowest, packing.reachRows));
            for (std::uint32_t r = lowest - reach; r < lowest; ++r)
                if (occupancy.freeOver(r, held)) {
                    row = r;
                    break;
                }
            occupancy.hold(row, held);
        }
        for (std::uint32_t& b : belowHeld)
            b = std::max(b, row + 1);
        rowOf[i] = row;
        if (row >= rowHeight.size())
            rowHeight.resize(row + 1, 0.0);
        rowHeight[row] = std::max(rowHeight[row], model::diagramSlotHeight(track));
    }

    model::DiagramLayout layout;
    std::vector<double> rowCentre(rowHeight.size());
    for (std::size_t row = 0; row < rowHeight.size(); ++row) {
        rowCentre[row] = layout.height + rowHeight[row] / 2.0;
        layout.height += rowHeight[row];
    }
    layout.centre.assign(tracks.trackCount(), model::DiagramLayout::kNotShown);
    for (std::size_t i = 0; i < order.size(); ++i)
        layout.centre[order[i]] = rowCentre[rowOf[i]];
    return layout;
}

std::vector<std::uint32_t> firstFitOrder(const model::ClusterTracks& tracks,
                                         std::span<const std::uint32_t> ids,
                                         std::size_t gapFrames) {
    gapFrames = std::max<std::size_t>(gapFrames, 1);
    std::vector<std::uint32_t> byStart(ids.begin(), ids.end());
    std::ranges::stable_sort(byStart, {},
                             [&](std::uint32_t t) { return tracks.track(t).firstFrame; });
    // A track takes the first free row: rows free at its start, and rows by the frame from
    // which they are free.
    using Row = std::pair<std::size_t, std::size_t>; // (free from frame, row)
    std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> free;
    std::priority_queue<Row, std::vector<Row>, std::greater<>> held;
    std::size_t rows = 0;
    std::vector<std::pair<std::size_t, std::uint32_t>> rowAndTrack;
    for (const std::uint32_t t : byStart) {
        const Held span = heldBy(tracks.track(t), gapFrames);
        for (; !held.empty() && held.top().first <= span.first; held.pop())
            free.push(held.top().second);
        std::size_t row = rows;
        if (free.empty()) {
            ++rows;
        } else {
            row = free.top();
            free.pop();
        }
        held.emplace(span.end, row);
        rowAndTrack.emplace_back(row, t);
    }
    std::ranges::stable_sort(rowAndTrack, {}, &std::pair<std::size_t, std::uint32_t>::first);
    std::vector<std::uint32_t> order;
    order.reserve(rowAndTrack.size());
    for (const auto& [row, t] : rowAndTrack)
        order.push_back(t);
    return order;
}

} // namespace coalesce::algorithms

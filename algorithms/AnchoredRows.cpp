#include "algorithms/AnchoredRows.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace coalesce::algorithms {
namespace {

// What a row without anchors weighs: enough to keep its packed place among rows without
// anchors, never enough to move an anchored row.
constexpr double kUnanchoredWeight = 1e-9;

struct Row {
    double height = 0.0; // the slot of its thickest track
    double target = 0.0; // weighted mean of its anchors, less the offset of its place
    double weight = 0.0;
};

} // namespace

model::DiagramLayout placeRowsAtAnchors(const model::ClusterTracks& tracks,
                                        const model::DiagramLayout& layout,
                                        std::span<const TrackAnchor> anchors) {
    // Rows by their packed centre, top first.
    std::map<double, Row> byCentre;
    for (std::uint32_t t = 0; t < layout.centre.size(); ++t) {
        if (!layout.shows(t))
            continue;
        Row& row = byCentre[layout.centre[t]];
        row.height = std::max(row.height, model::diagramSlotHeight(tracks.track(t)));
        if (t < anchors.size() && anchors[t].exists()) {
            row.target += anchors[t].molecules * anchors[t].centre;
            row.weight += anchors[t].molecules;
        }
    }
    if (byCentre.empty())
        return layout;
    std::vector<Row> rows;
    std::vector<double> packed, offset;
    double reach = 0.0; // the least distance from the first row's centre to this row's
    for (auto& [centre, row] : byCentre) {
        if (!rows.empty())
            reach += (rows.back().height + row.height) / 2.0;
        row.target = row.weight > 0.0 ? row.target / row.weight : centre;
        row.weight = std::max(row.weight, kUnanchoredWeight);
        // In z = y - reach the spacing becomes z ascending: an isotonic regression of
        // target - reach.
        row.target -= reach;
        packed.push_back(centre);
        offset.push_back(reach);
        rows.push_back(row);
    }

    // Pool adjacent violators: blocks of rows that sit at one z, means ascending.
    struct Block {
        double mean = 0.0, weight = 0.0;
        std::size_t rows = 0;
    };
    std::vector<Block> blocks;
    for (const Row& row : rows) {
        blocks.push_back({row.target, row.weight, 1});
        while (blocks.size() > 1 && blocks[blocks.size() - 2].mean >= blocks.back().mean) {
            const Block last = blocks.back();
            blocks.pop_back();
            Block& merged = blocks.back();
            merged.mean = (merged.mean * merged.weight + last.mean * last.weight) /
                          (merged.weight + last.weight);
            merged.weight += last.weight;
            merged.rows += last.rows;
        }
    }
    // The top row's top at 0 or below: a lower bound on every z, which clipping meets exactly.
    const double lowest = rows.front().height / 2.0;
    std::map<double, double> placed; // packed centre to placed centre
    std::size_t r = 0;
    for (const Block& block : blocks)
        for (std::size_t i = 0; i < block.rows; ++i, ++r)
            placed[packed[r]] = std::max(block.mean, lowest) + offset[r];

    model::DiagramLayout out = layout;
    for (double& centre : out.centre)
        if (!std::isnan(centre))
            centre = placed[centre];
    out.height = placed[packed.back()] + rows.back().height / 2.0;
    return out;
}

} // namespace coalesce::algorithms

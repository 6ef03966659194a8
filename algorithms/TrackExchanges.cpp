#include "algorithms/TrackExchanges.h"

#include <algorithm>

namespace coalesce::algorithms {

TrackExchanges::TrackExchanges(std::size_t trackCount, const model::FlowGroups& groups,
                               std::span<const std::uint32_t> shownGroups,
                               const std::vector<bool>& shownTracks) {
    const auto shown = [&](std::uint32_t track) {
        return track < trackCount && track < shownTracks.size() && shownTracks[track];
    };
    const auto joins = [&](const model::FlowGroup& group) {
        return group.fromTrack != group.toTrack && group.count() > 0 && shown(group.fromTrack) &&
               shown(group.toTrack);
    };
    // Laid out by counting: one entry per group and end, then each row merged by partner.
    std::vector<std::size_t> degree(trackCount, 0);
    for (const std::uint32_t index : shownGroups) {
        const model::FlowGroup group = groups.group(index);
        if (joins(group)) {
            ++degree[group.fromTrack];
            ++degree[group.toTrack];
        }
    }
    model::JaggedArray<Partner> entries;
    for (const std::size_t d : degree)
        entries.pushBack(d, Partner{});
    std::vector<std::size_t> filled(trackCount, 0);
    for (const std::uint32_t index : shownGroups) {
        const model::FlowGroup group = groups.group(index);
        if (!joins(group))
            continue;
        const double molecules = double(group.count());
        entries.mutableRow(group.fromTrack)[filled[group.fromTrack]++] = {group.toTrack, molecules};
        entries.mutableRow(group.toTrack)[filled[group.toTrack]++] = {group.fromTrack, molecules};
    }
    std::vector<Partner> merged;
    for (std::uint32_t track = 0; track < trackCount; ++track) {
        const std::span<Partner> row = entries.mutableRow(track);
        std::ranges::sort(row, {}, &Partner::track);
        merged.clear();
        for (const Partner& entry : row) {
            if (!merged.empty() && merged.back().track == entry.track)
                merged.back().molecules += entry.molecules;
            else
                merged.push_back(entry);
        }
        partners_.pushBack(std::span<const Partner>(merged));
    }
}

} // namespace coalesce::algorithms

#pragma once
// The coupled flow-group filter of ARCHITECTURE.md §6: drops small groups (clutter) and slow groups
// (likely chance rejoining), but keeps fast groups however small and large groups however slow.
// Immutable after construction, thread-safe.

#include "model/Parameters.h"
#include "model/data/FlowGroups.h"

#include <cstddef>
#include <vector>

namespace coalesce::model {

class FlowGroupFilter {
public:
    // min_count, max_travel, short_time, large_group (travel times in frames).
    static const std::vector<ParameterDescriptor>& parameters();

    // `values` as parsed against parameters().
    explicit FlowGroupFilter(const ParameterValues& values);

    // Kept when (count ≥ min_count or travel ≤ short_time) and
    // (travel ≤ max_travel or count ≥ large_group).
    bool keeps(const FlowGroup& group) const;
    FlowGroups apply(const FlowGroups& groups) const;

private:
    std::size_t minCount_;
    std::size_t maxTravel_;
    std::size_t shortTime_;
    std::size_t largeGroup_;
};

} // namespace coalesce::model

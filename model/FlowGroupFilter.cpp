#include "model/FlowGroupFilter.h"

namespace coalesce::model {

const std::vector<ParameterDescriptor>& FlowGroupFilter::parameters() {
    static const std::vector<ParameterDescriptor> declarations = {
        {.key = "min_count",
         .label = "Minimum molecules",
         .type = ParameterType::Int,
         .defaultValue = "2",
         .minimum = 1,
         .maximum = 1e9,
         .help = "Drop groups with fewer molecules (clutter)"},
        {.key = "max_travel",
         .label = "Maximum travel time",
         .type = ParameterType::Int,
         .defaultValue = "5",
         .minimum = 1,
         .maximum = 1e9,
         .unit = "frames",
         .help = "Drop groups whose t_v - t_e is longer (likely chance rejoining)"},
        {.key = "short_time",
         .label = "Short-time exception",
         .type = ParameterType::Int,
         .defaultValue = "1",
         .minimum = 0,
         .maximum = 1e9,
         .unit = "frames",
         .help = "Keep groups with t_v - t_e at most this, even if small"},
        {.key = "large_group",
         .label = "Large-group exception",
         .type = ParameterType::Int,
         .defaultValue = "10",
         .minimum = 1,
         .maximum = 1e9,
         .help = "Keep groups with at least this many molecules, even if slow"},
    };
    return declarations;
}

FlowGroupFilter::FlowGroupFilter(const ParameterValues& values)
    : minCount_(std::size_t(values.integer("min_count"))),
      maxTravel_(std::size_t(values.integer("max_travel"))),
      shortTime_(std::size_t(values.integer("short_time"))),
      largeGroup_(std::size_t(values.integer("large_group"))) {}

bool FlowGroupFilter::keeps(const FlowGroup& group) const {
    const bool bigEnough = group.count() >= minCount_ || group.travelTime() <= shortTime_;
    const bool fastEnough = group.travelTime() <= maxTravel_ || group.count() >= largeGroup_;
    return bigEnough && fastEnough;
}

FlowGroups FlowGroupFilter::apply(const FlowGroups& groups) const {
    return groups.filtered([this](const FlowGroup& group) { return keeps(group); });
}

} // namespace coalesce::model

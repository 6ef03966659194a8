#include "app/ShownFlowGroups.h"

#include "model/DiagramFilter.h"

namespace coalesce::app {

std::vector<std::uint32_t> shownFlowGroups(const model::ClusterRun& run,
                                           const model::DiagramState& state) {
    const model::DiagramFilter filter(
        model::parseParameters(model::DiagramFilter::parameters(), state.filter, "diagram filter"));
    return filter.shownGroups(run.flowGroups(), filter.shownTracks(run.tracks()));
}

} // namespace coalesce::app

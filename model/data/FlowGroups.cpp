#include "model/data/FlowGroups.h"

#include <utility>

namespace coalesce::model {

FlowGroups::FlowGroups(FlowGroupList groups, std::vector<std::size_t> firstFrames,
                       JaggedArray<FlowCounts> counts)
    : groups_(std::move(groups)), firstFrames_(std::move(firstFrames)), counts_(std::move(counts)) {
}

} // namespace coalesce::model

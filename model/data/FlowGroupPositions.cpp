#include "model/data/FlowGroupPositions.h"

#include <utility>

namespace coalesce::model {

FlowGroupPositions::FlowGroupPositions(HugePageVector<FlowGroupPlace> places)
    : places_(std::move(places)) {}

} // namespace coalesce::model

#include "model/Selection.h"

#include <algorithm>

namespace coalesce::model {

Selection Selection::ofParticles(DataSetId dataSet, std::vector<std::int64_t> ids, Origin origin) {
    if (ids.empty())
        return {};
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return {dataSet, origin, std::move(ids)};
}

bool Selection::contains(std::int64_t id) const {
    return std::binary_search(particleIds.begin(), particleIds.end(), id);
}

} // namespace coalesce::model

#include "model/data/ParticleIdOrder.h"

#include "model/data/Error.h"

#include <algorithm>
#include <functional>
#include <numeric>

namespace coalesce::model {

ParticleIdOrder ascendingIdOrder(std::span<const std::int64_t> ids, const std::string& frameName) {
    ParticleIdOrder out;
    const auto repeat = [&](std::int64_t id) {
        return Error("particle ID " + std::to_string(id) + " appears twice in " + frameName,
                     ErrorContext::inFile({}, "id", std::to_string(id)));
    };
    const auto unsorted = std::adjacent_find(ids.begin(), ids.end(), std::greater_equal<>());
    if (unsorted == ids.end())
        return out;
    if (*unsorted == *std::next(unsorted))
        throw repeat(*unsorted);
    out.order.resize(ids.size());
    std::iota(out.order.begin(), out.order.end(), 0u);
    std::sort(out.order.begin(), out.order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });
    for (std::size_t k = 1; k < ids.size(); ++k)
        if (ids[out.order[k]] == ids[out.order[k - 1]])
            throw repeat(ids[out.order[k]]);
    return out;
}

} // namespace coalesce::model

#pragma once
// The reference the comparison tests check RunComparison and the Comparison dock against: frame
// `frame` of two runs compared directly by algorithms::comparePartitions.

#include "algorithms/PartitionComparison.h"
#include "model/data/ClusterRun.h"

#include <cstddef>

namespace coalesce::tests {

inline algorithms::PartitionComparison compareFrame(const model::ClusterRun& a,
                                                    const model::ClusterRun& b, std::size_t frame) {
    const auto fa = a.labels().frame(frame);
    const auto fb = b.labels().frame(frame);
    return algorithms::comparePartitions({*fa.ids, fa.labels.labels()},
                                         {*fb.ids, fb.labels.labels()});
}

} // namespace coalesce::tests

#pragma once
// What the user selected, stated once for every view (ARCHITECTURE.md §2): particles of one data
// set by their stable IDs (frames may order particles differently, so never by index), and
// where the selection came from. Each view derives what it means for its own data.

#include "model/DataSet.h"

#include <cstdint>
#include <vector>

namespace coalesce::model {

struct Selection {
    enum class Origin {
        None,
        Particles, // picked or boxed in the 3D view
        Cluster,   // a cluster's members, picked as its ellipsoid in the 3D view
    };

    DataSetId dataSet = kNoDataSet;
    Origin origin = Origin::None;
    std::vector<std::int64_t> particleIds; // ascending, no repeats

    // IDs in any order, repeats allowed; no IDs give the empty selection.
    static Selection ofParticles(DataSetId dataSet, std::vector<std::int64_t> ids,
                                 Origin origin = Origin::Particles);

    bool isEmpty() const { return particleIds.empty(); }
    bool contains(std::int64_t id) const;
    bool operator==(const Selection&) const = default;
};

} // namespace coalesce::model

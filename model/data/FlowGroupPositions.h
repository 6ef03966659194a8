#pragma once
// Where each flow group of a run went (ARCHITECTURE.md §6, §7): the mean position of its
// molecules at its from frame t_e and at its to frame t_v, per group in the order of the run's
// FlowGroups. Built by algorithms::FlowGroupPositionExtractor; immutable value, thread-safe to
// share. Positions in the trajectory's length unit; a molecule of a run on molecules counts
// with its centre of mass.

#include "model/data/HugePages.h"

#include <cstddef>
#include <glm/glm.hpp>

namespace coalesce::model {

// The departure is unwrapped about the centre of the group's source cluster (the cluster of
// track e at t_e), so a group straddling a periodic face does not average to the box's middle;
// the arrival is the periodic image of the mean arrival nearest the departure, so the way from
// one to the other never crosses the box.
struct FlowGroupPlace {
    glm::dvec3 departure{0.0}; // mean position at t_e
    glm::dvec3 arrival{0.0};   // mean position at t_v
    bool operator==(const FlowGroupPlace&) const = default;
};

class FlowGroupPositions {
public:
    FlowGroupPositions() = default;
    explicit FlowGroupPositions(HugePageVector<FlowGroupPlace> places);

    std::size_t size() const { return places_.size(); }
    // Of group `group` (an index into the run's FlowGroups).
    const FlowGroupPlace& operator[](std::size_t group) const { return places_[group]; }
    std::size_t memoryBytes() const { return places_.capacity() * sizeof(FlowGroupPlace); }
    bool operator==(const FlowGroupPositions&) const = default;

private:
    HugePageVector<FlowGroupPlace> places_;
};

} // namespace coalesce::model
